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
  struct Partial
  {
    std::vector<CellMoments> moments;
    std::vector<double> inRow;         ///< voxels of each cell in the current row
    std::vector<std::size_t> touched;  ///< the cells the current row holds
  };
  std::vector<Partial> partial(workers);
  const std::size_t rows = static_cast<std::size_t>(g.dims[1]) * static_cast<std::size_t>(g.dims[2]);
  parallelFor(0, rows,
    [&](std::size_t rb, std::size_t re, unsigned w)
    {
      Partial& p = partial[w];
      p.moments.resize(cellCount);
      p.inRow.assign(cellCount, 0.0);
      for (std::size_t r = rb; r < re; ++r)
      {
        const std::size_t first = r * static_cast<std::size_t>(g.dims[0]);
        // Runs of voxels of one cell (long in real volumes: air, tissue)
        // add up in registers and reach the cell's moments once per run;
        // j and k (constant on a row) once per cell the row touched.
        std::size_t runCell = 0;
        double n = 0.0, sum = 0.0, squares = 0.0, lo = 0.0, hi = 0.0, iLo = 0.0, iHi = 0.0, iSum = 0.0;
        const auto flush = [&]()
        {
          if (n == 0.0)
          {
            return;
          }
          CellMoments& m = p.moments[runCell];
          m.sum += sum;
          m.sumSquares += squares;
          m.min = std::min(m.min, lo);
          m.max = std::max(m.max, hi);
          m.indexLow[0] = std::min(m.indexLow[0], iLo);
          m.indexHigh[0] = std::max(m.indexHigh[0], iHi);
          m.indexSum[0] += iSum;
          if (p.inRow[runCell] == 0.0)
          {
            p.touched.push_back(runCell);
          }
          p.inRow[runCell] += n;
          n = 0.0;
        };
        for (int i = 0; i < g.dims[0]; ++i)
        {
          const std::size_t v = first + static_cast<std::size_t>(i);
          const Label c = labels[v];
          if (c < 0 || !g.counts(v))
          {
            continue;
          }
          const auto cell = static_cast<std::size_t>(c);
          const double x = static_cast<double>(values[v]);
          const double d = x - shift;
          const double ii = static_cast<double>(i + indexOrigin[0]);
          if (cell != runCell || n == 0.0)
          {
            flush();
            runCell = cell;
            sum = squares = iSum = 0.0;
            lo = hi = x;
            iLo = ii;
          }
          n += 1.0;
          sum += d;
          squares += d * d;
          lo = x < lo ? x : lo;
          hi = x > hi ? x : hi;
          iHi = ii;
          iSum += ii;
        }
        flush();
        const double j = static_cast<double>(r % static_cast<std::size_t>(g.dims[1]) + indexOrigin[1]);
        const double k = static_cast<double>(r / static_cast<std::size_t>(g.dims[1]) + indexOrigin[2]);
        for (const std::size_t cell : p.touched)
        {
          CellMoments& m = p.moments[cell];
          const double n = p.inRow[cell];
          m.count += n;
          m.indexLow[1] = std::min(m.indexLow[1], j);
          m.indexHigh[1] = std::max(m.indexHigh[1], j);
          m.indexLow[2] = std::min(m.indexLow[2], k);
          m.indexHigh[2] = std::max(m.indexHigh[2], k);
          m.indexSum[1] += n * j;
          m.indexSum[2] += n * k;
          p.inRow[cell] = 0.0;
        }
        p.touched.clear();
      }
    });
  std::vector<CellMoments> all(cellCount);
  for (const auto& p : partial)
  {
    for (std::size_t c = 0; c < p.moments.size(); ++c)
    {
      all[c].merge(p.moments[c]);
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

std::vector<double> valueBinsOfCells(
  const Histogram2D& h, const std::vector<std::int32_t>& cellOfBin, const std::vector<std::uint8_t>& inRegion)
{
  std::vector<double> perBin(static_cast<std::size_t>(std::max(0, h.nx())), 0.0);
  for (std::size_t b = 0; b < h.counts.size() && b < cellOfBin.size(); ++b)
  {
    const std::int32_t c = cellOfBin[b];
    if (c >= 0 && static_cast<std::size_t>(c) < inRegion.size() && inRegion[c] && h.counts[b] > 0)
    {
      perBin[b % static_cast<std::size_t>(h.nx())] += static_cast<double>(h.counts[b]);
    }
  }
  return perBin;
}

RegionStatistics statisticsOf(
  const CellMoments& m, double shift, const std::vector<double>& perValueBin, const AxisBinning& x)
{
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
  double total = 0.0;
  for (const double c : perValueBin)
  {
    total += c;
  }
  s.median = medianOfBins(perValueBin, total, x);
  return s;
}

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
  return statisticsOf(m, shift, valueBinsOfCells(h, cellOfBin, inRegion), h.x);
}

} // namespace gve
