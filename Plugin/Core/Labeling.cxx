// SPDX-License-Identifier: BSD-3-Clause
#include "Labeling.h"

#include "Parallel.h"

namespace gve
{

namespace
{
template<typename Label>
void relabelAny(const Label* in, std::size_t count, const std::vector<std::int32_t>& table, Label* out)
{
  const std::int32_t* t = table.data();
  parallelFor(0, count,
    [&](std::size_t b, std::size_t e, unsigned)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const Label l = in[v];
        out[v] = l < 0 ? Label(-1) : static_cast<Label>(t[l]);
      }
    });
}
} // namespace

void relabel(const std::int32_t* in, std::size_t count, const std::vector<std::int32_t>& table,
  std::int32_t* out)
{
  relabelAny(in, count, table, out);
}

void relabel(const std::int16_t* in, std::size_t count, const std::vector<std::int32_t>& table,
  std::int16_t* out)
{
  relabelAny(in, count, table, out);
}

void compactLabels(std::int32_t* labels, std::size_t count)
{
  auto* out = reinterpret_cast<std::int16_t*>(labels);
  for (std::size_t v = 0; v < count; ++v)
  {
    const std::int32_t l = labels[v];
    out[v] = static_cast<std::int16_t>(l < 0 ? -1 : l);
  }
}

void relabelInPlace(std::int32_t* labels, std::size_t count, const std::vector<std::int32_t>& table)
{
  relabel(labels, count, table, labels);
}

std::vector<std::uint64_t> countLabels(
  const std::int32_t* labels, std::size_t count, std::size_t labelCount)
{
  const unsigned workers = workerCount();
  std::vector<std::vector<std::uint64_t>> partial(
    workers, std::vector<std::uint64_t>(labelCount, 0));
  parallelFor(0, count,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      auto& c = partial[w];
      for (std::size_t v = b; v < e; ++v)
      {
        if (labels[v] >= 0)
        {
          ++c[static_cast<std::size_t>(labels[v])];
        }
      }
    });
  std::vector<std::uint64_t> total(labelCount, 0);
  for (const auto& c : partial)
  {
    for (std::size_t l = 0; l < labelCount; ++l)
    {
      total[l] += c[l];
    }
  }
  return total;
}

} // namespace gve
