// SPDX-License-Identifier: BSD-3-Clause
#include "Histogram.h"
#include "TwoPassGradient.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <vector>

using namespace gve;

namespace
{

template<typename T>
std::vector<T> linearField(const Grid& g, double a, double b, double c)
{
  std::vector<T> v(g.voxelCount());
  std::size_t n = 0;
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        v[n++] = static_cast<T>(a * i * g.spacing[0] + b * j * g.spacing[1] + c * k * g.spacing[2]);
  return v;
}

} // namespace

TEST(Histogram, GradientOfLinearFieldIsExactEverywhereInPhysicalUnits)
{
  Grid g;
  g.dims = { 7, 5, 4 };
  g.spacing = { 0.5, 2.0, 1.5 };
  const auto v = linearField<double>(g, 2.0, -3.0, 0.5);
  const auto r = reference::gradientMagnitudeRange(g, v.data());
  const double expected = std::sqrt(4.0 + 9.0 + 0.25);
  EXPECT_NEAR(r.min, expected, 1e-12); // borders (one-sided) included
  EXPECT_NEAR(r.max, expected, 1e-12);
}

TEST(Histogram, GradientOfTwoDimensionalImageIgnoresFlatAxis)
{
  Grid g;
  g.dims = { 6, 9, 1 };
  g.spacing = { 1.0, 0.25, 7.0 };
  const auto v = linearField<float>(g, 1.0, 4.0, 0.0);
  const auto r = reference::gradientMagnitudeRange(g, v.data());
  EXPECT_NEAR(r.min, std::sqrt(17.0), 1e-5);
  EXPECT_NEAR(r.max, std::sqrt(17.0), 1e-5);
}

TEST(Histogram, QuadraticGradientUsesCentralDifferences)
{
  Grid g;
  g.dims = { 5, 1, 1 };
  const std::vector<double> v = { 0, 1, 4, 9, 16 }; // x^2
  std::vector<std::int32_t> bins(5);
  Histogram2D h;
  h.x = AxisBinning::fromRange(0, 16, 4, false);
  h.y = AxisBinning::fromRange(0, 8, 8, false);
  const GradientRanges measured = measureGradient(g, v.data(), bins.data());
  EXPECT_EQ(measured.y.max, 7.0);
  binWithGradient(g, v.data(), h.x, h.y, bins.data(), h.counts);
  // Gradients: one-sided 1 at x=0, central 2, 4, 6, one-sided 7 at x=4.
  const int expectedY[5] = { 1, 2, 4, 6, 7 };
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(bins[i] / h.nx(), expectedY[i]) << "voxel " << i;
  }
}

TEST(Histogram, NonFiniteAndExcludedVoxelsAreCountedNotBinned)
{
  Grid g;
  g.dims = { 4, 4, 1 };
  auto v = linearField<float>(g, 1.0, 1.0, 0.0);
  v[5] = std::numeric_limits<float>::quiet_NaN();
  v[10] = std::numeric_limits<float>::infinity();
  std::vector<std::uint8_t> mask(16, 0);
  mask[0] = 1;
  g.excluded = mask.data();
  std::vector<std::int32_t> bins(16);
  VoxelTally tally;
  const auto h =
    buildHistogram<float>(g, v.data(), nullptr, HistogramOptions{}, bins.data(), tally);
  EXPECT_EQ(tally.nonFinite, 2u);
  EXPECT_EQ(tally.excluded, 1u);
  EXPECT_EQ(tally.binned, 13u);
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), std::uint64_t{ 0 }), 13u);
  EXPECT_EQ(bins[5], -1);
  EXPECT_EQ(bins[10], -1);
  EXPECT_EQ(bins[0], -1);
  // Neighbours of the NaN keep a finite, correct gradient (one-sided).
  const auto r = reference::gradientMagnitudeRange(g, v.data());
  EXPECT_NEAR(r.max, std::sqrt(2.0), 1e-6);
}

TEST(Histogram, EveryVoxelBinMatchesTheCounts)
{
  Grid g;
  g.dims = { 16, 12, 10 };
  std::vector<std::uint16_t> v(g.voxelCount());
  for (std::size_t n = 0; n < v.size(); ++n)
  {
    v[n] = static_cast<std::uint16_t>((n * 7919) % 1000);
  }
  std::vector<std::int32_t> bins(v.size());
  VoxelTally tally;
  HistogramOptions o;
  const auto h = buildHistogram<std::uint16_t>(g, v.data(), nullptr, o, bins.data(), tally);
  std::vector<std::uint64_t> recount(h.binCount(), 0);
  for (const auto b : bins)
  {
    ASSERT_GE(b, 0);
    ++recount[b];
  }
  EXPECT_EQ(recount, h.counts);
  EXPECT_EQ(tally.binned, v.size());
  EXPECT_EQ(h.nx(), 250); // 1000 integer values, 4 per bin
}

TEST(Histogram, SecondAttributeReplacesGradient)
{
  Grid g;
  g.dims = { 3, 1, 1 };
  const std::vector<std::int16_t> x = { -5, 0, 5 };
  const std::vector<double> y = { 10.0, 20.0, 30.0 };
  std::vector<std::int32_t> bins(3);
  VoxelTally tally;
  HistogramOptions o;
  o.binsY = 2;
  const auto h = buildHistogram(g, x.data(), y.data(), o, bins.data(), tally);
  EXPECT_EQ(h.ny(), 2);
  EXPECT_EQ(bins[0] / h.nx(), 0);
  EXPECT_EQ(bins[2] / h.nx(), 1);
}

TEST(Histogram, GivenRangeExcludesVoxelsOutsideIt)
{
  Grid g;
  g.dims = { 5, 1, 1 };
  const std::vector<std::uint8_t> x = { 0, 10, 20, 30, 40 };
  std::vector<std::int32_t> bins(5);
  VoxelTally tally;
  HistogramOptions o;
  o.useXRange = true;
  o.xRange[0] = 10;
  o.xRange[1] = 30;
  buildHistogram<std::uint8_t>(g, x.data(), nullptr, o, bins.data(), tally);
  EXPECT_EQ(tally.outOfRange, 2u);
  EXPECT_EQ(tally.binned, 3u);
}

TEST(Histogram, BinsAreClampedToTheMaximum)
{
  EXPECT_EQ(clampBins(5000), MaximumBinsPerAxis);
  EXPECT_EQ(clampBins(0), 1);
}

TEST(Histogram, ResultDoesNotDependOnThreadSplit)
{
  Grid g;
  g.dims = { 33, 17, 9 };
  std::vector<float> v(g.voxelCount());
  for (std::size_t n = 0; n < v.size(); ++n)
  {
    v[n] = static_cast<float>(std::sin(0.37 * n) * 100.0);
  }
  std::vector<std::int32_t> a(v.size()), b(v.size());
  VoxelTally t;
  const auto ha = buildHistogram<float>(g, v.data(), nullptr, HistogramOptions{}, a.data(), t);
  const auto hb = buildHistogram<float>(g, v.data(), nullptr, HistogramOptions{}, b.data(), t);
  EXPECT_EQ(a, b);
  EXPECT_EQ(ha.counts, hb.counts);
}

TEST(Histogram, UncountedVoxelsAreBinnedButNotCounted)
{
  Grid g;
  g.dims = { 6, 1, 1 };
  const std::vector<std::uint8_t> x = { 0, 1, 2, 3, 4, 250 };
  std::vector<std::uint8_t> ghost = { 0, 0, 0, 0, 0, 1 };
  g.uncounted = ghost.data();
  std::vector<std::int32_t> bins(6);
  VoxelTally tally;
  const auto h =
    buildHistogram<std::uint8_t>(g, x.data(), nullptr, HistogramOptions{}, bins.data(), tally);
  EXPECT_EQ(tally.binned, 5u);
  EXPECT_EQ(h.nx(), 5);   // the ghost's 250 does not widen the range
  EXPECT_EQ(bins[5], -1); // outside the counted range: no bin
  EXPECT_GE(bins[4], 0);
}

namespace
{

/// The one-pass histogram against the two-pass definition: same ranges,
/// same bin for every voxel, same counts and tally.
template<typename T>
void expectOnePassEqualsDefinition(const Grid& g, const std::vector<T>& v, int binsX, int binsY)
{
  std::vector<std::int32_t> expected(g.voxelCount()), actual(g.voxelCount());
  VoxelTally te, ta;
  const Histogram2D he =
    reference::gradientHistogram(g, v.data(), binsX, binsY, expected.data(), te);
  HistogramOptions o;
  o.binsX = binsX;
  o.binsY = binsY;
  const Histogram2D ha = buildHistogram<T>(g, v.data(), nullptr, o, actual.data(), ta);
  EXPECT_EQ(ha.y.origin, he.y.origin);
  EXPECT_EQ(ha.y.width, he.y.width);
  EXPECT_EQ(ha.x.origin, he.x.origin);
  EXPECT_EQ(ha.counts, he.counts);
  EXPECT_EQ(ta.binned, te.binned);
  EXPECT_EQ(ta.nonFinite, te.nonFinite);
  EXPECT_EQ(ta.excluded, te.excluded);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    differing += expected[i] != actual[i];
  }
  EXPECT_EQ(differing, 0u);
}

std::uint64_t lcg(std::uint64_t& s)
{
  s = s * 6364136223846793005ULL + 1442695040888963407ULL;
  return s >> 33;
}

} // namespace

TEST(Histogram, OnePassGradientEqualsTheDefinitionOnNoisyIntegerVolumes)
{
  Grid g;
  g.dims = { 23, 17, 11 };
  std::uint64_t seed = 5;
  std::vector<std::uint8_t> u8(g.voxelCount());
  for (auto& x : u8)
  {
    x = static_cast<std::uint8_t>(lcg(seed) % 256);
  }
  expectOnePassEqualsDefinition(g, u8, 256, 256);
  expectOnePassEqualsDefinition(g, u8, 64, 1000);
  // An MPI piece: a ghost plane (uncounted) and a few hidden voxels; the
  // other rows stay on the vectorised path.
  Grid piece = g;
  std::vector<std::uint8_t> ghost(g.voxelCount(), 0), hidden(g.voxelCount(), 0);
  std::fill(ghost.begin(), ghost.begin() + 23 * 17, 1);
  hidden[23 * 17 * 5 + 40] = hidden[23 * 17 * 8 + 3] = 1;
  piece.uncounted = ghost.data();
  piece.excluded = hidden.data();
  expectOnePassEqualsDefinition(piece, u8, 256, 256);
  g.spacing = { 0.3, 1.7, 2.5 };
  std::vector<std::int16_t> s16(g.voxelCount());
  for (auto& x : s16)
  {
    x = static_cast<std::int16_t>(static_cast<int>(lcg(seed) % 4096) - 1024);
  }
  expectOnePassEqualsDefinition(g, s16, 256, 256);
  // The other types of the vectorised rows, and one that takes the general rule.
  std::vector<std::uint16_t> u16(g.voxelCount());
  std::vector<std::int8_t> s8(g.voxelCount());
  std::vector<std::int32_t> s32(g.voxelCount());
  for (std::size_t v = 0; v < g.voxelCount(); ++v)
  {
    u16[v] = static_cast<std::uint16_t>(lcg(seed) % 65536);
    s8[v] = static_cast<std::int8_t>(static_cast<int>(lcg(seed) % 256) - 128);
    s32[v] = static_cast<std::int32_t>(lcg(seed) % 100000) - 50000;
  }
  expectOnePassEqualsDefinition(g, u16, 256, 256);
  expectOnePassEqualsDefinition(g, s8, 100, 300);
  expectOnePassEqualsDefinition(g, s32, 256, 256);
}

TEST(Histogram, OnePassGradientResolvesMagnitudesOnBinEdgesExactly)
{
  // Gradients 0, 1, ..., 8 over 8 bins: every magnitude lies on an edge,
  // where a float-rounded value could fall either side.
  Grid g;
  g.dims = { 10, 1, 1 };
  std::vector<double> v(10);
  for (int i = 0; i < 10; ++i)
  {
    v[i] = 0.5 * i * (i - 1); // central differences i - 0.5 ... one-sided ends
  }
  expectOnePassEqualsDefinition(g, v, 4, 8);
  std::vector<std::uint8_t> steps = { 0, 0, 2, 4, 8, 12, 18, 24, 32, 40 };
  expectOnePassEqualsDefinition(g, steps, 5, 7);
  // A whole uint8 volume (the vectorised rows) whose magnitude 2 sqrt(3)
  // lies on the edge between y bins 1 and 2 of 4 (the maximum is 4 sqrt(3)),
  // where its float rounds into bin 1: found by searching random volumes.
  Grid g2;
  g2.dims = { 5, 5, 2 };
  const std::vector<std::uint8_t> onEdge = { 4, 5, 2, 1, 1, 4, 1, 4, 5, 0, 5, 3, 4, 5, 0, 4, 2, 4,
    5, 0, 4, 2, 4, 1, 0, 0, 4, 0, 5, 3, 4, 2, 3, 5, 0, 5, 3, 2, 5, 1, 4, 1, 5, 3, 2, 4, 2, 2, 0,
    0 };
  expectOnePassEqualsDefinition(g2, onEdge, 6, 4);
  // Magnitudes that a float cannot carry: tiny, huge, NaN and masked.
  std::vector<double> tiny(10), huge(10);
  for (int i = 0; i < 10; ++i)
  {
    tiny[i] = 1e-40 * i * i;
    huge[i] = 1e35 * i * i;
  }
  expectOnePassEqualsDefinition(g, tiny, 3, 5);
  expectOnePassEqualsDefinition(g, huge, 3, 5);
  Grid masked = g;
  std::vector<std::uint8_t> excluded(10, 0), uncounted(10, 0);
  excluded[3] = uncounted[7] = 1;
  masked.excluded = excluded.data();
  masked.uncounted = uncounted.data();
  huge[5] = std::numeric_limits<double>::quiet_NaN();
  expectOnePassEqualsDefinition(masked, huge, 3, 5);
  std::vector<float> floats = { 1, 2, std::numeric_limits<float>::infinity(), 4, 5, 6, 7, 8, 9,
    10 };
  expectOnePassEqualsDefinition(masked, floats, 4, 4);
}

TEST(Histogram, VectorisedLevelsAreTheScalarRule)
{
  // Random floats over and beyond the range, and the values where rounding
  // turns: level edges (k + 0.5) / q, the range's ends, zero.
  const double qMin = 0.75, qMax = 91.5;
  const double q = 65535.0 / (qMax - qMin);
  std::vector<float> f;
  std::uint64_t seed = 3;
  for (int i = 0; i < 20001; ++i) // odd: the two-wide loop's tail
  {
    f.push_back(static_cast<float>(static_cast<double>(lcg(seed) % 1000000) * 1e-4));
  }
  for (int k = 0; k < 65535; k += 97)
  {
    const float edge = static_cast<float>(qMin + (k + 0.5) / q);
    f.insert(f.end(), { std::nextafter(edge, 0.0f), edge, std::nextafter(edge, 1e9f) });
  }
  f.insert(f.end(), { 0.0f, static_cast<float>(qMin), static_cast<float>(qMax), 1e30f, 1.0f });
  std::vector<std::uint16_t> levels(f.size());
  detail::levelsOfRow(f.data(), static_cast<int>(f.size()), qMin, q, levels.data());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    const auto expected = static_cast<std::uint16_t>(
      std::min(std::max((static_cast<double>(f[i]) - qMin) * q, 0.0), 65535.0) + 0.5);
    differing += levels[i] != expected;
  }
  EXPECT_EQ(differing, 0u);
}

TEST(Histogram, SureMagnitudeBinsAreTheRulesBins)
{
  // Whenever the four-wide single-precision guess is sure, the rule
  // (both ends of the float's rounding interval in one bin) says the same;
  // near edges it must not be sure of a different bin. Binnings with the
  // origin at zero and far from it, and narrow bins.
  constexpr double e = 1.0 / (1 << 22);
  for (const auto& [origin, top, bins] : std::vector<std::tuple<double, double, int>>{
         { 0.0, 127.5, 256 }, { 3.0, 40.0, 7 }, { 1000.0, 2000.0, 1000 }, { 0.0, 1e-3, 64 } })
  {
    const AxisBinning b = AxisBinning::fromRange(origin, top, bins, false);
    const detail::FastMagnitudeBins rule(b, e);
    std::vector<float> f;
    std::uint64_t seed = 7;
    for (int i = 0; i < 4001; ++i)
    {
      f.push_back(static_cast<float>(origin + (top - origin) * 1.1 * (lcg(seed) % 100000) * 1e-5));
    }
    for (int k = 0; k <= bins; ++k)
    {
      const float edge = static_cast<float>(b.origin + k * b.width);
      float below = edge, above = edge;
      for (int step = 0; step < 8; ++step)
      {
        f.insert(f.end(), { below, above });
        below = std::nextafter(below, -1e30f);
        above = std::nextafter(above, 1e30f);
      }
    }
    f.push_back(std::numeric_limits<float>::quiet_NaN());
    std::vector<std::int32_t> sure(f.size());
    rule.sureBins(f.data(), static_cast<int>(f.size()), sure.data());
    std::size_t wrong = 0, decided = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
      if (sure[i] >= 0)
      {
        ++decided;
        wrong += sure[i] != rule(static_cast<double>(f[i]));
      }
      wrong += rule.decide(f[i]) != rule(static_cast<double>(f[i]));
    }
    EXPECT_EQ(wrong, 0u) << "origin " << origin << ", " << bins << " bins";
    EXPECT_GT(decided, 4001u * 8 / 10) << "the guess decides most floats in range";
  }
}

TEST(Histogram, StoredMagnitudesDoNotDependOnTheRowsPath)
{
  // Rows without a masked voxel take the vectorised pass, rows with one the
  // per-voxel rule; the magnitude either stores (and so the GradientMagnitude
  // output) must be the same. Under MPI a piece cut along x has an
  // uncounted voxel in every row, and its levels came out one step off the
  // one-process ones at a few voxels.
  Grid g;
  g.dims = { 40, 30, 20 };
  g.spacing = { 0.49, 0.49, 1.25 };
  std::uint64_t seed = 11;
  std::vector<std::int16_t> v(g.voxelCount());
  for (auto& x : v)
  {
    x = static_cast<std::int16_t>(static_cast<int>(lcg(seed) % 3000) - 1000);
  }
  std::vector<std::int32_t> plain(g.voxelCount()), masked(g.voxelCount());
  measureGradient(g, v.data(), plain.data());
  Grid piece = g;
  std::vector<std::uint8_t> ghost(g.voxelCount(), 0);
  for (std::size_t row = 0; row < g.voxelCount() / 40; ++row)
  {
    ghost[row * 40 + 39] = 1; // the piece's border column
  }
  piece.uncounted = ghost.data();
  measureGradient(piece, v.data(), masked.data());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < plain.size(); ++i)
  {
    differing += plain[i] != masked[i];
  }
  EXPECT_EQ(differing, 0u) << "of " << plain.size() << " stored magnitudes";
}
