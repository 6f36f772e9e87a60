// SPDX-License-Identifier: BSD-3-Clause
// components and refine: connected pieces, a region's own histogram, and
// how regions made of voxels live in the exploration (undo, replay, errors).
#include "Analysis.h"
#include "CarryOver.h"
#include "Connectivity.h"
#include "Exploration.h"
#include "GradientBands.h"
#include "PieceCentres.h"
#include "PieceNeighbours.h"
#include "TransferImage.h"
#include "VoxelRegionStatistics.h"
#include "VoxelRegions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <thread>

using namespace gve;

namespace
{

/// Flood fill with 6 (faces) or 26 (also edges and corners) neighbours: the
/// definition the run labelling must match.
std::vector<int> floodComponents(
  const std::vector<std::uint8_t>& mask, const std::array<int, 3>& d, int connectivity = 6)
{
  std::vector<int> label(mask.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < mask.size(); ++s)
  {
    if (!mask[s] || label[s] >= 0)
    {
      continue;
    }
    std::vector<std::size_t> stack{ s };
    label[s] = next;
    while (!stack.empty())
    {
      const std::size_t v = stack.back();
      stack.pop_back();
      const int x = static_cast<int>(v % d[0]), y = static_cast<int>(v / d[0] % d[1]),
                z = static_cast<int>(v / (static_cast<std::size_t>(d[0]) * d[1]));
      std::vector<std::array<int, 3>> n;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int steps = std::abs(dx) + std::abs(dy) + std::abs(dz);
            if (steps == 1 || (steps > 1 && connectivity == 26))
            {
              n.push_back({ { x + dx, y + dy, z + dz } });
            }
          }
      for (const auto& p : n)
      {
        if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= d[0] || p[1] >= d[1] || p[2] >= d[2])
        {
          continue;
        }
        const std::size_t w =
          p[0] + static_cast<std::size_t>(d[0]) * (p[1] + static_cast<std::size_t>(d[1]) * p[2]);
        if (mask[w] && label[w] < 0)
        {
          label[w] = next;
          stack.push_back(w);
        }
      }
    }
    ++next;
  }
  return label;
}

TEST(Connectivity, MatchesFloodFillOnRandomMasks)
{
  std::mt19937 rng(3);
  for (int trial = 0; trial < 40; ++trial)
  {
    const int connectivity = trial < 20 ? 6 : 26;
    SCOPED_TRACE(std::to_string(connectivity) + "-neighbours");
    const std::array<int, 3> d{ { 5 + trial % 7, 4 + trial % 5, 3 + trial % 4 } };
    const std::size_t n = static_cast<std::size_t>(d[0]) * d[1] * d[2];
    std::vector<std::uint8_t> mask(n);
    // (26-neighbours join nearly everything above a fill of 0.3.)
    std::bernoulli_distribution fill(
      connectivity == 6 ? 0.3 + 0.02 * trial : 0.05 + 0.01 * (trial - 20));
    std::vector<std::uint32_t> voxels;
    for (std::size_t v = 0; v < n; ++v)
    {
      mask[v] = fill(rng);
      if (mask[v])
      {
        voxels.push_back(static_cast<std::uint32_t>(v));
      }
    }
    const auto runs = runsOfVoxels(voxels, d[0]);
    const Components c = connectedComponents(runs, d, connectivity);
    const auto flood = floodComponents(mask, d, connectivity);
    const int pieces = flood.empty() ? 0 : *std::max_element(flood.begin(), flood.end()) + 1;
    ASSERT_EQ(c.voxels.size(), static_cast<std::size_t>(pieces)) << "trial " << trial;
    // Same partition: a run's voxels share a flood label, and flood labels
    // map one to one onto components.
    std::vector<int> componentOfFlood(pieces, -1);
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      std::vector<std::uint32_t> vs;
      appendVoxelsOfRun(runs[i], d[0], vs);
      for (const auto v : vs)
      {
        int& m = componentOfFlood[flood[v]];
        if (m < 0)
        {
          m = static_cast<int>(c.componentOfRun[i]);
        }
        ASSERT_EQ(m, static_cast<int>(c.componentOfRun[i]));
      }
    }
    for (std::size_t k = 1; k < c.voxels.size(); ++k)
    {
      EXPECT_GE(c.voxels[k - 1], c.voxels[k]) << "largest first";
    }
    EXPECT_EQ(std::accumulate(c.voxels.begin(), c.voxels.end(), std::uint64_t(0)), voxels.size());
  }
}

TEST(Connectivity, DiagonalNeighboursAreApart)
{
  // Two voxels touching at an edge only: two pieces with 6-neighbours.
  const std::array<int, 3> d{ { 2, 2, 1 } };
  const auto c = connectedComponents(runsOfVoxels(std::vector<std::uint32_t>{ 0, 3 }, 2), d);
  EXPECT_EQ(c.voxels.size(), 2u);
  // With 26-neighbours, one piece; so are two voxels touching at a corner.
  EXPECT_EQ(
    connectedComponents(runsOfVoxels(std::vector<std::uint32_t>{ 0, 3 }, 2), d, 26).voxels.size(),
    1u);
  const std::array<int, 3> cube{ { 2, 2, 2 } };
  EXPECT_EQ(connectedComponents(runsOfVoxels(std::vector<std::uint32_t>{ 0, 7 }, 2), cube, 26)
              .voxels.size(),
    1u);
  for (const std::vector<std::uint32_t>& corner :
    { std::vector<std::uint32_t>{ 1, 6 }, std::vector<std::uint32_t>{ 3, 4 } })
  {
    EXPECT_EQ(connectedComponents(runsOfVoxels(corner, 2), cube, 26).voxels.size(), 1u);
    EXPECT_EQ(connectedComponents(runsOfVoxels(corner, 2), cube, 6).voxels.size(), 2u);
  }
  // Rows that wrap (x = nx-1, then x = 0 of the next row) are not one run.
  EXPECT_EQ(runsOfVoxels(std::vector<std::uint32_t>{ 1, 2 }, 2).size(), 2u);
}

/// A histogram with two peaks (cells 0 and 1) and a volume in which cell 0
/// is two blobs (a big one and a small one) and cell 1 is the background.
struct TwoBlobs
{
  std::array<int, 3> dims{ { 16, 12, 10 } };
  Analysis analysis;
  std::vector<std::int32_t> cells;
  VoxelAccess access;
  VoxelOperationCache cache;
  std::int32_t blobCell = -1, backgroundCell = -1;
  std::size_t bigBlob = 0, smallBlob = 0;
  Histogram2D histogram;

  TwoBlobs()
  {
    Histogram2D h;
    h.x = AxisBinning{ 16, 0.0, 1.0 };
    h.y = AxisBinning{ 8, 0.0, 1.0 };
    h.counts.assign(static_cast<std::size_t>(h.nx()) * static_cast<std::size_t>(h.ny()), 0);
    for (int j = 0; j < 8; ++j)
    {
      for (int i = 0; i < 16; ++i)
      {
        const double a = 900.0 * std::exp(-0.5 * ((i - 3) * (i - 3) + (j - 2) * (j - 2)) / 2.0);
        const double b = 400.0 * std::exp(-0.5 * ((i - 12) * (i - 12) + (j - 5) * (j - 5)) / 2.0);
        h.counts[j * 16 + i] = static_cast<std::uint64_t>(1 + a + b);
      }
    }
    analysis = analyzeHistogram(h, HeightOptions{ HeightScale::Linear, 0.0 }, WeightOptions{});
    histogram = h;
    // Cell ids follow decreasing maxima: the 900 peak is cell 0.
    backgroundCell = 0;
    blobCell = 1;
    const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    cells.assign(n, backgroundCell);
    for (int z = 0; z < dims[2]; ++z)
      for (int y = 0; y < dims[1]; ++y)
        for (int x = 0; x < dims[0]; ++x)
        {
          const std::size_t v = x + dims[0] * (y + static_cast<std::size_t>(dims[1]) * z);
          if (x >= 1 && x < 7 && y >= 1 && y < 7 && z >= 1 && z < 7)
          {
            cells[v] = blobCell;
            ++bigBlob;
          }
          else if (x >= 10 && x < 13 && y >= 2 && y < 5 && z >= 2 && z < 5)
          {
            cells[v] = blobCell;
            ++smallBlob;
          }
        }
    cells[0] = -1; // a voxel without a cell (e.g. NaN)
    access.dims = dims;
    access.cells32 = cells.data();
    access.cache = &cache;
    // Values: the blob's voxels in two clusters along x (a left and a right
    // half), so its own histogram has two peaks.
    access.sample = [this](const VoxelIndices& vs, VoxelSamples& x, VoxelSamples& y)
    {
      x.clear();
      y.clear();
      for (const auto v : vs)
      {
        const int vx = static_cast<int>(v % dims[0]);
        x.push_back(vx < 4 || vx >= 10 ? 100.0 + (v % 3) : 200.0 + (v % 3));
        y.push_back(static_cast<double>(v % 5));
      }
    };
    access.refine.binsX = 64;
    access.refine.binsY = 16;
    access.refine.heights = HeightOptions{ HeightScale::Linear, 0.0 };
  }
};

/// TwoBlobs' exploration with the big blob taken by components (its
/// first voxel region).
std::unique_ptr<Exploration> withTheBigBlobsPiece(const TwoBlobs& t)
{
  auto e = std::make_unique<Exploration>(t.analysis.hierarchy, 2);
  e->setVoxelAccess(&t.access);
  EXPECT_FALSE(e->apply(Operation{ Operation::Kind::Components, t.blobCell }));
  EXPECT_EQ(e->voxelRegions().size(), 1u);
  return e;
}

TEST(VoxelRegions, ComponentsMovesTheLargestPiece)
{
  TwoBlobs t;
  ASSERT_EQ(t.analysis.hierarchy.cellCount, 2);
  Exploration e(t.analysis.hierarchy, 2);
  e.setVoxelAccess(&t.access);
  const std::int32_t cells = e.cellCount();
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Components, t.blobCell }));
  ASSERT_EQ(e.voxelRegions().size(), 1u);
  const std::int32_t piece = cells;
  EXPECT_TRUE(e.isRegion(piece));
  EXPECT_TRUE(e.isVoxelRegion(piece));
  EXPECT_EQ(e.voxelRegion(piece).voxelCount(), t.bigBlob);
  EXPECT_EQ(e.voxelRegion(piece).parent, t.blobCell);
  ASSERT_EQ(e.voxelRegion(piece).cellVoxels.size(), 1u);
  EXPECT_EQ(e.voxelRegion(piece).cellVoxels[0].first, t.blobCell);
  EXPECT_EQ(e.regions(), (std::vector<std::int32_t>{ 0, 1, piece }));
  EXPECT_NE(e.color(piece), e.color(t.blobCell)) << "a colour of its own";
  // The histogram region keeps the small blob.
  EXPECT_EQ(e.takenFromCells()[t.blobCell], t.bigBlob);
  // It is not part of the hierarchy.
  EXPECT_FALSE(e.canSplit(piece));
  const auto error = e.apply(Operation{ Operation::Kind::Split, piece });
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("came from 'components 1'"), std::string::npos) << *error;
  // Appearance operations work on it.
  EXPECT_FALSE(e.apply(Operation{ Operation::Kind::Delete, piece }));
  EXPECT_FALSE(e.isVisible(piece));
}

TEST(GradientBands, ARegionsBandCoversItsVoxelsAndItsEdgeAndRestoreGivesTheGradientBack)
{
  TwoBlobs t;
  const auto made = withTheBigBlobsPiece(t);
  ASSERT_EQ(made->voxelRegions().size(), 1u);
  Exploration& e = *made;
  const auto& d = t.dims;
  const std::size_t n = static_cast<std::size_t>(d[0]) * d[1] * d[2];
  std::vector<std::uint16_t> original(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    original[v] = static_cast<std::uint16_t>(v % 997); // no band value
  }
  std::vector<std::uint16_t> q = original;
  GradientBands bands;
  EXPECT_FALSE(bands.apply(q.data(), n - 1, e, d)) << "a gradient of another size is not written";
  EXPECT_EQ(q, original);
  ASSERT_TRUE(bands.apply(q.data(), n, e, d));
  EXPECT_TRUE(bands.holds(bandKey(e)));
  std::size_t inBand = 0, inShell = 0;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const std::size_t v = x + d[0] * (y + static_cast<std::size_t>(d[1]) * z);
        // The big blob ([1, 7) on every axis) is the piece; its edge is
        // every 26-neighbour, [0, 8) less the blob.
        const bool piece = x >= 1 && x < 7 && y >= 1 && y < 7 && z >= 1 && z < 7;
        const bool edge = !piece && x < 8 && y < 8 && z < 8;
        const std::uint16_t expected = piece  ? bandValue(0)
                                       : edge ? bandShellValue(0)
                                              : original[v];
        ASSERT_EQ(q[v], expected) << "voxel " << x << " " << y << " " << z;
        inBand += piece;
        inShell += edge;
      }
  EXPECT_EQ(inBand, t.bigBlob);
  EXPECT_EQ(inShell, 8u * 8u * 8u - t.bigBlob);
  // The shell's true gradients, for the band's lower row: their sum and
  // number (what the ranks add up).
  double shellSum = 0.0;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
      {
        const bool piece = x >= 1 && x < 7 && y >= 1 && y < 7 && z >= 1 && z < 7;
        shellSum += piece ? 0.0 : original[x + d[0] * (y + static_cast<std::size_t>(d[1]) * z)];
      }
  const auto sums = bands.shellGradientSums(1);
  ASSERT_EQ(sums.size(), 2u);
  EXPECT_DOUBLE_EQ(sums[0], shellSum);
  EXPECT_DOUBLE_EQ(sums[1], static_cast<double>(inShell));
  EXPECT_TRUE(bands.restore(q.data()));
  EXPECT_EQ(bands.shellGradientSums(1), std::vector<double>(2, 0.0)) << "no band, no shell";
  EXPECT_EQ(q, original) << "the true gradients are back";
  EXPECT_FALSE(bands.restore(q.data())) << "nothing left to put back";
}

TEST(GradientBands, AHiddenPieceOfHiddenCellsHasNoBandUntilEitherIsShown)
{
  // The Cranium's hidden air cut in two by components, both pieces hidden:
  // their bands' edge, the skin beside the air, was drawn in the colours
  // of bone's boundary cells (ray samples from the top of the gradient
  // axis to the next voxel sweep every gradient's row). Hidden pieces of
  // hidden cells are drawn as the real transfer function draws them.
  TwoBlobs t;
  const auto made = withTheBigBlobsPiece(t);
  ASSERT_EQ(made->voxelRegions().size(), 1u);
  Exploration& e = *made;
  const std::int32_t piece = e.cellCount(), rest = e.regionOfCell()[t.blobCell];
  const auto& d = t.dims;
  const std::size_t n = static_cast<std::size_t>(d[0]) * d[1] * d[2];
  const std::size_t inPiece = 3 + d[0] * (3 + static_cast<std::size_t>(d[1]) * 3);
  const std::vector<std::uint16_t> original(n, 7);
  std::vector<std::uint16_t> q = original;
  GradientBands bands;
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Delete, piece }));
  EXPECT_TRUE(needsBand(e, 0)) << "hidden, in cells shown: the band hides it";
  bands.apply(q.data(), n, e, d);
  EXPECT_EQ(q[inPiece], bandValue(0));
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Delete, rest }));
  EXPECT_FALSE(needsBand(e, 0));
  EXPECT_FALSE(bands.holds(bandKey(e))) << "the bands it needs changed";
  bands.apply(q.data(), n, e, d);
  EXPECT_EQ(q, original) << "no band, no edge";
  EXPECT_TRUE(bands.holds(bandKey(e)));
  EXPECT_EQ(bands.shellGradientSums(1), std::vector<double>(2, 0.0));
  // Shown again, either one: banded again.
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Restore, piece }));
  EXPECT_TRUE(needsBand(e, 0));
  EXPECT_FALSE(bands.holds(bandKey(e)));
  bands.apply(q.data(), n, e, d);
  EXPECT_EQ(q[inPiece], bandValue(0));
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Delete, piece }));
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Restore, rest }));
  EXPECT_TRUE(needsBand(e, 0));
  EXPECT_TRUE(bands.restore(q.data()));
  EXPECT_EQ(q, original);
}

TEST(VoxelRegionStatistics, APieceAndWhatItLeftAreMeasuredFromTheLabelsOfAnyValueType)
{
  TwoBlobs t;
  Exploration e(t.analysis.hierarchy, 2);
  e.setVoxelAccess(&t.access);
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Components, t.blobCell }));
  const std::int32_t piece = e.cellCount();
  const auto& d = t.dims;
  const std::size_t n = static_cast<std::size_t>(d[0]) * d[1] * d[2];
  // The labels the filter outputs: each voxel's region, then the piece's.
  std::vector<std::int32_t> ids(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    ids[v] = t.cells[v] < 0 ? -1 : e.regionOfCell()[static_cast<std::size_t>(t.cells[v])];
  }
  writeVoxelRegions(MutableLabels{ nullptr, ids.data(), n }, nullptr, e, {});
  EXPECT_EQ(static_cast<std::size_t>(std::count(ids.begin(), ids.end(), piece)), t.bigBlob);
  // Values: x + 10, as bytes and as doubles; the statistics must agree.
  std::vector<std::uint8_t> bytes(n);
  std::vector<double> doubles(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    bytes[v] = static_cast<std::uint8_t>(v % d[0] + 10);
    doubles[v] = static_cast<double>(bytes[v]);
  }
  Histogram2D h;
  h.x = AxisBinning{ 32, 0.0, 32.0 };
  h.y = AxisBinning{ 1, 0.0, 1.0 };
  const std::array<int, 6> extent{ { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 } };
  const LabelView regionIds{ nullptr, ids.data(), n };
  const LabelView cellIds{ nullptr, t.cells.data(), n };
  std::vector<std::vector<RegionStatistics>> results;
  for (const ScalarView values : { ScalarView{ bytes.data(), ScalarKind::UInt8, n },
         ScalarView{ doubles.data(), ScalarKind::Float64, n } })
  {
    VoxelRegionStatistics statistics;
    statistics.update(e, regionIds, cellIds, values, extent, h, 0.0, {});
    EXPECT_TRUE(statistics.holds(e.membershipKey()));
    results.push_back(statistics.statistics(e, h, t.analysis, 0.0));
  }
  ASSERT_EQ(results[0].size(), e.regions().size());
  const std::vector<std::int32_t> regions = e.regions();
  const auto at = [&regions](std::int32_t region)
  { return std::find(regions.begin(), regions.end(), region) - regions.begin(); };
  const RegionStatistics& p = results[0][static_cast<std::size_t>(at(piece))];
  EXPECT_EQ(p.voxels, t.bigBlob);
  EXPECT_DOUBLE_EQ(p.min, 11.0); // x from 1 to 6
  EXPECT_DOUBLE_EQ(p.max, 16.0);
  EXPECT_DOUBLE_EQ(p.mean, 13.5);
  EXPECT_EQ(results[0][static_cast<std::size_t>(at(t.blobCell))].voxels, t.smallBlob)
    << "the histogram region keeps the small blob";
  for (std::size_t r = 0; r < results[0].size(); ++r)
  {
    EXPECT_EQ(results[0][r].voxels, results[1][r].voxels);
    EXPECT_DOUBLE_EQ(results[0][r].mean, results[1][r].mean);
  }
  // A label array of another size is not read.
  VoxelRegionStatistics short_;
  short_.update(e, LabelView{ nullptr, ids.data(), n - 1 }, cellIds,
    ScalarView{ doubles.data(), ScalarKind::Float64, n }, extent, h, 0.0, {});
  EXPECT_EQ(
    short_.statistics(e, h, t.analysis, 0.0)[static_cast<std::size_t>(at(piece))].voxels, 0u);
}

TEST(VoxelRegions, ComponentsRefusesWhatItCannotDo)
{
  TwoBlobs t;
  Exploration e(t.analysis.hierarchy, 2);
  // No voxels: refused, nothing changed.
  auto error = e.apply(Operation{ Operation::Kind::Components, t.blobCell });
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("needs the voxels"), std::string::npos) << *error;
  t.access.unavailable = "which are split over 2 MPI ranks";
  e.setVoxelAccess(&t.access);
  error = e.apply(Operation{ Operation::Kind::Components, t.blobCell });
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("2 MPI ranks"), std::string::npos) << *error;
  t.access.unavailable.clear();
  // The background is one piece.
  error = e.apply(Operation{ Operation::Kind::Components, t.backgroundCell });
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("one connected piece"), std::string::npos) << *error;
  // Two pieces: at most one can move.
  Operation two{ Operation::Kind::Components, t.blobCell };
  two.count = 2;
  error = e.apply(two);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("at most 1"), std::string::npos) << *error;
  EXPECT_TRUE(e.voxelRegions().empty());
  EXPECT_TRUE(e.history().empty());
  // Bad lines are refused by the parser with the reason.
  std::string reason;
  EXPECT_FALSE(parseOperation("components 1 0", reason));
  EXPECT_NE(reason.find("from 1 to 30"), std::string::npos) << reason;
  EXPECT_FALSE(parseOperation("refine 1 1", reason));
  EXPECT_NE(reason.find("from 2 to 30"), std::string::npos) << reason;
  EXPECT_FALSE(parseOperation("components 1 2 3", reason));
  EXPECT_FALSE(parseOperation("components", reason));
  const auto parsed = parseOperation("components 7", reason);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->toString(), "components 7 1");
  EXPECT_EQ(parseOperation("refine 7", reason)->toString(), "refine 7 2");
}

TEST(VoxelRegions, LinesAfterAnUnmadeVoxelRegionNeverActOnAnother)
{
  TwoBlobs t;
  Exploration e(t.analysis.hierarchy, 2);
  e.setVoxelAccess(&t.access);
  const std::int32_t first = e.cellCount();
  // Written when region 9 existed: its components would have made region
  // `first`, and "components <blob>" the next. Here line 1 does not apply.
  const auto errors =
    e.applyLines({ "components 9 1", "components " + std::to_string(t.blobCell) + " 1",
      "delete " + std::to_string(first), "opacity " + std::to_string(t.blobCell) + " 0.5" });
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].line, 1u);
  EXPECT_EQ(errors[1].line, 3u);
  EXPECT_NE(errors[1].reason.find("line 1"), std::string::npos) << errors[1].reason;
  // The piece line 2 made (numbered `first` now) is left alone; the
  // histogram region's line still applies.
  EXPECT_TRUE(e.isVisible(first));
  EXPECT_EQ(e.opacity(t.blobCell), 0.5);
}

TEST(VoxelRegions, OutOfMemoryIsARefusedOperation)
{
  TwoBlobs t;
  Exploration e(t.analysis.hierarchy, 2);
  VoxelAccess starved = t.access;
  starved.cache = nullptr;
  starved.sample = [](const VoxelIndices&, VoxelSamples&, VoxelSamples&)
  { throw std::bad_alloc(); };
  e.setVoxelAccess(&starved);
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Delete, t.backgroundCell }));
  Operation refine{ Operation::Kind::Refine, t.blobCell };
  refine.count = 2;
  const auto error = e.apply(refine);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("not enough memory for 'refine 1 2'"), std::string::npos) << *error;
  EXPECT_TRUE(e.voxelRegions().empty());
  EXPECT_EQ(e.history().size(), 1u) << "the exploration is as it was";
  EXPECT_FALSE(e.isVisible(t.backgroundCell));
}

TEST(VoxelRegions, UndoRedoAndReplayAreExact)
{
  TwoBlobs t;
  const std::vector<std::string> lines{ "components 1", "color 2 0.25 0.5 1", "refine 1",
    "opacity 3 0.5", "delete 0" };
  Exploration live(t.analysis.hierarchy, 2);
  live.setVoxelAccess(&t.access);
  ASSERT_TRUE(live.applyLines(lines).empty());
  ASSERT_EQ(live.voxelRegions().size(), 2u);
  // Replaying without the cache labels the voxels again: same regions.
  VoxelAccess fresh = t.access;
  fresh.cache = nullptr;
  Exploration replay(t.analysis.hierarchy, 2);
  replay.setVoxelAccess(&fresh);
  ASSERT_TRUE(replay.applyLines(lines).empty());
  ASSERT_EQ(replay.voxelRegions().size(), live.voxelRegions().size());
  for (std::size_t i = 0; i < live.voxelRegions().size(); ++i)
  {
    EXPECT_EQ(*replay.voxelRegions()[i].voxels, *live.voxelRegions()[i].voxels);
  }
  EXPECT_EQ(replay.regions(), live.regions());
  EXPECT_EQ(replay.color(2), live.color(2));
  EXPECT_EQ(replay.opacity(3), 0.5);
  EXPECT_EQ(replay.membershipKey(), "k 2\ncomponents 1 1\nrefine 1 2\n");
  // The cached replay reuses the voxel lists themselves.
  Exploration cached(t.analysis.hierarchy, 2);
  cached.setVoxelAccess(&t.access);
  cached.applyLines(lines);
  EXPECT_EQ(cached.voxelRegions()[0].voxels.get(), live.voxelRegions()[0].voxels.get());
  // Undo back past refine and components, then redo: same state.
  const auto regionsBefore = live.regions();
  ASSERT_TRUE(live.undo());
  ASSERT_TRUE(live.undo());
  ASSERT_TRUE(live.undo());
  EXPECT_EQ(live.voxelRegions().size(), 1u);
  ASSERT_TRUE(live.undo());
  ASSERT_TRUE(live.undo());
  EXPECT_TRUE(live.voxelRegions().empty());
  EXPECT_EQ(live.regions(), (std::vector<std::int32_t>{ 0, 1 }));
  while (live.redo())
  {
  }
  EXPECT_EQ(live.regions(), regionsBefore);
  EXPECT_EQ(*live.voxelRegions()[1].voxels, *replay.voxelRegions()[1].voxels);
}

TEST(VoxelRegions, RefineCutsTheRegionsOwnHistogram)
{
  TwoBlobs t;
  Exploration e(t.analysis.hierarchy, 2);
  e.setVoxelAccess(&t.access);
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Refine, t.blobCell, {}, 1.0, 2 }));
  ASSERT_EQ(e.voxelRegions().size(), 1u);
  const VoxelRegion& made = e.voxelRegions()[0];
  EXPECT_EQ(made.origin, Operation::Kind::Refine);
  // The two value clusters: x < 4 or >= 10 (100..102) vs 4..9 (200..202).
  std::size_t low = 0;
  for (const auto v : *made.voxels)
  {
    const int x = static_cast<int>(v % t.dims[0]);
    low += x < 4 || x >= 10;
  }
  EXPECT_TRUE(low == 0 || low == made.voxelCount()) << "one cluster, whole";
  EXPECT_EQ(e.takenFromCells()[t.blobCell], made.voxelCount());
  EXPECT_LE(2 * made.voxelCount(), t.bigBlob + t.smallBlob) << "the largest group stays the region";
  // Voxels that all share one value have a single peak: nothing to refine.
  t.access.sample = [](const VoxelIndices& vs, VoxelSamples& x, VoxelSamples& y)
  {
    x.assign(vs.size(), 5.0);
    y.assign(vs.size(), 1.0);
  };
  t.cache.clear();
  const auto error = e.apply(Operation{ Operation::Kind::Refine, t.blobCell, {}, 1.0, 2 });
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("single peak"), std::string::npos) << *error;
  EXPECT_EQ(e.voxelRegions().size(), 1u);
}

TEST(VoxelRegions, PiecesOfAVoxelRegionLeaveIt)
{
  TwoBlobs t;
  // Refine first (both blobs hold both clusters), then split a refined
  // region into its pieces: the parent keeps the rest, nothing overlaps.
  Exploration e(t.analysis.hierarchy, 2);
  e.setVoxelAccess(&t.access);
  ASSERT_FALSE(e.apply(Operation{ Operation::Kind::Refine, t.blobCell, {}, 1.0, 2 }));
  const std::int32_t refined = e.cellCount();
  const std::uint64_t before = e.voxelRegion(refined).voxelCount();
  const auto error = e.apply(Operation{ Operation::Kind::Components, refined });
  if (error)
  {
    EXPECT_NE(error->find("one connected piece"), std::string::npos) << *error;
    return;
  }
  const VoxelRegion& parent = e.voxelRegion(refined);
  const VoxelRegion& piece = e.voxelRegion(refined + 1);
  EXPECT_EQ(parent.voxelCount() + piece.voxelCount(), before);
  std::vector<std::uint32_t> both;
  std::set_intersection(parent.voxels->begin(), parent.voxels->end(), piece.voxels->begin(),
    piece.voxels->end(), std::back_inserter(both));
  EXPECT_TRUE(both.empty());
  EXPECT_EQ(piece.parent, refined);
}

} // namespace

TEST(VoxelRegions, RanksWithoutVoxelsFollowTheRankThatHoldsThem)
{
  // Under MPI with rank 0 holding every voxel: rank 0 computes, the agree
  // hook carries its outcome, and a rank without voxels adds as many empty
  // regions (or refuses with the same reason), so region ids match.
  TwoBlobs t;
  std::optional<std::string> sharedError;
  std::size_t sharedRegions = 0;
  int calls = 0;
  t.access.agree = [&](std::optional<std::string>& error, std::size_t& regions)
  {
    ++calls;
    sharedError = error;
    sharedRegions = regions;
  };
  Exploration holder(t.analysis.hierarchy, 2);
  holder.setVoxelAccess(&t.access);
  ASSERT_FALSE(holder.apply(Operation{ Operation::Kind::Components, t.blobCell }));
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(sharedError);
  EXPECT_EQ(sharedRegions, 1u);

  VoxelAccess none;
  none.dims = t.access.dims; // no cell ids here: this rank holds nothing
  none.holdsVoxels = false;
  none.agree = [&](std::optional<std::string>& error, std::size_t& regions)
  {
    EXPECT_FALSE(error) << "a rank without voxels computes nothing";
    error = sharedError;
    regions = sharedRegions;
  };
  Exploration follower(t.analysis.hierarchy, 2);
  follower.setVoxelAccess(&none);
  ASSERT_FALSE(follower.apply(Operation{ Operation::Kind::Components, t.blobCell }));
  ASSERT_EQ(follower.voxelRegions().size(), 1u);
  EXPECT_EQ(follower.regions(), holder.regions());
  EXPECT_EQ(follower.voxelRegion(follower.cellCount()).voxelCount(), 0u);
  EXPECT_EQ(follower.color(follower.cellCount()), holder.color(holder.cellCount()));

  // The holder's refusal is the follower's, and nothing changes on either.
  const auto refused = holder.apply(Operation{ Operation::Kind::Components, t.backgroundCell });
  ASSERT_TRUE(refused);
  ASSERT_TRUE(sharedError);
  const auto followed = follower.apply(Operation{ Operation::Kind::Components, t.backgroundCell });
  ASSERT_TRUE(followed);
  EXPECT_EQ(*followed, *refused);
  EXPECT_EQ(follower.voxelRegions().size(), 1u);
  EXPECT_EQ(follower.history().size(), holder.history().size());

  // Where a piece lies is the holder's on every rank (fromHolder shares
  // its sums); without the hook a follower could not know it.
  // (In call order, as a broadcast pairs them: describing the regions
  // shares the pieces' sums, then the cells'.)
  std::deque<std::vector<std::uint64_t>> holderSums;
  t.access.fromHolder = [&](std::vector<std::uint64_t>& sums) { holderSums.push_back(sums); };
  none.fromHolder = [&](std::vector<std::uint64_t>& sums)
  {
    ASSERT_FALSE(holderSums.empty()) << "the follower shares more than the holder";
    ASSERT_EQ(holderSums.front().size(), sums.size()) << "the ranks share different lengths";
    sums = holderSums.front();
    holderSums.pop_front();
  };
  none.dims = { { 0, 0, 0 } }; // as in the filter: a rank holding nothing has no grid
  const std::vector<std::int32_t> piece{ holder.cellCount() };
  const auto held = voxelRegionCentres(holder, piece);
  const auto theirs = voxelRegionCentres(follower, piece);
  ASSERT_TRUE(held && theirs);
  EXPECT_EQ((*held)[0].voxels, holder.voxelRegion(holder.cellCount()).voxelCount());
  EXPECT_GT((*held)[0].voxels, 0u);
  EXPECT_EQ((*theirs)[0].voxels, (*held)[0].voxels);
  EXPECT_EQ((*theirs)[0].at, (*held)[0].at);
  // So are what touches and wraps it (a carry seeks an object's outer
  // layer so): the follower lists no voxels.
  const VoxelIndices& heldVoxels = *holder.voxelRegion(holder.cellCount()).voxels;
  static const VoxelIndices noVoxels;
  const VoxelIndices& theirVoxels = follower.voxelRegion(follower.cellCount()).voxels
                                      ? *follower.voxelRegion(follower.cellCount()).voxels
                                      : noVoxels;
  const auto heldAround = voxelsAround(holder, heldVoxels);
  const auto theirAround = voxelsAround(follower, theirVoxels);
  ASSERT_TRUE(heldAround && theirAround);
  EXPECT_GT(std::accumulate(heldAround->begin(), heldAround->end(), std::uint64_t(0)), 0u);
  EXPECT_EQ(*theirAround, *heldAround);
  // (The candidate: every voxel of the holder's grid outside the piece.)
  VoxelIndices rest;
  for (std::uint32_t v = 0; v < static_cast<std::uint32_t>(t.access.voxelCount()); ++v)
  {
    if (!std::binary_search(heldVoxels.begin(), heldVoxels.end(), v))
    {
      rest.push_back(v);
    }
  }
  const auto heldTouching = touchingVoxels(holder, heldVoxels, { &rest });
  const auto theirTouching = touchingVoxels(follower, theirVoxels, { &noVoxels });
  ASSERT_TRUE(heldTouching && theirTouching);
  EXPECT_GT((*heldTouching)[0], 0u);
  EXPECT_EQ(*theirTouching, *heldTouching);
  // And so is the piece's size in the region map each rank describes (the
  // follower's own lists are empty): a carry decides from both which
  // components to run, and a rank that ran another would wait forever.
  const auto sizeAndPlace = [&](const Exploration& e)
  {
    const RegionMap map = describeRegions(t.histogram, t.analysis.segmentation, e);
    const auto piece = std::find_if(map.regions.begin(), map.regions.end(),
      [&](const RegionSignature& r) { return r.id == e.cellCount(); });
    EXPECT_NE(piece, map.regions.end());
    return piece == map.regions.end() ? std::make_pair(0.0, std::array<double, 3>{})
                                      : std::make_pair(piece->share, piece->centre);
  };
  const auto mine = sizeAndPlace(holder);
  EXPECT_GT(mine.first, 0.0);
  EXPECT_EQ(sizeAndPlace(follower), mine);
  EXPECT_TRUE(holderSums.empty());
  // So are where each histogram region lies and how far it spreads (a
  // carry may seek one by place) and its footprint, the size it is then
  // sought by.
  const RegionMap heldMap = describeRegions(t.histogram, t.analysis.segmentation, holder);
  const RegionMap theirMap = describeRegions(t.histogram, t.analysis.segmentation, follower);
  ASSERT_EQ(theirMap.regions.size(), heldMap.regions.size());
  int placed = 0;
  for (std::size_t i = 0; i < heldMap.regions.size(); ++i)
  {
    const RegionSignature& a = heldMap.regions[i];
    const RegionSignature& b = theirMap.regions[i];
    EXPECT_EQ(b.hasCentre, a.hasCentre) << "region " << a.id;
    EXPECT_EQ(b.centre, a.centre) << "region " << a.id;
    EXPECT_EQ(b.spread, a.spread) << "region " << a.id;
    EXPECT_EQ(b.footprint, a.footprint) << "region " << a.id;
    placed += a.origin == Operation::Kind::None && a.hasCentre;
  }
  EXPECT_GT(placed, 0);
  EXPECT_TRUE(holderSums.empty());
}

namespace
{

/// Ranks of one process, one thread each: the collectives VoxelPieces
/// needs, as MPI would give them (every rank deposits, all read the result).
class ThreadRanks
{
public:
  explicit ThreadRanks(int n)
    : Count(n)
    , Words(n)
    , Sums(n)
    , Minima(n)
  {
  }

  void install(VoxelPieces& p, int rank)
  {
    p.sum = [this, rank](std::vector<std::uint64_t>& v) { exchange(Sums, rank, v, Combine::Sum); };
    p.minimum = [this, rank](std::vector<double>& v) { exchange(Minima, rank, v, Combine::Min); };
    p.gather = [this, rank](std::vector<std::uint32_t>& v)
    { exchange(Words, rank, v, Combine::Concatenate); };
  }

private:
  enum class Combine
  {
    Sum,
    Min,
    Concatenate
  };

  template<typename T>
  void exchange(std::vector<std::vector<T>>& slots, int rank, std::vector<T>& v, Combine how)
  {
    slots[static_cast<std::size_t>(rank)] = v;
    barrier();
    std::vector<T> out;
    for (const auto& s : slots)
    {
      if (how == Combine::Concatenate || out.empty())
      {
        out.insert(out.end(), s.begin(), s.end());
        continue;
      }
      EXPECT_EQ(s.size(), out.size()) << "every rank reduces as many values";
      for (std::size_t i = 0; i < out.size() && i < s.size(); ++i)
      {
        out[i] = how == Combine::Sum ? out[i] + s[i] : std::min(out[i], s[i]);
      }
    }
    barrier(); // nobody writes a slot before every rank has read them all
    v = out;
  }

  void barrier()
  {
    std::unique_lock<std::mutex> lock(Mutex);
    const int generation = Generation;
    if (++Arrived == Count)
    {
      Arrived = 0;
      ++Generation;
      Wake.notify_all();
      return;
    }
    // A rank that skipped a collective would leave the others here: fail
    // instead of hanging the test.
    ASSERT_TRUE(
      Wake.wait_for(lock, std::chrono::seconds(20), [&] { return Generation != generation; }))
      << "a rank did not reach a collective";
  }

  int Count;
  std::vector<std::vector<std::uint32_t>> Words;
  std::vector<std::vector<std::uint64_t>> Sums;
  std::vector<std::vector<double>> Minima;
  std::mutex Mutex;
  std::condition_variable Wake;
  int Arrived = 0;
  int Generation = 0;
};

/// One rank's piece of TwoBlobs: the voxels [lo, hi) it counts and the
/// grid it holds (one more plane where the volume continues, as the filter's
/// grown pieces), its cell ids and a sampler over whole-grid indices.
struct RankPiece
{
  std::array<int, 3> lo{}, hi{}, heldLo{}, dims{};
  std::vector<std::int32_t> cells;
  VoxelAccess access;
  VoxelOperationCache cache;

  RankPiece(const TwoBlobs& t, std::array<int, 3> l, std::array<int, 3> h)
    : lo(l)
    , hi(h)
  {
    bool empty = false;
    for (int a = 0; a < 3; ++a)
    {
      empty = empty || lo[a] >= hi[a];
    }
    for (int a = 0; a < 3; ++a)
    {
      heldLo[a] = empty ? 0 : std::max(0, lo[a] - 1);
      dims[a] = empty ? 0 : std::min(t.dims[a], hi[a] + 1) - heldLo[a];
    }
    for (int z = 0; z < dims[2]; ++z)
      for (int y = 0; y < dims[1]; ++y)
        for (int x = 0; x < dims[0]; ++x)
        {
          cells.push_back(
            t.cells[whole(t, static_cast<std::uint32_t>(x + dims[0] * (y + dims[1] * z)))]);
        }
    access.dims = dims;
    access.cells32 = cells.empty() ? nullptr : cells.data();
    access.cache = &cache;
    access.refine = t.access.refine;
    const auto sampleWhole = t.access.sample;
    access.sample = [this, &t, sampleWhole](
                      const VoxelIndices& vs, VoxelSamples& x, VoxelSamples& y)
    {
      VoxelIndices w;
      for (const auto v : vs)
      {
        w.push_back(whole(t, v));
      }
      sampleWhole(w, x, y);
    };
    VoxelPieces p;
    p.wholeDims = t.dims;
    p.offset = heldLo;
    for (int a = 0; a < 3; ++a)
    {
      p.counted[2 * a] = empty ? 0 : lo[a] - heldLo[a];
      p.counted[2 * a + 1] = empty ? 0 : hi[a] - heldLo[a];
    }
    access.pieces = p;
  }

  std::uint32_t whole(const TwoBlobs& t, std::uint32_t v) const
  {
    const int x = static_cast<int>(v % dims[0]), y = static_cast<int>(v / dims[0] % dims[1]),
              z = static_cast<int>(v / (static_cast<std::uint32_t>(dims[0]) * dims[1]));
    return static_cast<std::uint32_t>(
      x + heldLo[0] + t.dims[0] * (y + heldLo[1] + t.dims[1] * (z + heldLo[2])));
  }
};

} // namespace

TEST(VoxelRegions, PiecesOverRanksGiveTheOneProcessRegions)
{
  // components and refine on a volume split over ranks (a parallel reader
  // under MPI): every rank lists exactly the one-process regions' voxels it
  // holds, counted voxels add up to them once each, the cells' counts and
  // every refusal are the same, and no rank waits for a collective another
  // skipped. Splits along x (through a blob), z, x and y, and with a rank
  // that holds nothing.
  const std::vector<std::string> lines{ "components 1", "refine 1", "components 0", "refine 0",
    "components 1 4", "components 3", "refine 2", "delete 2" };
  TwoBlobs serial;
  Exploration one(serial.analysis.hierarchy, 2);
  one.setVoxelAccess(&serial.access);
  const auto serialErrors = one.applyLines(lines);
  ASSERT_GE(one.voxelRegions().size(), 3u) << "the lines make regions";
  ASSERT_FALSE(serialErrors.empty()) << "and some are refused";
  // Where the pieces lie (what carry-over matches them by) is the same on
  // every rank as in one process.
  const std::vector<std::int32_t> voxelIds = voxelRegionIds(one);
  const auto serialCentres = voxelRegionCentres(one, voxelIds);
  ASSERT_TRUE(serialCentres);
  // And where each cell's voxels lie (the histogram regions' places).
  const auto serialPlaces = cellPlaces(one);
  ASSERT_TRUE(serialPlaces);
  // What touches and wraps a region (an object's outer layer, carry-over).
  static const VoxelIndices noVoxels;
  const auto listsOf = [](const Exploration& e)
  {
    std::vector<const VoxelIndices*> lists;
    for (const VoxelRegion& v : e.voxelRegions())
    {
      lists.push_back(v.voxels ? v.voxels.get() : &noVoxels);
    }
    return lists;
  };
  const auto firstOf = [](const Exploration& e) -> const VoxelIndices&
  { return e.voxelRegions()[0].voxels ? *e.voxelRegions()[0].voxels : noVoxels; };
  const auto serialTouching = touchingVoxels(one, firstOf(one), listsOf(one));
  const auto serialAround = voxelsAround(one, firstOf(one));
  ASSERT_TRUE(serialTouching && serialAround);
  EXPECT_GT(std::accumulate(serialAround->begin(), serialAround->end(), std::uint64_t(0)), 0u)
    << "something lies beside the first region";
  // Another voxel region's voxels beside the first: counted alike by both.
  for (std::size_t i = 1; i < one.voxelRegions().size(); ++i)
  {
    EXPECT_EQ((*serialTouching)[i], (*serialAround)[static_cast<std::size_t>(one.cellCount()) + i])
      << "region " << i;
  }
  using Box = std::pair<std::array<int, 3>, std::array<int, 3>>;
  const std::vector<std::vector<Box>> splits{
    { { { 0, 0, 0 }, { 8, 12, 10 } }, { { 8, 0, 0 }, { 16, 12, 10 } } },
    { { { 0, 0, 0 }, { 16, 12, 3 } }, { { 0, 0, 3 }, { 16, 12, 6 } },
      { { 0, 0, 6 }, { 16, 12, 10 } } },
    { { { 0, 0, 0 }, { 11, 5, 10 } }, { { 11, 0, 0 }, { 16, 5, 10 } },
      { { 0, 5, 0 }, { 11, 12, 10 } }, { { 11, 5, 0 }, { 16, 12, 10 } } },
    { { { 0, 0, 0 }, { 16, 12, 4 } }, { { 0, 0, 0 }, { 0, 0, 0 } },
      { { 0, 0, 4 }, { 16, 12, 10 } } },
  };
  for (std::size_t s = 0; s < splits.size(); ++s)
  {
    const int n = static_cast<int>(splits[s].size());
    ThreadRanks ranks(n);
    std::vector<std::unique_ptr<RankPiece>> pieces;
    std::vector<std::unique_ptr<Exploration>> explorations;
    for (int r = 0; r < n; ++r)
    {
      pieces.push_back(
        std::make_unique<RankPiece>(serial, splits[s][r].first, splits[s][r].second));
      ranks.install(*pieces.back()->access.pieces, r);
      explorations.push_back(std::make_unique<Exploration>(serial.analysis.hierarchy, 2));
      explorations.back()->setVoxelAccess(&pieces.back()->access);
    }
    std::vector<std::vector<OperationError>> errors(n);
    std::vector<std::optional<std::vector<PieceCentre>>> centres(n);
    std::vector<std::optional<CellPlaces>> places(n);
    std::vector<std::optional<std::vector<std::uint64_t>>> touching(n), around(n);
    std::vector<std::thread> threads;
    for (int r = 0; r < n; ++r)
    {
      threads.emplace_back(
        [&, r]
        {
          errors[r] = explorations[r]->applyLines(lines);
          centres[r] = voxelRegionCentres(*explorations[r], voxelIds);
          places[r] = cellPlaces(*explorations[r]);
          touching[r] =
            touchingVoxels(*explorations[r], firstOf(*explorations[r]), listsOf(*explorations[r]));
          around[r] = voxelsAround(*explorations[r], firstOf(*explorations[r]));
        });
    }
    for (auto& th : threads)
    {
      th.join();
    }
    for (int r = 0; r < n; ++r)
    {
      SCOPED_TRACE("split " + std::to_string(s) + ", rank " + std::to_string(r));
      const Exploration& e = *explorations[r];
      const RankPiece& p = *pieces[r];
      ASSERT_EQ(errors[r].size(), serialErrors.size());
      for (std::size_t i = 0; i < errors[r].size(); ++i)
      {
        EXPECT_EQ(errors[r][i].describe(), serialErrors[i].describe());
      }
      ASSERT_EQ(e.regions(), one.regions());
      ASSERT_EQ(e.voxelRegions().size(), one.voxelRegions().size());
      ASSERT_TRUE(centres[r]);
      ASSERT_TRUE(places[r]);
      EXPECT_EQ(places[r]->sums, serialPlaces->sums);
      EXPECT_EQ(places[r]->whole, serialPlaces->whole);
      EXPECT_EQ(touching[r], serialTouching);
      EXPECT_EQ(around[r], serialAround);
      for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
      {
        EXPECT_EQ((*centres[r])[i].voxels, (*serialCentres)[i].voxels) << "region " << i;
        EXPECT_EQ((*centres[r])[i].at, (*serialCentres)[i].at) << "region " << i;
        EXPECT_EQ((*centres[r])[i].spread, (*serialCentres)[i].spread) << "region " << i;
        EXPECT_EQ(e.voxelRegions()[i].cellVoxels, one.voxelRegions()[i].cellVoxels)
          << "region " << i;
        EXPECT_EQ(e.color(e.cellCount() + static_cast<int>(i)),
          one.color(one.cellCount() + static_cast<int>(i)));
        // The one-process region's voxels that this rank holds, exactly.
        VoxelIndices expected;
        for (const auto v : *one.voxelRegions()[i].voxels)
        {
          const int x = static_cast<int>(v % 16) - p.heldLo[0],
                    y = static_cast<int>(v / 16 % 12) - p.heldLo[1],
                    z = static_cast<int>(v / (16 * 12)) - p.heldLo[2];
          if (x >= 0 && y >= 0 && z >= 0 && x < p.dims[0] && y < p.dims[1] && z < p.dims[2])
          {
            expected.push_back(static_cast<std::uint32_t>(x + p.dims[0] * (y + p.dims[1] * z)));
          }
        }
        EXPECT_EQ(*e.voxelRegions()[i].voxels, expected) << "region " << i;
      }
    }
  }
}
