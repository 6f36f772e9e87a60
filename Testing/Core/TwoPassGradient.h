// SPDX-License-Identifier: BSD-3-Clause
// The gradient histogram's definition, evaluated the straightforward way
// (stencil once for the range, once more for the bins, all in double): the
// reference the core's one-pass measureGradient + binWithGradient must
// equal bin for bin.
#pragma once

#include "Histogram.h"

namespace gve
{
namespace reference
{

/// Range of the gradient magnitude over finite, non-excluded voxels.
template<typename T>
ValueRange gradientMagnitudeRange(const Grid& g, const T* values)
{
  const gve::detail::GradientStencil<T> stencil(g, values);
  std::vector<ValueRange> partial(workerCount());
  std::vector<std::vector<double>> rows(workerCount());
  gve::detail::forEachRow(g,
    [&](int j, int k, std::size_t first, unsigned w)
    {
      auto& m2 = rows[w];
      m2.resize(static_cast<std::size_t>(g.dims[0]));
      stencil.rowMagnitudesSquared(j, k, first, m2.data());
      double lo = INFINITY, hi = -INFINITY;
      const std::uint8_t* excluded = g.excluded;
      const std::uint8_t* uncounted = g.uncounted;
      if (!excluded && !uncounted && !std::is_floating_point_v<T>)
      {
        // The common case (a whole integer volume): a branch-free min/max.
        for (int i = 0; i < g.dims[0]; ++i)
        {
          lo = std::min(lo, m2[i]);
          hi = std::max(hi, m2[i]);
        }
      }
      else
      {
        for (int i = 0; i < g.dims[0]; ++i)
        {
          const std::size_t v = first + i;
          if ((excluded && excluded[v]) || (uncounted && uncounted[v]) ||
              !gve::detail::isFinite(values[v]))
          {
            continue;
          }
          lo = std::min(lo, m2[i]);
          hi = std::max(hi, m2[i]);
        }
      }
      if (hi >= lo)
      {
        partial[w].include(std::sqrt(lo));
        partial[w].include(std::sqrt(hi));
      }
    });
  ValueRange all;
  for (const auto& r : partial)
  {
    all.include(r);
  }
  return all;
}

/// Second pass of the definition: bins[v] holds the x bin; adds the y bin.
template<typename T>
VoxelTally addGradientAxis(const Grid& g, const T* values, const AxisBinning& yBinning, int nx,
  std::int32_t* bins, std::vector<std::uint64_t>& counts)
{
  const gve::detail::GradientStencil<T> stencil(g, values);
  return gve::detail::addSecondAxis(g, yBinning, nx, bins, counts,
    [&](int j, int k, std::size_t first, double* out)
    {
      stencil.rowMagnitudesSquared(j, k, first, out);
      for (int i = 0; i < g.dims[0]; ++i)
      {
        out[i] = std::sqrt(out[i]);
      }
    });
}

/// The whole histogram by the definition (ranges from the data).
template<typename T>
Histogram2D gradientHistogram(const Grid& g, const T* values, int binsX, int binsY,
  std::int32_t* bins, VoxelTally& tally)
{
  Histogram2D h;
  const ValueRange xr = fieldRange(g, values), yr = gradientMagnitudeRange(g, values);
  h.x = AxisBinning::fromRange(xr.min, xr.max, binsX, std::is_integral_v<T>);
  h.y = AxisBinning::fromRange(yr.min, yr.max, binsY, false);
  tally = assignScalarBins(g, values, h.x, bins);
  tally += addGradientAxis(g, values, h.y, h.nx(), bins, h.counts);
  return h;
}

} // namespace reference
} // namespace gve
