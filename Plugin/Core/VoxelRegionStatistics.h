// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Analysis.h"
#include "Communicator.h"
#include "Exploration.h"
#include "Histogram.h"
#include "RegionStatistics.h"
#include "ScalarView.h"
#include "VoxelPieces.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gve
{

/// Writes the voxel regions' ids into a RegionId label array (over the
/// histogram regions relabel wrote) and, when rgba is given, their colours
/// (one per voxel region, in order) into an RGBA array of the same voxels.
void writeVoxelRegions(const MutableLabels& regionIds, std::array<unsigned char, 4>* rgba,
  const Exploration& e, const std::vector<std::array<unsigned char, 4>>& rgbaOfVoxelRegion);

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
  /// regionIds: the RegionId labels of the volume (or of this rank's
  /// piece), cellIds its histogram cells, values the scalars (one
  /// component), all over `extent`'s voxels; a missing or mis-sized array
  /// leaves the moments empty (with pieces the rank still joins the
  /// collectives).
  void update(const Exploration& e, const LabelView& regionIds, const LabelView& cellIds,
    const ScalarView& values, const std::array<int, 6>& extent, const Histogram2D& h, double shift,
    const std::vector<CellMoments>& cells, const VoxelPieces* pieces = nullptr,
    Communicator* ranks = nullptr);
  /// Whether update() would keep what it has for this membership.
  bool holds(const std::string& membership) const { return !Moments.empty() && Key == membership; }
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

} // namespace gve
