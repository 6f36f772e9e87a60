// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Palette.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// How a histogram bin is drawn, the one rule the Histogram Explorer dock,
/// the filter's Histogram output (its Display array) and the Python
/// module's PNG share: the region's colour, stronger where log(1 + count)
/// is higher; sparse bins fade towards white (not black) so a few stray
/// voxels do not darken the cells; a light colour (the palette's) is drawn
/// more saturated in its hue; deleted regions grey; empty bins white.
struct HistogramShading
{
  double maxLogCount = 0.0; ///< log1p of the largest count

  static HistogramShading forCounts(const std::vector<std::uint64_t>& counts);
  static HistogramShading forCounts(const std::vector<double>& counts);

  /// RGB in 0..255 of a bin of `count` voxels in a region of `color`;
  /// `dimmed` (the dock's unselected regions while something is selected)
  /// fades the region colour further.
  std::array<std::uint8_t, 3> shade(
    double count, const Color& color, bool visible, bool dimmed = false) const;

  /// The grey a deleted region of this colour is drawn in (0..1).
  static double deletedGrey(const Color& color);

  /// Which of the regions holding voxels of one histogram cell draws bin
  /// (i, j): diagonal stripes two bins wide cycling through them, so a cell
  /// that components or refine divided shows every region it feeds (-1
  /// when there are none).
  static std::int32_t stripedRegion(int i, int j, const std::vector<std::int32_t>& regions);
};

} // namespace gve
