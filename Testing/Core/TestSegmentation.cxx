// SPDX-License-Identifier: BSD-3-Clause
#include "CellGraph.h"
#include "Segmentation.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <map>
#include <new>
#include <set>
#include <stdexcept>

using namespace gve;
using namespace gve::testing;

namespace
{

int countType(const Segmentation& s, PointType t)
{
  return static_cast<int>(std::count(s.pointType.begin(), s.pointType.end(), t));
}

void expectPartition(const Segmentation& s, const std::vector<std::uint64_t>& counts)
{
  std::vector<std::int64_t> area(s.cells.size(), 0);
  for (std::size_t b = 0; b < counts.size(); ++b)
  {
    if (counts[b] == 0)
    {
      EXPECT_EQ(s.cellOfBin[b], -1);
      continue;
    }
    ASSERT_GE(s.cellOfBin[b], 0);
    ASSERT_LT(s.cellOfBin[b], static_cast<int>(s.cells.size()));
    ++area[s.cellOfBin[b]];
  }
  for (std::size_t c = 0; c < s.cells.size(); ++c)
  {
    EXPECT_EQ(area[c], s.cells[c].area);
    EXPECT_EQ(s.cellOfBin[s.cells[c].maximumBin], static_cast<int>(c));
    EXPECT_EQ(s.pointType[s.cells[c].maximumBin], PointType::Maximum);
    if (c > 0)
    {
      EXPECT_TRUE(isAbove(s.heights, s.cells[c - 1].maximumBin, s.cells[c].maximumBin));
    }
  }
}

} // namespace

TEST(Mesh, SixNeighboursFollowTheDocumentedDiagonal)
{
  HistogramMesh m;
  m.nx = 5;
  m.ny = 5;
  const std::int32_t centre = 2 * 5 + 2;
  std::set<std::int32_t> n;
  for (int k = 0; k < 6; ++k)
  {
    n.insert(m.neighbour(centre, k));
  }
  const std::set<std::int32_t> expected = { 13, 17, 16, 11, 7, 8 };
  EXPECT_EQ(n, expected); // (+1,0) (0,+1) (-1,+1) (-1,0) (0,-1) (+1,-1)
  EXPECT_EQ(m.neighbour(0, 3), -1);
  EXPECT_EQ(m.neighbour(4, 0), -1);
}

TEST(Segmentation, SingleBumpIsOneCellWithOneMaximum)
{
  const int nx = 21, ny = 17;
  const auto h = sumOfGaussians(nx, ny, { { 10, 8, 5.0, 3.0 } });
  const auto counts = allFilled(nx, ny);
  const auto s = segmentHistogram(counts, h, nx, ny);
  EXPECT_EQ(s.cells.size(), 1u);
  EXPECT_EQ(countType(s, PointType::Maximum), 1);
  EXPECT_EQ(countType(s, PointType::Saddle), 0);
  EXPECT_EQ(s.cells[0].maximumBin, 8 * nx + 10);
  expectPartition(s, counts);
}

TEST(Segmentation, SumOfGaussiansHasOneCellPerBumpAndOrderedIds)
{
  const int nx = 64, ny = 64;
  const std::vector<Bump> bumps = { { 12, 12, 3.0, 4.0 }, { 50, 14, 5.0, 4.0 },
    { 14, 50, 2.0, 4.0 }, { 48, 48, 4.0, 4.0 } };
  const auto h = sumOfGaussians(nx, ny, bumps);
  const auto counts = allFilled(nx, ny);
  const auto s = segmentHistogram(counts, h, nx, ny);
  ASSERT_EQ(s.cells.size(), 4u);
  // Decreasing maximum: bump heights 5, 4, 3, 2.
  EXPECT_EQ(s.cells[0].maximumBin, 14 * nx + 50);
  EXPECT_EQ(s.cells[1].maximumBin, 48 * nx + 48);
  EXPECT_EQ(s.cells[2].maximumBin, 12 * nx + 12);
  EXPECT_EQ(s.cells[3].maximumBin, 50 * nx + 14);
  expectPartition(s, counts);
  // Four bumps on a square: their cells meet pairwise along the sides,
  // through saddles; opposite corners may meet only at the centre.
  const auto edges = buildCellGraph(s);
  EXPECT_GE(edges.size(), 4u);
  for (const auto& e : edges)
  {
    EXPECT_LT(e.a, e.b);
    EXPECT_GE(e.saddleBin, 0);
  }
}

TEST(Segmentation, TwoBumpsShareTheLowestSaddle)
{
  const int nx = 40, ny = 9;
  const auto h = sumOfGaussians(nx, ny, { { 10, 4, 5.0, 4.0 }, { 30, 4, 4.0, 4.0 } });
  const auto counts = allFilled(nx, ny);
  const auto s = segmentHistogram(counts, h, nx, ny);
  ASSERT_EQ(s.cells.size(), 2u);
  const auto edges = buildCellGraph(s);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].origin, EdgeOrigin::Saddle);
  // Every saddle linking the two cells is at least as high as the chosen one.
  for (std::size_t b = 0; b < h.size(); ++b)
  {
    if (s.pointType[b] == PointType::Saddle)
    {
      EXPECT_FALSE(isAbove(h, edges[0].saddleBin, static_cast<std::int32_t>(b)));
    }
  }
}

TEST(Segmentation, HandMadeCriticalPoints)
{
  // 3x3, centre low with four higher corners-ish pattern:
  // row 2: 9 1 8
  // row 1: 2 0 3
  // row 0: 7 4 6
  const int nx = 3, ny = 3;
  const std::vector<double> h = { 7, 4, 6, 2, 0, 3, 9, 1, 8 };
  const auto counts = allFilled(nx, ny);
  const auto s = segmentHistogram(counts, h, nx, ny);
  // The centre has no lower neighbour: a minimum.
  EXPECT_EQ(s.pointType[4], PointType::Minimum);
  // Maxima: 9 (bin 6), 8 (bin 8), 7 (bin 0); bin 2 (6) has neighbour 8 above
  // via (0,+1)... bin 2 at (2,0): neighbours (1,0)=4, (2,1)=3, (1,1)=0 -> all lower.
  EXPECT_EQ(s.pointType[6], PointType::Maximum);
  EXPECT_EQ(s.pointType[8], PointType::Maximum);
  EXPECT_EQ(s.pointType[0], PointType::Maximum);
  EXPECT_EQ(s.pointType[2], PointType::Maximum);
  EXPECT_EQ(s.cells.size(), 4u);
  expectPartition(s, counts);
}

TEST(Segmentation, MonkeySaddleSplitsIntoTwoFoldSaddles)
{
  // Centre (1,1) of a 3x3 grid with link, in cyclic order
  // (+1,0) (0,+1) (-1,+1) (-1,0) (0,-1) (+1,-1): high, low, high, low, high, low.
  const int nx = 3, ny = 3;
  std::vector<double> h(9, 0.0);
  h[4] = 5.0;
  h[5] = 9.0; // (+1,0)
  h[7] = 1.0; // (0,+1)
  h[6] = 8.0; // (-1,+1)
  h[3] = 2.0; // (-1,0)
  h[1] = 7.0; // (0,-1)
  h[2] = 3.0; // (+1,-1)
  h[0] = 0.5;
  h[8] = 0.7;
  const auto counts = allFilled(nx, ny);
  const auto s = segmentHistogram(counts, h, nx, ny);
  EXPECT_EQ(s.upperPieces[4], 3);
  EXPECT_EQ(s.pointType[4], PointType::Saddle);
  ASSERT_EQ(s.cells.size(), 3u);
  // The 3-fold saddle becomes two 2-fold saddles from its own cell (that of
  // its highest neighbour, 9) to the other two.
  const auto edges = buildCellGraph(s);
  int throughCentre = 0;
  for (const auto& e : edges)
  {
    if (e.saddleBin == 4)
    {
      ++throughCentre;
      EXPECT_EQ(e.a, 0); // cell of the maximum 9
    }
  }
  EXPECT_EQ(throughCentre, 2);
}

TEST(Segmentation, EmptyBinsAreBackgroundAndSeparateComponents)
{
  const int nx = 9, ny = 3;
  std::vector<std::uint64_t> counts(nx * ny, 1);
  for (int j = 0; j < ny; ++j)
  {
    counts[j * nx + 4] = 0; // an empty column
  }
  std::vector<double> h(nx * ny);
  for (int b = 0; b < nx * ny; ++b)
  {
    const int i = b % nx, j = b / nx;
    const int peakColumn = i < 4 ? 1 : 7;
    h[b] = counts[b] ? 10.0 - std::abs(i - peakColumn) + 0.01 * j : 0.0;
  }
  const auto s = segmentHistogram(counts, h, nx, ny);
  EXPECT_EQ(s.cells.size(), 2u);
  expectPartition(s, counts);
  // The two islands are joined across the gap, through an empty bin at height 0.
  const auto edges = buildCellGraph(s);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].origin, EdgeOrigin::Background);
  EXPECT_EQ(counts[edges[0].saddleBin], 0u);
  EXPECT_EQ(edges[0].saddleBin % nx, 4);
}

TEST(Segmentation, PlateausHaveOneMaximumByIndexOrder)
{
  const int nx = 5, ny = 4;
  const std::vector<double> h(nx * ny, 3.0);
  const auto counts = allFilled(nx, ny);
  const auto s = segmentHistogram(counts, h, nx, ny);
  ASSERT_EQ(s.cells.size(), 1u);
  EXPECT_EQ(s.cells[0].maximumBin, nx * ny - 1);
}

TEST(CellGraph, RandomHistogramsGiveOneEdgePerAdjacentPair)
{
  std::mt19937 rng(7);
  int boundaryEdges = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const int nx = 8 + trial % 13, ny = 5 + trial % 7;
    std::vector<std::uint64_t> counts;
    std::vector<double> h;
    randomHistogram(nx, ny, trial % 3 == 0 ? 0.3 : 0.0, rng, counts, h);
    const auto s = segmentHistogram(counts, h, nx, ny);
    expectPartition(s, counts);
    const auto edges = buildCellGraph(s);
    // Reference: adjacency and highest boundary point by brute force.
    std::map<std::pair<int, int>, std::int32_t> highestBoundary;
    for (std::int32_t b = 0; b < nx * ny; ++b)
    {
      for (int n = 0; n < 6; ++n)
      {
        const std::int32_t q = s.mesh.neighbour(b, n);
        if (q < 0 || s.cellOfBin[b] < 0 || s.cellOfBin[q] < 0 || s.cellOfBin[b] == s.cellOfBin[q])
        {
          continue;
        }
        const auto key = std::minmax(s.cellOfBin[b], s.cellOfBin[q]);
        const std::int32_t low = isAbove(h, q, b) ? b : q;
        auto it = highestBoundary.find(key);
        if (it == highestBoundary.end() || isAbove(h, low, it->second))
        {
          highestBoundary[key] = low;
        }
      }
    }
    std::size_t realEdges = 0;
    std::vector<int> component(s.cells.size());
    for (std::size_t c = 0; c < component.size(); ++c)
    {
      component[c] = static_cast<int>(c);
    }
    std::function<int(int)> find = [&](int c)
    { return component[c] == c ? c : component[c] = find(component[c]); };
    for (const auto& e : edges)
    {
      component[find(e.a)] = find(e.b);
      if (e.origin == EdgeOrigin::Background)
      {
        // Only for cells that share no mesh edge, through an empty bin.
        EXPECT_EQ(highestBoundary.count({ e.a, e.b }), 0u);
        EXPECT_EQ(counts[e.saddleBin], 0u);
        continue;
      }
      ++realEdges;
      const auto it = highestBoundary.find({ e.a, e.b });
      ASSERT_NE(it, highestBoundary.end());
      if (e.origin == EdgeOrigin::Boundary)
      {
        ++boundaryEdges;
        EXPECT_EQ(e.saddleBin, it->second);
      }
      else
      {
        EXPECT_EQ(s.pointType[e.saddleBin], PointType::Saddle);
      }
      // The representative point lies below both maxima.
      EXPECT_TRUE(isAbove(h, s.cells[e.a].maximumBin, e.saddleBin));
      EXPECT_TRUE(isAbove(h, s.cells[e.b].maximumBin, e.saddleBin));
    }
    EXPECT_EQ(realEdges, highestBoundary.size());
    // Islands are bridged: the cell graph is connected.
    for (std::size_t c = 0; c < component.size(); ++c)
    {
      EXPECT_EQ(find(static_cast<int>(c)), find(0));
    }
  }
  // The fallback is exercised by these inputs, not just present in the code.
  EXPECT_GT(boundaryEdges, 0);
}

#include "Parallel.h"

TEST(Parallel, WorkerLimitCapsTheThreadsAndTheWorkIsTheSame)
{
  const unsigned system = gve::systemWorkerCount();
  EXPECT_GE(system, 1u);
  EXPECT_EQ(gve::workerCount(), system);
  gve::setWorkerLimit(1);
  EXPECT_EQ(gve::workerCount(), 1u);
  std::vector<int> seen;
  gve::parallelFor(
    0, 100,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      EXPECT_EQ(w, 0u);
      for (std::size_t i = b; i < e; ++i)
      {
        seen.push_back(static_cast<int>(i));
      }
    },
    gve::workerCount());
  EXPECT_EQ(seen.size(), 100u);
  gve::setWorkerLimit(0);
  EXPECT_EQ(gve::workerCount(), system);
}

TEST(Parallel, AnExceptionInAWorkerReachesTheCallerAfterEveryChunkEnded)
{
  // Out of memory in a worker thread used to escape it: std::terminate,
  // and ParaView aborted (the address-space sweep of pv.MemoryLimits).
  std::vector<int> done(4, 0);
  EXPECT_THROW(gve::parallelFor(
                 0, 4,
                 [&](std::size_t b, std::size_t, unsigned w)
                 {
                   if (w == 2)
                   {
                     throw std::bad_alloc();
                   }
                   done[b] = 1;
                 },
                 4),
    std::bad_alloc);
  EXPECT_EQ(done, (std::vector<int>{ 1, 1, 0, 1 }));
  // The calling thread's own chunk too.
  EXPECT_THROW(gve::parallelFor(
                 0, 4,
                 [](std::size_t, std::size_t, unsigned w)
                 {
                   if (w == 0)
                   {
                     throw std::runtime_error("first chunk");
                   }
                 },
                 4),
    std::runtime_error);
}
