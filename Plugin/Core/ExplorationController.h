// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Operation.h"
#include "OperationSteps.h"
#include "Palette.h"
#include "RegionSummary.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace gve
{

/// What the Histogram Explorer dock does with a click, without widgets:
/// the selection, which actions apply to it, the operation lines an action
/// appends (written by the core's grammar, Operation::toString), undo and
/// redo by the user's steps (one action on several regions is one step),
/// and the regions an action made. The dock shows what it says and writes
/// the lists it returns into the filter's Operations property; the tests
/// drive it directly.
class ExplorationController
{
public:
  using Lines = std::vector<std::string>;

  /// A filter the dock now shows: its regions and lines, one step a line,
  /// no redo, nothing selected.
  void restart(const std::vector<RegionSummaryRow>& regions, const Lines& lines);
  /// After an update: the filter's regions and its lines (which a script, a
  /// loaded file or Edit > Undo may have changed). The selection keeps the
  /// regions that still exist; when none does (Undo of the split that made
  /// them), the selection they replaced comes back, where it still exists.
  void show(const std::vector<RegionSummaryRow>& regions, const Lines& lines);

  const std::vector<RegionSummaryRow>& regions() const { return Regions; }
  const RegionSummaryRow* region(int id) const;
  const Lines& lines() const { return Current; }

  const std::set<int>& selection() const { return Selection; }
  void select(const std::set<int>& regions) { Selection = regions; }
  /// Every region that is not selected, and none of those that are.
  void invertSelection();

  /// The selected regions an operation applies to (split: those that can
  /// split; join: can join; delete: visible; restore: deleted), ascending.
  std::vector<int> applicable(Operation::Kind kind) const;

  // Actions: the whole new list of lines, or nothing when the action does
  // nothing (nothing selected it applies to, nothing to undo). Every action
  // but undo and redo clears what redo would bring back.
  /// split / join / delete / restore on the selection.
  std::optional<Lines> act(Operation::Kind kind);
  /// components / refine of every selected region with N or K = count.
  /// Whether a region has pieces (or peaks) is only known by trying, so
  /// this keeps redo: clearRedo() once the filter accepted the lines.
  std::optional<Lines> actOnVoxels(Operation::Kind kind, int count);
  void clearRedo() { RedoSteps.clear(); }
  /// Every other region deleted and the selected deleted ones restored.
  std::optional<Lines> onlySelected();
  std::optional<Lines> setVisible(int region, bool visible);
  std::optional<Lines> setColor(int region, const Color& color);
  std::optional<Lines> setOpacity(int region, double opacity);
  /// Every operation cleared (the initial k regions).
  std::optional<Lines> reset();
  /// The last step's lines taken back (kept for redo).
  std::optional<Lines> undo();
  std::optional<Lines> redo();

  /// Before a list is committed: the regions and the selection it starts
  /// from (the filter's update may show() the new regions before
  /// committed() is called).
  void committing();
  /// After a list was committed and the filter updated: the regions it
  /// made (a split's children, components' pieces) become the selection,
  /// so the next click acts on them; recut (a new k) selects nothing new.
  void committed(const std::vector<RegionSummaryRow>& regions, const Lines& lines, bool recut);

  struct Enabled
  {
    bool split = false, join = false, remove = false, restore = false;
    bool components = false, refine = false; ///< whether a region has pieces is known by trying
    bool undo = false, redo = false, reset = false;
    bool onlySelected = false, invertSelection = false, exportRegions = false;
  };
  /// Which actions apply now: a button is enabled only when its click does
  /// something, so a click never ends in an error message.
  Enabled enabled() const;

  int deletedCount() const;
  /// "1 operation", "3 operations" (the dock's status line and messages).
  std::string operationCount() const;
  /// The selection in ascending order, "none" when empty.
  std::string selectionText() const;

private:
  std::optional<Lines> append(const Lines& more);

  std::vector<RegionSummaryRow> Regions;
  Lines Current;
  std::set<int> Selection;
  std::set<int> SelectionBeforeMade;          ///< what an action that made regions replaced
  std::optional<std::set<int>> RegionsBefore; ///< committing()'s
  std::set<int> SelectedBefore;
  std::vector<Lines> RedoSteps;
  OperationSteps Steps;
};

} // namespace gve
