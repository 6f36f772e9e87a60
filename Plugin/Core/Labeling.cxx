// SPDX-License-Identifier: BSD-3-Clause
#include "Labeling.h"

#include "Parallel.h"

#include <algorithm>

namespace gve
{

namespace
{
template<typename Label>
void relabelAny(
  const Label* in, std::size_t count, const std::vector<std::int32_t>& table, Label* out)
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

void relabelCompact(
  std::int32_t* labels, std::size_t count, const std::vector<std::int32_t>& table, unsigned workers)
{
  const std::int32_t* t = table.data();
  auto* out = reinterpret_cast<std::int16_t*>(labels);
  // Rounded up, so that the last 16-bit slot (bytes up to 2 count) stays
  // below the first 32-bit value step 2 reads (byte 4 half).
  const std::size_t half = (count + 1) / 2;
  workers = workers > 0 ? workers : workerCount();
  if (workers < 2 || count < 2)
  {
    for (std::size_t v = 0; v < count; ++v)
    {
      const std::int32_t l = labels[v];
      out[v] = static_cast<std::int16_t>(l < 0 ? -1 : t[l]);
    }
    return;
  }
  // Step 1: worker 0 takes [0, half) (its 16-bit writes trail its 32-bit
  // reads), the others relabel [half, count) where it lies.
  parallelFor(
    0, workers,
    [&](std::size_t wb, std::size_t we, unsigned)
    {
      for (std::size_t w = wb; w < we; ++w)
      {
        if (w == 0)
        {
          for (std::size_t v = 0; v < half; ++v)
          {
            const std::int32_t l = labels[v];
            out[v] = static_cast<std::int16_t>(l < 0 ? -1 : t[l]);
          }
          continue;
        }
        const std::size_t n = count - half, share = (n + workers - 2) / (workers - 1);
        const std::size_t b = half + (w - 1) * share, e = std::min(count, b + share);
        for (std::size_t v = b; v < e; ++v)
        {
          const std::int32_t l = labels[v];
          labels[v] = l < 0 ? -1 : t[l];
        }
      }
    },
    workers);
  // Step 2: out[half, count) occupies bytes [2 half, 2 count), all below
  // byte 4 half where the values still to be read begin.
  parallelFor(
    half, count,
    [&](std::size_t b, std::size_t e, unsigned)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        out[v] = static_cast<std::int16_t>(labels[v]);
      }
    },
    workers);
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
