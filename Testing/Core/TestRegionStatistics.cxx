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
