// SPDX-License-Identifier: BSD-3-Clause
// The session the filter delegates to: the rules its outputs share, tested
// without VTK.
#include "HistogramHierarchySession.h"
#include "MaterialStart.h"
#include "RegionSummary.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace gve;
using namespace gve::testing;

namespace
{

constexpr int NX = 48, NY = 12;

/// Four materials apart in value: four peaks, so k = 4 gives one each.
HistogramHierarchySession sessionOfFourPeaks()
{
  HistogramHierarchySession s;
  s.histogram.x = AxisBinning::fromRange(0.0, 480.0, NX, false);
  s.histogram.y = AxisBinning::fromRange(0.0, 12.0, NY, false);
  const auto heights = sumOfGaussians(NX, NY,
    { { 5, 1, 50000, 2 }, { 17, 2, 8000, 1.5 }, { 29, 1, 6000, 1.5 }, { 41, 1, 3000, 1.5 } });
  s.histogram.counts.resize(heights.size());
  for (std::size_t b = 0; b < heights.size(); ++b)
  {
    s.histogram.counts[b] = static_cast<std::uint64_t>(heights[b] + 0.5);
    s.tally.binned += s.histogram.counts[b];
  }
  s.scalarRange = { 0.0, 480.0, true };
  s.secondRange = { 0.0, 12.0, true };
  AnalysisSettings settings;
  settings.binsX = NX;
  settings.binsY = NY;
  s.analyse(checkAnalysisSettings(settings));
  return s;
}

const RunStartCounter noVoxels = [](const std::vector<std::int32_t>&)
{ return std::vector<std::uint64_t>(); };

ExploreOutcome exploreOpaque(HistogramHierarchySession& s, int k = 4)
{
  return s.explore(k, StartChoice::Opaque, noVoxels, { { 1, 1, 1 } }, nullptr, std::nullopt);
}

} // namespace

TEST(RegionSummary, RowsSurviveTheFlatArrayAndAPartialRowIsIgnored)
{
  RegionSummaryRow a;
  a.id = 7;
  a.visible = true;
  a.color = { { 0.25, 0.5, 0.75 } };
  a.opacity = 0.4;
  a.voxelCount = 1234;
  a.canSplit = true;
  a.volume = 9.5;
  a.minimum = -3;
  a.maximum = 40;
  a.mean = 12.5;
  a.standardDeviation = 2;
  a.median = 11;
  a.indexBox = { { 1, 2, 3, 4, 5, 6 } };
  a.bounds = { { -1, 1, -2, 2, -3, 3 } };
  a.centroid = { { 0.5, 0.25, 0.125 } };
  a.parent = 3;
  a.origin = RegionSummaryRow::Refine;
  RegionSummaryRow b;
  b.id = 2;
  b.canJoin = true;
  auto flat = encodeRegionSummary({ a, b });
  ASSERT_EQ(flat.size(), 2 * RegionSummaryRow::Width);
  flat.push_back(99.0); // a partial third row
  const auto rows = decodeRegionSummary(flat.data(), flat.size());
  ASSERT_EQ(rows.size(), 2u);
  const RegionSummaryRow& r = rows[0];
  EXPECT_EQ(r.id, 7);
  EXPECT_TRUE(r.visible);
  EXPECT_EQ(r.color, a.color);
  EXPECT_EQ(r.opacity, 0.4);
  EXPECT_EQ(r.voxelCount, 1234);
  EXPECT_TRUE(r.canSplit);
  EXPECT_FALSE(r.canJoin);
  EXPECT_EQ(r.volume, 9.5);
  EXPECT_EQ(r.minimum, -3);
  EXPECT_EQ(r.maximum, 40);
  EXPECT_EQ(r.mean, 12.5);
  EXPECT_EQ(r.standardDeviation, 2);
  EXPECT_EQ(r.median, 11);
  EXPECT_EQ(r.indexBox, a.indexBox);
  EXPECT_EQ(r.bounds, a.bounds);
  EXPECT_EQ(r.centroid, a.centroid);
  EXPECT_EQ(r.parent, 3);
  EXPECT_EQ(r.origin, RegionSummaryRow::Refine);
  EXPECT_EQ(rows[1].id, 2);
  EXPECT_TRUE(rows[1].canJoin);
  EXPECT_EQ(rows[1].parent, -1);
  EXPECT_TRUE(decodeRegionSummary(nullptr, 64).empty());

  HistogramAxesSummary axes{ 256, 128, -1.5, 0.25, 0.0, 2.0, 1e6 };
  const auto encoded = axes.encode();
  const auto back = HistogramAxesSummary::decode(encoded.data(), encoded.size());
  EXPECT_EQ(back.nx, 256);
  EXPECT_EQ(back.ny, 128);
  EXPECT_EQ(back.xOrigin, -1.5);
  EXPECT_EQ(back.yWidth, 2.0);
  EXPECT_EQ(back.countedVoxels, 1e6);
  EXPECT_EQ(HistogramAxesSummary::decode(encoded.data(), 6).nx, 0);
}

TEST(HistogramHierarchySession, SettingsOutsideTheirDomainAreClampedWithAWarningNamingThem)
{
  AnalysisSettings good;
  EXPECT_TRUE(checkAnalysisSettings(good).warnings.empty());

  AnalysisSettings bad;
  bad.binsX = 0;
  bad.smoothingSigma = 25.0;
  bad.representativeSaddle = 7;
  bad.noiseFraction = -1.0;
  bad.noisePeakCount = -2;
  const auto c = checkAnalysisSettings(bad);
  EXPECT_EQ(c.binsX, 1);
  EXPECT_EQ(c.heights.smoothingSigma, AnalysisSettings::MaximumSmoothingSigma);
  EXPECT_EQ(c.weights.saddle, SaddleRule::Highest);
  EXPECT_EQ(c.weights.noiseFraction, 0.0);
  EXPECT_EQ(c.weights.noisePeakCount, 0);
  ASSERT_EQ(c.warnings.size(), 5u);
  EXPECT_NE(c.warnings[0].find("Number Of Bins 0 x 256 clamped to 1 x 256"), std::string::npos);
  EXPECT_NE(
    c.warnings[1].find("Smoothing Sigma 25 is outside [0, 10]; using 10."), std::string::npos);
  EXPECT_NE(c.warnings[2].find("Representative Saddle 7"), std::string::npos);
  EXPECT_NE(c.warnings[3].find("Noise Fraction -1"), std::string::npos);
  EXPECT_NE(c.warnings[4].find("Noise Peak Count -2"), std::string::npos);

  AnalysisSettings tiny;
  tiny.smoothingSigma = 1e-170;
  EXPECT_EQ(checkAnalysisSettings(tiny).heights.smoothingSigma, 0.0);
  AnalysisSettings notANumber;
  notANumber.smoothingSigma = std::nan("");
  EXPECT_EQ(checkAnalysisSettings(notANumber).heights.smoothingSigma, 0.0);

  // The paper's rules ignore the custom ones, even out of domain.
  bad.paperRules = true;
  const auto paper = checkAnalysisSettings(bad);
  EXPECT_EQ(paper.weights.saddle, WeightOptions().saddle);
  EXPECT_EQ(paper.warnings.size(), 2u); // bins and sigma only
}

TEST(HistogramHierarchySession, HighlightAndDeletionDecideTheShownOpacityOfEveryOutput)
{
  auto s = sessionOfFourPeaks();
  EXPECT_EQ(s.analysisCount(), 1);
  exploreOpaque(s);
  const auto regions = s.exploration().regions();
  ASSERT_EQ(regions.size(), 4u);
  for (const int r : regions)
  {
    EXPECT_EQ(s.shownOpacity(r), 1.0);
  }
  s.operations = { "delete " + std::to_string(regions[0]),
    "opacity " + std::to_string(regions[1]) + " 0.5" };
  exploreOpaque(s);
  EXPECT_EQ(s.shownOpacity(regions[0]), 0.0);
  EXPECT_EQ(s.shownOpacity(regions[1]), 0.5);
  s.highlight = { regions[2], regions[0] };
  EXPECT_EQ(s.shownOpacity(regions[0]), 0.0); // a deleted region stays hidden
  EXPECT_EQ(s.shownOpacity(regions[2]), 1.0);
  EXPECT_DOUBLE_EQ(s.shownOpacity(regions[1]), 0.12 * 0.5);
  EXPECT_EQ(s.regionRgba(regions[2])[3], 255);
  EXPECT_EQ(s.regionRgba(regions[1])[3], static_cast<unsigned char>(std::lround(255 * 0.06)));

  // The transfer function's bins and the cells' colours read the same rule.
  const TransferSource t = s.transferSource(false);
  ASSERT_EQ(t.binRgba.size(), 4u * NX * NY);
  const auto cells = s.cellColors();
  const auto& seg = s.analysis().segmentation;
  for (std::size_t b = 0; b < seg.cellOfBin.size(); ++b)
  {
    const int c = seg.cellOfBin[b];
    if (c < 0)
    {
      continue;
    }
    const int r = s.exploration().regionOfCell()[c];
    EXPECT_FLOAT_EQ(t.binRgba[4 * b + 3], static_cast<float>(s.shownOpacity(r)));
    EXPECT_EQ(cells[c][3], static_cast<unsigned char>(std::lround(255 * s.shownOpacity(r))));
  }
  EXPECT_EQ(cells.back()[3], 0); // voxels without a cell
  EXPECT_EQ(t.yData[1], 12.0);
  // With bands, the 16 bits run from the steepest gradient (0) down past
  // the flattest (RealGradientTop) to the bands: quantizedGradientSpan.
  const auto banded = s.transferSource(true).yData;
  EXPECT_EQ(banded[0], 12.0);
  EXPECT_LT(banded[1], t.yData[0]);
}

TEST(HistogramHierarchySession, RefusedLinesAreReportedOncePerChangeOfTheList)
{
  auto s = sessionOfFourPeaks();
  s.operations = { "split 999" };
  auto first = exploreOpaque(s);
  ASSERT_EQ(first.errors.size(), 1u);
  EXPECT_EQ(first.errors[0].line, 1u);
  EXPECT_TRUE(first.reportErrors);
  // The message names each refused line, with the singular for one.
  EXPECT_EQ(first.errorMessage().rfind("Operation not applied:\n  ", 0), 0u);
  EXPECT_NE(first.errorMessage().find(first.errors[0].describe()), std::string::npos);
  // A highlight or a render updates again with the same list: no repeat.
  EXPECT_FALSE(exploreOpaque(s).reportErrors);
  s.operations.push_back("delete 998");
  auto second = exploreOpaque(s);
  EXPECT_EQ(second.errors.size(), 2u);
  EXPECT_TRUE(second.reportErrors);
  EXPECT_EQ(second.errorMessage().rfind("Operations not applied:", 0), 0u);
  EXPECT_NE(second.errorMessage().find("\n  " + second.errors[1].describe()), std::string::npos);
  // A new analysis reports again.
  AnalysisSettings settings;
  settings.binsX = NX;
  settings.binsY = NY;
  s.analyse(checkAnalysisSettings(settings));
  EXPECT_EQ(s.analysisCount(), 2);
  EXPECT_TRUE(exploreOpaque(s).reportErrors);
  EXPECT_FALSE(exploreOpaque(s).regionMap.empty());
}

TEST(HistogramHierarchySession, TheMaterialsStartReadsTheVoxelsOncePerAnalysisAndK)
{
  auto s = sessionOfFourPeaks();
  int passes = 0;
  const RunStartCounter counter = [&passes](const std::vector<std::int32_t>& regionOfCell)
  {
    ++passes;
    std::int32_t top = 0;
    for (const auto r : regionOfCell)
    {
      top = std::max(top, r);
    }
    // Every region a slab 4 voxels thick along every axis.
    return std::vector<std::uint64_t>(3 * static_cast<std::size_t>(top + 1), 100);
  };
  const std::array<double, 3> spacing{ { 0.5, 0.5, 1.0 } };
  s.explore(4, StartChoice::Materials, counter, spacing, nullptr, std::nullopt);
  s.operations = { "opacity 0 0.3" };
  s.explore(4, StartChoice::Materials, counter, spacing, nullptr, std::nullopt);
  EXPECT_EQ(passes, 1);
  s.explore(3, StartChoice::Materials, counter, spacing, nullptr, std::nullopt);
  EXPECT_EQ(passes, 2);
  s.explore(3, StartChoice::Opaque, counter, spacing, nullptr, std::nullopt);
  EXPECT_EQ(passes, 2);
  s.explore(3, StartChoice::Materials, counter, spacing, nullptr, std::nullopt);
  EXPECT_EQ(passes, 3);
}

TEST(HistogramHierarchySession, SummaryRowsFollowTheRegionsAndLabelRangesCoverThem)
{
  auto s = sessionOfFourPeaks();
  s.statistics.geometry.spacing = { { 2, 2, 3 } };
  s.operations = { "delete 1" };
  exploreOpaque(s);
  const auto regions = s.exploration().regions();
  const auto stats = s.cellRegionStatistics();
  ASSERT_EQ(stats.size(), regions.size());
  const auto rows = s.summaryRows(stats);
  ASSERT_EQ(rows.size(), regions.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    EXPECT_EQ(rows[i].id, regions[i]);
    EXPECT_EQ(rows[i].visible, s.exploration().isVisible(regions[i]));
    EXPECT_EQ(rows[i].volume, static_cast<double>(stats[i].voxels) * 12.0);
    EXPECT_EQ(rows[i].origin, RegionSummaryRow::Histogram);
  }
  const auto ranges = s.labelRanges(true, s.cellColors());
  EXPECT_EQ(ranges.cellIds[0], -1.0);
  EXPECT_EQ(ranges.regionIds[0], -1.0);
  EXPECT_GE(ranges.regionIds[1], static_cast<double>(regions.back()));
  EXPECT_EQ(ranges.rgba[3][0], 0.0);   // the deleted region and the voxels without a cell
  EXPECT_EQ(ranges.rgba[3][1], 255.0); // opaque regions
  EXPECT_EQ(s.labelRanges(false, s.cellColors()).cellIds[0], 0.0);
  const auto axes = s.axesSummary();
  EXPECT_EQ(axes.nx, NX);
  EXPECT_EQ(axes.xWidth, 10.0);
  EXPECT_EQ(axes.countedVoxels, static_cast<double>(s.tally.binned));
}
