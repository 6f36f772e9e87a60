// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Binning.h"
#include "GradientRows.h"
#include "Parallel.h"
#include "Volume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace gve
{

/// 2D histogram: x = scalar value, y = second attribute; bins x-fastest.
struct Histogram2D
{
  AxisBinning x;
  AxisBinning y;
  std::vector<std::uint64_t> counts;

  int nx() const { return x.bins; }
  int ny() const { return y.bins; }
  std::size_t binCount() const { return counts.size(); }
};

namespace detail
{

template<typename T>
inline bool isFinite(T v)
{
  if constexpr (std::is_floating_point_v<T>)
  {
    return std::isfinite(v);
  }
  else
  {
    (void)v;
    return true;
  }
}

template<typename T>
constexpr bool isIntegerValued()
{
  return std::is_integral_v<T>;
}

/// Rows (j, k) are the unit of parallel work: they stay cache friendly and
/// still split 2D images.
inline std::size_t rowCount(const Grid& g)
{
  return static_cast<std::size_t>(g.dims[1]) * static_cast<std::size_t>(g.dims[2]);
}

/// Central differences in physical units; one-sided where the grid ends or
/// a neighbour is not finite, zero along a flat axis, so 2D images and
/// masked floats get the gradient a user expects.
template<typename T>
class GradientStencil
{
public:
  GradientStencil(const Grid& g, const T* v)
    : Values(v)
  {
    for (int a = 0; a < 3; ++a)
    {
      Dims[a] = g.dims[a];
      InverseSpacing[a] = g.spacing[a] != 0.0 ? 1.0 / g.spacing[a] : 0.0;
    }
    Strides[0] = 1;
    Strides[1] = g.dims[0];
    Strides[2] = static_cast<std::ptrdiff_t>(g.dims[0]) * g.dims[1];
  }

  double magnitudeSquared(std::size_t index, const int ijk[3]) const
  {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double d = derivative(index, ijk[a], a);
      sum += d * d;
    }
    return sum;
  }

  /// Squared gradient magnitude of every voxel of row (j, k), starting at
  /// voxel index first. Interior rows of integer data take a branch-free
  /// path: this loop is most of the histogram's cost.
  void rowMagnitudesSquared(int j, int k, std::size_t first, double* out) const
  {
    const int nx = Dims[0];
    const bool interiorRow = !std::is_floating_point_v<T> && nx >= 3 && j > 0 && j < Dims[1] - 1 &&
                             k > 0 && k < Dims[2] - 1;
    int ijk[3] = { 0, j, k };
    if (!interiorRow)
    {
      for (int i = 0; i < nx; ++i)
      {
        ijk[0] = i;
        out[i] = magnitudeSquared(first + i, ijk);
      }
      return;
    }
    const T* row = Values + first;
    const std::ptrdiff_t sy = Strides[1], sz = Strides[2];
    const double hx = 0.5 * InverseSpacing[0], hy = 0.5 * InverseSpacing[1],
                 hz = 0.5 * InverseSpacing[2];
    // Integer differences first where they are exact (8- and 16-bit
    // values): the same doubles as differences of doubles, with half the
    // conversions.
    using Difference = std::conditional_t<(sizeof(T) <= 2), int, double>;
    for (int i = 1; i < nx - 1; ++i)
    {
      const double gx = static_cast<double>(static_cast<Difference>(row[i + 1]) -
                                            static_cast<Difference>(row[i - 1])) *
                        hx;
      const double gy = static_cast<double>(static_cast<Difference>(row[i + sy]) -
                                            static_cast<Difference>(row[i - sy])) *
                        hy;
      const double gz = static_cast<double>(static_cast<Difference>(row[i + sz]) -
                                            static_cast<Difference>(row[i - sz])) *
                        hz;
      out[i] = gx * gx + gy * gy + gz * gz;
    }
    ijk[0] = 0;
    out[0] = magnitudeSquared(first, ijk);
    ijk[0] = nx - 1;
    out[nx - 1] = magnitudeSquared(first + nx - 1, ijk);
  }

private:
  double derivative(std::size_t index, int coordinate, int axis) const
  {
    const int n = Dims[axis];
    if (n < 2)
    {
      return 0.0;
    }
    const std::ptrdiff_t s = Strides[axis];
    const double centre = static_cast<double>(Values[index]);
    const bool hasLow = coordinate > 0 && isFinite(Values[index - s]);
    const bool hasHigh = coordinate < n - 1 && isFinite(Values[index + s]);
    if (hasLow && hasHigh)
    {
      return (static_cast<double>(Values[index + s]) - static_cast<double>(Values[index - s])) *
             0.5 * InverseSpacing[axis];
    }
    if (hasHigh)
    {
      return (static_cast<double>(Values[index + s]) - centre) * InverseSpacing[axis];
    }
    if (hasLow)
    {
      return (centre - static_cast<double>(Values[index - s])) * InverseSpacing[axis];
    }
    return 0.0;
  }

  const T* Values;
  int Dims[3];
  std::ptrdiff_t Strides[3];
  double InverseSpacing[3];
};

template<typename RowFn>
void forEachRow(const Grid& g, RowFn&& rowFn)
{
  parallelFor(0, rowCount(g),
    [&](std::size_t rb, std::size_t re, unsigned worker)
    {
      for (std::size_t r = rb; r < re; ++r)
      {
        const int j = static_cast<int>(r % static_cast<std::size_t>(g.dims[1]));
        const int k = static_cast<int>(r / static_cast<std::size_t>(g.dims[1]));
        rowFn(j, k, r * static_cast<std::size_t>(g.dims[0]), worker);
      }
    });
}

} // namespace detail

/// Range of the finite, non-excluded values.
template<typename T>
ValueRange fieldRange(const Grid& g, const T* values)
{
  std::vector<ValueRange> partial(workerCount());
  detail::forEachRow(g,
    [&](int, int, std::size_t first, unsigned w)
    {
      ValueRange& r = partial[w];
      const std::uint8_t* excluded = g.excluded;
      const std::uint8_t* uncounted = g.uncounted;
      if (!excluded && !uncounted && !std::is_floating_point_v<T>)
      {
        if (g.dims[0] > 0)
        {
          const auto [lo, hi] = std::minmax_element(values + first, values + first + g.dims[0]);
          r.include(static_cast<double>(*lo));
          r.include(static_cast<double>(*hi));
        }
        return;
      }
      for (int i = 0; i < g.dims[0]; ++i)
      {
        const std::size_t v = first + i;
        if ((excluded && excluded[v]) || (uncounted && uncounted[v]) ||
            !detail::isFinite(values[v]))
        {
          continue;
        }
        r.include(static_cast<double>(values[v]));
      }
    });
  ValueRange all;
  for (const auto& r : partial)
  {
    all.include(r);
  }
  return all;
}

namespace detail
{

/// The x bin of voxel v, or -1 (tallied as excluded, non-finite or out of
/// range; uncounted voxels are binned but left out of every tally): the one
/// rule both binning passes apply.
template<typename T>
inline std::int32_t scalarBin(
  const Grid& g, std::size_t v, T value, const BinLookup& xBin, VoxelTally& t)
{
  VoxelTally ignored;
  VoxelTally& tv = g.counts(v) ? t : ignored;
  if (g.excluded && g.excluded[v])
  {
    ++tv.excluded;
    return -1;
  }
  if (!isFinite(value))
  {
    ++tv.nonFinite;
    return -1;
  }
  const std::int32_t b = xBin(static_cast<double>(value));
  if (b < 0)
  {
    ++tv.outOfRange;
  }
  return b;
}

} // namespace detail

/// First pass: bins[v] = x bin of voxel v, or -1 when it takes no part.
template<typename T>
VoxelTally assignScalarBins(
  const Grid& g, const T* values, const AxisBinning& binning, std::int32_t* bins)
{
  std::vector<VoxelTally> partial(workerCount());
  const BinLookup xBin(binning);
  detail::forEachRow(g,
    [&](int, int, std::size_t first, unsigned w)
    {
      VoxelTally& t = partial[w];
      for (int i = 0; i < g.dims[0]; ++i)
      {
        const std::size_t v = first + i;
        bins[v] = detail::scalarBin(g, v, values[v], xBin, t);
      }
    });
  VoxelTally all;
  for (const auto& t : partial)
  {
    all += t;
  }
  return all;
}

namespace detail
{

/// The counting scaffold of the binning passes: per-worker 32-bit partial
/// counts (half the cache footprint of the scattered increments, flushed
/// before they could overflow) merged into counts at the end.
/// rowFn(j, k, first, partialCounts, tally, worker) handles one row.
template<typename RowFn>
VoxelTally countRows(
  const Grid& g, std::size_t binTotal, std::vector<std::uint64_t>& counts, RowFn&& rowFn)
{
  const unsigned workers = workerCount();
  std::vector<std::vector<std::uint32_t>> partialCounts(workers);
  std::vector<std::vector<std::uint64_t>> flushed(workers);
  std::vector<std::uint64_t> sinceFlush(workers, 0);
  std::vector<VoxelTally> partial(workers);
  forEachRow(g,
    [&](int j, int k, std::size_t first, unsigned w)
    {
      auto& c = partialCounts[w];
      if (c.empty())
      {
        c.assign(binTotal, 0);
        flushed[w].assign(binTotal, 0);
      }
      if (sinceFlush[w] > 0xF0000000u)
      {
        for (std::size_t b = 0; b < binTotal; ++b)
        {
          flushed[w][b] += c[b];
          c[b] = 0;
        }
        sinceFlush[w] = 0;
      }
      rowFn(j, k, first, c.data(), partial[w], w);
      sinceFlush[w] += static_cast<std::uint64_t>(g.dims[0]);
    });
  counts.assign(binTotal, 0);
  VoxelTally all;
  for (unsigned w = 0; w < workers; ++w)
  {
    all += partial[w];
    if (!partialCounts[w].empty())
    {
      for (std::size_t b = 0; b < binTotal; ++b)
      {
        counts[b] += flushed[w][b] + partialCounts[w][b];
      }
    }
  }
  return all;
}

/// Adds the y bin of one voxel whose x bin is xb >= 0: returns the 2D bin,
/// or -1 (tallied as non-finite or out of range).
inline std::int32_t combineBins(std::int32_t xb, double y, const BinLookup& yBin, int nx,
  bool counted, std::uint32_t* c, VoxelTally& t)
{
  if (!std::isfinite(y))
  {
    t.nonFinite += counted;
    return -1;
  }
  const int yb = yBin(y);
  if (yb < 0)
  {
    t.outOfRange += counted;
    return -1;
  }
  const std::int32_t b = xb + nx * yb;
  c[static_cast<std::size_t>(b)] += counted;
  t.binned += counted;
  return b;
}

/// Second pass for a per-voxel second attribute: combines the x bin
/// already in bins[v] with the y bin of the row's second values, and counts.
/// rowValues(j, k, first, out) fills out[i] for the row's voxels.
template<typename RowValues>
VoxelTally addSecondAxis(const Grid& g, const AxisBinning& yBinning, int nx, std::int32_t* bins,
  std::vector<std::uint64_t>& counts, RowValues&& rowValues)
{
  std::vector<std::vector<double>> rowBuffers(workerCount());
  const BinLookup yBin(yBinning);
  return countRows(g, static_cast<std::size_t>(nx) * yBinning.bins, counts,
    [&](int j, int k, std::size_t first, std::uint32_t* c, VoxelTally& t, unsigned w)
    {
      auto& y = rowBuffers[w];
      y.resize(static_cast<std::size_t>(g.dims[0]));
      rowValues(j, k, first, y.data());
      for (int i = 0; i < g.dims[0]; ++i)
      {
        const std::size_t v = first + i;
        if (bins[v] >= 0)
        {
          bins[v] = combineBins(bins[v], y[i], yBin, nx, g.counts(v), c, t);
        }
      }
    });
}

} // namespace detail

/// Where the gradient pass also stores each voxel's gradient magnitude,
/// quantised to 16 bits from min (0) to max (65535; max may lie below min)
/// (0 for non-finite ones): the y-axis
/// array a 2D transfer function renders with, at half a float's memory.
struct QuantizedGradient
{
  std::uint16_t* values = nullptr;
  double min = 0.0;
  double max = 0.0;
};

/// The histogram of value against gradient magnitude evaluates the
/// gradient stencil once (it is most of the cost), in two passes over the
/// voxels that share the caller's bins buffer:
///  1. measureGradient: the x and gradient ranges (as fieldRange and the
///     two-pass gradientMagnitudeRange define them), and each voxel's
///     magnitude as a float in bins[v];
///  2. binWithGradient, once the (MPI-reduced) ranges gave the binnings:
///     reads the float back, bins x and y, counts, and writes the 2D bin
///     over it.
/// The bins are exact, not float-rounded: a float within its rounding
/// error (2^-24 relative) of a bin edge, or one that cannot carry the
/// magnitude (NaN, below 1e-30 or above 1e30), is resolved from the
/// stencil again in double, as the two-pass definition computes it.
struct GradientRanges
{
  ValueRange x;
  ValueRange y;
};

namespace detail
{

/// A magnitude as pass 1 stores it: NaN means "recompute in pass 2".
inline float storedMagnitude(double g)
{
  return g == 0.0 || (g >= 1e-30 && g <= 1e30) ? static_cast<float>(g)
                                               : std::numeric_limits<float>::quiet_NaN();
}

/// The magnitude pass 1 stores for a squared magnitude m2, whichever way
/// its row goes: the vectorised rows' single-precision root of the float
/// square wherever m2 is a normal float (within 1.5 * 2^-24 of the exact
/// magnitude), else storedMagnitude of the double root. One rule, so the
/// GradientMagnitude output does not depend on the row's path: under MPI a
/// piece cut along x has a masked voxel in every row, and those rows'
/// levels came out one step off the one-process ones.
inline float storedMagnitudeOfSquare(double m2)
{
  return m2 == 0.0 || (m2 >= 1e-36 && m2 <= 1e36) ? std::sqrt(static_cast<float>(m2))
                                                  : storedMagnitude(std::sqrt(m2));
}

inline void storeFloat(std::int32_t* slot, float f)
{
  std::memcpy(slot, &f, sizeof f);
}

inline float loadFloat(const std::int32_t* slot)
{
  float f;
  std::memcpy(&f, slot, sizeof f);
  return f;
}

} // namespace detail

template<typename T>
GradientRanges measureGradient(const Grid& g, const T* values, std::int32_t* bins)
{
  static_assert(sizeof(float) == sizeof(std::int32_t), "bins hold a float in pass 1");
  const detail::GradientStencil<T> stencil(g, values);
  struct Partial
  {
    ValueRange x, y;
    std::vector<double> m2;
    std::vector<float> f;
  };
  std::vector<Partial> partial(workerCount());
  detail::forEachRow(g,
    [&](int j, int k, std::size_t first, unsigned w)
    {
      Partial& p = partial[w];
      p.m2.resize(static_cast<std::size_t>(g.dims[0]));
      double* m2 = p.m2.data();
      stencil.rowMagnitudesSquared(j, k, first, m2);
      double lo = INFINITY, hi = -INFINITY;
      const std::uint8_t* excluded = g.excluded;
      const std::uint8_t* uncounted = g.uncounted;
      if constexpr (detail::hasFastGradientRows<T>())
      {
        if (g.plainRow(first, p.m2.size()))
        {
          // The common case (8- or 16-bit values, no voxel of the row
          // masked): vectorised.
          p.f.resize(p.m2.size());
          if (detail::measureRow(values + first, m2, g.dims[0], p.f.data(), p.x, lo, hi))
          {
            std::memcpy(bins + first, p.f.data(), p.f.size() * sizeof(float));
          }
          else
          {
            for (int i = 0; i < g.dims[0]; ++i)
            {
              detail::storeFloat(bins + first + i, detail::storedMagnitudeOfSquare(m2[i]));
            }
          }
          if (hi >= lo)
          {
            p.y.include(std::sqrt(lo));
            p.y.include(std::sqrt(hi));
          }
          return;
        }
      }
      if (!excluded && !uncounted && !std::is_floating_point_v<T>)
      {
        // A whole integer volume of a wider type: branch-free.
        if (g.dims[0] > 0)
        {
          const auto [xlo, xhi] = std::minmax_element(values + first, values + first + g.dims[0]);
          p.x.include(static_cast<double>(*xlo));
          p.x.include(static_cast<double>(*xhi));
        }
        for (int i = 0; i < g.dims[0]; ++i)
        {
          lo = std::min(lo, m2[i]);
          hi = std::max(hi, m2[i]);
          detail::storeFloat(bins + first + i, detail::storedMagnitudeOfSquare(m2[i]));
        }
      }
      else
      {
        for (int i = 0; i < g.dims[0]; ++i)
        {
          const std::size_t v = first + i;
          detail::storeFloat(bins + v, detail::storedMagnitudeOfSquare(m2[i]));
          if ((excluded && excluded[v]) || (uncounted && uncounted[v]) ||
              !detail::isFinite(values[v]))
          {
            continue;
          }
          p.x.include(static_cast<double>(values[v]));
          lo = std::min(lo, m2[i]);
          hi = std::max(hi, m2[i]);
        }
      }
      if (hi >= lo)
      {
        p.y.include(std::sqrt(lo));
        p.y.include(std::sqrt(hi));
      }
    });
  GradientRanges all;
  for (const auto& p : partial)
  {
    all.x.include(p.x);
    all.y.include(p.y);
  }
  return all;
}

template<typename T>
VoxelTally binWithGradient(const Grid& g, const T* values, const AxisBinning& xBinning,
  const AxisBinning& yBinning, std::int32_t* bins, std::vector<std::uint64_t>& counts,
  QuantizedGradient quantized = {})
{
  const detail::GradientStencil<T> stencil(g, values);
  const BinLookup xBin(xBinning), yBin(yBinning);
  const int nx = xBinning.bins;
  // (A reversed range, max below min, quantises the steepest to 0.)
  const double q = quantized.max != quantized.min ? 65535.0 / (quantized.max - quantized.min) : 0.0;
  // A float f = fl(m) satisfies |f - m| <= 2^-24 m, and the vectorised
  // rows' f = sqrtf(fl(m^2)) |f - m| <= 1.5 * 2^-24 m (GradientRows.h):
  // either way [f(1-e), f(1+e)] holds m.
  constexpr double e = 1.0 / (1 << 22);
  std::vector<std::vector<double>> exactRows(workerCount());
  // Per worker: the y bins of a row that sureBins decided (-1: not sure).
  std::vector<std::vector<std::int32_t>> sureRows(
    workerCount(), std::vector<std::int32_t>(static_cast<std::size_t>(std::max(g.dims[0], 0))));
  // Rows of 8- or 16-bit values without masked voxels take the vectorised
  // path.
  const detail::FastMagnitudeBins fastY(yBinning, e);
  std::unique_ptr<detail::ValueBinTable<T>> xTable;
  const bool fastRows = detail::hasFastGradientRows<T>() && fastY.usable();
  if constexpr (detail::hasFastGradientRows<T>())
  {
    if (fastRows)
    {
      xTable = std::make_unique<detail::ValueBinTable<T>>(xBin);
    }
  }
  // A finite magnitude's 16-bit level (by value: the row loops below copy
  // it into registers).
  const auto levelOf = [qMin = quantized.min, q](double y)
  { return static_cast<std::uint16_t>(std::min(std::max((y - qMin) * q, 0.0), 65535.0) + 0.5); };
  // One plain row of 8- or 16-bit values; returns the voxels it binned and
  // hands the ones it cannot decide to binVoxel (the documented rule).
  const auto fastRow = [&](auto quantize, const T* row, std::int32_t* out, std::uint16_t* qrow,
                         std::uint32_t* c, std::vector<std::int32_t>& sureRow,
                         const auto& binVoxel) -> std::uint64_t
  {
    // Locals, so the stores below cannot make the compiler reload them.
    const detail::FastMagnitudeBins& y = fastY;
    const std::int32_t* xBins = xTable->table();
    const int n = g.dims[0];
    const std::int32_t columns = nx;
    std::uint64_t binned = 0;
    // Neighbouring voxels often share a bin (air, a material's interior):
    // counting runs keeps the increments off one memory slot's
    // store-to-load chain.
    std::int32_t runBin = -1;
    std::uint32_t runLength = 0;
    std::int32_t* sure = sureRow.data();
    y.sureBins(reinterpret_cast<const float*>(out), n, sure);
    if constexpr (decltype(quantize)::value)
    {
      // Every voxel's level from its float; binVoxel rewrites the ones it
      // takes (NaN markers, edges) from the exact magnitude.
      detail::levelsOfRow(reinterpret_cast<const float*>(out), n, quantized.min, q, qrow);
    }
    for (int i = 0; i < n; ++i)
    {
      const float f = detail::loadFloat(out + i);
      const int yb = sure[i] >= 0 ? sure[i] : y.decide(f);
      const std::int32_t xb = xBins[detail::ValueBinTable<T>::index(row[i])];
      if ((yb | xb) < 0)
      {
        binVoxel(i);
        continue;
      }
      const std::int32_t b = xb + columns * yb;
      if (b != runBin)
      {
        if (runLength > 0)
        {
          c[static_cast<std::size_t>(runBin)] += runLength;
        }
        binned += runLength;
        runBin = b;
        runLength = 0;
      }
      ++runLength;
      out[i] = b;
    }
    if (runLength > 0)
    {
      c[static_cast<std::size_t>(runBin)] += runLength;
    }
    return binned + runLength;
  };
  return detail::countRows(g, static_cast<std::size_t>(nx) * yBinning.bins, counts,
    [&](int j, int k, std::size_t first, std::uint32_t* c, VoxelTally& t, unsigned w)
    {
      auto& exact = exactRows[w];
      exact.clear(); // the row's double magnitudes, computed only if needed
      const auto exactMagnitude = [&](int i)
      {
        if (exact.empty())
        {
          exact.resize(static_cast<std::size_t>(g.dims[0]));
          stencil.rowMagnitudesSquared(j, k, first, exact.data());
          for (double& m : exact)
          {
            m = std::sqrt(m);
          }
        }
        return exact[static_cast<std::size_t>(i)];
      };
      std::uint16_t* qrow = quantized.values ? quantized.values + first : nullptr;
      const auto quantize = [&](int i, double y)
      { qrow[i] = std::isfinite((y - quantized.min) * q) ? levelOf(y) : 0; };
      // The documented rule for voxel i of the row.
      const auto binVoxel = [&](int i)
      {
        const std::size_t v = first + i;
        const double f = detail::loadFloat(bins + v);
        // The y bin when both ends of f's rounding interval agree, else
        // (or for a NaN marker) the exact magnitude's.
        double y = f;
        int yb = yBin(f * (1.0 - e));
        if (yb < 0 || yb != yBin(f * (1.0 + e)))
        {
          y = exactMagnitude(i);
          yb = -2;
        }
        if (qrow)
        {
          quantize(i, y);
        }
        // scalarBin tallies the voxels that get no x bin.
        const std::int32_t xb = detail::scalarBin(g, v, values[v], xBin, t);
        std::int32_t b = -1;
        if (xb >= 0 && yb >= 0)
        {
          b = xb + nx * yb;
          c[static_cast<std::size_t>(b)] += g.counts(v);
          t.binned += g.counts(v);
        }
        else if (xb >= 0)
        {
          b = detail::combineBins(xb, y, yBin, nx, g.counts(v), c, t);
        }
        bins[v] = b;
      };
      if constexpr (detail::hasFastGradientRows<T>())
      {
        if (fastRows && g.plainRow(first, static_cast<std::size_t>(g.dims[0])))
        {
          if (qrow)
          {
            t.binned += fastRow(
              std::true_type{}, values + first, bins + first, qrow, c, sureRows[w], binVoxel);
          }
          else
          {
            t.binned += fastRow(
              std::false_type{}, values + first, bins + first, qrow, c, sureRows[w], binVoxel);
          }
          return;
        }
      }
      for (int i = 0; i < g.dims[0]; ++i)
      {
        binVoxel(i);
      }
    });
}

/// Second pass, any per-voxel attribute as the y axis.
template<typename T>
VoxelTally addAttributeAxis(const Grid& g, const T* values, const AxisBinning& yBinning, int nx,
  std::int32_t* bins, std::vector<std::uint64_t>& counts)
{
  return detail::addSecondAxis(g, yBinning, nx, bins, counts,
    [&](int, int, std::size_t first, double* out)
    {
      for (int i = 0; i < g.dims[0]; ++i)
      {
        const T v = values[first + i];
        out[i] = detail::isFinite(v) ? static_cast<double>(v) : NAN;
      }
    });
}

/// Everything a serial caller needs: ranges from the data unless given,
/// then both passes. Distributed callers run the passes themselves and
/// reduce ranges and counts in between.
struct HistogramOptions
{
  int binsX = 256;
  int binsY = 256;
  bool useXRange = false; ///< else from the data
  double xRange[2] = { 0.0, 1.0 };
  bool useYRange = false;
  double yRange[2] = { 0.0, 1.0 };
};

constexpr int MaximumBinsPerAxis = 1024;

inline int clampBins(int requested)
{
  return requested < 1 ? 1 : (requested > MaximumBinsPerAxis ? MaximumBinsPerAxis : requested);
}

namespace detail
{

inline ValueRange givenRange(const double range[2])
{
  ValueRange r;
  r.include(range[0]);
  r.include(range[1]);
  return r;
}

} // namespace detail

/// xValues of type TX; yValues == nullptr selects the gradient magnitude of
/// xValues (one stencil evaluation: measureGradient + binWithGradient).
template<typename TX, typename TY = TX>
Histogram2D buildHistogram(const Grid& g, const TX* xValues, const TY* yValues,
  const HistogramOptions& options, std::int32_t* bins, VoxelTally& tally)
{
  Histogram2D h;
  ValueRange xr, yr;
  if (yValues)
  {
    xr = options.useXRange ? detail::givenRange(options.xRange) : fieldRange(g, xValues);
    yr = options.useYRange ? detail::givenRange(options.yRange) : fieldRange(g, yValues);
  }
  else
  {
    const GradientRanges measured = measureGradient(g, xValues, bins);
    xr = options.useXRange ? detail::givenRange(options.xRange) : measured.x;
    yr = options.useYRange ? detail::givenRange(options.yRange) : measured.y;
  }
  h.x =
    AxisBinning::fromRange(xr.min, xr.max, clampBins(options.binsX), detail::isIntegerValued<TX>());
  h.y = AxisBinning::fromRange(
    yr.min, yr.max, clampBins(options.binsY), yValues != nullptr && detail::isIntegerValued<TY>());
  if (yValues)
  {
    tally = assignScalarBins(g, xValues, h.x, bins);
    tally += addAttributeAxis(g, yValues, h.y, h.nx(), bins, h.counts);
  }
  else
  {
    tally = binWithGradient(g, xValues, h.x, h.y, bins, h.counts);
  }
  return h;
}

/// Scalar value against its gradient magnitude, the paper's histogram.
template<typename TX>
Histogram2D buildHistogram(const Grid& g, const TX* xValues, std::nullptr_t,
  const HistogramOptions& options, std::int32_t* bins, VoxelTally& tally)
{
  return buildHistogram<TX, TX>(g, xValues, static_cast<const TX*>(nullptr), options, bins, tally);
}

} // namespace gve
