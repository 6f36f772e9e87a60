// SPDX-License-Identifier: BSD-3-Clause
#include "Analysis.h"
#include "Exploration.h"
#include "Labeling.h"
#include "Operation.h"
#include "Palette.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace gve;
using namespace gve::testing;

namespace
{

Analysis sampleAnalysis(int seed = 5)
{
  std::mt19937 rng(seed);
  Histogram2D h;
  h.x.bins = 24;
  h.y.bins = 16;
  std::vector<double> heights;
  randomHistogram(24, 16, 0.1, rng, h.counts, heights);
  return analyzeHistogram(h, HeightOptions{ HeightScale::Linear, 0.0 }, WeightOptions{});
}

struct Snapshot
{
  std::vector<std::int32_t> regionOfCell;
  std::vector<std::int32_t> regions;
  std::vector<bool> visible;
  std::vector<Color> colors;
  std::vector<double> opacity;
  bool operator==(const Snapshot& o) const
  {
    return regionOfCell == o.regionOfCell && regions == o.regions && visible == o.visible &&
           colors == o.colors && opacity == o.opacity;
  }
};

Snapshot snapshot(const Exploration& e)
{
  Snapshot s;
  s.regionOfCell = e.regionOfCell();
  s.regions = e.regions();
  for (const auto r : s.regions)
  {
    s.visible.push_back(e.isVisible(r));
    s.colors.push_back(e.color(r));
    s.opacity.push_back(e.opacity(r));
  }
  return s;
}

Operation op(Operation::Kind kind, std::int32_t region)
{
  Operation o;
  o.kind = kind;
  o.region = region;
  return o;
}

/// A random operation that may or may not be valid in the current state.
Operation randomOperation(const Exploration& e, std::mt19937& rng)
{
  const auto regions = e.regions();
  std::uniform_int_distribution<int> kindDist(0, 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Operation o;
  o.region = regions[std::uniform_int_distribution<std::size_t>(0, regions.size() - 1)(rng)];
  switch (kindDist(rng))
  {
    case 0:
    case 1:
      o.kind = Operation::Kind::Split;
      break;
    case 2:
      o.kind = Operation::Kind::Join;
      break;
    case 3:
      o.kind = e.isVisible(o.region) ? Operation::Kind::Delete : Operation::Kind::Restore;
      break;
    case 4:
      o.kind = Operation::Kind::SetColor;
      o.color = { unit(rng), unit(rng), unit(rng) };
      break;
    default:
      o.kind = Operation::Kind::SetOpacity;
      o.opacity = unit(rng);
  }
  return o;
}

} // namespace

TEST(Operation, ParsesTheGrammarAndRoundTrips)
{
  std::string error;
  for (const std::string line : { "split 3", "join 3", "delete 5", "restore 5", "color 5 1 0.2 0",
         "opacity 5 0.3", "components 5 3", "components 5 3 26", "refine 5 2" })
  {
    const auto o = parseOperation(line, error);
    ASSERT_TRUE(o) << line << ": " << error;
    EXPECT_EQ(o->toString(), line);
  }
  // A components line's connectivity: 6 unless it says 26 (and "6" is
  // written as the default it is).
  const auto faces = parseOperation("components 5 3 6", error);
  ASSERT_TRUE(faces) << error;
  EXPECT_EQ(faces->connectivity, 6);
  EXPECT_EQ(faces->toString(), "components 5 3");
  EXPECT_EQ(parseOperation("components 5", error)->connectivity, 6);
  EXPECT_EQ(parseOperation("components 5 1 26", error)->connectivity, 26);
  const auto blank = parseOperation("   # just a comment", error);
  ASSERT_TRUE(blank);
  EXPECT_EQ(blank->kind, Operation::Kind::None);
}

TEST(Operation, RejectsMalformedLinesWithAReason)
{
  for (const std::string line : { "explode 3", "split", "split x", "split -1", "split 3 4",
         "color 5 1 0.2", "color 5 1 2 0", "opacity 5 nan", "opacity 5 -0.1", "opacity 5 0.5x",
         "components 5 2 18", "components 5 2 26 1", "components 5 2 x", "refine 5 2 26" })
  {
    std::string error;
    EXPECT_FALSE(parseOperation(line, error)) << line;
    EXPECT_FALSE(error.empty()) << line;
  }
}

TEST(Exploration, StartsWithKRegionsThatPartitionTheCells)
{
  const auto a = sampleAnalysis();
  ASSERT_GT(a.hierarchy.cellCount, 10);
  Exploration e(a.hierarchy, 6);
  EXPECT_EQ(e.regionCount(), std::max(6, a.hierarchy.componentCount()));
  for (std::size_t c = 0; c < e.regionOfCell().size(); ++c)
  {
    EXPECT_TRUE(e.isRegion(e.regionOfCell()[c]));
    EXPECT_LE(e.regionOfCell()[c], static_cast<int>(c)); // id = highest maximum
  }
  // The first six palette colours, one per initial region.
  std::set<Color> colors;
  for (const auto r : e.regions())
  {
    colors.insert(e.color(r));
  }
  EXPECT_EQ(colors.size(), static_cast<std::size_t>(e.regionCount()));
}

TEST(Exploration, KLargerThanCellsGivesAllCells)
{
  const auto a = sampleAnalysis();
  Exploration e(a.hierarchy, a.hierarchy.cellCount + 5);
  EXPECT_EQ(e.regionCount(), a.hierarchy.cellCount);
}

TEST(Exploration, SplitUndoesTheLatestJoinIntoTheRegion)
{
  const auto a = sampleAnalysis();
  Exploration e(a.hierarchy, 6);
  const auto cut = a.hierarchy.joinsForRegions(6);
  // The last join of the cut kept some region r and absorbed some cell c.
  const Join& last = a.hierarchy.joins[cut - 1];
  ASSERT_FALSE(e.apply(op(Operation::Kind::Split, last.kept)));
  EXPECT_EQ(e.regionCount(), 7);
  EXPECT_TRUE(e.isRegion(last.absorbed));
  ASSERT_FALSE(e.apply(op(Operation::Kind::Join, last.kept)));
  EXPECT_EQ(e.regionCount(), 6);
  EXPECT_FALSE(e.isRegion(last.absorbed));
}

TEST(Exploration, WhatASplitGivesIsShownInAColourNoRegionShows)
{
  const auto a = sampleAnalysis();
  // The start hides the background cell by cell, as the Materials start
  // does: a split of it used to give a hidden child (nothing changed on
  // screen). Now the child shows, the background stays hidden.
  Exploration first(a.hierarchy, 9);
  const std::int32_t background = first.regions()[0];
  StartAppearance start;
  start.deleted.assign(first.regionOfCell().size(), 0);
  for (std::size_t c = 0; c < start.deleted.size(); ++c)
  {
    start.deleted[c] = first.regionOfCell()[c] == background ? 1 : 0;
  }
  ASSERT_TRUE(first.canSplit(background));
  Exploration e(a.hierarchy, 9, start);
  ASSERT_FALSE(e.isVisible(background));
  const auto before = e.regions();
  ASSERT_FALSE(e.apply(op(Operation::Kind::Split, background)));
  std::int32_t child = -1;
  for (const auto r : e.regions())
  {
    if (std::find(before.begin(), before.end(), r) == before.end())
    {
      child = r;
    }
  }
  ASSERT_GE(child, 0);
  EXPECT_TRUE(e.isVisible(child)) << "the split-off part of a hidden region is shown";
  EXPECT_FALSE(e.isVisible(background)) << "the region split stays hidden";

  // Ten regions now show all ten palette colours. Join the child back (its
  // colour leaves the screen) and split another region: the new child must
  // take that free colour, not the next one round the palette (in use).
  ASSERT_FALSE(e.apply(op(Operation::Kind::Join, background)));
  std::int32_t other = -1;
  for (const auto r : e.regions())
  {
    if (r != background && e.canSplit(r))
    {
      other = r;
    }
  }
  ASSERT_GE(other, 0);
  std::set<Color> shown;
  for (const auto r : e.regions())
  {
    shown.insert(e.color(r));
  }
  ASSERT_LT(shown.size(), paletteSize());
  const auto old = e.regions();
  ASSERT_FALSE(e.apply(op(Operation::Kind::Split, other)));
  for (const auto r : e.regions())
  {
    if (std::find(old.begin(), old.end(), r) == old.end())
    {
      EXPECT_TRUE(e.isVisible(r));
      EXPECT_EQ(shown.count(e.color(r)), 0u) << "region " << r << " took a colour in use";
    }
  }
}

TEST(Exploration, InvalidLinesAreReportedByLineAndChangeNothing)
{
  const auto a = sampleAnalysis();
  Exploration e(a.hierarchy, 6);
  const auto before = snapshot(e);
  const auto regions = e.regions();
  // A region that is not current: a cell absorbed in the cut.
  const std::int32_t absorbed = a.hierarchy.joins[0].absorbed;
  const auto errors =
    e.applyLines({ "split 99999", "frobnicate", "delete " + std::to_string(absorbed),
      "join " + std::to_string(regions[0]), "restore " + std::to_string(regions[0]),
      "delete " + std::to_string(regions[1]), "delete " + std::to_string(regions[1]) });
  ASSERT_EQ(errors.size(), 6u);
  EXPECT_EQ(errors[0].line, 1u);
  EXPECT_NE(errors[0].describe().find("line 1 ('split 99999')"), std::string::npos);
  EXPECT_NE(errors[0].reason.find("not a current region"), std::string::npos);
  EXPECT_EQ(errors[1].line, 2u);
  EXPECT_EQ(errors[2].line, 3u);
  EXPECT_EQ(errors[3].line, 4u);
  EXPECT_NE(errors[3].reason.find("no split"), std::string::npos);
  EXPECT_EQ(errors[4].line, 5u);
  EXPECT_EQ(errors[5].line, 7u);
  // Only line 6 applied.
  EXPECT_FALSE(e.isVisible(regions[1]));
  ASSERT_TRUE(e.undo());
  EXPECT_EQ(snapshot(e), before);
}

TEST(Exploration, SplittingASingleCellIsAnError)
{
  const auto a = sampleAnalysis();
  Exploration e(a.hierarchy, a.hierarchy.cellCount);
  const auto error = e.apply(op(Operation::Kind::Split, 0));
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("nothing to split"), std::string::npos);
}

TEST(Exploration, RandomSequencesKeepTheInvariants)
{
  const auto a = sampleAnalysis(9);
  std::mt19937 rng(1234);
  for (int run = 0; run < 25; ++run)
  {
    Exploration live(a.hierarchy, 6);
    std::vector<std::string> lines;
    for (int step = 0; step < 40; ++step)
    {
      const Operation o = randomOperation(live, rng);
      const auto before = snapshot(live);
      const auto error = live.apply(o);
      if (error)
      {
        EXPECT_EQ(snapshot(live), before) << "a rejected operation changed the state";
        continue;
      }
      lines.push_back(o.toString());
      // Partition: every cell in exactly one current region.
      for (const auto r : live.regionOfCell())
      {
        ASSERT_TRUE(live.isRegion(r));
      }
      if (o.kind == Operation::Kind::Split)
      {
        // split then join is the identity
        Exploration probe = live;
        const auto afterSplit = snapshot(probe);
        ASSERT_FALSE(probe.apply(op(Operation::Kind::Join, o.region)));
        EXPECT_EQ(snapshot(probe).regionOfCell, before.regionOfCell);
        ASSERT_FALSE(probe.apply(op(Operation::Kind::Split, o.region)));
        EXPECT_EQ(snapshot(probe), afterSplit);
      }
      // undo then redo is the identity
      const auto now = snapshot(live);
      ASSERT_TRUE(live.undo());
      EXPECT_EQ(snapshot(live), before);
      ASSERT_TRUE(live.redo());
      EXPECT_EQ(snapshot(live), now);
    }
    // Replaying the text gives the live state.
    Exploration replay(a.hierarchy, 6);
    EXPECT_TRUE(replay.applyLines(lines).empty());
    EXPECT_EQ(snapshot(replay), snapshot(live));
  }
}

TEST(Labeling, VoxelsFollowCellsToRegionsAndCountsAreConserved)
{
  const std::vector<std::int32_t> cellOfVoxel = { 0, 1, 2, -1, 2, 1, 0, 0 };
  const std::vector<std::int32_t> regionOfCell = { 0, 0, 2 };
  std::vector<std::int32_t> region(cellOfVoxel.size());
  relabel(cellOfVoxel.data(), cellOfVoxel.size(), regionOfCell, region.data());
  EXPECT_EQ(region, (std::vector<std::int32_t>{ 0, 0, 2, -1, 2, 0, 0, 0 }));
  const auto counts = countLabels(region.data(), region.size(), 3);
  EXPECT_EQ(counts, (std::vector<std::uint64_t>{ 5, 0, 2 }));
}

TEST(Operation, ControlCharactersAreRejectedSoStateFilesStayLoadable)
{
  std::string error;
  EXPECT_FALSE(parseOperation("delete 3 # note\f", error).has_value());
  EXPECT_NE(error.find("U+000C"), std::string::npos) << error;
  EXPECT_FALSE(parseOperation(std::string("split 1\x01", 8), error).has_value());
  EXPECT_TRUE(parseOperation("split\t1", error).has_value()) << "tab is white space";
}

TEST(Operation, NumbersAreReadWithoutTheLocale)
{
  std::string error;
  const auto op = parseOperation("opacity 2 +0.25", error);
  ASSERT_TRUE(op.has_value()) << error;
  EXPECT_DOUBLE_EQ(op->opacity, 0.25);
  EXPECT_FALSE(parseOperation("opacity 2 0,25", error).has_value());
  EXPECT_FALSE(parseOperation("opacity 2 nan", error).has_value());
  EXPECT_FALSE(parseOperation("color 2 1 0 1e400", error).has_value());
}

TEST(Labeling, RelabelCompactEqualsRelabelThenCompactForEveryLength)
{
  // Odd and even lengths, from one voxel to enough for every worker: the
  // two parallel steps must never write a slot still to be read.
  const std::vector<std::int32_t> table = { 4, -1, 32767, 0, 9, 2 };
  for (const std::size_t n : { 1u, 2u, 3u, 7u, 8u, 1001u, 100000u, 100001u })
  {
    std::vector<std::int32_t> labels(n);
    std::uint32_t seed = 7;
    for (auto& l : labels)
    {
      seed = seed * 1664525u + 1013904223u;
      l = static_cast<std::int32_t>((seed >> 16) % 7) - 1; // -1 .. 5
    }
    std::vector<std::int32_t> expected(n);
    relabel(labels.data(), n, table, expected.data());
    // One to many workers (more than this machine's cores: the shares of
    // the second half move past each other in step 2).
    for (const unsigned workers : { 1u, 2u, 3u, 5u, 16u })
    {
      std::vector<std::int32_t> work = labels;
      relabelCompact(work.data(), n, table, workers);
      const auto* compact = reinterpret_cast<const std::int16_t*>(work.data());
      std::size_t differing = 0;
      for (std::size_t v = 0; v < n; ++v)
      {
        differing += compact[v] != expected[v];
      }
      EXPECT_EQ(differing, 0u) << n << " labels, " << workers << " workers";
    }
  }
}

TEST(Labeling, CompactLabelsKeepEveryValueInHalfTheBytes)
{
  std::vector<std::int32_t> labels = { -1, 0, 5, 32767, -1, 12, 7 };
  const std::vector<std::int32_t> expected = labels;
  std::vector<std::int32_t> identity(MaximumCompactLabel + 1);
  for (std::size_t l = 0; l < identity.size(); ++l)
  {
    identity[l] = static_cast<std::int32_t>(l);
  }
  relabelCompact(labels.data(), labels.size(), identity);
  const auto* compact = reinterpret_cast<const std::int16_t*>(labels.data());
  for (std::size_t v = 0; v < expected.size(); ++v)
  {
    EXPECT_EQ(compact[v], expected[v]);
  }
  // 16-bit relabelling gives what the 32-bit one gives.
  const std::vector<std::int32_t> table = { 3, 3, 3, 3, 3, 1, 3, 0, 3, 3, 3, 3, 2 };
  std::vector<std::int32_t> small = { -1, 0, 5, 12, 7 };
  std::vector<std::int32_t> out32(small.size());
  relabel(small.data(), small.size(), table, out32.data());
  std::vector<std::int16_t> in16(small.begin(), small.end()), out16(small.size());
  relabel(in16.data(), in16.size(), table, out16.data());
  for (std::size_t v = 0; v < small.size(); ++v)
  {
    EXPECT_EQ(out16[v], out32[v]);
  }
}

// A hostile script or a damaged state file can put anything in Operations:
// random tokens and random bytes, with a fixed seed, must each give either a
// clean application or a per-line reason, and a bad line must change nothing.
TEST(Operation, FuzzedLinesNeverCrashAndBadOnesChangeNothing)
{
  const Analysis a = sampleAnalysis(9);
  std::mt19937 rng(20261213);
  const char* verbs[] = { "split", "join", "delete", "restore", "color", "opacity", "SPLIT", "",
    "#", "splitt" };
  const char* numbers[] = { "0", "1", "2", "3", "5", "-1", "0.5", "1e400", "nan", "+0.25", "0,5",
    "99999999999", "0x1", " ", "\t", "inf", "1.0000001", "007" };
  Exploration e(a.hierarchy, 4);
  int applied = 0, refused = 0;
  for (int i = 0; i < 30000; ++i)
  {
    std::string line;
    if (rng() % 4 == 0)
    {
      const int n = static_cast<int>(rng() % 40);
      for (int c = 0; c < n; ++c)
      {
        line.push_back(static_cast<char>(rng() % 256));
      }
    }
    else
    {
      line = verbs[rng() % 10];
      const int args = static_cast<int>(rng() % 6);
      for (int k = 0; k < args; ++k)
      {
        line += std::string(" ") + numbers[rng() % 18];
      }
    }
    const Snapshot before = snapshot(e);
    const auto errors = e.applyLines({ line });
    if (errors.empty())
    {
      ++applied;
    }
    else
    {
      ++refused;
      ASSERT_EQ(errors.size(), 1u);
      EXPECT_EQ(errors[0].line, 1u);
      EXPECT_FALSE(errors[0].reason.empty());
      EXPECT_TRUE(snapshot(e) == before) << "a refused line changed the state: " << line;
    }
    // The partition invariant holds whatever was applied.
    for (std::size_t c = 0; c < e.regionOfCell().size(); ++c)
    {
      ASSERT_TRUE(e.isRegion(e.regionOfCell()[c]));
    }
  }
  EXPECT_GT(applied, 1000);
  EXPECT_GT(refused, 1000);
}

TEST(Operation, ANonBreakingSpaceIsNamedNotEchoedAsASpace)
{
  // Pasted from a document, "delete\u00a01" read as "delete 1" in every
  // message that quoted it.
  std::string error;
  EXPECT_FALSE(parseOperation("delete\xc2\xa0"
                              "1",
    error)
                 .has_value());
  EXPECT_NE(error.find("U+00A0 (a non-breaking space) after 'delete'"), std::string::npos) << error;
  EXPECT_FALSE(parseOperation("opacity 2 \xe2\x88\x92"
                              "1",
    error)
                 .has_value());
  EXPECT_NE(error.find("U+2212 (a minus sign"), std::string::npos) << error;
  EXPECT_FALSE(parseOperation("split \xff", error).has_value());
  EXPECT_NE(error.find("U+FFFD"), std::string::npos) << error;
  EXPECT_TRUE(parseOperation("split 1 # note: \xc3\xa9t\xc3\xa9", error).has_value())
    << "a comment may hold any text: " << error;
}
