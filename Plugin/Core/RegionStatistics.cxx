// SPDX-License-Identifier: BSD-3-Clause
#include "RegionStatistics.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace gve
{

void CellMoments::merge(const CellMoments& o)
{
  count += o.count;
  sum += o.sum;
  sumSquares += o.sumSquares;
  min = std::min(min, o.min);
  max = std::max(max, o.max);
  for (int a = 0; a < 3; ++a)
  {
    indexLow[a] = std::min(indexLow[a], o.indexLow[a]);
    indexHigh[a] = std::max(indexHigh[a], o.indexHigh[a]);
    indexSum[a] += o.indexSum[a];
  }
}

template<typename T, typename Label>
std::vector<CellMoments> cellMoments(const Grid& g, const T* values, const Label* labels,
  std::size_t cellCount, const std::array<int, 3>& indexOrigin, double shift)
{
  const unsigned workers = workerCount();
  std::vector<std::vector<CellMoments>> partial(workers);
  const std::size_t rows = static_cast<std::size_t>(g.dims[1]) * static_cast<std::size_t>(g.dims[2]);
  parallelFor(0, rows,
    [&](std::size_t rb, std::size_t re, unsigned w)
    {
      auto& mine = partial[w];
      mine.resize(cellCount);
      for (std::size_t r = rb; r < re; ++r)
      {
        const double j = static_cast<double>(r % static_cast<std::size_t>(g.dims[1]) + indexOrigin[1]);
        const double k = static_cast<double>(r / static_cast<std::size_t>(g.dims[1]) + indexOrigin[2]);
        const std::size_t first = r * static_cast<std::size_t>(g.dims[0]);
        for (int i = 0; i < g.dims[0]; ++i)
        {
          const std::size_t v = first + static_cast<std::size_t>(i);
          const Label c = labels[v];
          if (c < 0 || !g.counts(v))
          {
            continue;
          }
          CellMoments& m = mine[static_cast<std::size_t>(c)];
          const double x = static_cast<double>(values[v]);
          const double d = x - shift;
          const double ii = static_cast<double>(i + indexOrigin[0]);
          m.count += 1.0;
          m.sum += d;
          m.sumSquares += d * d;
          m.min = std::min(m.min, x);
          m.max = std::max(m.max, x);
          m.indexLow = { { std::min(m.indexLow[0], ii), std::min(m.indexLow[1], j),
            std::min(m.indexLow[2], k) } };
          m.indexHigh = { { std::max(m.indexHigh[0], ii), std::max(m.indexHigh[1], j),
            std::max(m.indexHigh[2], k) } };
          m.indexSum[0] += ii;
          m.indexSum[1] += j;
          m.indexSum[2] += k;
        }
      }
    });
  std::vector<CellMoments> all(cellCount);
  for (const auto& mine : partial)
  {
    for (std::size_t c = 0; c < mine.size(); ++c)
    {
      all[c].merge(mine[c]);
    }
  }
  return all;
}

#define GVE_INSTANTIATE(T)                                                                         \
  template std::vector<CellMoments> cellMoments<T, std::int16_t>(const Grid&, const T*,            \
    const std::int16_t*, std::size_t, const std::array<int, 3>&, double);                          \
  template std::vector<CellMoments> cellMoments<T, std::int32_t>(const Grid&, const T*,            \
    const std::int32_t*, std::size_t, const std::array<int, 3>&, double);
GVE_INSTANTIATE(std::int8_t)
GVE_INSTANTIATE(std::uint8_t)
GVE_INSTANTIATE(std::int16_t)
GVE_INSTANTIATE(std::uint16_t)
GVE_INSTANTIATE(std::int32_t)
GVE_INSTANTIATE(std::uint32_t)
GVE_INSTANTIATE(std::int64_t)
GVE_INSTANTIATE(std::uint64_t)
GVE_INSTANTIATE(long long)
GVE_INSTANTIATE(unsigned long long)
GVE_INSTANTIATE(char)
GVE_INSTANTIATE(float)
GVE_INSTANTIATE(double)
#undef GVE_INSTANTIATE

namespace
{

/// The value below which half the region's voxels lie, from its counts per
/// value bin.
double medianOfBins(const std::vector<double>& perBin, double total, const AxisBinning& x)
{
  const double half = 0.5 * total;
  double below = 0.0;
  for (std::size_t b = 0; b < perBin.size(); ++b)
  {
    if (perBin[b] > 0.0 && below + perBin[b] >= half)
    {
      const int bin = static_cast<int>(b);
      if (x.width == 1.0 && x.origin == std::floor(x.origin) + 0.5)
      {
        return x.center(bin); // one integer value per bin: exact
      }
      const double fraction = (half - below) / perBin[b];
      return x.origin + x.width * (static_cast<double>(bin) + fraction);
    }
    below += perBin[b];
  }
  return NAN;
}

} // namespace

RegionStatistics regionStatistics(const std::vector<CellMoments>& moments,
  const std::vector<std::uint8_t>& inRegion, double shift, const Histogram2D& h,
  const std::vector<std::int32_t>& cellOfBin)
{
  CellMoments m;
  for (std::size_t c = 0; c < moments.size() && c < inRegion.size(); ++c)
  {
    if (inRegion[c])
    {
      m.merge(moments[c]);
    }
  }
  RegionStatistics s;
  s.voxels = static_cast<std::uint64_t>(m.count);
  if (m.count <= 0.0)
  {
    s.min = s.max = s.mean = s.standardDeviation = s.median = NAN;
    return s;
  }
  const double meanShifted = m.sum / m.count;
  s.mean = shift + meanShifted;
  s.standardDeviation = std::sqrt(std::max(0.0, m.sumSquares / m.count - meanShifted * meanShifted));
  s.min = m.min;
  s.max = m.max;
  for (int a = 0; a < 3; ++a)
  {
    s.indexBounds[2 * a] = static_cast<int>(m.indexLow[a]);
    s.indexBounds[2 * a + 1] = static_cast<int>(m.indexHigh[a]);
    s.centroidIndex[a] = m.indexSum[a] / m.count;
  }
  std::vector<double> perBin(static_cast<std::size_t>(std::max(0, h.nx())), 0.0);
  double total = 0.0;
  for (std::size_t b = 0; b < h.counts.size() && b < cellOfBin.size(); ++b)
  {
    const std::int32_t c = cellOfBin[b];
    if (c >= 0 && static_cast<std::size_t>(c) < inRegion.size() && inRegion[c] && h.counts[b] > 0)
    {
      perBin[b % static_cast<std::size_t>(h.nx())] += static_cast<double>(h.counts[b]);
      total += static_cast<double>(h.counts[b]);
    }
  }
  s.median = medianOfBins(perBin, total, h.x);
  return s;
}

} // namespace gve
