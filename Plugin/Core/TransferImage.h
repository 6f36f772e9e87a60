// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Binning.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// For every bin, the cell of the nearest non-empty bin (itself when it is
/// not empty; -1 only when every bin is empty). A ray samples the volume
/// between voxel centres, where (value, gradient) pairs can fall into bins
/// no voxel filled; without this they would render as holes. Ties go to
/// the lower cell id, so the result is deterministic.
std::vector<std::int32_t> nearestCellOfBins(const std::vector<std::int32_t>& cellOfBin, int nx, int ny);

/// What a region transfer function is built from, per analysis and
/// exploration state. Colours are straight (not premultiplied) RGBA in
/// [0, 1]; alpha is the region's opacity per OpacityUnitDistance.
struct TransferSource
{
  AxisBinning x, y;                ///< the histogram's binning
  std::array<double, 2> xData{};   ///< the range the renderer maps x over
  std::array<double, 2> yData{};   ///< likewise for the y-axis array
  std::vector<float> binRgba;      ///< nx * ny * 4, every bin filled
  bool valid() const { return !binRgba.empty() && x.bins > 0 && y.bins > 0; }
};

struct TransferImageOptions
{
  int width = 1024; ///< the GPU mapper resamples anything else (Lanczos)
  int height = 1024;
  /// Ray step over the distance at which alpha is the region's opacity:
  /// VTK corrects 1D opacities for the sample distance but not 2D ones,
  /// so the image holds 1 - (1 - a)^ratio.
  double sampleToUnitRatio = 1.0;
  /// Gaussian smoothing across region borders, in bins (0: exact regions).
  /// Noise moves voxels near a border of two regions back and forth across
  /// it; a soft border turns that speckle into a blend.
  double borderSmoothing = 0.0;
};

/// The RGBA float image (width * height * 4, x fastest) of a 2D transfer
/// function over [xData] x [yData]: each pixel centre takes the colour of
/// the bin its (value, gradient) falls in (bilinear between smoothed bins
/// when borderSmoothing > 0), with the alpha corrected for the ray step.
std::vector<float> buildTransferImage(const TransferSource& source, const TransferImageOptions& options);

} // namespace gve
