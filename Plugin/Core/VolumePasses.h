// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Histogram.h"
#include "RegionStatistics.h"
#include "ScalarView.h"
#include "Volume.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// The analysis passes of Histogram.h and RegionStatistics.h over a volume
/// of any numeric type: the VTK layer hands the core a ScalarView and the
/// core picks the typed pass, so the type dispatch lives here once rather
/// than in each caller (see Histogram.h for what each pass computes).
/// On a grid of no voxels (an empty MPI piece) the view may hold no data:
/// the passes then read nothing and still give the reductions their shape.

/// fieldRange: the range over the grid's counted voxels.
ValueRange fieldRange(const Grid& g, const ScalarView& values);

/// measureGradient: the value and gradient-magnitude ranges, each voxel's
/// magnitude stored in bins for binWithGradient.
GradientRanges measureGradient(const Grid& g, const ScalarView& values, std::int32_t* bins);

/// binWithGradient: the 2D bins of value x gradient magnitude, counted.
VoxelTally binWithGradient(const Grid& g, const ScalarView& values, const AxisBinning& xBinning,
  const AxisBinning& yBinning, std::int32_t* bins, std::vector<std::uint64_t>& counts,
  QuantizedGradient quantized);

/// assignScalarBins then addAttributeAxis: the 2D bins of value x a second
/// array, counted.
VoxelTally binWithAttribute(const Grid& g, const ScalarView& values, const ScalarView& second,
  const AxisBinning& xBinning, const AxisBinning& yBinning, std::int32_t* bins,
  std::vector<std::uint64_t>& counts);

/// cellMoments over 16- or 32-bit cell ids.
std::vector<CellMoments> cellMoments(const Grid& g, const ScalarView& values,
  const LabelView& cells, std::size_t cellCount, const std::array<int, 3>& indexOrigin,
  double shift);

} // namespace gve
