// SPDX-License-Identifier: BSD-3-Clause
#include "RegionStatistics.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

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

namespace
{

/// One worker's moments, and the cells the current row touched.
struct PartialMoments
{
  std::vector<CellMoments> moments;
  std::vector<double> inRow;        ///< voxels of each cell in the current row
  std::vector<std::size_t> touched; ///< the cells the current row holds
};

/// 8- and 16-bit values add up exactly in 64-bit integers (one-cycle adds
/// instead of a floating-point chain per sum), about a whole-number shift;
/// other types in double about the shift itself.
template<typename T>
constexpr bool sumsInIntegers()
{
  return std::is_integral_v<T> && sizeof(T) <= 2;
}

/// Adds one row (its values, labels and ghost flags from voxel 0 of the
/// row) to p: the row is scanned as runs of one cell (long in real volumes:
/// air, tissue), each summed in registers and added to its cell's moments
/// once; its index sums follow from the run's ends.
template<typename T, typename Label, bool Ghosts, bool Filtered>
void addRow(const T* values, const Label* labels, const std::uint8_t* uncounted,
  const std::uint8_t* wanted, int n, int iOrigin, double shift, PartialMoments& p)
{
  using Sum = std::conditional_t<sumsInIntegers<T>(), long long, double>;
  const Sum base =
    sumsInIntegers<T>() ? static_cast<Sum>(std::llround(shift)) : static_cast<Sum>(shift);
  const double residual = shift - static_cast<double>(base); // 0 for double sums
  const auto counted = [&](int i) { return labels[i] >= 0 && (!Ghosts || !uncounted[i]); };
  int i = 0;
  while (i < n)
  {
    if (!counted(i))
    {
      ++i;
      continue;
    }
    const Label c = labels[i];
    if (Filtered && !wanted[static_cast<std::size_t>(c)])
    {
      for (++i; i < n && labels[i] == c; ++i)
      {
      }
      continue;
    }
    const int start = i;
    Sum sum = 0, squares = 0;
    T lo = values[i], hi = values[i];
    for (; i < n && labels[i] == c && (!Ghosts || !uncounted[i]); ++i)
    {
      const T x = values[i];
      const Sum d = static_cast<Sum>(x) - base;
      sum += d;
      squares += d * d;
      lo = x < lo ? x : lo;
      hi = x > hi ? x : hi;
    }
    const double count = static_cast<double>(i - start);
    const auto cell = static_cast<std::size_t>(c);
    CellMoments& m = p.moments[cell];
    const double s = static_cast<double>(sum);
    m.sum += s - count * residual;
    m.sumSquares += static_cast<double>(squares) - 2.0 * residual * s + count * residual * residual;
    m.min = std::min(m.min, static_cast<double>(lo));
    m.max = std::max(m.max, static_cast<double>(hi));
    m.indexLow[0] = std::min(m.indexLow[0], static_cast<double>(start + iOrigin));
    m.indexHigh[0] = std::max(m.indexHigh[0], static_cast<double>(i - 1 + iOrigin));
    // start + ... + (i - 1), offset by the piece's origin.
    m.indexSum[0] +=
      0.5 * count * static_cast<double>(start + i - 1) + count * static_cast<double>(iOrigin);
    if (p.inRow[cell] == 0.0)
    {
      p.touched.push_back(cell);
    }
    p.inRow[cell] += count;
  }
}

} // namespace

template<typename T, typename Label>
std::vector<CellMoments> cellMoments(const Grid& g, const T* values, const Label* labels,
  std::size_t cellCount, const std::array<int, 3>& indexOrigin, double shift,
  const std::array<int, 6>* box, const std::vector<std::uint8_t>* wanted)
{
  // The x range of every row, and which rows: all, or the box's.
  const int x0 = box ? std::max(0, (*box)[0]) : 0;
  const int x1 = box ? std::min(g.dims[0], (*box)[1]) : g.dims[0];
  const auto inBox = [&](std::size_t r)
  {
    if (!box)
    {
      return true;
    }
    const int y = static_cast<int>(r % static_cast<std::size_t>(g.dims[1]));
    const int z = static_cast<int>(r / static_cast<std::size_t>(g.dims[1]));
    return x0 < x1 && y >= (*box)[2] && y < (*box)[3] && z >= (*box)[4] && z < (*box)[5];
  };
  // (A table shorter than the labels cannot be read: then every label.)
  const std::uint8_t* flags = wanted && wanted->size() >= cellCount ? wanted->data() : nullptr;
  const unsigned workers = workerCount();
  std::vector<PartialMoments> partial(workers);
  const std::size_t rows =
    static_cast<std::size_t>(g.dims[1]) * static_cast<std::size_t>(g.dims[2]);
  parallelFor(0, rows,
    [&](std::size_t rb, std::size_t re, unsigned w)
    {
      PartialMoments& p = partial[w];
      p.moments.resize(cellCount);
      p.inRow.assign(cellCount, 0.0);
      for (std::size_t r = rb; r < re; ++r)
      {
        if (!inBox(r))
        {
          continue;
        }
        const std::size_t first =
          r * static_cast<std::size_t>(g.dims[0]) + static_cast<std::size_t>(x0);
        const std::uint8_t* ghosts = g.uncounted ? g.uncounted + first : nullptr;
        const int n = x1 - x0, i0 = indexOrigin[0] + x0;
        if (ghosts)
        {
          flags ? addRow<T, Label, true, true>(
                    values + first, labels + first, ghosts, flags, n, i0, shift, p)
                : addRow<T, Label, true, false>(
                    values + first, labels + first, ghosts, nullptr, n, i0, shift, p);
        }
        else
        {
          flags ? addRow<T, Label, false, true>(
                    values + first, labels + first, nullptr, flags, n, i0, shift, p)
                : addRow<T, Label, false, false>(
                    values + first, labels + first, nullptr, nullptr, n, i0, shift, p);
        }
        // j and k (constant on a row) once per cell the row touched.
        const double j =
          static_cast<double>(r % static_cast<std::size_t>(g.dims[1]) + indexOrigin[1]);
        const double k =
          static_cast<double>(r / static_cast<std::size_t>(g.dims[1]) + indexOrigin[2]);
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
    const std::int16_t*, std::size_t, const std::array<int, 3>&, double,                           \
    const std::array<int, 6>*, const std::vector<std::uint8_t>*);                                  \
  template std::vector<CellMoments> cellMoments<T, std::int32_t>(const Grid&, const T*,            \
    const std::int32_t*, std::size_t, const std::array<int, 3>&, double,                           \
    const std::array<int, 6>*, const std::vector<std::uint8_t>*);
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

std::vector<double> valueBinsOfCells(const Histogram2D& h,
  const std::vector<std::int32_t>& cellOfBin, const std::vector<std::uint8_t>& inRegion)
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
  s.standardDeviation =
    std::sqrt(std::max(0.0, m.sumSquares / m.count - meanShifted * meanShifted));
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
