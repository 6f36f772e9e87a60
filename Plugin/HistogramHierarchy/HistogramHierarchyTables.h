// SPDX-License-Identifier: BSD-3-Clause
// Ports 1-3 of vtkHistogramHierarchy (private to the module).
#pragma once

#include "Analysis.h"
#include "Exploration.h"
#include "Histogram.h"

class vtkImageData;
class vtkTable;

namespace gve
{
namespace vtkhelpers
{

/// The histogram as an image of exactly outputBins bins (announced in
/// RequestInformation before the data is read); bins the data does not
/// reach (integer data with fewer values than bins) are empty.
void fillHistogram(vtkImageData* image, const int outputBins[2], const Histogram2D& h,
  const Analysis& a, const Exploration& e);

/// One row per cell: its region, visibility, colour, opacity, voxels, peak.
void fillRegions(vtkTable* table, const Histogram2D& h, const Analysis& a, const Exploration& e,
  const VoxelTally& tally);

/// The joins in order, with their weights.
void fillHierarchy(vtkTable* table, const Analysis& a);

} // namespace vtkhelpers
} // namespace gve
