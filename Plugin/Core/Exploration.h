// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Hierarchy.h"
#include "Operation.h"
#include "Palette.h"
#include "VoxelRegions.h"

#include <cstdint>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace gve
{

/// An operation line that could not be applied.
struct OperationError
{
  std::size_t line = 0; ///< 1-based position in the list
  std::string text;     ///< the line as given
  std::string reason;

  /// "line 3 ('split 99'): region 99 is not a current region"
  std::string describe() const;
};

/// How the regions look before any operation: per cell, the opacity and
/// whether it starts deleted (a region takes the values of its own cell).
/// Empty vectors mean the paper's start: every region visible and opaque.
struct StartAppearance
{
  std::vector<double> opacity;       ///< per cell, in [0, 1]
  std::vector<std::uint8_t> deleted; ///< per cell
  /// Joins of the k-cut left undone at the start (materialStartPlan): the
  /// start then has k + openJoins.size() regions. Part of the membership
  /// key, so caches and replays tell the two starts apart.
  std::vector<std::int32_t> openJoins;
};

/// The user's view of the hierarchy (paper Sec. 5): which joins are in
/// effect, which regions are deleted, and each region's colour and opacity.
/// It is a pure function of (hierarchy, k, operations) and, once components
/// or refine are used, of the voxels (setVoxelAccess): undo and redo replay
/// the operation list from the k-cut.
///
/// Region ids: a histogram region is the id of its cell with the highest
/// maximum (0 .. cellCount - 1); the regions components and refine make are
/// numbered cellCount, cellCount + 1, ... in the order they were made.
class Exploration
{
public:
  Exploration(const Hierarchy& hierarchy, std::int32_t k, const StartAppearance& start = {});

  std::int32_t regionCount() const { return static_cast<std::int32_t>(regions().size()); }
  std::int32_t k() const { return K; }

  /// Applies op, or returns why it cannot be applied and changes nothing.
  std::optional<std::string> apply(const Operation& op);
  /// The voxels components and refine read (nullptr: they are refused).
  /// Must outlive the exploration's use of it.
  void setVoxelAccess(const VoxelAccess* access) { Voxels = access; }
  const VoxelAccess* voxelAccess() const { return Voxels; }
  /// Parses and applies each line; bad lines are reported and skipped.
  /// After a components or refine line that did not apply, lines naming a
  /// voxel region numbered from there on are refused too (their ids would
  /// name other regions).
  std::vector<OperationError> applyLines(const std::vector<std::string>& lines);

  bool undo();
  bool redo();
  bool canUndo() const { return !History.empty(); }
  bool canRedo() const { return !RedoStack.empty(); }
  const std::vector<Operation>& history() const { return History; }

  /// Histogram region of each cell: the id of the region's cell with the
  /// highest maximum. A voxel of the cell is in that region unless a voxel
  /// region (components, refine) has taken it.
  const std::vector<std::int32_t>& regionOfCell() const { return Current.RegionOfCell; }
  std::int32_t cellCount() const { return static_cast<std::int32_t>(AbsorbedAt.size()); }
  /// Regions made by components and refine, id cellCount() + index.
  const std::vector<VoxelRegion>& voxelRegions() const { return Current.VoxelRegions; }
  bool isVoxelRegion(std::int32_t r) const
  {
    return r >= cellCount() &&
           r - cellCount() < static_cast<std::int32_t>(Current.VoxelRegions.size());
  }
  const VoxelRegion& voxelRegion(std::int32_t r) const
  {
    return Current.VoxelRegions.at(static_cast<std::size_t>(r - cellCount()));
  }
  /// Per cell, the voxels voxel regions have taken from it.
  std::vector<std::uint64_t> takenFromCells() const;
  /// k and the operations so far that decided which voxel is in which
  /// region (split, join, components, refine), one per line: equal keys,
  /// equal regions.
  const std::string& membershipKey() const { return Current.MembershipKey; }
  /// Current regions, ascending.
  std::vector<std::int32_t> regions() const;
  bool isRegion(std::int32_t r) const;
  bool isVisible(std::int32_t r) const { return !Current.Deleted.at(r); }
  const Color& color(std::int32_t r) const { return Current.Colors.at(r); }
  /// Whether "split r" / "join r" would apply (r must be a current region).
  bool canSplit(std::int32_t r) const;
  bool canJoin(std::int32_t r) const;
  double opacity(std::int32_t r) const { return Current.Opacity.at(r); }

  static constexpr double DefaultOpacity = 1.0;

private:
  /// Drops the cached results of operations on voxels after a collective
  /// section was abandoned (every rank does, so the caches stay alike).
  void forgetVoxelResults(const VoxelPieces* pieces);
  struct State
  {
    std::vector<std::uint8_t> Applied; ///< per join
    std::vector<std::int32_t> RegionOfCell;
    std::vector<std::uint8_t> Deleted;  ///< per cell, kept while a region is absorbed
    std::vector<std::uint8_t> HasColor; ///< per cell
    std::vector<Color> Colors;          ///< per cell
    std::vector<double> Opacity;        ///< per cell
    std::size_t NextColor = 0;
    std::vector<VoxelRegion> VoxelRegions;
    std::string Key;           ///< the operations applied, one per line
    std::string MembershipKey; ///< those that moved voxels between regions
  };

  std::optional<std::string> applyTo(State& s, const Operation& op) const;
  /// Makes next the current state, op the latest step.
  std::optional<std::string> commit(const Operation& op, State&& next);
  std::optional<std::string> applyOperation(State& s, const Operation& op) const;
  void updateRegions(State& s) const;
  void giveColor(State& s, std::int32_t cell) const;
  std::optional<std::string> applyVoxelOperation(State& s, const Operation& op) const;
  /// components or refine on this process's voxels (cached by state).
  std::optional<std::string> computeVoxelOperation(
    const State& s, const Operation& op, std::vector<VoxelList>& lists) const;
  /// The runs of region r's voxels in state s.
  std::vector<VoxelRun> voxelsOfRegion(const State& s, std::int32_t r) const;
  void addVoxelRegions(State& s, const Operation& op, const std::vector<VoxelList>& lists) const;

  const Hierarchy* Tree;
  std::int32_t K;
  std::int32_t CutJoins;
  std::vector<std::int32_t> AbsorbedAt;          ///< per cell: its join, or -1
  std::vector<std::vector<std::int32_t>> KeptAt; ///< per cell: joins it kept, ascending
  State Initial;
  State Current;
  std::vector<Operation> History;
  std::vector<Operation> RedoStack;
  const VoxelAccess* Voxels = nullptr;
};

/// Voxels of each current region (indexed by region id, voxel regions
/// included; 0 for ids that are not current regions), from the voxel counts
/// of the cells less what voxel regions took.
std::vector<std::uint64_t> regionVoxelCounts(const std::vector<Cell>& cells, const Exploration& e);

/// Per cell, the regions holding its voxels: its histogram region (unless
/// voxel regions took them all) and then the voxel regions that took some,
/// in id order. One entry for every cell no voxel region touched.
std::vector<std::vector<std::int32_t>> regionsOfCells(
  const std::vector<Cell>& cells, const Exploration& e);

/// The region of every voxel of access's grid (-1: no cell): the histogram
/// region of its cell, unless a voxel region holds it.
std::vector<std::int32_t> regionsOfVoxels(const Exploration& e, const VoxelAccess& access);

} // namespace gve
