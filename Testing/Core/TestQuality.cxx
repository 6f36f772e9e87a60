// SPDX-License-Identifier: BSD-3-Clause
#include "Evaluation.h"
#include "EvaluationSupport.h"

#include <gtest/gtest.h>

using namespace gve;
using namespace gve::testing;

TEST(Evaluation, ScoresAHandMadeHierarchy)
{
  // Cells 0..3; joins: 0 absorbs 3, 1 absorbs 2, 0 absorbs 1. Voxels: one per
  // cell, structure 1 = cells {1, 2}.
  Hierarchy h;
  h.cellCount = 4;
  h.joins = { Join{ 0, 3, -1, {} }, Join{ 1, 2, -1, {} }, Join{ 0, 1, -1, {} } };
  const std::vector<std::int32_t> cells = { 0, 1, 2, 3 };
  const std::vector<std::uint8_t> truth = { 0, 1, 1, 0 };
  // k = 1: one region {0,1,2,3}; one split separates {1,2}: F1 = 1.
  auto s = scoreHierarchy(h, 1, cells.data(), truth.data(), nullptr, 4, 1);
  EXPECT_EQ(s[0].splits, 1);
  EXPECT_EQ(s[0].deletes, 1);
  EXPECT_DOUBLE_EQ(s[0].f1, 1.0);
  // k = 2 already has {1,2} as a region.
  s = scoreHierarchy(h, 2, cells.data(), truth.data(), nullptr, 4, 1);
  EXPECT_EQ(s[0].splits, 0);
}

// The default setting must keep isolating the phantom structures with no
// more splits than it needs today (docs/exploration-quality.md); a change
// that makes exploration harder fails here. The paper's rules are pinned
// too, so the comparison in the docs stays true.
namespace
{
struct FamilyScore
{
  int found = 0;
  int withinOneSplit = 0;
};

FamilyScore scoreFamily(const Configuration& config)
{
  FamilyScore f;
  for (const auto& c : phantomFamily())
  {
    for (const auto& s : evaluatePhantom(makePhantom(c.n, c.noise, c.seed), config))
    {
      f.found += s.splits >= 0;
      f.withinOneSplit += s.splits >= 0 && s.splits <= 1;
    }
  }
  return f;
}
} // namespace

TEST(Quality, DefaultSettingIsolatesThePhantomStructures)
{
  const auto f = scoreFamily(standardConfigurations().front());
  EXPECT_GE(f.found, GVE_QUALITY_MIN_FOUND);
  EXPECT_GE(f.withinOneSplit, GVE_QUALITY_MIN_WITHIN_ONE);
}

TEST(Quality, ThePapersRulesFindFewer)
{
  const auto paper = scoreFamily(standardConfigurations()[1]);
  const auto ours = scoreFamily(standardConfigurations().front());
  EXPECT_LT(paper.found, ours.found);
  EXPECT_LE(paper.found, GVE_QUALITY_PAPER_FOUND);
}

// With components and refine as well: the structures no union of cells
// separates (the twin objects) must stay reachable, in the operations
// docs/exploration-quality.md reports. The four smallest phantoms keep the
// test fast (the search replays operation lists through gve::Exploration).
TEST(Quality, EveryOperationReachesWhatTheHistogramCannot)
{
  int found = 0, withinOne = 0, twins = 0;
  const auto family = phantomFamily();
  for (std::size_t i = 0; i < 4; ++i)
  {
    const auto& c = family[i];
    const auto scores =
      evaluatePhantomOperations(makePhantom(c.n, c.noise, c.seed), standardConfigurations().front());
    for (std::size_t s = 0; s < scores.size(); ++s)
    {
      found += scores[s].operations >= 0;
      withinOne += scores[s].operations >= 0 && scores[s].operations <= 1;
      twins += s + 1 == 6 && scores[s].operations >= 0;
    }
  }
  EXPECT_GE(found, GVE_QUALITY_OPERATIONS_FOUND);
  EXPECT_GE(withinOne, GVE_QUALITY_OPERATIONS_WITHIN_ONE);
  EXPECT_EQ(twins, 4) << "components separates the twin from the side object";
}

TEST(Evaluation, HierarchyShapeOfAChainAndOfABalancedTree)
{
  Hierarchy chain; // 0 absorbs 3, then 2, then 1: a chain of depth 3
  chain.cellCount = 4;
  chain.joins = { Join{ 0, 3, -1, {} }, Join{ 0, 2, -1, {} }, Join{ 0, 1, -1, {} } };
  auto s = hierarchyShape(chain);
  EXPECT_EQ(s.height, 3);
  EXPECT_EQ(s.leaves, 4);
  EXPECT_EQ(s.roots, 1);
  EXPECT_DOUBLE_EQ(s.meanLeafDepth, (3 + 3 + 2 + 1) / 4.0);
  Hierarchy balanced; // 0 absorbs 1, 2 absorbs 3, then 0 absorbs 2
  balanced.cellCount = 4;
  balanced.joins = { Join{ 0, 1, -1, {} }, Join{ 2, 3, -1, {} }, Join{ 0, 2, -1, {} } };
  s = hierarchyShape(balanced);
  EXPECT_EQ(s.height, 2);
  EXPECT_DOUBLE_EQ(s.meanLeafDepth, 2.0);
}
