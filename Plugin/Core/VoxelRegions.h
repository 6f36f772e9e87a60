// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Connectivity.h"
#include "Heights.h"
#include "Operation.h"
#include "ScalarView.h"
#include "VoxelPieces.h"
#include "Weights.h"

#include <array>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gve
{

/// At most this many regions come from components and refine: each one
/// renders through a band of rows of its own at the top of the region
/// transfer function (TransferImage.h's BandCount), and the bands share
/// 1/16 of it.
constexpr std::int32_t MaxVoxelRegions = 30;

using VoxelList = std::shared_ptr<const VoxelIndices>;
/// Values sampled at listed voxels. Single precision: a region's own
/// histogram needs no more (its bins are 1/256 of its range), and half the
/// memory of millions of samples is half the page faults.
using VoxelSamples = LargeVector<float>;

/// A region that is a set of voxels rather than a union of histogram cells:
/// what components and refine make. Its voxels leave their histogram
/// region for good (a later split or join of that region does not touch
/// them), so two regions can share a histogram cell.
struct VoxelRegion
{
  std::int32_t parent = -1; ///< the region its voxels came from
  Operation::Kind origin = Operation::Kind::Components;
  std::int32_t asked = 1; ///< the operation's N (components) or K (refine)
  std::int32_t rank = 0;  ///< among the regions that operation made, 0 first (the largest)
  VoxelList voxels;       ///< ascending linear indices
  /// The histogram cells its voxels lie in, ascending, with their counts.
  std::vector<std::pair<std::int32_t, std::uint64_t>> cellVoxels;

  /// The voxels listed here: with pieces under MPI, this rank's grid's.
  std::uint64_t voxelCount() const { return voxels ? voxels->size() : 0; }
  /// The region's voxels over all ranks, each counted once (cellVoxels).
  std::uint64_t totalVoxelCount() const
  {
    std::uint64_t n = 0;
    for (const auto& c : cellVoxels)
    {
      n += c.second;
    }
    return n;
  }
};

/// What refine needs to build a region's own histogram: the analysis's
/// bins and rules.
struct RefineSettings
{
  int binsX = 256;
  int binsY = 256;
  bool integerX = false; ///< integer scalars: bins of whole values
  HeightOptions heights;
  WeightOptions weights;
  /// The noise tier of the region's own histogram, as a share of the
  /// region's voxels (at least the analysis's): what is a structure in a
  /// whole volume is noise within one region, and the tail of a material
  /// breaks into hundreds of little cells that must chain up before the
  /// cut (measured: headsq's bone, F1 0.10 -> 0.80 in one refine).
  double noiseFraction = 0.02;
};

/// The last results of voxel operations, keyed by the exploration state
/// they ran in (the operations before them), so replaying the list at every
/// update, undo and redo do not label the voxels again.
class VoxelOperationCache
{
public:
  const std::vector<VoxelList>* find(const std::string& key);
  void store(const std::string& key, std::vector<VoxelList> result);
  void clear() { Entries.clear(); }

  static constexpr std::size_t Capacity = 16;

private:
  std::list<std::pair<std::string, std::vector<VoxelList>>> Entries; ///< newest first
};

/// The voxels behind a hierarchy: the cell of every voxel of the analysed
/// grid (-1: none) and, for refine, the two axis values of listed voxels.
struct VoxelAccess
{
  std::array<int, 3> dims{ { 0, 0, 0 } };
  const std::int16_t* cells16 = nullptr; ///< one of the two
  const std::int32_t* cells32 = nullptr;
  /// x (value) and y (second axis) of each listed voxel, in list order.
  std::function<void(const VoxelIndices&, VoxelSamples&, VoxelSamples&)> sample;
  RefineSettings refine;
  /// Why voxel operations cannot run here (empty: they can).
  std::string unavailable;
  VoxelOperationCache* cache = nullptr;
  /// Under MPI with one piece holding the whole volume and the other
  /// ranks none (a serial reader): whether this rank holds it, and how the
  /// ranks agree on each voxel operation's outcome (the holder's error and
  /// number of new regions replace the others', called once per operation
  /// on every rank, in the same order). Unset: one process.
  bool holdsVoxels = true;
  std::function<void(std::optional<std::string>& error, std::size_t& regions)> agree;
  /// With agree: the holder's numbers to every rank, in place (the same
  /// length on every rank), so that what the ranks decide from the voxels
  /// (where a piece lies) is the holder's everywhere.
  std::function<void(std::vector<std::uint64_t>&)> fromHolder;
  /// Under MPI with the volume in pieces (a parallel reader): this rank's
  /// piece and the collectives every rank takes part in (VoxelPieces.h).
  std::optional<VoxelPieces> pieces;

  std::size_t voxelCount() const
  {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
           static_cast<std::size_t>(dims[2]);
  }
  std::int32_t cellOf(std::uint32_t v) const { return cells16 ? cells16[v] : cells32[v]; }
};

/// VoxelAccess::sample over plain arrays: xs the values less valueOrigin
/// (single precision; values without data: xs is only sized, the caller
/// fills it), ys the quantised gradient back in data units (gradientOrigin
/// + gradientScale * q), every worker taking a share of the list.
void sampleVoxels(const VoxelIndices& voxels, const ScalarView& values,
  const std::uint16_t* gradient, double gradientOrigin, double gradientScale, double valueOrigin,
  VoxelSamples& xs, VoxelSamples& ys);

/// Runs of the voxels whose cell is flagged in inCell (ascending voxel
/// order), leaving out the voxels set in the bit mask `taken` (may be empty).
std::vector<VoxelRun> cellRuns(const VoxelAccess& access, const std::vector<std::uint8_t>& inCell,
  const LargeVector<std::uint64_t>& taken);

/// The histogram cells (0 .. cellCount - 1; -1 first for voxels without
/// one) of listed voxels, with counts; with pieces, of the voxels each rank
/// counts, summed over the ranks (collective).
std::vector<std::pair<std::int32_t, std::uint64_t>> cellsOfVoxels(
  const VoxelAccess& access, const VoxelIndices& voxels, std::int32_t cellCount);

/// Refine (paper Sec. 8): the voxels' own 2D histogram over their own
/// ranges, analysed with the same rules and cut into k regions. Returns
/// the groups of voxels (ascending indices) but the largest, which stays
/// the region (with any voxel that has no bin), largest first; none when
/// their histogram has a single peak. With pieces (collective), the
/// ranges, the histogram and the groups' sizes are those of every rank's
/// counted voxels, so every rank makes the same cut and lists the voxels
/// of its grid that fall in each group; dims is then its grid's shape.
std::vector<VoxelIndices> refineVoxels(const VoxelIndices& voxels, const VoxelSamples& x,
  const VoxelSamples& y, const RefineSettings& settings, int k, const VoxelPieces* pieces = nullptr,
  const std::array<int, 3>& dims = { { 0, 0, 0 } });

} // namespace gve
