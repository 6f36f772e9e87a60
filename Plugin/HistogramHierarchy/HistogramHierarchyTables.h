// SPDX-License-Identifier: BSD-3-Clause
// Ports 1-3 of vtkHistogramHierarchy (private to the module).
#pragma once

#include "Analysis.h"
#include "Exploration.h"
#include "Histogram.h"
#include "RegionStatistics.h"

#include <array>
#include <vector>

class vtkImageData;
class vtkTable;

namespace gve
{
namespace vtkhelpers
{

/// The histogram as an image of exactly outputBins bins (announced in
/// RequestInformation before the data is read); bins the data does not
/// reach (integer data with fewer values than bins) are empty.
/// TransferFunction: binRgba (gve::TransferSource) per bin, RGBA floats.
void fillHistogram(vtkImageData* image, const int outputBins[2], const Histogram2D& h,
  const Analysis& a, const Exploration& e, const std::vector<float>& binRgba);

/// Where the voxels are in space: index (i, j, k) lies at
/// origin + direction * (index * spacing), as vtkImageData places it.
struct ImageGeometry
{
  std::array<double, 3> origin{ { 0, 0, 0 } };
  std::array<double, 3> spacing{ { 1, 1, 1 } };
  std::array<double, 9> direction{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };

  static ImageGeometry Of(vtkImageData* image);
  std::array<double, 3> point(const std::array<double, 3>& index) const;
  /// World bounds (xmin, xmax, ...) of an index box (imin, imax, ...).
  std::array<double, 6> worldBounds(const std::array<int, 6>& indexBox) const;
};

/// What fillRegions needs for the statistics columns: the cells' moments
/// (reduced over ranks) and the image's geometry.
struct StatisticsSource
{
  std::vector<CellMoments> moments;
  double shift = 0.0;
  ImageGeometry geometry;
};

/// One row per cell: its region, visibility, colour, opacity, voxels, peak;
/// on the rows of current regions (Active) also the region's statistics:
/// Volume (voxels x spacing cubed), Minimum, Maximum, Mean,
/// StandardDeviation, Median of the scalar, IndexBounds, Bounds (world),
/// Centroid (world). Other rows hold NaN there. statistics: one per
/// e.regions() entry (currentRegionStatistics).
void fillRegions(vtkTable* table, const Histogram2D& h, const Analysis& a, const Exploration& e,
  const VoxelTally& tally, const ImageGeometry& geometry,
  const std::vector<RegionStatistics>& statistics);

/// The statistics of every current region, in e.regions() order: computed
/// once per update for the dock's summary and the Regions table.
std::vector<RegionStatistics> currentRegionStatistics(
  const Histogram2D& h, const Analysis& a, const Exploration& e, const StatisticsSource& source);

/// The joins in order, with their weights.
void fillHierarchy(vtkTable* table, const Analysis& a);

} // namespace vtkhelpers
} // namespace gve
