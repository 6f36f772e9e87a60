// SPDX-License-Identifier: BSD-3-Clause
#include "RegionStatistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace gve;

TEST(RegionStatistics, MergesCellsAndSkipsUncountedVoxels)
{
  Grid g;
  g.dims = { 4, 2, 1 };
  const std::vector<std::uint8_t> values = { 10, 20, 30, 40, 50, 60, 70, 80 };
  const std::vector<std::int16_t> cells = { 0, 0, 1, 1, -1, 0, 1, 1 };
  std::vector<std::uint8_t> uncounted(8, 0);
  uncounted[7] = 1; // a ghost copy another piece counts
  g.uncounted = uncounted.data();
  const auto m = cellMoments(g, values.data(), cells.data(), 2, { { 5, 0, 3 } }, 45.0);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].count, 3.0);
  EXPECT_EQ(m[1].count, 3.0);
  Histogram2D h;
  h.x = AxisBinning::fromRange(0, 100, 2, false);
  h.y = AxisBinning::fromRange(0, 1, 1, false);
  h.counts = { 3, 3 };
  const std::vector<std::int32_t> cellOfBin = { 0, 1 };
  const auto both = regionStatistics(m, { 1, 1 }, 45.0, h, cellOfBin);
  EXPECT_EQ(both.voxels, 6u);
  EXPECT_EQ(both.min, 10.0);
  EXPECT_EQ(both.max, 70.0);
  const double mean = (10 + 20 + 60 + 30 + 40 + 70) / 6.0;
  EXPECT_NEAR(both.mean, mean, 1e-12);
  double var = 0;
  for (double v : { 10, 20, 60, 30, 40, 70 })
  {
    var += (v - mean) * (v - mean) / 6.0;
  }
  EXPECT_NEAR(both.standardDeviation, std::sqrt(var), 1e-12);
  EXPECT_EQ(both.indexBounds[0], 5); // i from the piece's origin
  EXPECT_EQ(both.indexBounds[1], 8);
  EXPECT_EQ(both.indexBounds[4], 3);
  EXPECT_NEAR(both.median, 50.0, 1e-12); // half the voxels in [0, 50)
  const auto none = regionStatistics(m, { 0, 0 }, 45.0, h, cellOfBin);
  EXPECT_EQ(none.voxels, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
}

// The filter's pass once voxel regions exist reads only the labels whose
// moments changed: the flagged labels get exactly the unfiltered moments,
// the others none, whatever the runs of labels around them.
TEST(RegionStatistics, WantedLabelsGetTheirMomentsAndTheOthersNone)
{
  Grid g;
  g.dims = { 7, 3, 2 };
  std::vector<std::int16_t> values(42);
  std::vector<std::int32_t> labels(42);
  for (int v = 0; v < 42; ++v)
  {
    values[v] = static_cast<std::int16_t>((v * 37) % 101 - 50);
    labels[v] = (v * 7 + v / 5) % 4 - 1; // -1 (no label), 0, 1, 2, in short runs
  }
  for (const bool ghosts : { false, true })
  {
    std::vector<std::uint8_t> uncounted(42, 0);
    for (int v = 2; v < 42; v += 7)
    {
      uncounted[v] = ghosts;
    }
    g.uncounted = ghosts ? uncounted.data() : nullptr;
    const auto all = cellMoments(g, values.data(), labels.data(), 3, { { 2, 1, 0 } }, 3.0);
    const std::vector<std::uint8_t> wanted = { 1, 0, 1 };
    const auto some =
      cellMoments(g, values.data(), labels.data(), 3, { { 2, 1, 0 } }, 3.0, nullptr, &wanted);
    ASSERT_EQ(some.size(), 3u);
    for (const int c : { 0, 2 })
    {
      EXPECT_GT(all[c].count, 0.0);
      EXPECT_EQ(some[c].count, all[c].count);
      EXPECT_EQ(some[c].sum, all[c].sum);
      EXPECT_EQ(some[c].sumSquares, all[c].sumSquares);
      EXPECT_EQ(some[c].min, all[c].min);
      EXPECT_EQ(some[c].max, all[c].max);
      EXPECT_EQ(some[c].indexLow, all[c].indexLow);
      EXPECT_EQ(some[c].indexHigh, all[c].indexHigh);
      EXPECT_EQ(some[c].indexSum, all[c].indexSum);
    }
    EXPECT_GT(all[1].count, 0.0);
    EXPECT_EQ(some[1].count, 0.0);
    EXPECT_EQ(some[1].sum, 0.0);
  }
}
