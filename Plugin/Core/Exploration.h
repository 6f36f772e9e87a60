// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Hierarchy.h"
#include "Operation.h"
#include "Palette.h"

#include <cstdint>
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
};

/// The user's view of the hierarchy (paper Sec. 5): which joins are in
/// effect, which regions are deleted, and each region's colour and opacity.
/// It is a pure function of (hierarchy, k, operations): undo and redo
/// replay the operation list from the k-cut.
class Exploration
{
public:
  Exploration(const Hierarchy& hierarchy, std::int32_t k, const StartAppearance& start = {});

  std::int32_t regionCount() const { return static_cast<std::int32_t>(regions().size()); }
  std::int32_t k() const { return K; }

  /// Applies op, or returns why it cannot be applied and changes nothing.
  std::optional<std::string> apply(const Operation& op);
  /// Parses and applies each line; bad lines are reported and skipped.
  std::vector<OperationError> applyLines(const std::vector<std::string>& lines);

  bool undo();
  bool redo();
  bool canUndo() const { return !History.empty(); }
  bool canRedo() const { return !RedoStack.empty(); }
  const std::vector<Operation>& history() const { return History; }

  /// Region of each cell: the id of the region's cell with the highest maximum.
  const std::vector<std::int32_t>& regionOfCell() const { return Current.RegionOfCell; }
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
  struct State
  {
    std::vector<std::uint8_t> Applied; ///< per join
    std::vector<std::int32_t> RegionOfCell;
    std::vector<std::uint8_t> Deleted;  ///< per cell, kept while a region is absorbed
    std::vector<std::uint8_t> HasColor; ///< per cell
    std::vector<Color> Colors;          ///< per cell
    std::vector<double> Opacity;        ///< per cell
    std::size_t NextColor = 0;
  };

  std::optional<std::string> applyTo(State& s, const Operation& op) const;
  void updateRegions(State& s) const;
  void giveColor(State& s, std::int32_t cell) const;

  const Hierarchy* Tree;
  std::int32_t K;
  std::int32_t CutJoins;
  std::vector<std::int32_t> AbsorbedAt;          ///< per cell: its join, or -1
  std::vector<std::vector<std::int32_t>> KeptAt; ///< per cell: joins it kept, ascending
  State Initial;
  State Current;
  std::vector<Operation> History;
  std::vector<Operation> RedoStack;
};

/// Voxels of each current region (indexed by region id; 0 for ids that are
/// not current regions), from the voxel counts of the cells.
std::vector<std::uint64_t> regionVoxelCounts(const std::vector<Cell>& cells, const Exploration& e);

} // namespace gve
