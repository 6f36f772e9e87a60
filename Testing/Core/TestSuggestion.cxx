// SPDX-License-Identifier: BSD-3-Clause
#include "Analysis.h"
#include "Exploration.h"
#include "Suggestion.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace gve;
using namespace gve::testing;

namespace
{

/// Four materials along the value axis: a huge low-value background, a
/// large soft one, a small dense one and a tiny densest one.
Analysis fourMaterials()
{
  const int nx = 64, ny = 16;
  Histogram2D h;
  h.x.bins = nx;
  h.y.bins = ny;
  const std::vector<Bump> bumps = { { 5, 2, 100000, 2 }, { 25, 3, 20000, 2 }, { 45, 3, 800, 2 },
    { 58, 4, 60, 1.5 } };
  const auto heights = sumOfGaussians(nx, ny, bumps);
  h.counts.resize(heights.size());
  for (std::size_t b = 0; b < heights.size(); ++b)
  {
    h.counts[b] = static_cast<std::uint64_t>(heights[b] + 0.5);
  }
  return analyzeHistogram(h, HeightOptions{ HeightScale::Log, 0.0 }, WeightOptions{});
}

std::int32_t regionAtValue(const Analysis& a, const Exploration& e, int x)
{
  std::int32_t best = -1;
  for (const auto r : e.regions())
  {
    const int px = a.segmentation.cells[r].maximumBin % 64;
    if (best < 0 || std::abs(px - x) < std::abs(a.segmentation.cells[best].maximumBin % 64 - x))
    {
      best = r;
    }
  }
  return best;
}

} // namespace

TEST(Suggestion, OpaqueModeIsThePapersStart)
{
  const Analysis a = fourMaterials();
  const auto start = suggestStart(a.hierarchy, a.segmentation.cells, 64, 4, StartMode::Opaque);
  EXPECT_TRUE(start.opacity.empty());
  const Exploration e(a.hierarchy, 4, start);
  for (const auto r : e.regions())
  {
    EXPECT_TRUE(e.isVisible(r));
    EXPECT_EQ(e.opacity(r), 1.0);
  }
}

TEST(Suggestion, HidesTheBackgroundAndRampsOpacityWithValue)
{
  const Analysis a = fourMaterials();
  ASSERT_GE(a.hierarchy.cellCount, 4);
  const auto start = suggestStart(a.hierarchy, a.segmentation.cells, 64, 4, StartMode::Suggested);
  const Exploration e(a.hierarchy, 4, start);
  ASSERT_EQ(e.regionCount(), 4);
  const auto air = regionAtValue(a, e, 5), soft = regionAtValue(a, e, 25),
             dense = regionAtValue(a, e, 45), densest = regionAtValue(a, e, 58);
  EXPECT_FALSE(e.isVisible(air));
  EXPECT_TRUE(e.isVisible(soft));
  EXPECT_TRUE(e.isVisible(dense));
  EXPECT_TRUE(e.isVisible(densest));
  // A large soft region is a veil, the densest nearly opaque over its depth.
  EXPECT_LT(e.opacity(soft), 0.1);
  EXPECT_LT(e.opacity(soft), e.opacity(dense));
  EXPECT_LT(e.opacity(dense), e.opacity(densest));
  for (const auto r : e.regions())
  {
    EXPECT_GE(e.opacity(r), 0.005);
    EXPECT_LE(e.opacity(r), 1.0);
  }
}

TEST(Suggestion, SplitHalvesKeepTheParentsLookAndRestoreShowsTheBackground)
{
  const Analysis a = fourMaterials();
  const auto start = suggestStart(a.hierarchy, a.segmentation.cells, 64, 2, StartMode::Suggested);
  Exploration e(a.hierarchy, 2, start);
  const auto regions = e.regions();
  ASSERT_EQ(regions.size(), 2u);
  std::int32_t hidden = -1, shown = -1;
  for (const auto r : regions)
  {
    (e.isVisible(r) ? shown : hidden) = r;
  }
  ASSERT_GE(hidden, 0);
  ASSERT_GE(shown, 0);
  const double before = e.opacity(shown);
  Operation split;
  split.kind = Operation::Kind::Split;
  split.region = shown;
  ASSERT_FALSE(e.apply(split).has_value());
  for (const auto r : e.regions())
  {
    if (r != hidden)
    {
      EXPECT_TRUE(e.isVisible(r));
      EXPECT_EQ(e.opacity(r), before);
    }
  }
  Operation restore;
  restore.kind = Operation::Kind::Restore;
  restore.region = hidden;
  EXPECT_FALSE(e.apply(restore).has_value());
  EXPECT_TRUE(e.isVisible(hidden));
}

TEST(Suggestion, DegenerateInputsGiveThePapersStart)
{
  Hierarchy empty;
  EXPECT_TRUE(suggestStart(empty, {}, 16, 6, StartMode::Suggested).opacity.empty());
  // One cell: nothing to call background, it stays visible.
  Hierarchy one;
  one.cellCount = 1;
  std::vector<Cell> cells(1);
  cells[0].maximumBin = 3;
  cells[0].voxelCount = 10;
  const auto start = suggestStart(one, cells, 16, 6, StartMode::Suggested);
  ASSERT_EQ(start.deleted.size(), 1u);
  EXPECT_EQ(start.deleted[0], 0u) << "a lone region is what there is to see";
}
