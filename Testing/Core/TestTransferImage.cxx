// SPDX-License-Identifier: BSD-3-Clause
#include "Histogram.h"
#include "TransferImage.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace gve;

TEST(TransferImage, EmptyBinsTakeTheNearestCell)
{
  // 5 x 1: cells 0 and 1 at both ends, three empty bins between.
  const std::vector<std::int32_t> cells = { 0, -1, -1, -1, 1 };
  const auto nearest = nearestCellOfBins(cells, 5, 1);
  EXPECT_EQ(nearest, (std::vector<std::int32_t>{ 0, 0, 0, 1, 1 })) << "tie in the middle: lower id";
  EXPECT_EQ(nearestCellOfBins({ -1, -1, -1, -1 }, 2, 2), (std::vector<std::int32_t>(4, -1)));
  EXPECT_EQ(nearestCellOfBins({ 3, 1 }, 3, 1), (std::vector<std::int32_t>(3, -1)))
    << "a size mismatch fills nothing";
}

TEST(TransferImage, EveryBinIsReachedIn2D)
{
  std::vector<std::int32_t> cells(16 * 9, -1);
  cells[0] = 2;
  cells[16 * 9 - 1] = 5;
  const auto nearest = nearestCellOfBins(cells, 16, 9);
  for (const auto c : nearest)
  {
    EXPECT_TRUE(c == 2 || c == 5);
  }
  EXPECT_EQ(nearest[8 * 16], 2); // column 0: chessboard distance 8 to both, tie -> 2
  EXPECT_EQ(nearest[15], 5);     // (15, 0): 15 from cell 2, 8 from cell 5
}

namespace
{

TransferSource twoRegions()
{
  TransferSource s;
  s.x = AxisBinning{ 4, 0.0, 25.0 }; // values 0..100
  s.y = AxisBinning{ 2, 0.0, 5.0 };  // gradients 0..10
  s.xData = { 0.0, 100.0 };
  s.yData = { 0.0, 10.0 };
  // left half red at 0.5, right half blue at 1.0 (the blue one deleted: alpha 0
  // in the second test)
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      const bool left = i < 2;
      s.binRgba.insert(
        s.binRgba.end(), { left ? 1.0f : 0.0f, 0.0f, left ? 0.0f : 1.0f, left ? 0.5f : 1.0f });
    }
  }
  return s;
}

} // namespace

TEST(TransferImage, PixelsTakeTheirBinsColourAndCorrectedAlpha)
{
  const TransferSource s = twoRegions();
  TransferImageOptions o;
  o.width = 8;
  o.height = 4;
  o.sampleToUnitRatio = 0.5;
  const auto image = buildTransferImage(s, o);
  ASSERT_EQ(image.size(), 8u * 4u * 4u);
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      const float* p = &image[4 * (j * 8 + i)];
      if (i < 4)
      {
        EXPECT_FLOAT_EQ(p[0], 1.0f);
        EXPECT_FLOAT_EQ(p[2], 0.0f);
        EXPECT_NEAR(p[3], 1.0 - std::sqrt(0.5), 1e-6) << "half a unit step: 1 - (1 - a)^0.5";
      }
      else
      {
        EXPECT_FLOAT_EQ(p[2], 1.0f);
        EXPECT_FLOAT_EQ(p[3], 1.0f);
      }
    }
  }
}

TEST(TransferImage, ABandsLowerRowIsTheRealRowAtItsShellsGradient)
{
  // The shell around a voxel region renders as its values are at its
  // gradient (100 of 65535: a row of the lowest gradient bin, as row 0 is:
  // red left, blue right), not as a transparent layer; without a known
  // gradient it stays transparent.
  TransferSource s = twoRegions();
  s.reservesBands = true;
  TransferBand band;
  band.slot = 0;
  band.rgba = { { 0.0f, 1.0f, 0.0f, 0.8f } };
  band.shellGradient = 100.0;
  s.bands.push_back(band);
  TransferImageOptions o;
  o.width = 8;
  o.height = 1024;
  auto rowOf = [&](double q) { return static_cast<int>(q / 65535.0 * o.height); };
  const int shellRow = rowOf(bandShellValue(0)), regionRow = rowOf(bandValue(0));
  for (const bool known : { true, false })
  {
    s.bands[0].shellGradient = known ? 100.0 : -1.0;
    const auto image = buildTransferImage(s, o);
    for (int i = 0; i < o.width; ++i)
    {
      const float* shell = &image[4 * (static_cast<std::size_t>(shellRow) * o.width + i)];
      const float* real = &image[4 * static_cast<std::size_t>(i)];
      const float* region = &image[4 * (static_cast<std::size_t>(regionRow) * o.width + i)];
      for (int c = 0; c < 4; ++c)
      {
        EXPECT_FLOAT_EQ(region[c], band.rgba[c]) << "the region's row, channel " << c;
        if (known)
        {
          EXPECT_FLOAT_EQ(shell[c], real[c]) << "pixel " << i << " channel " << c;
        }
      }
      if (!known)
      {
        EXPECT_FLOAT_EQ(shell[3], 0.0f);
        EXPECT_FLOAT_EQ(shell[1], 1.0f) << "in the region's colour, so the ramp only fades it";
      }
    }
  }
}

TEST(TransferImage, SmoothingBlendsBordersWithoutLeakingDeletedColours)
{
  TransferSource s = twoRegions();
  for (std::size_t b = 0; b < s.binRgba.size(); b += 4)
  {
    if (s.binRgba[b + 2] > 0.5f)
    {
      s.binRgba[b + 3] = 0.0f; // the blue region is deleted
    }
  }
  TransferImageOptions o;
  o.width = 64;
  o.height = 4;
  o.borderSmoothing = 1.0;
  const auto image = buildTransferImage(s, o);
  float previousAlpha = 2.0f;
  for (int i = 0; i < 64; ++i)
  {
    const float* p = &image[4 * (2 * 64 + i)];
    EXPECT_LE(p[3], previousAlpha + 1e-6f) << "alpha falls monotonically towards the deleted side";
    previousAlpha = p[3];
    if (p[3] > 1e-4f)
    {
      EXPECT_NEAR(p[0], 1.0f, 1e-5) << "only red is visible, at pixel " << i;
      EXPECT_NEAR(p[2], 0.0f, 1e-5);
    }
  }
  EXPECT_GT(image[4 * (2 * 64 + 0) + 3], 0.45f);
  EXPECT_LT(image[4 * (2 * 64 + 63) + 3], 0.05f);
}

TEST(TransferImage, InvalidSourceGivesATransparentImage)
{
  TransferSource s;
  TransferImageOptions o;
  o.width = 4;
  o.height = 4;
  const auto image = buildTransferImage(s, o);
  ASSERT_EQ(image.size(), 64u);
  for (float v : image)
  {
    EXPECT_EQ(v, 0.0f);
  }
}

TEST(TransferImage, QuantisedGradientSpansTheRange)
{
  Grid g;
  g.dims = { 5, 1, 1 };
  const float values[5] = { 0, 1, 3, 6, 10 };
  std::int32_t bins[5] = { 0, 0, 0, 0, 0 };
  std::vector<std::uint64_t> counts;
  std::uint16_t q[5] = {};
  const GradientRanges r = measureGradient(g, values, bins);
  const AxisBinning x = AxisBinning::fromRange(r.x.min, r.x.max, 1, false);
  const AxisBinning y = AxisBinning::fromRange(r.y.min, r.y.max, 4, false);
  binWithGradient(g, values, x, y, bins, counts, QuantizedGradient{ q, r.y.min, r.y.max });
  // central differences: 1, 1.5, 2.5, 3.5, 4 (one-sided at the ends)
  EXPECT_EQ(q[0], 0);
  EXPECT_EQ(q[4], 65535);
  EXPECT_NEAR(q[2], 65535.0 * (2.5 - 1.0) / 3.0, 1.0);
}

#include "HistogramShading.h"

TEST(HistogramShading, DenseBinsCarryTheColourSparseFadeToWhiteDeletedGrey)
{
  const auto shading = HistogramShading::forCounts(std::vector<std::uint64_t>{ 0, 1, 1000 });
  const Color red{ { 1.0, 0.0, 0.0 } };
  EXPECT_EQ(shading.shade(0.0, red, true), (std::array<std::uint8_t, 3>{ { 255, 255, 255 } }));
  const auto dense = shading.shade(1000.0, red, true);
  EXPECT_EQ(dense, (std::array<std::uint8_t, 3>{ { 255, 0, 0 } }));
  const auto sparse = shading.shade(1.0, red, true);
  EXPECT_EQ(sparse[0], 255);
  EXPECT_GT(sparse[1], 100) << "a sparse bin is paler";
  EXPECT_LT(sparse[1], 160) << "but still reads as its region";
  const auto deleted = shading.shade(1000.0, red, false);
  EXPECT_EQ(deleted[0], deleted[1]);
  EXPECT_EQ(deleted[1], deleted[2]);
  const auto dimmed = shading.shade(1000.0, red, true, true);
  EXPECT_GT(dimmed[1], dense[1]) << "unselected regions fade while others are selected";
}

#include "Palette.h"

TEST(HistogramShading, ThePaletteShowsOnTheViewAndTheHistogramBackgrounds)
{
  auto luminance = [](double r, double g, double b)
  { return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
  // ParaView 5.11's default render view background.
  const double view = luminance(0.32, 0.34, 0.43);
  const auto shading = HistogramShading::forCounts(std::vector<std::uint64_t>{ 1, 1000 });
  for (std::size_t i = 0; i < paletteSize(); ++i)
  {
    const Color c = paletteColor(i);
    EXPECT_GE(luminance(c[0], c[1], c[2]), view + 0.3) << "colour " << i << " reads on the view";
    const auto dense = shading.shade(1000.0, c, true);
    double fromWhite = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      fromWhite += (1.0 - dense[k] / 255.0) * (1.0 - dense[k] / 255.0);
    }
    EXPECT_GE(std::sqrt(fromWhite), 0.6)
      << "colour " << i << " stands out on the histogram's white";
    // The same hue: the channels keep their order.
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        if (c[a] > c[b] + 0.05)
        {
          EXPECT_GT(dense[a], dense[b]) << "colour " << i;
        }
      }
    }
    for (std::size_t j = 0; j < i; ++j)
    {
      const Color d = paletteColor(j);
      const double distance =
        std::sqrt((c[0] - d[0]) * (c[0] - d[0]) + (c[1] - d[1]) * (c[1] - d[1]) +
                  (c[2] - d[2]) * (c[2] - d[2]));
      EXPECT_GT(distance, 0.15) << "colours " << j << " and " << i << " apart";
    }
  }
}
