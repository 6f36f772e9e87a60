// SPDX-License-Identifier: BSD-3-Clause
// Ports 1-3 of vtkHistogramHierarchy (private to the module).
#pragma once

#include "Analysis.h"
#include "Exploration.h"
#include "Histogram.h"
#include "ImageGeometry.h"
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

/// One row per cell: its region, visibility, colour, opacity, voxels, peak;
/// on the rows of current regions (Active) also the region's statistics:
/// Volume (voxels x spacing cubed), Minimum, Maximum, Mean,
/// StandardDeviation, Median of the scalar, IndexBounds, Bounds (world),
/// Centroid (world). Other rows hold NaN there. statistics: one per
/// e.regions() entry (HistogramHierarchySession::cellRegionStatistics).
void fillRegions(vtkTable* table, const Histogram2D& h, const Analysis& a, const Exploration& e,
  const VoxelTally& tally, const ImageGeometry& geometry,
  const std::vector<RegionStatistics>& statistics);

/// The joins in order, with their weights.
void fillHierarchy(vtkTable* table, const Analysis& a);

} // namespace vtkhelpers
} // namespace gve
