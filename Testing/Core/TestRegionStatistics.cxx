// SPDX-License-Identifier: BSD-3-Clause
#include "Labeling.h"
#include "RegionStatistics.h"

#include <gtest/gtest.h>

#include <array>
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

namespace
{

/// Every field of two moments, sums to rounding.
void expectSameMoments(const CellMoments& a, const CellMoments& b)
{
  EXPECT_EQ(a.count, b.count);
  EXPECT_NEAR(a.sum, b.sum, 1e-9 * (1.0 + std::abs(b.sum)));
  EXPECT_NEAR(a.sumSquares, b.sumSquares, 1e-9 * (1.0 + std::abs(b.sumSquares)));
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(a.indexLow[k], b.indexLow[k]);
    EXPECT_EQ(a.indexHigh[k], b.indexHigh[k]);
    EXPECT_EQ(a.indexSum[k], b.indexSum[k]);
  }
}

} // namespace

TEST(RegionStatistics, MeasuringWhileCompactingEqualsRelabelThenMeasure)
{
  // Odd and even row counts (the in-place halves), ghosts, voxels without
  // a bin, int16 and float values.
  for (const auto& dims : { std::array<int, 3>{ { 7, 5, 3 } }, std::array<int, 3>{ { 16, 4, 4 } },
         std::array<int, 3>{ { 1, 1, 1 } } })
  {
    Grid g;
    g.dims = dims;
    const std::size_t n = g.voxelCount();
    std::vector<std::int32_t> bins(n);
    std::vector<std::int16_t> values(n);
    std::vector<float> floats(n);
    std::vector<std::uint8_t> ghosts(n, 0);
    std::uint32_t seed = 11;
    for (std::size_t v = 0; v < n; ++v)
    {
      seed = seed * 1664525u + 1013904223u;
      bins[v] = static_cast<std::int32_t>((seed >> 8) % 9) - 1; // -1: no bin
      values[v] = static_cast<std::int16_t>(static_cast<int>((seed >> 12) % 4000) - 1000);
      floats[v] = 0.25f * values[v];
      ghosts[v] = (seed >> 20) % 7 == 0;
    }
    g.uncounted = ghosts.data();
    const std::vector<std::int32_t> cellOfBin = { 2, 0, 0, 1, 3, 2, 1, 0 };
    const std::array<int, 3> origin{ { 2, 0, 5 } };
    std::vector<std::int32_t> cells(n);
    relabel(bins.data(), n, cellOfBin, cells.data());
    const auto expected = cellMoments(g, values.data(), cells.data(), 4, origin, 1000.0);
    const auto expectedFloat = cellMoments(g, floats.data(), cells.data(), 4, origin, 250.0);
    std::vector<std::int32_t> buffer = bins;
    const auto measured =
      relabelCompactMeasuring(g, values.data(), buffer.data(), cellOfBin, 4, origin, 1000.0);
    const auto* compact = reinterpret_cast<const std::int16_t*>(buffer.data());
    for (std::size_t v = 0; v < n; ++v)
    {
      ASSERT_EQ(compact[v], cells[v]) << "voxel " << v;
    }
    buffer = bins;
    const auto measuredFloat =
      relabelCompactMeasuring(g, floats.data(), buffer.data(), cellOfBin, 4, origin, 250.0);
    ASSERT_EQ(measured.size(), 4u);
    for (std::size_t c = 0; c < 4; ++c)
    {
      expectSameMoments(measured[c], expected[c]);
      expectSameMoments(measuredFloat[c], expectedFloat[c]);
    }
  }
}
