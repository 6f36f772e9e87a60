// SPDX-License-Identifier: BSD-3-Clause
#include "Analysis.h"
#include "Exploration.h"
#include "MaterialStart.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace gve;
using namespace gve::testing;

namespace
{

constexpr int NX = 64, NY = 16;

/// The container case in value x gradient: a huge air peak, a wall just
/// above it and an object a little higher, joined to the air by a
/// partial-volume ridge at higher gradients, and a dense support apart.
Histogram2D containerHistogram(bool padding = false)
{
  Histogram2D h;
  h.x.bins = NX;
  h.y.bins = NY;
  std::vector<Bump> bumps = { { 5, 1, 200000, 2 }, { 11, 2, 3000, 1.5 }, { 18, 1, 6000, 1.5 },
    { 48, 1, 20000, 2 } };
  // The ridge from the air to the object (boundary voxels).
  for (int x = 6; x < 18; x += 2)
  {
    bumps.push_back({ static_cast<double>(x), 6.0, 400.0, 1.5 });
  }
  if (padding)
  {
    // Zeros outside a scanner's field of view, at higher gradients where
    // they meet the air: lower than the air and smaller.
    bumps.push_back({ 0, 8, 60000, 1.5 });
  }
  const auto heights = sumOfGaussians(NX, NY, bumps);
  h.counts.resize(heights.size());
  for (std::size_t b = 0; b < heights.size(); ++b)
  {
    h.counts[b] = static_cast<std::uint64_t>(heights[b] + 0.5);
  }
  return h;
}

/// Voxels of each region in bins at or above value x.
double voxelsAbove(const Histogram2D& h, const Segmentation& s,
  const std::vector<std::int32_t>& regionOfCell, std::int32_t region, int x)
{
  double n = 0;
  for (std::size_t b = 0; b < h.counts.size(); ++b)
  {
    const auto c = s.cellOfBin[b];
    if (c >= 0 && regionOfCell[c] == region && static_cast<int>(b % NX) >= x)
    {
      n += static_cast<double>(h.counts[b]);
    }
  }
  return n;
}

} // namespace

TEST(MaterialStart, OtsuSplitsTwoPopulationsBetweenThem)
{
  std::vector<double> h(100, 0.0);
  for (int i = 0; i < 100; ++i)
  {
    h[i] = 1000.0 * std::exp(-0.5 * (i - 20) * (i - 20) / 16.0) +
           300.0 * std::exp(-0.5 * (i - 70) * (i - 70) / 25.0);
  }
  const int t = otsuThreshold(h);
  EXPECT_GT(t, 30);
  EXPECT_LT(t, 60);
  EXPECT_EQ(otsuThreshold(std::vector<double>(10, 0.0)), 10) << "nothing to split";
}

TEST(MaterialStart, TheBackgroundKeepsNoMaterialAboveTheAir)
{
  const Histogram2D h = containerHistogram();
  const Analysis a = analyzeHistogram(h, HeightOptions{ HeightScale::Log, 0.0 }, WeightOptions{});
  const auto& s = a.segmentation;
  // The landed rule's k-cut: find a k at which the air's region holds the
  // object (what the plan must undo), so the test exercises the case.
  std::int32_t k = 0;
  for (std::int32_t tryK = 2; tryK <= 4 && k == 0; ++tryK)
  {
    const Exploration cut(a.hierarchy, tryK);
    const auto air = cut.regionOfCell()[s.cellOfBin[1 * NX + 5]];
    if (cut.regionOfCell()[s.cellOfBin[1 * NX + 18]] == air)
    {
      k = tryK;
    }
  }
  ASSERT_GT(k, 0) << "the histogram should reproduce an object joined to the air";
  const auto plan = planMaterialStart(a.hierarchy, s.cells, h.counts, s.cellOfBin, NX, k);
  ASSERT_GE(plan.background, 0);
  EXPECT_EQ(plan.regionOfCell[s.cellOfBin[1 * NX + 5]], plan.background) << "the air is hidden";
  EXPECT_NE(plan.regionOfCell[s.cellOfBin[1 * NX + 18]], plan.background) << "the object is not";
  EXPECT_NE(plan.regionOfCell[s.cellOfBin[1 * NX + 48]], plan.background) << "nor the support";
  EXPECT_FALSE(plan.openJoins.empty());
  const double all = voxelsAbove(h, s, plan.regionOfCell, plan.background, 0);
  EXPECT_LE(voxelsAbove(h, s, plan.regionOfCell, plan.background, plan.airTopBin), 0.05 * all);

  // The exploration starts from the plan's regions, k + the opened joins.
  std::vector<std::uint64_t> starts(3 * s.cells.size(), 0);
  const auto start = materialStart(plan, s.cells, NX, starts, { { 1.0, 1.0, 1.0 } });
  const Exploration e(a.hierarchy, k, start);
  EXPECT_EQ(e.regionCount(), k + static_cast<std::int32_t>(plan.openJoins.size()));
  EXPECT_EQ(e.regionOfCell(), plan.regionOfCell);
  EXPECT_FALSE(e.isVisible(plan.background));
  EXPECT_NE(e.membershipKey(), Exploration(a.hierarchy, k).membershipKey())
    << "another start, another key: caches and replays tell them apart";
}

TEST(MaterialStart, RunStartsGiveChordsAndSumOverPieces)
{
  // A 10 x 8 x 6 grid: cell 0 everywhere, cell 1 a plate two voxels thick in z.
  const std::array<int, 3> dims{ { 10, 8, 6 } };
  std::vector<std::int16_t> cells(10 * 8 * 6, 0);
  for (int z = 2; z < 4; ++z)
  {
    for (int i = 0; i < 80; ++i)
    {
      cells[z * 80 + i] = 1;
    }
  }
  VoxelAccess access;
  access.dims = dims;
  access.cells16 = cells.data();
  const std::vector<std::int32_t> regionOfCell{ 0, 1 };
  const auto whole = countRunStarts(access, regionOfCell, { { 0, 10, 0, 8, 0, 6 } });
  ASSERT_EQ(whole.size(), 6u);
  EXPECT_EQ(whole[3 + 0], 16u) << "one run along x per row of the plate";
  EXPECT_EQ(whole[3 + 1], 20u) << "one along y per column";
  EXPECT_EQ(whole[3 + 2], 80u) << "one along z per voxel of its face";
  EXPECT_EQ(whole[0 + 2], 160u) << "cell 0: above and below the plate";
  // Split into counted boxes as MPI pieces are: the sums are the whole's.
  std::vector<std::uint64_t> sum(6, 0);
  for (const auto& box :
    { std::array<int, 6>{ { 0, 4, 0, 8, 0, 6 } }, std::array<int, 6>{ { 4, 10, 0, 3, 0, 6 } },
      std::array<int, 6>{ { 4, 10, 3, 8, 0, 3 } }, std::array<int, 6>{ { 4, 10, 3, 8, 3, 6 } } })
  {
    const auto part = countRunStarts(access, regionOfCell, box);
    for (std::size_t i = 0; i < 6; ++i)
    {
      sum[i] += part[i];
    }
  }
  EXPECT_EQ(sum, whole);
}

TEST(MaterialStart, ThinRegionsGetMoreOpacityPerVoxelAndTheDensestIsOpaque)
{
  // Three cells, each its own region: background (value 2), a thin plate
  // (value 8) and a block of the same voxels (value 12).
  std::vector<Cell> cells(3);
  cells[0].maximumBin = 2;
  cells[1].maximumBin = 8;
  cells[2].maximumBin = 12;
  for (auto& c : cells)
  {
    c.voxelCount = 1000;
  }
  cells[0].voxelCount = 100000;
  MaterialStartPlan plan;
  plan.regionOfCell = { 0, 1, 2 };
  plan.background = 0;
  // Plate: chords 10, 10 and 2 voxels; block: 10 along every axis.
  const std::vector<std::uint64_t> starts = { 0, 0, 0, 100, 100, 500, 100, 100, 100 };
  const auto start = materialStart(plan, cells, 16, starts, { { 1.0, 1.0, 1.0 } });
  ASSERT_EQ(start.opacity.size(), 3u);
  EXPECT_EQ(start.deleted, (std::vector<std::uint8_t>{ 1, 0, 0 }));
  // The plate absorbs at least LeastAbsorbed over its chord (3 / (1/10 +
  // 1/10 + 1/2) = 4.3 voxels): a visible wall, not a veil.
  EXPECT_GT(1.0 - std::pow(1.0 - start.opacity[1], 3.0 / 0.7), 0.5);
  // The densest absorbs nearly everything over its 10 voxels.
  EXPECT_GT(1.0 - std::pow(1.0 - start.opacity[2], 10.0), 0.99);
  EXPECT_GT(start.opacity[1], 1.0 - std::pow(1.0 - 0.55, 1.0 / 10.0))
    << "the plate's opacity per voxel exceeds that of a block absorbing the same";
}

TEST(MaterialStart, InconsistentInputsGiveTheKCutWithNothingHidden)
{
  const Histogram2D h = containerHistogram();
  const Analysis a = analyzeHistogram(h, HeightOptions{ HeightScale::Log, 0.0 }, WeightOptions{});
  const auto& s = a.segmentation;
  const auto plan = planMaterialStart(a.hierarchy, s.cells, {}, s.cellOfBin, NX, 3);
  EXPECT_EQ(plan.background, -1);
  EXPECT_TRUE(plan.openJoins.empty());
  EXPECT_EQ(plan.regionOfCell, Exploration(a.hierarchy, 3).regionOfCell());
  EXPECT_TRUE(materialStart(plan, s.cells, 0, {}, { { 1, 1, 1 } }).opacity.empty());
}

TEST(MaterialStart, TheAirIsTheBackgroundAndWhatLiesBelowItIsHiddenWithIt)
{
  const Histogram2D h = containerHistogram(true);
  const Analysis a = analyzeHistogram(h, HeightOptions{ HeightScale::Log, 0.0 }, WeightOptions{});
  const auto& s = a.segmentation;
  for (std::int32_t k = 3; k <= 6; ++k)
  {
    const auto plan = planMaterialStart(a.hierarchy, s.cells, h.counts, s.cellOfBin, NX, k);
    const auto air = plan.regionOfCell[s.cellOfBin[1 * NX + 5]];
    const auto padding = plan.regionOfCell[s.cellOfBin[8 * NX + 0]];
    EXPECT_EQ(plan.background, air) << "k " << k << ": the largest low region, not the lowest";
    EXPECT_TRUE(plan.hides(padding)) << "k " << k;
    EXPECT_FALSE(plan.hides(plan.regionOfCell[s.cellOfBin[1 * NX + 48]])) << "k " << k;
    const auto start = materialStart(plan, s.cells, NX, {}, { { 1.0, 1.0, 1.0 } });
    EXPECT_EQ(start.deleted[s.cellOfBin[8 * NX + 0]], 1) << "k " << k;
  }
}

TEST(MaterialStart, ASecondMaterialWithoutAPeakIsSplitFromTheOneItLeansOn)
{
  // A CT's bone (headsq): no peak of its own, a plateau of values above the
  // soft tissue's peak that the k-cut joins into the soft tissue's region.
  Histogram2D h;
  h.x.bins = NX;
  h.y.bins = NY;
  std::vector<Bump> bumps = { { 5, 1, 200000, 2 }, { 20, 1, 60000, 2 } };
  for (int x = 26; x <= 38; x += 4)
  {
    bumps.push_back({ static_cast<double>(x), 1.0, 6000.0, 2.0 });
  }
  const auto heights = sumOfGaussians(NX, NY, bumps);
  h.counts.resize(heights.size());
  for (std::size_t b = 0; b < heights.size(); ++b)
  {
    h.counts[b] = static_cast<std::uint64_t>(heights[b] + 0.5);
  }
  const Analysis a = analyzeHistogram(h, HeightOptions{ HeightScale::Log, 0.0 }, WeightOptions{});
  const auto& s = a.segmentation;
  const auto soft = [&](const std::vector<std::int32_t>& regionOfCell)
  { return regionOfCell[s.cellOfBin[1 * NX + 20]]; };
  const double plateau = voxelsAbove(h, s, std::vector<std::int32_t>(s.cells.size(), 0), 0, 28);
  ASSERT_GT(plateau, 0.0);
  const Exploration cut(a.hierarchy, 2);
  ASSERT_GT(voxelsAbove(h, s, cut.regionOfCell(), soft(cut.regionOfCell()), 28), 0.9 * plateau)
    << "the 2-cut should hold the plateau in the soft tissue's region";
  const auto mixed = planMaterialStart(a.hierarchy, s.cells, h.counts, s.cellOfBin, NX, 2);
  EXPECT_LT(voxelsAbove(h, s, mixed.regionOfCell, soft(mixed.regionOfCell), 28), 0.5 * plateau)
    << "the plateau is a material of its own";
  for (int x = 26; x <= 38; x += 4)
  {
    EXPECT_FALSE(mixed.hides(mixed.regionOfCell[s.cellOfBin[1 * NX + x]]));
  }
  EXPECT_EQ(mixed.regionOfCell[s.cellOfBin[1 * NX + 5]], mixed.background);
  // The soft tissue alone is one material: not split.
  Histogram2D alone = h;
  const auto pure = sumOfGaussians(NX, NY, { bumps[0], bumps[1] });
  for (std::size_t b = 0; b < pure.size(); ++b)
  {
    alone.counts[b] = static_cast<std::uint64_t>(pure[b] + 0.5);
  }
  const Analysis b =
    analyzeHistogram(alone, HeightOptions{ HeightScale::Log, 0.0 }, WeightOptions{});
  const auto plan = planMaterialStart(
    b.hierarchy, b.segmentation.cells, alone.counts, b.segmentation.cellOfBin, NX, 2);
  EXPECT_TRUE(plan.openJoins.empty());
}
