// SPDX-License-Identifier: BSD-3-Clause
// Carrying an exploration to another time step or another scan (issue 28).
#include "CarryOver.h"
#include "EvaluationSupport.h"
#include "Following.h"
#include "Phantom.h"
#include "ValueAlignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace gve;
using namespace gve::testing;

namespace
{

const Configuration& byDefault()
{
  static const Configuration c = standardConfigurations().front();
  return c;
}

constexpr int K = 6;
/// The dense core and the side object: the structures the time-series
/// exploration keeps (the side object needs components: its twin is the
/// same material).
const std::vector<int> Kept = { 3, 5 };

/// The regions of e that took the appearance of one of the saved regions.
std::vector<std::int32_t> regionsOf(
  const CarryOverResult& r, const std::vector<std::int32_t>& saved)
{
  std::vector<std::int32_t> out;
  for (const auto& [from, to] : r.matches)
  {
    if (std::find(saved.begin(), saved.end(), from) != saved.end())
    {
      out.push_back(to);
    }
  }
  return out;
}

struct Made
{
  std::unique_ptr<AnalysedPhantom> analysed;
  std::unique_ptr<Exploration> exploration;
  std::vector<std::vector<std::int32_t>> isolating; ///< per structure, its regions
};

Made explore(const Phantom& p, const std::vector<int>& structures)
{
  Made m;
  m.analysed = analysePhantom(p, byDefault());
  m.exploration = std::make_unique<Exploration>(m.analysed->analysis.hierarchy, K);
  m.exploration->setVoxelAccess(&m.analysed->access);
  m.isolating = isolateStructures(*m.exploration, *m.analysed, structures);
  return m;
}

/// The region map of what m made (as the filter publishes it).
RegionMap mapOf(const Made& m)
{
  return describeRegions(m.analysed->histogram, m.analysed->analysis.segmentation, *m.exploration);
}

/// gve-evaluate --carry-over's noisiest small source, every structure
/// isolated: 64^3, noise 10.
Made exploreTheNoisySource(Phantom& source)
{
  source = makePhantom(64, 10.0, 7);
  return explore(source, { 1, 2, 3, 4, 5, 6, 7 });
}

struct Carried
{
  std::unique_ptr<AnalysedPhantom> analysed;
  std::unique_ptr<Exploration> exploration;
  CarryOverResult result;
};

Carried carry(const RegionMap& map, const Phantom& p)
{
  Carried c;
  c.analysed = analysePhantom(p, byDefault());
  c.exploration = std::make_unique<Exploration>(c.analysed->analysis.hierarchy, map.k);
  c.exploration->setVoxelAccess(&c.analysed->access);
  c.result =
    carryOver(map, c.analysed->histogram, c.analysed->analysis.segmentation, *c.exploration);
  return c;
}

/// Carries what m made to `target` and expects each structure (an index
/// into m.isolating: structure i + 1) there at F1 >= 0.9.
void expectCarried(const Made& m, const Phantom& target, const std::vector<std::size_t>& which)
{
  Carried c = carry(mapOf(m), target);
  const auto regionOfVoxel = regionsOfVoxels(*c.exploration, c.analysed->access);
  for (const std::size_t i : which)
  {
    const int structure = static_cast<int>(i + 1);
    EXPECT_GE(regionsF1(regionOfVoxel, regionsOf(c.result, m.isolating[i]), target, structure), 0.9)
      << Phantom::structureName(structure);
  }
}

/// The test's greedy user's exploration of all seven structures of
/// source (which must outlive the call: the analysis points into it),
/// carried to target: expectCarried.
void expectCarriedFromAll(
  const Phantom& source, const Phantom& target, const std::vector<std::size_t>& which)
{
  const Made m = explore(source, { 1, 2, 3, 4, 5, 6, 7 });
  expectCarried(m, target, which);
}

} // namespace

TEST(CarryOver, TheMapReadsBackAsItWasWritten)
{
  const Phantom p = makePhantom(48, 4.0, 7);
  Made m = explore(p, Kept);
  const RegionMap map = mapOf(m);
  ASSERT_FALSE(map.regions.empty());
  const std::string text = formatRegionMap(map);
  std::string error;
  const auto back = parseRegionMap(text, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(formatRegionMap(*back), text);
  EXPECT_EQ(back->labelOfBin, map.labelOfBin);
  ASSERT_EQ(back->regions.size(), map.regions.size());
  // The voxel region the components made records where it came from.
  const auto voxel = std::find_if(back->regions.begin(), back->regions.end(),
    [](const RegionSignature& r) { return r.origin == Operation::Kind::Components; });
  ASSERT_NE(voxel, back->regions.end());
  EXPECT_EQ(voxel->rank, 0);
  EXPECT_GE(voxel->parent, 0);
  // And where it lies: the side object's piece at its centre, (-0.36,
  // -0.36, 0.3) from the phantom's middle in shares of its side.
  const auto side = std::find_if(back->regions.begin(), back->regions.end(),
    [&](const RegionSignature& r)
    {
      return r.origin == Operation::Kind::Components &&
             std::find(m.isolating[1].begin(), m.isolating[1].end(), r.id) != m.isolating[1].end();
    });
  ASSERT_NE(side, back->regions.end());
  ASSERT_TRUE(side->hasCentre);
  EXPECT_NEAR(side->centre[0], 0.14, 0.02);
  EXPECT_NEAR(side->centre[1], 0.14, 0.02);
  EXPECT_NEAR(side->centre[2], 0.80, 0.02);
}

TEST(CarryOver, ABadMapIsRefusedWithItsReason)
{
  const Phantom p = makePhantom(40, 4.0, 7);
  Made m = explore(p, { 3 });
  const std::string good = formatRegionMap(
    describeRegions(m.analysed->histogram, m.analysed->analysis.segmentation, *m.exploration));
  const auto replaced = [&](const std::string& from, const std::string& to)
  {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  std::vector<std::pair<std::string, std::string>> cases = {
    { "", "not a region map" },
    { replaced("graph-volume-explorer-regions 1", "graph-volume-explorer-regions 2"),
      "not a region map" },
    { replaced("k 6", "k 0"), "k must be" },
    { replaced("\nx ", "\nx 0 "), "an axis needs bins" },
    { replaced("\nrow 0 ", "\nrow 0 99999 1 "), "names no region" },
    { replaced("\nregion ", "\nregion 3 2 "), "visibility 0 or 1" },
    { replaced("\nrow 1 ", "\nrow 0 "), "given twice" },
    { replaced("\nmarginal ", "\nmarginal 1 "), "needs one finite count" },
    { replaced("\ngradient-marginal ", "\ngradient-marginal -1 "), "needs one finite count" },
    { good.substr(0, good.rfind("\nrow ") + 1), "incomplete" },
    { replaced("\nregion ", "\nbogus 1\nregion "), "unknown entry" },
  };
  {
    // A bin held by a region components made (from a map with one).
    const Phantom withPieces = makePhantom(48, 4.0, 7);
    Made pieces = explore(withPieces, Kept);
    RegionMap map = describeRegions(
      pieces.analysed->histogram, pieces.analysed->analysis.segmentation, *pieces.exploration);
    const auto voxel = std::find_if(map.regions.begin(), map.regions.end(),
      [](const RegionSignature& r) { return r.origin == Operation::Kind::Components; });
    ASSERT_NE(voxel, map.regions.end());
    map.labelOfBin.front() = static_cast<std::int32_t>(voxel - map.regions.begin());
    cases.push_back({ formatRegionMap(map), "only histogram regions hold bins" });
    // A piece's place outside the grid, or words after it.
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           { " at ", " at 1.5 " }, { " at ", " at -0.1 " }, { " at ", " near " },
           { " spread ", " spread 2 " }, { " spread ", " " }, { " spread ", " spread 0.1 0.2 " } })
    {
      std::string t = formatRegionMap(map);
      const auto at = t.find(from);
      ASSERT_NE(at, std::string::npos);
      cases.push_back({ t.replace(at, from.size(), to), "three shares of the grid" });
    }
    // More regions than a map may hold.
    map = describeRegions(
      pieces.analysed->histogram, pieces.analysed->analysis.segmentation, *pieces.exploration);
    map.regions.resize(4097, map.regions.front());
    for (std::size_t i = 0; i < map.regions.size(); ++i)
    {
      map.regions[i].id = static_cast<std::int32_t>(i);
      map.regions[i].origin = Operation::Kind::None;
    }
    cases.push_back({ formatRegionMap(map), "more than 4096 regions" });
  }
  for (const auto& [text, reason] : cases)
  {
    std::string error;
    const auto map = parseRegionMap(text, error);
    EXPECT_FALSE(map) << reason;
    EXPECT_NE(error.find(reason), std::string::npos) << "expected '" << reason << "' in: " << error;
  }
  // Non-finite numbers are refused.
  std::string error;
  std::string nan = good;
  const auto at = nan.find("\nregion ");
  const auto end = nan.find(' ', nan.find(' ', nan.find(' ', at + 1) + 1) + 1);
  nan.replace(end + 1, nan.find(' ', end + 1) - end - 1, "nan");
  EXPECT_FALSE(parseRegionMap(nan, error));
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;
}

TEST(CarryOver, OnItsOwnVolumeItGivesBackTheSameRegions)
{
  const Phantom p = makePhantom(48, 6.0, 11);
  Made m = explore(p, Kept);
  const RegionMap map = mapOf(m);
  Carried c = carry(map, p);
  EXPECT_TRUE(c.result.unmatched.empty()) << c.result.unmatched.front();
  const auto before = regionsOfVoxels(*m.exploration, m.analysed->access);
  const auto after = regionsOfVoxels(*c.exploration, c.analysed->access);
  // Every voxel looks as it did: same visibility and colour.
  std::size_t differ = 0;
  for (std::size_t v = 0; v < before.size(); ++v)
  {
    if (before[v] < 0 || after[v] < 0)
    {
      EXPECT_EQ(before[v] < 0, after[v] < 0);
      continue;
    }
    const bool seen = m.exploration->isVisible(before[v]);
    differ += seen != c.exploration->isVisible(after[v]) ||
              (seen && m.exploration->color(before[v]) != c.exploration->color(after[v]));
  }
  EXPECT_EQ(differ, 0u);
}

TEST(CarryOver, AnExplorationFollowsATimeSeries)
{
  // Made at step 0 (the dense core and the side object kept, the rest
  // deleted); carried with no user action to every other step, where the
  // core has moved, grown and darkened and the side object grown and
  // brightened.
  // The full change: the side object rises by 15 grey levels, past its
  // peak's width (at noise 4), into where no saved region of its own lay:
  // followed by the drift of its peak (alignPeaks).
  constexpr int Steps = 11, Change = 11, N = 96;
  const Phantom first = makePhantom(N, 4.0, 3, phantomStep(0, Change));
  Made m = explore(first, Kept);
  const auto firstRegions = regionsOfVoxels(*m.exploration, m.analysed->access);
  for (std::size_t i = 0; i < Kept.size(); ++i)
  {
    ASSERT_GE(regionsF1(firstRegions, m.isolating[i], first, Kept[i]), 0.9)
      << Phantom::structureName(Kept[i]);
  }
  const RegionMap map = mapOf(m);
  for (int t = 1; t < Steps; ++t)
  {
    const Phantom step = makePhantom(N, 4.0, 3 + t, phantomStep(t, Change));
    Carried c = carry(map, step);
    const auto regionOfVoxel = regionsOfVoxels(*c.exploration, c.analysed->access);
    for (std::size_t i = 0; i < Kept.size(); ++i)
    {
      const auto mine = regionsOf(c.result, m.isolating[i]);
      const double f1 = regionsF1(regionOfVoxel, mine, step, Kept[i]);
      EXPECT_GE(f1, 0.9) << "step " << t << ", " << Phantom::structureName(Kept[i]);
      for (const std::int32_t r : mine)
      {
        EXPECT_TRUE(c.exploration->isVisible(r));
      }
    }
    // Nothing else is visible.
    for (const std::int32_t r : c.exploration->regions())
    {
      const bool kept = std::any_of(m.isolating.begin(), m.isolating.end(),
        [&](const std::vector<std::int32_t>& s)
        {
          auto mine = regionsOf(c.result, s);
          return std::find(mine.begin(), mine.end(), r) != mine.end();
        });
      if (!kept && c.exploration->isVisible(r))
      {
        // A region with no counterpart keeps its start look: allowed only
        // when it is one of those named.
        EXPECT_NE(std::find(c.result.unclaimed.begin(), c.result.unclaimed.end(), r),
          c.result.unclaimed.end())
          << "step " << t << ": region " << r << " visible";
      }
    }
  }
}

TEST(CarryOver, ARegionWithNoCounterpartIsNamedNotRetargeted)
{
  // Saved on a phantom with its dense core kept; carried to a volume of
  // noisy air only: the core's regions are reported by name and no region
  // here takes their look. (Known limit, issue 28 notes: a small region
  // whose part of value x gradient overlaps other materials' boundary arcs
  // is matched to those arcs when its own material is gone; a components
  // piece is found again by rank and size only.)
  const Phantom with = makePhantom(64, 4.0, 7);
  Made m = explore(with, Kept);
  const RegionMap map = mapOf(m);
  // Only noisy air: nothing lies where the kept regions lay.
  Phantom without = makePhantom(64, 4.0, 7);
  std::fill(without.truth.begin(), without.truth.end(), 0);
  for (std::size_t v = 0; v < without.values.size(); ++v)
  {
    without.values[v] = static_cast<std::uint8_t>(20 + (v * 2654435761u >> 13) % 17);
  }
  Carried c = carry(map, without);
  ASSERT_FALSE(m.isolating[0].empty());
  for (const std::int32_t r : m.isolating[0])
  {
    const auto core = std::to_string(r);
    const bool named = std::any_of(c.result.unmatched.begin(), c.result.unmatched.end(),
      [&](const std::string& s) { return s.rfind("region " + core + " ", 0) == 0; });
    EXPECT_TRUE(named) << "region " << core << " not named among " << c.result.unmatched.size();
  }
  for (const std::int32_t r : regionsOf(c.result, m.isolating[0]))
  {
    EXPECT_FALSE(c.exploration->isVisible(r)) << "region " << r << " took the core's look";
  }
}

TEST(CarryOver, TheShellCarriesFromANoisyScanToCleanerOnesByTheCellsDenseParts)
{
  // gve-evaluate --carry-over's source 64^3 noise 10 (every structure
  // isolated), carried to 72^3 noise 3 and 96^3 noise 4: each cell of the
  // cleaner scans votes with its dense part. With every bin voting
  // (CarryOverVotingShare 0) the shell reached F1 0.63 and 0.17: the cells'
  // tails ran into the noisy source's air and interior.
  Phantom source;
  Made m = exploreTheNoisySource(source);
  const RegionMap map = mapOf(m);
  for (const auto& [n, noise, seed] : std::vector<PhantomCase>{ { 72, 3.0, 11 }, { 96, 4.0, 7 } })
  {
    const Phantom target = makePhantom(n, noise, seed);
    Carried c = carry(map, target);
    EXPECT_GE(regionsF1(regionsOfVoxels(*c.exploration, c.analysed->access),
                regionsOf(c.result, m.isolating[0]), target, 1),
      0.9)
      << n << "^3, noise " << noise;
  }
}

TEST(CarryOver, PiecesAreFoundWhereTheyLayNotByTheirRank)
{
  // gve-evaluate --carry-over's source 64^3 noise 10: the side object and
  // its twin (one material, two places) are the pieces two `components N 1`
  // took from one region. Carried to 96^3 noise 4 and noise 10 by rank
  // (re-run on the largest region their parent went to, pieces taken in
  // size order) both reached F1 0.00 there: the largest pieces there were
  // not theirs. Found by where they lay and their size, >= 0.9.
  Phantom source;
  Made m = exploreTheNoisySource(source);
  const RegionMap map = mapOf(m);
  for (const double noise : { 4.0, 10.0 })
  {
    const Phantom target = makePhantom(96, noise, 7);
    Carried c = carry(map, target);
    const auto regionOfVoxel = regionsOfVoxels(*c.exploration, c.analysed->access);
    for (const std::size_t i : { 4u, 5u })
    {
      EXPECT_GE(regionsF1(regionOfVoxel, regionsOf(c.result, m.isolating[i]), target, i + 1), 0.9)
        << Phantom::structureName(static_cast<int>(i + 1)) << ", 96^3 noise " << noise;
    }
  }
  // A map without places (written before they were kept) still carries
  // its pieces, by rank, and names those it cannot place.
  RegionMap old = map;
  for (RegionSignature& r : old.regions)
  {
    r.hasCentre = false;
  }
  std::string error;
  const auto back = parseRegionMap(formatRegionMap(old), error);
  ASSERT_TRUE(back) << error;
  const Phantom target = makePhantom(96, 4.0, 7);
  Carried c = carry(*back, target);
  EXPECT_FALSE(c.result.lines.empty());
  EXPECT_NE(std::find_if(c.result.lines.begin(), c.result.lines.end(),
              [](const std::string& l) { return l.rfind("components ", 0) == 0; }),
    c.result.lines.end())
    << "the saved components are re-run";
}

TEST(CarryOver, AnObjectsOuterLayerBrokenIntoPiecesTakesItsLook)
{
  // gve-evaluate --carry-over's source 64^3 noise 10 carried to 72^3 noise
  // 3: the side object's body is found by place, but a quarter of its
  // voxels, the partial-volume layer around it, lie in a boundary region
  // of the parent's look that also holds its twin's layer; face-connected,
  // that layer breaks into pieces of 10 to 30 voxels, each centred off the
  // body (F1 0.84). Cut 26-connected, the layer is a piece most of whose
  // voxels lie beside the body, and takes its look: >= 0.9.
  Phantom source;
  const Made m = exploreTheNoisySource(source);
  expectCarried(m, makePhantom(72, 3.0, 11), { 4 });
}

TEST(CarryOver, AnObjectsOuterLayerIsSoughtInTheRegionsWrappingIt)
{
  // gve-evaluate --carry-over's source 96^3 noise 4 carried to 128^3 noise
  // 12: the side object's layer lies in a boundary region none of its
  // parent's looks leads to (no look), beside the body
  // (CarryOverLayerWrap); sought there too, it takes the body's look (F1
  // 0.89 without).
  const Phantom source = makePhantom(96, 4.0, 7);
  expectCarriedFromAll(source, makePhantom(128, 12.0, 15), { 4 });
}

TEST(CarryOver, APieceIsSoughtWhereItsParentLayWhenTheParentsLookWentNowhere)
{
  // gve-evaluate --carry-over's source 64^3 noise 4: the interior is mostly
  // a `components` piece of a region the exploration then deleted. In the
  // noisier 112^3 noise 8 that region's part of value x gradient lies in
  // the air's region (also deleted: one look), so the parent "was not
  // found" and the interior was lost (F1 0.00). Sought where the parent
  // lay, by its place and size: >= 0.9.
  // (The shell and the dense core, carried before, stay carried.)
  const Phantom source = makePhantom(64, 4.0, 7); // (the analysis keeps a pointer to it)
  expectCarriedFromAll(source, makePhantom(112, 8.0, 13), { 1, 0, 2 });
}

TEST(CarryOver, APieceIsSoughtWhereItsParentLayWhenTheParentsRegionsHoldNoneLikeIt)
{
  // gve-evaluate --carry-over's source 96^3 noise 4: the side object and its
  // twin are `components` pieces of one region. In 112^3 noise 8 that
  // region's look went to regions holding no piece near them (the
  // material's voxels there lie mostly in a region that took another
  // look): both were lost (F1 0.10 and 0.00). Sought also in the regions
  // holding the parent's part of value x gradient: >= 0.9.
  const Phantom source = makePhantom(96, 4.0, 7);
  expectCarriedFromAll(source, makePhantom(112, 8.0, 13), { 4, 5 });
}

TEST(CarryOver, APieceIsSoughtWhereItsParentLayEvenWhenTheParentIsNotHereAsAWhole)
{
  // gve-evaluate --carry-over's source 64^3 noise 10: the side object and
  // its twin are `components` pieces of a wide mixed region (values 72 to
  // 173, 9 % of the voxels). In the cleaner 64^3 noise 4 far fewer voxels
  // lie where that region lay, so it is "not here" and took no region; its
  // pieces were lost with it (F1 0.00) until the voxels that do lie there
  // told where to seek them.
  Phantom source;
  const Made m = exploreTheNoisySource(source);
  expectCarried(m, makePhantom(64, 4.0, 7), { 4, 5 });
}

TEST(CarryOver, ASmallRegionIsNotHereWhereAnotherMaterialFillsItsPart)
{
  // gve-evaluate --carry-over's source 96^3 noise 10: the shell is a
  // `components` piece and a small region (0.3 % of the voxels, values 2.5
  // to 116.5: its part of value x gradient reaches down to the air's
  // values at high gradients). In the cleaner 64^3 noise 4, 44.7 % of the
  // voxels lie in that part, the air's: the small region's look went to
  // the air (shell F1 0.001) and the interior was lost (F1 0.00). A
  // visible region whose part here holds more than CarryOverCrowdRatio
  // times its share is not here, and is named with the reason.
  const Phantom source = makePhantom(96, 10.0, 7);
  const Made m = explore(source, { 1, 2, 3, 4, 5, 6, 7 });
  const Phantom target = makePhantom(64, 4.0, 7);
  expectCarried(m, target, { 0, 1 });
  const Carried c = carry(mapOf(m), target);
  EXPECT_TRUE(std::any_of(c.result.unmatched.begin(), c.result.unmatched.end(),
    [](const std::string& s)
    { return s.find("another material lies there") != std::string::npos; }));
}

TEST(CarryOver, ARegionMostlyWhereRegionsNotHereLayTakesNoLook)
{
  // gve-evaluate --carry-over's source 96^3 noise 4 carried to the noisier
  // 64^3 noise 10: three small visible regions are not here (their parts
  // hold 23.4, 4.9 and 0.4 % of the voxels against 0.17, 0.02 and 0.0005 %:
  // another material lies there). A 150-voxel region lying mostly where
  // they lay then took the look left, the dense core's, with none of the
  // core's voxels (F1 0.54). It stays unclaimed (CarryOverLeastClaim).
  const Phantom source = makePhantom(96, 4.0, 7);
  expectCarriedFromAll(source, makePhantom(64, 10.0, 7), { 2 });
}

TEST(CarryOver, APieceIsSoughtInASmallRegionLyingMostlyWhereItsParentLay)
{
  // gve-evaluate --carry-over's source 80^3 noise 6: the side object is a
  // `components` piece of a region spread over the boundary arcs (values
  // 37.5 to 157.5), which in the cleaner 64^3 noise 4 is not here (another
  // material lies there). Its pieces were sought only in the regions
  // holding a tenth of that part, not in the small region holding the side
  // object and its twin alone (F1 0.02). A region lying mostly in the
  // parent's part is searched too (CarryOverMostlyWithin).
  const Phantom source = makePhantom(80, 6.0, 12);
  expectCarriedFromAll(source, makePhantom(64, 4.0, 7), { 4 });
}

TEST(CarryOver, AnObjectsPiecesInOtherRegionsAtItsPlaceTakeItsLook)
{
  // gve-evaluate --carry-over's source 96^3 noise 10 carried to the cleaner
  // 96^3 noise 4: the twin is a `components` piece there; here its voxels
  // lie in several regions, and the piece found at its place was not the
  // one holding most of it (F1 0.00). The pieces of the other regions
  // searched at the same place take its look too (CarryOverSamePlace),
  // while the shell and interior, at one place, keep theirs.
  const Phantom source = makePhantom(96, 10.0, 7);
  expectCarriedFromAll(source, makePhantom(96, 4.0, 7), { 0, 1, 5 });
}

TEST(CarryOver, AnObjectsOuterLayerInAnotherLooksRegionTakesItsLook)
{
  // gve-evaluate --carry-over's source 80^3 noise 6 carried to the cleaner
  // 72^3 noise 3: the side object's outer layer (a quarter of its scored
  // voxels, blurred towards the air) lies here in a region that took
  // another look, as a smaller piece of it at the side object's place
  // (F1 0.84). Not its region's largest piece, it is the object's part.
  const Phantom source = makePhantom(80, 6.0, 12);
  expectCarriedFromAll(source, makePhantom(72, 3.0, 11), { 0, 4 });
}

TEST(CarryOver, GradientsAreMappedByTheirBoundariesNotByTheAirsNoise)
{
  // gve-evaluate --carry-over's source 64^3 noise 4 carried to 128^3 noise
  // 5: with the gradients scaled by the ratio of the two medians (the air's
  // noise) the side object, its twin and the thin plate lay in one region
  // of the plate's look (F1 0.06 and 0.45). Scaled by the upper tails
  // (CarryOverGradientQuantile), each is carried.
  const Phantom source = makePhantom(64, 4.0, 7);
  expectCarriedFromAll(source, makePhantom(128, 5.0, 14), { 3, 4, 5 });
}

TEST(CarryOver, WhatIsLeftOfARegionAPieceWasCarvedFromIsNotTheDominantPiecesRest)
{
  // gve-evaluate --carry-over's source 96^3 noise 4 carried to 128^3 noise
  // 12: what was left of a region here that `components` carved the thin
  // plate's piece from (the side object's scattered noisy voxels), left
  // unclaimed, took the look of the plate's parent's dominant piece by its
  // cells' votes, which still count the voxels that went to the piece
  // (plate F1 0.70). It keeps its start look. (So does one in 80^3 noise 6
  // that took the interior's: 0.898 -> >= 0.9.)
  const Phantom source = makePhantom(96, 4.0, 7);
  expectCarriedFromAll(source, makePhantom(128, 12.0, 15), { 3 });
}

TEST(CarryOver, AnObjectsOwnHistogramRegionIsFoundByPlaceInANoisierScan)
{
  // gve-evaluate --carry-over's source 64^3 noise 4 carried to 144^3 noise
  // 7: the clean source holds the thin plate in histogram regions of its
  // own; here the plate's values lie in one region with the interior's
  // boundary and the objects, which took no look of the plate's (F1 0.00).
  // Sought where the plate's regions lay, as compact as they were, its
  // piece there is found (CarryOverSpreadRatio).
  const Phantom source = makePhantom(64, 4.0, 7);
  const Made m = explore(source, { 1, 2, 3, 4, 5, 6, 7 });
  const RegionMap map = mapOf(m);
  // The plate's regions carry their place and spread in the map.
  for (const std::int32_t id : m.isolating[3])
  {
    const auto r = std::find_if(
      map.regions.begin(), map.regions.end(), [&](const RegionSignature& x) { return x.id == id; });
    ASSERT_NE(r, map.regions.end());
    if (r->origin == Operation::Kind::None && r->share > 0.001)
    {
      ASSERT_TRUE(r->hasCentre) << "region " << id;
      EXPECT_NEAR(r->centre[2], 0.62, 0.03) << "region " << id; // (z - 0.12 from the middle)
      EXPECT_GT(r->spread, 0.05) << "region " << id;            // a disc, not a point
      EXPECT_LT(r->spread, 0.2) << "region " << id;
    }
  }
  const Phantom target = makePhantom(144, 7.0, 16);
  const Carried c = carry(map, target);
  const auto regionOfVoxel = regionsOfVoxels(*c.exploration, c.analysed->access);
  EXPECT_GE(regionsF1(regionOfVoxel, regionsOf(c.result, m.isolating[3]), target, 4), 0.9);
  // Found, the plate's region is not reported as not found (its tiny rim
  // region is: another material lies where it lay).
  for (const std::string& u : c.result.unmatched)
  {
    for (const RegionSignature& r : map.regions)
    {
      const bool plate =
        std::find(m.isolating[3].begin(), m.isolating[3].end(), r.id) != m.isolating[3].end();
      if (plate && r.share > 0.001)
      {
        EXPECT_NE(u.rfind("region " + std::to_string(r.id) + " ", 0), 0u) << u;
      }
    }
  }
}

TEST(CarryOver, AnObjectsPartFarFromWhereItsRegionsLookLayTakesTheObjectsLook)
{
  // gve-evaluate --carry-over's source 80^3 noise 6 carried to 64^3 noise
  // 4: the twin's outer layer is the largest piece of a region that took
  // the look of a histogram region lying elsewhere (far from the twin), so
  // it was not taken as the twin's other part (F1 0.02). Where that region
  // lay, the map says: the layer is not what gave its region the look.
  const Phantom source = makePhantom(80, 6.0, 12);
  expectCarriedFromAll(source, makePhantom(64, 4.0, 7), { 5 });
}

TEST(CarryOver, AnExplorationCarriesBetweenScansWhoseAirIsClippedDifferently)
{
  // gve-evaluate --carry-over's source 72^3 noise 3 (its air at 20) carried
  // to 64^3 noise 10, whose noisier air is clipped at 0 and peaks there:
  // the two air peaks were paired and every value below the next pair
  // shifted by 20, and the shell's look went to the wrong regions (F1
  // 0.64). A clipped peak now pairs its material but moves no value.
  const Phantom source = makePhantom(72, 3.0, 11);
  expectCarriedFromAll(source, makePhantom(64, 10.0, 7), { 0 });
}

TEST(CarryOver, APieceTakesNoOtherStructureAFifthOfTheGridAway)
{
  // gve-evaluate --carry-over's source 72^3 noise 3 takes the plate as a
  // `components` piece; in 96^3 noise 10 its counterpart lies in a region
  // of another look, and within 0.25 of the grid the nearest piece of a
  // similar size among those searched was the dense core's, which then
  // took the plate's look (the core F1 0.00). Within CarryOverPieceShift
  // (0.15) it is not.
  const Phantom source = makePhantom(72, 3.0, 11);
  expectCarriedFromAll(source, makePhantom(96, 10.0, 7), { 2 });
}

TEST(CarryOver, WhereAParentNotHereLayItsDominantPieceLies)
{
  // gve-evaluate --carry-over's source 112^3 noise 8 takes the shell as the
  // largest `components` piece of a region (the piece 0.092 of the voxels,
  // the rest of the region 0.003), which in 64^3 noise 10 is not here
  // (another material lies there). The piece is found in one region; the
  // rest of the shell lay in a region left unclaimed, at its start look
  // (F1 0.83). Where the parent lay, its dominant piece's material lies
  // (CarryOverDominantPiece).
  const Phantom source = makePhantom(112, 8.0, 13);
  expectCarriedFromAll(source, makePhantom(64, 10.0, 7), { 0 });
}

TEST(CarryOver, AnExplorationCarriesToOtherScansOfTheFamily)
{
  // Made on one member of the phantom family (64^3, noise 4), applied to
  // two others of different size, seed and noise up to 1.5 times the
  // source's: the shell, the dense core and the plate. (Measured and left
  // open, issue 28 notes: a noise-10 member, and the side object, whose
  // components piece is matched by rank.)
  const std::vector<int> structures = { 1, 3, 4 };
  const Phantom source = makePhantom(64, 4.0, 7);
  Made m = explore(source, structures);
  const RegionMap map = mapOf(m);
  int good = 0, all = 0;
  const auto madeF1 = [&](const Made& made, const Phantom& p, std::size_t i)
  {
    return regionsF1(regionsOfVoxels(*made.exploration, made.analysed->access), made.isolating[i],
      p, structures[i]);
  };
  for (const auto& [n, noise, seed] : std::vector<PhantomCase>{ { 72, 3.0, 11 }, { 80, 6.0, 12 } })
  {
    const Phantom target = makePhantom(n, noise, seed);
    // What the same user's operations reach on the target itself: a
    // structure no exploration isolates there is not counted.
    Made own = explore(target, structures);
    Carried c = carry(map, target);
    const auto regionOfVoxel = regionsOfVoxels(*c.exploration, c.analysed->access);
    for (std::size_t i = 0; i < structures.size(); ++i)
    {
      if (madeF1(m, source, i) < 0.9 || madeF1(own, target, i) < 0.9)
      {
        continue;
      }
      ++all;
      const double f1 =
        regionsF1(regionOfVoxel, regionsOf(c.result, m.isolating[i]), target, structures[i]);
      good += f1 >= 0.9;
      if (f1 < 0.9)
      {
        std::printf(
          "  %d^3 noise %g: %s F1 %.3f\n", n, noise, Phantom::structureName(structures[i]), f1);
      }
    }
  }
  ASSERT_GE(all, 4);
  EXPECT_EQ(good, all);
}

TEST(RegionFollower, OperationsMadeAtOneStepFollowToTheOthersAndUndoComesBack)
{
  constexpr int Change = 14, N = 96;
  const Phantom p0 = makePhantom(N, 4.0, 3, phantomStep(0, Change));
  const Phantom p6 = makePhantom(N, 4.0, 9, phantomStep(6, Change));
  Made m = explore(p0, { 3 });
  std::vector<std::string> lines;
  for (const Operation& op : m.exploration->history())
  {
    lines.push_back(op.toString());
  }
  auto a0 = analysePhantom(p0, byDefault());
  auto a6 = analysePhantom(p6, byDefault());
  RegionFollower follower;
  const auto at =
    [&](AnalysedPhantom& a, double time, const std::vector<std::string>& ops, std::int64_t analysis)
  {
    auto e = std::make_unique<Exploration>(a.analysis.hierarchy, K);
    e->setVoxelAccess(&a.access);
    const FollowResult r =
      follower.explore(*e, a.histogram, a.analysis.segmentation, {}, ops, time, analysis);
    EXPECT_TRUE(r.errors.empty()) << r.errors.front().describe();
    // The map, with where the voxel regions lie (kept by the follower from
    // update to update), is the one described afresh.
    EXPECT_EQ(r.map, formatRegionMap(describeRegions(a.histogram, a.analysis.segmentation, *e)))
      << "at time " << time;
    return std::make_pair(std::move(e), r);
  };
  // Made at time 0: exactly the lines.
  auto [e0, r0] = at(*a0, 0.0, lines, 1);
  EXPECT_FALSE(r0.carried);
  EXPECT_EQ(r0.map, formatRegionMap(describeRegions(
                      m.analysed->histogram, m.analysed->analysis.segmentation, *m.exploration)));
  // At time 6: carried, the core isolated.
  auto [e6, r6] = at(*a6, 6.0, lines, 2);
  EXPECT_TRUE(r6.carried);
  std::vector<std::int32_t> visible;
  for (const std::int32_t r : e6->regions())
  {
    if (e6->isVisible(r))
    {
      visible.push_back(r);
    }
  }
  EXPECT_GE(regionsF1(regionsOfVoxels(*e6, a6->access), visible, p6, 3), 0.9);
  // An operation added at time 6 acts on time 6's regions, then time 0
  // follows time 6.
  ASSERT_FALSE(visible.empty());
  auto more = lines;
  more.push_back("delete " + std::to_string(visible.front()));
  auto [e6b, r6b] = at(*a6, 6.0, more, 2);
  EXPECT_FALSE(e6b->isVisible(visible.front()));
  EXPECT_EQ(follower.depth(), 2u);
  auto [e0b, r0b] = at(*a0, 0.0, more, 1);
  EXPECT_TRUE(r0b.carried);
  // Taking the operation back at time 0 gives time 0's own regions again.
  auto [e0c, r0c] = at(*a0, 0.0, lines, 1);
  EXPECT_EQ(r0c.map, r0.map);
  EXPECT_EQ(follower.depth(), 1u);
  // Not following (no time): the lines as written.
  auto [ez, rz] = at(*a0, 0.0, lines, 1);
  (void)ez;
  RegionFollower fresh;
  auto e = std::make_unique<Exploration>(a6->analysis.hierarchy, K);
  const FollowResult plain =
    fresh.explore(*e, a6->histogram, a6->analysis.segmentation, {}, lines, std::nullopt, 2);
  EXPECT_FALSE(plain.carried);
  EXPECT_EQ(fresh.depth(), 0u);
}

TEST(RegionFollower, WhereVoxelRegionsLieIsKeptOnlyWhileTheirVoxelsAreTheSame)
{
  // The follower keeps the places of the voxel regions from update to
  // update (reading their voxels cost as much as the update): the map it
  // gives is the one described afresh, at the step the lines were made on,
  // at another step (another analysis, the pieces made again there), for
  // the same lines on another analysis, after an operation that moves
  // voxels, and back.
  constexpr int Change = 14, N = 96;
  const Phantom p0 = makePhantom(N, 4.0, 3, phantomStep(0, Change));
  const Phantom p9 = makePhantom(N, 4.0, 9, phantomStep(9, Change));
  // p0 mirrored along x: the same histogram and hierarchy, so the same
  // lines make the same regions, with their voxels elsewhere.
  Phantom mirrored = p0;
  for (std::size_t row = 0; row < mirrored.values.size(); row += N)
  {
    std::reverse(mirrored.values.begin() + row, mirrored.values.begin() + row + N);
  }
  Made m = explore(p0, Kept); // the side object by components: a voxel region
  std::vector<std::string> lines;
  for (const Operation& op : m.exploration->history())
  {
    lines.push_back(op.toString());
  }
  auto a0 = analysePhantom(p0, byDefault());
  auto a9 = analysePhantom(p9, byDefault());
  auto aMirrored = analysePhantom(mirrored, byDefault());
  RegionFollower follower;
  const auto check = [&](AnalysedPhantom& a, std::optional<double> time,
                       const std::vector<std::string>& ops, std::int64_t analysis)
  {
    Exploration e(a.analysis.hierarchy, K);
    e.setVoxelAccess(&a.access);
    const FollowResult r =
      follower.explore(e, a.histogram, a.analysis.segmentation, {}, ops, time, analysis);
    EXPECT_FALSE(e.voxelRegions().empty()) << "at time " << time.value_or(-1.0);
    EXPECT_EQ(r.map, formatRegionMap(describeRegions(a.histogram, a.analysis.segmentation, e)))
      << "at time " << time.value_or(-1.0);
  };
  check(*a0, 0.0, lines, 1);
  check(*a9, 9.0, lines, 2);
  // Not following: the same lines, so the same membership, on another
  // analysis' voxels.
  check(*a0, std::nullopt, lines, 1);
  check(*aMirrored, std::nullopt, lines, 3);
  auto more = lines;
  more.push_back("components " + std::to_string(m.exploration->cellCount()) + " 1");
  check(*a0, 0.0, more, 1);
  check(*a0, 0.0, lines, 1);
}

TEST(RegionFollower, ABadCarriedMapIsReportedAndTheOperationsStillApply)
{
  const Phantom p = makePhantom(40, 4.0, 7);
  auto a = analysePhantom(p, byDefault());
  Exploration e(a->analysis.hierarchy, K);
  RegionFollower follower;
  const FollowResult r = follower.explore(e, a->histogram, a->analysis.segmentation,
    { "graph-volume-explorer-regions 1", "k 6", "x 0 0 1" }, { "delete 0" }, std::nullopt, 1);
  ASSERT_EQ(r.report.size(), 1u);
  EXPECT_NE(r.report.front().find("not used"), std::string::npos) << r.report.front();
  EXPECT_FALSE(e.isVisible(0));
}

TEST(ValueAlignment, AQuantileOfAMarginalIsReadWithinItsBin)
{
  // 100 voxels in four unit bins from 0: 10, 40, 30, 20. Half lie below 2
  // (the second bin's end), 60 % below 2 and a third of the third bin, 95 %
  // below 3 and three quarters of the last (the voxels spread evenly
  // within a bin).
  AxisBinning y;
  y.bins = 4;
  y.width = 1.0;
  const std::vector<double> m = { 10.0, 40.0, 30.0, 20.0 };
  EXPECT_NEAR(marginalQuantile(m, y, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(marginalQuantile(m, y, 0.6), 2.0 + 10.0 / 30.0, 1e-12);
  EXPECT_NEAR(marginalQuantile(m, y, 0.95), 3.0 + 15.0 / 20.0, 1e-12);
  EXPECT_EQ(marginalQuantile(std::vector<double>(4, 0.0), y, 0.95), 0.0);
}

TEST(ValueAlignment, MaterialsThatDriftArePairedInOrder)
{
  // Three materials at 20, 100, 180 (in 256 one-value bins), then at 24,
  // 112, 165 with other proportions.
  AxisBinning x;
  x.bins = 256;
  const auto marginal = [&](std::vector<std::pair<double, double>> peaks)
  {
    std::vector<double> m(256, 0.0);
    for (int i = 0; i < 256; ++i)
    {
      for (const auto& [at, height] : peaks)
      {
        m[static_cast<std::size_t>(i)] +=
          height * std::exp(-0.5 * std::pow((i + 0.5 - at) / 4.0, 2));
      }
    }
    return m;
  };
  const auto before = marginalPeaks(marginal({ { 20, 1e6 }, { 100, 1e5 }, { 180, 1e4 } }), x);
  const auto after = marginalPeaks(marginal({ { 24, 3e5 }, { 112, 2e5 }, { 165, 3e4 } }), x);
  ASSERT_EQ(before.size(), 3u);
  ASSERT_EQ(after.size(), 3u);
  const ValueWarp w = alignPeaks(after, before, 0.15 * 256);
  ASSERT_EQ(w.knots.size(), 3u);
  EXPECT_NEAR(w(24.5), 20.5, 1.0);
  EXPECT_NEAR(w(112.5), 100.5, 1.0);
  EXPECT_NEAR(w(165.5), 180.5, 1.0);
  EXPECT_NEAR(w(68.5), 60.5, 1.5);   // between knots: linear
  EXPECT_NEAR(w(250.0), 265.0, 1.0); // beyond: the last knot's shift
  // Peaks that moved further than the allowed drift are left unpaired.
  const ValueWarp tight = alignPeaks(after, before, 10.0);
  EXPECT_EQ(tight.knots.size(), 1u); // only 24 -> 20 (12 and 15 are too far)
  // The same marginal: the identity.
  const ValueWarp same = alignPeaks(before, before, 0.15 * 256);
  for (const double v : { 0.5, 50.5, 140.5, 255.5 })
  {
    EXPECT_DOUBLE_EQ(same(v), v);
  }
  EXPECT_DOUBLE_EQ(ValueWarp{}(7.0), 7.0);
  // Another calibration: the same materials 1000 units up (raw CT units
  // against Hounsfield), two of them drifted too: paired after the offset.
  AxisBinning wide;
  wide.bins = 512;
  wide.origin = 900.0;
  wide.width = 1.0;
  const auto raw = marginalPeaks(
    [&]
    {
      // (one count per bin of the axis: a marginal cut short at 256 bins
      // would end on the slope of the 1165 peak, a peak at the axis' end)
      std::vector<double> m(512, 0.0);
      for (int i = 0; i < 512; ++i)
      {
        for (const auto& [at, height] :
          std::vector<std::pair<double, double>>{ { 1020, 3e5 }, { 1112, 2e5 }, { 1165, 3e4 } })
        {
          m[static_cast<std::size_t>(i)] +=
            height * std::exp(-0.5 * std::pow((wide.center(i) - at) / 8.0, 2));
        }
      }
      return m;
    }(),
    wide);
  ASSERT_EQ(raw.size(), 3u);
  EXPECT_EQ(alignPeaks(raw, before, 0.15 * 256).knots.size(), 0u);
  const ValueWarp calibrated = alignPeaksWithOffset(raw, before, 0.15 * 256);
  ASSERT_EQ(calibrated.knots.size(), 3u);
  // (within 10: the smoothing over 1.5 % of 512 bins moves the small peaks)
  EXPECT_NEAR(calibrated(1024.5), 20.5, 10.0);
  EXPECT_NEAR(calibrated(1112.5), 100.5, 10.0);
  EXPECT_NEAR(calibrated(1165.5), 180.5, 10.0);
  // Drift alone is not taken for another calibration.
  EXPECT_EQ(alignPeaksWithOffset(after, before, 0.15 * 256).knots, w.knots);
}

TEST(ValueAlignment, AClippedPeakPairsItsMaterialButMovesNoValue)
{
  // The air at 20 in a clean scan; in a noisy one the same air, clipped at
  // 0, piles up in the first bin (its only peak there); the other
  // materials stay at 100 and 180.
  AxisBinning x;
  x.bins = 256;
  const auto marginal = [&](std::vector<std::pair<double, double>> peaks, double clipped)
  {
    std::vector<double> m(256, 0.0);
    for (int i = 0; i < 256; ++i)
    {
      for (const auto& [at, height] : peaks)
      {
        m[static_cast<std::size_t>(i)] +=
          height * std::exp(-0.5 * std::pow((i + 0.5 - at) / 4.0, 2));
      }
    }
    m[0] += clipped;
    return m;
  };
  const auto clean = marginalPeaks(marginal({ { 20, 1e6 }, { 100, 1e5 }, { 180, 1e4 } }, 0.0), x);
  const auto noisy = marginalPeaks(marginal({ { 100, 1e5 }, { 180, 1e4 } }, 1e7), x);
  ASSERT_EQ(noisy.size(), 3u);
  EXPECT_TRUE(noisy.front().atEnd);
  EXPECT_FALSE(clean.front().atEnd);
  // The clipped peak pairs with the air (no offset is read from two
  // peaks alone), but every value keeps its place: not shifted by 20.
  for (const auto& w : { alignPeaksWithOffset(noisy, clean, 0.15 * 256),
         alignPeaksWithOffset(clean, noisy, 0.15 * 256) })
  {
    EXPECT_EQ(w.knots.size(), 2u);
    for (const double v : { 0.5, 20.5, 60.5, 100.5, 180.5 })
    {
      EXPECT_NEAR(w(v), v, 1.0) << v;
    }
  }
  // Two clipped peaks are the same material at the same end: a knot.
  EXPECT_EQ(alignPeaksWithOffset(noisy, noisy, 0.15 * 256).knots.size(), 3u);
}
