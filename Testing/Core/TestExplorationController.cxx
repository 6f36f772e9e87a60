// SPDX-License-Identifier: BSD-3-Clause
// The dock's clicks, driven without widgets.
#include "ExplorationController.h"

#include <gtest/gtest.h>

using namespace gve;
using Lines = ExplorationController::Lines;

namespace
{

RegionSummaryRow row(int id, bool visible, bool canSplit = false, bool canJoin = false)
{
  RegionSummaryRow r;
  r.id = id;
  r.visible = visible;
  r.canSplit = canSplit;
  r.canJoin = canJoin;
  return r;
}

/// Six regions, 0 deleted (the background), 2 and 4 can split.
std::vector<RegionSummaryRow> start()
{
  return { row(0, false), row(1, true), row(2, true, true), row(3, true), row(4, true, true),
    row(5, true) };
}

} // namespace

TEST(ExplorationController, AnActionOnSeveralRegionsIsOneStepAndOneUndo)
{
  ExplorationController c;
  c.restart(start(), {});
  EXPECT_FALSE(c.enabled().remove);
  EXPECT_FALSE(c.act(Operation::Kind::Delete).has_value()); // nothing selected
  c.select({ 0, 1, 3, 5 });
  // Delete applies to the visible ones only, restore to the deleted one.
  EXPECT_EQ(c.applicable(Operation::Kind::Delete), (std::vector<int>{ 1, 3, 5 }));
  EXPECT_EQ(c.applicable(Operation::Kind::Restore), (std::vector<int>{ 0 }));
  EXPECT_FALSE(c.enabled().split);
  const auto deleted = c.act(Operation::Kind::Delete);
  ASSERT_TRUE(deleted.has_value());
  EXPECT_EQ(*deleted, (Lines{ "delete 1", "delete 3", "delete 5" }));
  c.committed({ row(0, false), row(1, false), row(2, true, true), row(3, false), row(4, true, true),
                row(5, false) },
    *deleted, false);
  EXPECT_EQ(c.operationCount(), "3 operations");
  EXPECT_EQ(c.deletedCount(), 4);
  EXPECT_TRUE(c.enabled().undo);
  const auto undone = c.undo();
  ASSERT_TRUE(undone.has_value());
  EXPECT_TRUE(undone->empty()); // all three back in one step
  c.show(start(), *undone);
  EXPECT_TRUE(c.enabled().redo);
  EXPECT_FALSE(c.enabled().undo);
  const auto redone = c.redo();
  ASSERT_TRUE(redone.has_value());
  EXPECT_EQ(*redone, *deleted);
  c.show(start(), *redone);
  EXPECT_FALSE(c.enabled().redo);
  EXPECT_FALSE(c.redo().has_value());
}

TEST(ExplorationController, WhatASplitMakesIsSelectedAndANewKSelectsNothingNew)
{
  ExplorationController c;
  c.restart(start(), {});
  c.select({ 2, 3 });
  const auto split = c.act(Operation::Kind::Split);
  ASSERT_TRUE(split.has_value());
  EXPECT_EQ(*split, (Lines{ "split 2" })); // 3 cannot split
  auto after = start();
  after.push_back(row(9, true));
  c.committed(after, *split, false);
  EXPECT_EQ(c.selection(), (std::set<int>{ 9 }));
  EXPECT_EQ(c.selectionText(), "9");
  // Lines changed elsewhere (a script appended two): the two are one step.
  c.show(after, { "split 2", "delete 9", "delete 3" });
  const auto undone = c.undo();
  ASSERT_TRUE(undone.has_value());
  EXPECT_EQ(*undone, (Lines{ "split 2" }));
  // A new k: the re-cut's regions are not "made" by an action.
  c.restart(start(), {});
  c.select({ 1 });
  c.committed({ row(0, true), row(7, true) }, {}, true);
  EXPECT_TRUE(c.selection().empty()); // region 1 no longer exists
}

TEST(ExplorationController, OnlySelectedInvertAndTheGrammarsLines)
{
  ExplorationController c;
  c.restart(start(), { "opacity 1 0.5" });
  c.select({ 0, 4 });
  EXPECT_TRUE(c.enabled().onlySelected);
  const auto only = c.onlySelected();
  ASSERT_TRUE(only.has_value());
  EXPECT_EQ(
    *only, (Lines{ "opacity 1 0.5", "restore 0", "delete 1", "delete 2", "delete 3", "delete 5" }));
  c.invertSelection();
  EXPECT_EQ(c.selection(), (std::set<int>{ 1, 2, 3, 5 }));
  // Lines in the core's grammar: what parseOperation reads back exactly.
  const auto color = c.setColor(3, { { 0.1, 0.5019607843137255, 1.0 } });
  ASSERT_TRUE(color.has_value());
  std::string error;
  const auto parsed = parseOperation(color->back(), error);
  ASSERT_TRUE(parsed.has_value()) << error;
  EXPECT_EQ(parsed->color[1], 0.5019607843137255);
  EXPECT_EQ(c.setOpacity(3, 0.25)->back(), "opacity 3 0.25");
  EXPECT_EQ(c.setVisible(0, true)->back(), "restore 0");
  const auto pieces = c.actOnVoxels(Operation::Kind::Components, 3);
  ASSERT_TRUE(pieces.has_value());
  EXPECT_EQ(pieces->back(), "components 5 3");
  EXPECT_EQ(pieces->size(), 5u);
  // Only selected with nothing to change does nothing.
  c.restart(start(), {});
  c.select({ 1, 2, 3, 4, 5 });
  EXPECT_FALSE(c.enabled().onlySelected);
  EXPECT_FALSE(c.onlySelected().has_value());
  EXPECT_TRUE(c.reset()->empty());
  EXPECT_TRUE(c.enabled().exportRegions);
}

TEST(ExplorationController, UndoOfWhatAnActionMadeGivesBackTheSelectionItReplaced)
{
  ExplorationController c;
  c.restart(start(), {});
  c.select({ 4 });
  const auto split = c.act(Operation::Kind::Split);
  auto after = start();
  after.push_back(row(11, true));
  c.committed(after, *split, false);
  EXPECT_EQ(c.selection(), (std::set<int>{ 11 }));
  const auto undone = c.undo();
  ASSERT_TRUE(undone.has_value());
  c.committed(start(), *undone, false);
  EXPECT_EQ(c.selection(), (std::set<int>{ 4 }));
}

TEST(ExplorationController, TheFiltersUpdateDuringACommitDoesNotHideWhatTheActionMade)
{
  // The dock's commit updates the pipeline, which refreshes the dock (show)
  // before committed() is called.
  ExplorationController c;
  c.restart(start(), {});
  c.select({ 2 });
  const auto split = c.act(Operation::Kind::Split);
  c.committing();
  auto after = start();
  after.push_back(row(12, true));
  c.show(after, *split);
  c.committed(after, *split, false);
  EXPECT_EQ(c.selection(), (std::set<int>{ 12 }));
}
