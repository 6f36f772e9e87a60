// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace gve
{

/// One current region as the filter's RegionSummary information property
/// carries it to client-side widgets (a flat array of doubles, Width per
/// region, in id order). The layout lives here only: the filter encodes
/// with encodeRegionSummary, the dock decodes with decodeRegionSummary.
struct RegionSummaryRow
{
  /// Values per row in the flat array.
  static constexpr std::size_t Width = 32;

  int id = -1;
  bool visible = false;
  std::array<double, 3> color{ { 0, 0, 0 } };
  double opacity = 0.0;
  double voxelCount = 0.0; ///< over the whole volume (the histogram's count)
  bool canSplit = false;
  bool canJoin = false;
  // The Regions table's statistics of the scalar.
  double volume = 0.0; ///< voxels x the voxel's volume
  double minimum = 0.0;
  double maximum = 0.0;
  double mean = 0.0;
  double standardDeviation = 0.0;
  double median = 0.0;
  std::array<double, 6> indexBox{ { 0, 0, 0, 0, 0, 0 } }; ///< imin, imax, jmin, ...
  std::array<double, 6> bounds{ { 0, 0, 0, 0, 0, 0 } };   ///< world: xmin, xmax, ...
  std::array<double, 3> centroid{ { 0, 0, 0 } };          ///< world
  int parent = -1; ///< the region components or refine divided; -1 for histogram regions
  /// How the region was made.
  enum Origin
  {
    Histogram = 0,
    Components = 1,
    Refine = 2
  };
  int origin = Histogram;
};

std::vector<double> encodeRegionSummary(const std::vector<RegionSummaryRow>& rows);
/// The rows of a flat array; a trailing partial row is ignored.
std::vector<RegionSummaryRow> decodeRegionSummary(const double* values, std::size_t count);

/// The histogram's axes as the HistogramAxes information property carries
/// them.
struct HistogramAxesSummary
{
  static constexpr std::size_t Width = 7;

  int nx = 0;
  int ny = 0;
  double xOrigin = 0.0;
  double xWidth = 0.0;
  double yOrigin = 0.0;
  double yWidth = 0.0;
  double countedVoxels = 0.0;

  std::array<double, Width> encode() const;
  /// Nothing (nx = ny = 0) from fewer than Width values.
  static HistogramAxesSummary decode(const double* values, std::size_t count);
};

} // namespace gve
