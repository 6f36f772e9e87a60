// SPDX-License-Identifier: BSD-3-Clause
#include "Binning.h"

#include <gtest/gtest.h>

using gve::AxisBinning;

TEST(Binning, FloatRangePutsMaximumInLastBin)
{
  const auto b = AxisBinning::fromRange(-1.0, 3.0, 256, false);
  EXPECT_EQ(b.bins, 256);
  EXPECT_EQ(b.binOf(-1.0), 0);
  EXPECT_EQ(b.binOf(3.0), 255);
  EXPECT_EQ(b.binOf(3.0 - 1e-9), 255);
  EXPECT_EQ(b.binOf(1.0), 128);
  EXPECT_EQ(b.binOf(3.1), -1);
  EXPECT_EQ(b.binOf(-1.1), -1);
}

TEST(Binning, NarrowIntegerRangeGetsOneBinPerValue)
{
  // 0..99 in 256 requested bins: 100 bins, none empty by construction.
  const auto b = AxisBinning::fromRange(0, 99, 256, true);
  EXPECT_EQ(b.bins, 100);
  for (int v = 0; v <= 99; ++v)
  {
    EXPECT_EQ(b.binOf(v), v);
  }
}

TEST(Binning, WideIntegerRangeGetsEqualWholeValueBins)
{
  // headsq: 0..3926 -> 16 values per bin, 246 bins, each bin 16 values wide.
  const auto b = AxisBinning::fromRange(0, 3926, 256, true);
  EXPECT_EQ(b.width, 16.0);
  EXPECT_EQ(b.bins, 246);
  EXPECT_EQ(b.binOf(0), 0);
  EXPECT_EQ(b.binOf(15), 0);
  EXPECT_EQ(b.binOf(16), 1);
  EXPECT_EQ(b.binOf(3926), 245);
  // 300 values in 256 bins would alternate 1- and 2-value bins; 2 per bin instead.
  const auto c = AxisBinning::fromRange(0, 299, 256, true);
  EXPECT_EQ(c.width, 2.0);
  EXPECT_EQ(c.bins, 150);
}

TEST(Binning, ConstantRangeIsOneBin)
{
  EXPECT_EQ(AxisBinning::fromRange(5.0, 5.0, 256, false).bins, 1);
  EXPECT_EQ(AxisBinning::fromRange(5.0, 5.0, 256, false).binOf(5.0), 0);
  EXPECT_EQ(AxisBinning::fromRange(7, 7, 256, true).binOf(7), 0);
}

TEST(Binning, Uint8FullRangeUsesAll256Bins)
{
  const auto b = AxisBinning::fromRange(0, 255, 256, true);
  EXPECT_EQ(b.bins, 256);
  EXPECT_EQ(b.binOf(255), 255);
}

TEST(Binning, RangesWiderThanTheLargestDoubleStillGetTheirBins)
{
  const double big = 1.7e308;
  const auto b = AxisBinning::fromRange(-big, big, 256, false);
  EXPECT_EQ(b.bins, 256);
  EXPECT_TRUE(std::isfinite(b.width));
  EXPECT_EQ(b.binOf(-big), 0);
  EXPECT_EQ(b.binOf(big), 255);
  EXPECT_EQ(b.binOf(0.0), 128);
}

TEST(Binning, DenormalRangesStillGetTheirBins)
{
  const auto b = AxisBinning::fromRange(0.0, 1e-310, 256, false);
  EXPECT_GE(b.bins, 1);
  EXPECT_GT(b.width, 0.0);
  EXPECT_EQ(b.binOf(0.0), 0);
  EXPECT_EQ(b.binOf(1e-310), b.bins - 1);
  EXPECT_LT(b.binOf(0.5e-310), b.bins);
  EXPECT_GE(b.binOf(0.5e-310), 0);
}
