// SPDX-License-Identifier: BSD-3-Clause
// What vtkHistogramHierarchy adds for the regions components and refine
// make (private to the module): the voxels the core reads, the per-voxel
// overrides of the outputs, and the statistics such regions need.
#pragma once

#include "Analysis.h"
#include "Communicator.h"
#include "Exploration.h"
#include "GradientBands.h"
#include "RegionStatistics.h"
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
/// relabel wrote) and, when given, their colours (one per voxel region, in
/// order) into RegionColor.
void writeVoxelRegions(vtkDataArray* regionIds, vtkUnsignedCharArray* rgba, const Exploration& e,
  const std::vector<std::array<unsigned char, 4>>& rgbaOfVoxelRegion);

/// Statistics once voxel regions exist: a region is no longer a union of
/// cells, so its moments come from one pass over the RegionId output, and
/// the value bins (for the median) from the histogram less what the voxel
/// regions took. Kept until the membership of the voxels changes.
class VoxelRegionStatistics
{
public:
  /// Recomputes when e's membership differs from the last call's. cells:
  /// the moments of every histogram cell (over all ranks), which give the
  /// regions no voxel region took from (empty: every region from the
  /// labels). With pieces (a volume split over MPI ranks; collective), of
  /// the voxels each rank counts, reduced over the ranks.
  void update(const Exploration& e, vtkDataArray* regionIds, vtkDataArray* cellIds,
    vtkImageData* input, vtkDataArray* scalars, int component, const Histogram2D& h, double shift,
    const std::vector<CellMoments>& cells, const VoxelPieces* pieces = nullptr,
    Communicator* ranks = nullptr);
  void forget() { Key.clear(); }

  /// One per e.regions() entry.
  std::vector<RegionStatistics> statistics(
    const Exploration& e, const Histogram2D& h, const Analysis& a, double shift) const;

private:
  void reduceOverPieces(
    const Exploration& e, const VoxelPieces& pieces, Communicator& ranks, std::size_t nx);

  std::string Key;
  std::vector<CellMoments> Moments;           ///< per region id
  std::vector<std::vector<double>> OwnBins;   ///< per voxel region: voxels per value bin
  std::vector<std::vector<double>> TakenBins; ///< per cell: value bins voxel regions took
};

} // namespace vtkhelpers
} // namespace gve
