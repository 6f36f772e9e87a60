// SPDX-License-Identifier: BSD-3-Clause
// What vtkHistogramHierarchy adds for the regions components and refine
// make (private to the module): the voxels the core reads, the per-voxel
// overrides of the outputs, and the statistics such regions need.
#pragma once

#include "Communicator.h"
#include "Exploration.h"
#include "GradientBands.h"
#include "RegionStatistics.h"
#include "VoxelRegionStatistics.h"
#include "VoxelRegions.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;

class vtkUnsignedCharArray;
class vtkUnsignedShortArray;

namespace gve
{
namespace vtkhelpers
{

/// The voxels behind the exploration for gve::Exploration::setVoxelAccess:
/// the cell ids, and a sampler reading the scalars (component or magnitude,
/// as the histogram, less valueOrigin: the volume's lowest value) and the
/// quantised gradient back in data units.
/// `unavailable` says why voxel operations cannot run (then nothing else
/// is read).
VoxelAccess voxelAccess(vtkDataArray* cellIds, const int extent[6], vtkDataArray* scalars,
  int component, double valueOrigin, vtkUnsignedShortArray* gradient,
  const ValueRange& gradientRange, const std::string& unavailable);

/// The rendering bands (gve::GradientBands) in a VTK gradient array:
/// restored or applied, the array marked modified when it changed.
void restoreBands(GradientBands& bands, vtkUnsignedShortArray* gradient);
void applyBands(GradientBands& bands, vtkUnsignedShortArray* gradient, const Exploration& e,
  const std::array<int, 3>& dims);

/// Writes the voxel regions' ids into RegionId (over the histogram regions
/// relabel wrote) and, when given, their colours into RegionColor
/// (gve::writeVoxelRegions on the arrays' memory).
void writeVoxelRegions(vtkDataArray* regionIds, vtkUnsignedCharArray* rgba, const Exploration& e,
  const std::vector<std::array<unsigned char, 4>>& rgbaOfVoxelRegion);

/// The voxel-region statistics of a VTK volume: the scalars' component (or
/// magnitude) and the label arrays handed to gve::VoxelRegionStatistics.
void updateVoxelStatistics(VoxelRegionStatistics& statistics, const Exploration& e,
  vtkDataArray* regionIds, vtkDataArray* cellIds, vtkImageData* input, vtkDataArray* scalars,
  int component, const Histogram2D& h, double shift, const std::vector<CellMoments>& cells,
  const VoxelPieces* pieces = nullptr, Communicator* ranks = nullptr);

} // namespace vtkhelpers
} // namespace gve
