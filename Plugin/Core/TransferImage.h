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
std::vector<std::int32_t> nearestCellOfBins(
  const std::vector<std::int32_t>& cellOfBin, int nx, int ny);

/// The y axis of the shaded rendering is the filter's 16-bit
/// GradientMagnitude array. A 2D transfer function cannot tell apart two
/// voxels with the same value and gradient, but components and refine put
/// voxels of one histogram cell into different regions; so real gradients
/// are quantised to 0..RealGradientTop and the top 1/16 of the axis holds
/// one band per voxel region. The filter writes the band's top value into
/// the region's voxels and its bottom value into the voxels around them
/// (26-neighbours in no voxel region); the band's rows ramp from the
/// surroundings at the bottom to the region's colour and opacity at the
/// top. A ray sample between the region and its surroundings then gets
/// each side's share of the interpolation, a smooth surface (a hard band
/// would render only samples wholly inside, eroded and aliased); shading
/// comes from the scalars' own gradient. The bottom row is the real
/// transfer function's row at the shell's mean true gradient, so the
/// one-voxel layer around the region renders in the regions its values lie
/// in (at that gradient). It was transparent: a region deleted inside a
/// visible one left holes a voxel deep in it (pv.Rendering's pieces check).
constexpr std::uint16_t RealGradientTop = 61439;
/// Bands: after a gap of 256 values (4 of 1024 rows), 128 values (2 rows)
/// each, 30 of them.
constexpr int BandGap = 256;
constexpr int BandWidth = 128;
constexpr int BandCount = 30;
/// The value whose texel row centre (1024 rows over 0..65535) is row j.
inline std::uint16_t rowCentreValue(int j)
{
  return static_cast<std::uint16_t>((j + 0.5) * 65535.0 / 1024.0 + 0.5);
}
/// The GradientMagnitude value of the voxels of the region in band slot,
/// and of the voxels around them (on the centres of the band's two rows).
inline std::uint16_t bandValue(int slot)
{
  return rowCentreValue((RealGradientTop + 1 + BandGap) / 64 + 2 * slot + 1);
}
inline std::uint16_t bandShellValue(int slot)
{
  return rowCentreValue((RealGradientTop + 1 + BandGap) / 64 + 2 * slot);
}
/// The band a 16-bit axis value lies in (-1 for none: real gradients, the
/// gap, past the last band) and where in it, 0 at the bottom, 1 at the top.
int bandOfValue(double q, int bands, double* position = nullptr);
/// The factor that stretches a gradient range so that its end quantises to
/// RealGradientTop (its minimum: quantizedGradientSpan).
constexpr double GradientRangeStretch = 65535.0 / RealGradientTop;
/// What 0 and 65535 of the 16-bit gradient stand for, given the real
/// gradient range [min, max]: reversed, the steepest gradient at 0 and the
/// flattest at RealGradientTop, next to the gap below the bands. A ray
/// sample between a band's edge and the voxel beyond it sweeps every row
/// between the two values; the flat air a region's edge mostly meets is
/// then a few rows away, where the steepest gradients were all the axis
/// away: with the steepest at the top, the Cranium's skin piece drew in the
/// colours of bone's boundary cells, which lie at high gradients.
inline std::array<double, 2> quantizedGradientSpan(double min, double max)
{
  return { { max, max - (max - min) * GradientRangeStretch } };
}

/// One voxel region's band: its colour and shown opacity.
struct TransferBand
{
  int slot = 0;
  std::array<float, 4> rgba{ { 0, 0, 0, 0 } }; ///< straight colour, shown opacity
  /// The shell's mean true gradient on the 16-bit axis (< 0: unknown, the
  /// bottom row transparent).
  double shellGradient = -1.0;
};

/// What a region transfer function is built from, per analysis and
/// exploration state. Colours are straight (not premultiplied) RGBA in
/// [0, 1]; alpha is the region's opacity per OpacityUnitDistance.
struct TransferSource
{
  AxisBinning x, y;              ///< the histogram's binning
  std::array<double, 2> xData{}; ///< the range the renderer maps x over
  std::array<double, 2> yData{}; ///< likewise for the y-axis array
  std::vector<float> binRgba;    ///< nx * ny * 4, every bin filled
  /// yData is the reversed, stretched gradient range
  /// (quantizedGradientSpan): rows above RealGradientTop are transparent
  /// except for the bands.
  bool reservesBands = false;
  std::vector<TransferBand> bands;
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
std::vector<float> buildTransferImage(
  const TransferSource& source, const TransferImageOptions& options);

} // namespace gve
