// SPDX-License-Identifier: BSD-3-Clause
#include "Analysis.h"
#include "CellGraph.h"
#include "Hierarchy.h"
#include "TestSupport.h"
#include "Weights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <tuple>

using namespace gve;
using namespace gve::testing;

TEST(Weights, FormulasMatchThePaper)
{
  JoinCandidate c;
  c.maximumHeightA = 10.0;
  c.maximumHeightB = 4.0;
  c.saddleHeight = 1.0;
  c.areaA = 30.0;
  c.areaB = 10.0;
  c.maximumDistance = 5.0;
  c.diagonal = 20.0;
  const auto w = computeWeight(c, WeightOptions{});
  EXPECT_DOUBLE_EQ(w.persistence, 3.0);                      // eq. 1: min(10, 4) - 1
  EXPECT_DOUBLE_EQ(w.w1, 1.0 + 4.0 / 10.0);                  // eq. 2, corrected
  EXPECT_DOUBLE_EQ(w.w2, 1.0 + 10.0 / 30.0);                 // eq. 3
  EXPECT_DOUBLE_EQ(w.w3, 1.0 + 5.0 / 20.0);                  // eq. 4
  EXPECT_DOUBLE_EQ(w.total, 3.0 * 1.4 * (4.0 / 3.0) * 1.25); // eq. 5
}

TEST(Weights, EachFactorCanBeSwitchedOff)
{
  JoinCandidate c{ 8.0, 8.0, 2.0, 5.0, 5.0, 10.0, 10.0 };
  WeightOptions persistenceOnly{ false, false, false };
  EXPECT_DOUBLE_EQ(computeWeight(c, persistenceOnly).total, 6.0);
  WeightOptions heightOnly{ true, false, false };
  EXPECT_DOUBLE_EQ(computeWeight(c, heightOnly).total, 12.0);
  WeightOptions areaOnly{ false, true, false };
  EXPECT_DOUBLE_EQ(computeWeight(c, areaOnly).total, 12.0);
  WeightOptions distanceOnly{ false, false, true };
  EXPECT_DOUBLE_EQ(computeWeight(c, distanceOnly).total, 12.0);
  // Every factor lies in [1, 2].
  const auto w = computeWeight(c, WeightOptions{});
  for (double f : { w.w1, w.w2, w.w3 })
  {
    EXPECT_GE(f, 1.0);
    EXPECT_LE(f, 2.0);
  }
}

namespace
{

/// Kruskal recomputed from scratch at every step: the definition the
/// incremental queue must reproduce, whichever way weights move.
std::vector<Join> referenceKruskal(
  const Segmentation& s, const std::vector<CellEdge>& edges, const WeightOptions& o)
{
  const int n = static_cast<int>(s.cells.size());
  std::vector<int> group(n);
  for (int c = 0; c < n; ++c)
  {
    group[c] = c;
  }
  std::vector<double> area(n);
  for (int c = 0; c < n; ++c)
  {
    area[c] = static_cast<double>(s.cells[c].area);
  }
  const double diag = std::hypot(s.mesh.nx - 1, s.mesh.ny - 1);
  std::vector<Join> joins;
  for (;;)
  {
    std::map<std::pair<int, int>, std::int32_t> saddle;
    std::map<std::pair<int, int>, EdgeOrigin> origin;
    for (const auto& e : edges)
    {
      int a = group[e.a], b = group[e.b];
      if (a == b)
      {
        continue;
      }
      if (a > b)
      {
        std::swap(a, b);
      }
      auto it = saddle.find({ a, b });
      if (it == saddle.end() ||
          isBetterRepresentative(s.heights, e.saddleBin, e.origin, it->second, origin[{ a, b }]))
      {
        saddle[{ a, b }] = e.saddleBin;
        origin[{ a, b }] = e.origin;
      }
    }
    if (saddle.empty())
    {
      return joins;
    }
    std::tuple<double, int, int> best{ std::numeric_limits<double>::infinity(), 0, 0 };
    EdgeWeight bestWeight;
    for (const auto& [key, sb] : saddle)
    {
      const auto& ca = s.cells[key.first];
      const auto& cb = s.cells[key.second];
      JoinCandidate c;
      c.maximumHeightA = ca.maximumHeight;
      c.maximumHeightB = cb.maximumHeight;
      c.saddleHeight = s.heights[sb];
      c.areaA = area[key.first];
      c.areaB = area[key.second];
      c.maximumDistance = std::hypot(ca.maximumBin % s.mesh.nx - cb.maximumBin % s.mesh.nx,
        ca.maximumBin / s.mesh.nx - cb.maximumBin / s.mesh.nx);
      c.diagonal = diag;
      const auto w = computeWeight(c, o);
      const std::tuple<double, int, int> t{ w.total, key.first, key.second };
      if (t < best)
      {
        best = t;
        bestWeight = w;
      }
    }
    const int kept = std::get<1>(best), absorbed = std::get<2>(best);
    Join j;
    j.kept = kept;
    j.absorbed = absorbed;
    j.saddleBin = saddle[{ kept, absorbed }];
    j.weight = bestWeight;
    joins.push_back(j);
    area[kept] += area[absorbed];
    for (int c = 0; c < n; ++c)
    {
      if (group[c] == absorbed)
      {
        group[c] = kept;
      }
    }
  }
}

Analysis randomAnalysis(int seed, const WeightOptions& o, double emptyFraction)
{
  std::mt19937 rng(seed);
  const int nx = 12 + seed % 9, ny = 10 + seed % 5;
  Histogram2D h;
  h.x.bins = nx;
  h.y.bins = ny;
  std::vector<double> heights;
  randomHistogram(nx, ny, emptyFraction, rng, h.counts, heights);
  return analyzeHistogram(h, HeightOptions{ HeightScale::Linear, 0.0 }, o);
}

} // namespace

TEST(Hierarchy, IncrementalQueueEqualsRecomputingEveryWeight)
{
  int decreases = 0;
  for (int seed = 0; seed < 30; ++seed)
  {
    for (const WeightOptions o : { WeightOptions{}, WeightOptions{ false, false, false },
           WeightOptions{ false, true, false } })
    {
      const auto a = randomAnalysis(seed, o, seed % 2 ? 0.25 : 0.0);
      const auto expected = referenceKruskal(a.segmentation, a.edges, o);
      ASSERT_EQ(a.hierarchy.joins.size(), expected.size()) << "seed " << seed;
      for (std::size_t i = 0; i < expected.size(); ++i)
      {
        EXPECT_EQ(a.hierarchy.joins[i].kept, expected[i].kept) << "seed " << seed << " join " << i;
        EXPECT_EQ(a.hierarchy.joins[i].absorbed, expected[i].absorbed);
        EXPECT_EQ(a.hierarchy.joins[i].saddleBin, expected[i].saddleBin);
        EXPECT_DOUBLE_EQ(a.hierarchy.joins[i].weight.total, expected[i].weight.total);
      }
      // The area factor does fall for some edge as cells grow: the case the
      // paper says cannot happen, which the queue must still handle.
      for (std::size_t i = 1; i < expected.size(); ++i)
      {
        decreases += expected[i].weight.w2 < expected[i - 1].weight.w2;
      }
    }
  }
  EXPECT_GT(decreases, 0);
}

TEST(Hierarchy, JoinsEveryComponentDownToOneRootAndAbsorbsTheLowerMaximum)
{
  for (int seed = 0; seed < 20; ++seed)
  {
    const auto a = randomAnalysis(seed, WeightOptions{}, 0.3);
    const auto& s = a.segmentation;
    const int n = static_cast<int>(s.cells.size());
    // Connected components of the cell graph.
    std::vector<int> comp(n);
    for (int c = 0; c < n; ++c)
    {
      comp[c] = c;
    }
    std::function<int(int)> find = [&](int c)
    { return comp[c] == c ? c : comp[c] = find(comp[c]); };
    for (const auto& e : a.edges)
    {
      comp[find(e.a)] = find(e.b);
    }
    std::set<int> roots;
    for (int c = 0; c < n; ++c)
    {
      roots.insert(find(c));
    }
    EXPECT_EQ(a.hierarchy.componentCount(), static_cast<int>(roots.size()));
    EXPECT_EQ(a.hierarchy.componentCount(), 1); // islands are bridged
    std::vector<int> absorbedTimes(n, 0);
    std::vector<std::int64_t> area(n);
    for (int c = 0; c < n; ++c)
    {
      area[c] = s.cells[c].area;
    }
    for (const auto& j : a.hierarchy.joins)
    {
      EXPECT_LT(j.kept, j.absorbed);
      EXPECT_GE(s.cells[j.kept].maximumHeight, s.cells[j.absorbed].maximumHeight);
      EXPECT_EQ(absorbedTimes[j.kept], 0) << "an absorbed cell kept something";
      ++absorbedTimes[j.absorbed];
      area[j.kept] += area[j.absorbed];
      area[j.absorbed] = 0;
    }
    std::int64_t total = 0, remaining = 0;
    for (int c = 0; c < n; ++c)
    {
      EXPECT_LE(absorbedTimes[c], 1);
      total += s.cells[c].area;
      remaining += area[c];
    }
    EXPECT_EQ(total, remaining); // area is conserved by joins
  }
}

TEST(Hierarchy, KCutIsAPrefix)
{
  const auto a = randomAnalysis(3, WeightOptions{}, 0.0);
  const auto& h = a.hierarchy;
  ASSERT_GT(h.cellCount, 6);
  EXPECT_EQ(h.joinsForRegions(6), h.cellCount - 6);
  EXPECT_EQ(h.joinsForRegions(h.cellCount + 10), 0);
  EXPECT_EQ(h.joinsForRegions(1), static_cast<int>(h.joins.size()));
  EXPECT_EQ(h.joinsForRegions(0), static_cast<int>(h.joins.size()));
}

TEST(Hierarchy, IsDeterministic)
{
  const auto a = randomAnalysis(11, WeightOptions{}, 0.1);
  const auto b = randomAnalysis(11, WeightOptions{}, 0.1);
  ASSERT_EQ(a.hierarchy.joins.size(), b.hierarchy.joins.size());
  for (std::size_t i = 0; i < a.hierarchy.joins.size(); ++i)
  {
    EXPECT_EQ(a.hierarchy.joins[i].kept, b.hierarchy.joins[i].kept);
    EXPECT_EQ(a.hierarchy.joins[i].absorbed, b.hierarchy.joins[i].absorbed);
  }
}

TEST(Hierarchy, EmptyHistogramHasNoCells)
{
  Histogram2D h;
  h.counts.assign(1, 0);
  const auto a = analyzeHistogram(h, HeightOptions{}, WeightOptions{});
  EXPECT_EQ(a.hierarchy.cellCount, 0);
  EXPECT_TRUE(a.hierarchy.joins.empty());
}

TEST(Hierarchy, HighestSaddleRuleKeepsTheHigherSharedSaddle)
{
  int differing = 0;
  for (int seed = 0; seed < 20; ++seed)
  {
    const auto a = randomAnalysis(seed, WeightOptions{}, 0.1);
    const auto& s = a.segmentation;
    const auto lowest = buildCellGraph(s, SaddleRule::Lowest);
    const auto highest = buildCellGraph(s, SaddleRule::Highest);
    ASSERT_EQ(lowest.size(), highest.size()) << "the same pairs of cells touch";
    for (std::size_t i = 0; i < lowest.size(); ++i)
    {
      ASSERT_EQ(lowest[i].a, highest[i].a);
      ASSERT_EQ(lowest[i].b, highest[i].b);
      ASSERT_EQ(lowest[i].origin, highest[i].origin);
      if (lowest[i].origin == EdgeOrigin::Saddle)
      {
        EXPECT_GE(s.heights[highest[i].saddleBin], s.heights[lowest[i].saddleBin]);
        differing += highest[i].saddleBin != lowest[i].saddleBin;
      }
    }
  }
  EXPECT_GT(differing, 0) << "some cells share more than one saddle";
}

TEST(Hierarchy, NoiseTierJoinsSmallCellsFirstToTheirNearestNeighbour)
{
  for (int seed = 0; seed < 10; ++seed)
  {
    WeightOptions o;
    o.saddle = SaddleRule::Highest;
    o.noiseFraction = 0.02;
    const auto a = randomAnalysis(seed, o, 0.2);
    const auto& cells = a.segmentation.cells;
    std::uint64_t total = 0;
    for (const auto& c : cells)
    {
      total += c.voxelCount;
    }
    std::vector<std::uint64_t> voxels(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
      voxels[c] = cells[c].voxelCount;
    }
    auto noise = [&](std::int32_t c) { return double(voxels[c]) < o.noiseFraction * total; };
    bool tierOver = false;
    int noiseJoins = 0;
    for (const auto& j : a.hierarchy.joins)
    {
      const bool touchesNoise = noise(j.kept) || noise(j.absorbed);
      if (!touchesNoise)
      {
        tierOver = true;
      }
      EXPECT_FALSE(tierOver && touchesNoise) << "seed " << seed << ": a noise cell joined late";
      noiseJoins += touchesNoise;
      voxels[j.kept] += voxels[j.absorbed];
    }
    EXPECT_GT(noiseJoins, 0) << "seed " << seed;
    EXPECT_EQ(a.hierarchy.componentCount(), 1);
    // The first join is the shortest noise edge (distance between maxima).
    const int nx = a.segmentation.mesh.nx;
    auto distance = [&](std::int32_t p, std::int32_t q)
    {
      const double dx = cells[p].maximumBin % nx - cells[q].maximumBin % nx;
      const double dy = cells[p].maximumBin / nx - cells[q].maximumBin / nx;
      return std::sqrt(dx * dx + dy * dy);
    };
    double shortest = std::numeric_limits<double>::infinity();
    for (const auto& e : a.edges)
    {
      if (double(cells[e.a].voxelCount) < o.noiseFraction * total ||
          double(cells[e.b].voxelCount) < o.noiseFraction * total)
      {
        shortest = std::min(shortest, distance(e.a, e.b));
      }
    }
    const auto& first = a.hierarchy.joins.front();
    EXPECT_DOUBLE_EQ(distance(first.kept, first.absorbed), shortest) << "seed " << seed;
  }
}

TEST(Hierarchy, NoiseTierOffIsThePapersOrder)
{
  WeightOptions o;
  o.noiseFraction = 0.0;
  o.noisePeakCount = 0;
  const auto a = randomAnalysis(4, o, 0.1);
  const auto b = randomAnalysis(4, WeightOptions{}, 0.1);
  ASSERT_EQ(a.hierarchy.joins.size(), b.hierarchy.joins.size());
  for (std::size_t i = 0; i < a.hierarchy.joins.size(); ++i)
  {
    EXPECT_EQ(a.hierarchy.joins[i].absorbed, b.hierarchy.joins[i].absorbed);
  }
}
