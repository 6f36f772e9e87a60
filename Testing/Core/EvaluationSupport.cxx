// SPDX-License-Identifier: BSD-3-Clause
#include "EvaluationSupport.h"

#include "Analysis.h"
#include "Evaluation.h"
#include "Histogram.h"
#include "Labeling.h"
#include "VoxelRegions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace gve::testing
{

std::vector<Configuration> standardConfigurations()
{
  const HeightOptions logSmooth{ HeightScale::Log, 1.0 };
  const HeightOptions logRaw{ HeightScale::Log, 0.0 };
  const HeightOptions linearSmooth{ HeightScale::Linear, 1.0 };
  const HeightOptions linearRaw{ HeightScale::Linear, 0.0 };
  // The filter's default (vtkHistogramHierarchy): highest saddle, noise tier
  // by voxel share (0.05 %), distance factor only (measured below).
  const WeightOptions byDefault{ false, false, true, SaddleRule::Highest, 0.0005, 0 };
  const WeightOptions topological{ true, true, true, SaddleRule::Highest, 0.0005, 0 };
  const WeightOptions topologicalPersistence{ false, false, false, SaddleRule::Highest, 0.0005, 0 };
  const WeightOptions highestOnly{ false, false, true, SaddleRule::Highest, 0.0, 0 };
  const WeightOptions lowestNoise{ false, false, true, SaddleRule::Lowest, 0.0005, 0 };
  const WeightOptions bothNoise{ false, false, true, SaddleRule::Highest, 0.0005, 3 };
  const WeightOptions noise002{ false, false, true, SaddleRule::Highest, 0.002, 0 };
  return {
    { "highest saddle, noise tier 0.05 %, distance factor, log, sigma 1 (default)", byDefault,
      logSmooth },
    { "the paper: lowest saddle, all three factors, log, sigma 1", { true, true, true },
      logSmooth },
    { "highest saddle, noise tier 0.05 %, all three factors", topological, logSmooth },
    { "highest saddle, noise tier 0.05 %, persistence only", topologicalPersistence, logSmooth },
    { "highest saddle, no noise tier, distance factor", highestOnly, logSmooth },
    { "lowest saddle, noise tier 0.05 %, distance factor", lowestNoise, logSmooth },
    { "highest saddle, noise tier 0.05 % or peak < 3 voxels, distance factor", bothNoise,
      logSmooth },
    { "highest saddle, noise tier 0.2 %, distance factor", noise002, logSmooth },
    { "highest saddle, noise tier 0.05 %, distance factor, no smoothing", byDefault, logRaw },
    { "highest saddle, noise tier 0.05 %, distance factor, sigma 2", byDefault,
      HeightOptions{ HeightScale::Log, 2.0 } },
    { "persistence only (Wang), lowest saddle, log, sigma 1", { false, false, false }, logSmooth },
    { "height factor only, log, sigma 1", { true, false, false }, logSmooth },
    { "area factor only, log, sigma 1", { false, true, false }, logSmooth },
    { "distance factor only, log, sigma 1", { false, false, true }, logSmooth },
    { "area + distance, log, sigma 1", { false, true, true }, logSmooth },
    { "all three factors, log, no smoothing", { true, true, true }, logRaw },
    { "all three factors, linear, sigma 1", { true, true, true }, linearSmooth },
    { "all three factors, linear, no smoothing", { true, true, true }, linearRaw },
    { "persistence only, linear, no smoothing", { false, false, false }, linearRaw },
  };
}

std::vector<PhantomCase> phantomFamily()
{
  return { { 64, 4.0, 7 }, { 64, 10.0, 7 }, { 96, 4.0, 7 }, { 96, 10.0, 7 }, { 72, 3.0, 11 },
    { 80, 6.0, 12 }, { 112, 8.0, 13 }, { 128, 5.0, 14 }, { 128, 12.0, 15 }, { 144, 7.0, 16 },
    { 160, 4.0, 17 }, { 160, 10.0, 18 } };
}

std::vector<StructureScore> evaluatePhantom(
  const Phantom& p, const Configuration& c, int k, std::vector<double>* reachable)
{
  const auto analysed = analysePhantom(p, c);
  const Analysis& a = analysed->analysis;
  const std::vector<std::int32_t>& cells = analysed->cells;
  if (reachable)
  {
    *reachable = reachableF1(a.hierarchy.cellCount, cells.data(), p.truth.data(), p.scored.data(),
      cells.size(), Phantom::StructureCount);
  }
  return scoreHierarchy(a.hierarchy, k, cells.data(), p.truth.data(), p.scored.data(), cells.size(),
    Phantom::StructureCount);
}

std::unique_ptr<AnalysedPhantom> analysePhantom(const Phantom& p, const Configuration& c)
{
  auto out = std::make_unique<AnalysedPhantom>();
  AnalysedPhantom& a = *out;
  a.phantom = &p;
  Grid g;
  g.dims = { p.n, p.n, p.n };
  a.cells.resize(p.values.size());
  VoxelTally tally;
  a.histogram = buildHistogram<std::uint8_t>(
    g, p.values.data(), nullptr, HistogramOptions{}, a.cells.data(), tally);
  a.analysis = analyzeHistogram(a.histogram, c.heights, c.weights);
  relabelInPlace(a.cells.data(), a.cells.size(), a.analysis.segmentation.cellOfBin);
  // The voxels as the filter gives them to the core: cell ids, and the
  // value and gradient magnitude (the histogram's stencil) of listed voxels.
  a.access.dims = g.dims;
  a.access.cells32 = a.cells.data();
  a.access.cache = &a.cache;
  a.access.refine.integerX = true;
  a.access.refine.heights = c.heights;
  a.access.refine.weights = c.weights;
  a.access.sample = [&p, g](const VoxelIndices& voxels, VoxelSamples& x, VoxelSamples& y)
  {
    const detail::GradientStencil<std::uint8_t> stencil(g, p.values.data());
    x.resize(voxels.size());
    y.resize(voxels.size());
    const std::size_t n = static_cast<std::size_t>(p.n);
    for (std::size_t i = 0; i < voxels.size(); ++i)
    {
      const std::size_t v = voxels[i];
      const int ijk[3] = { static_cast<int>(v % n), static_cast<int>(v / n % n),
        static_cast<int>(v / (n * n)) };
      x[i] = p.values[v];
      y[i] = std::sqrt(stencil.magnitudeSquared(v, ijk));
    }
  };
  return out;
}

double regionsF1(const std::vector<std::int32_t>& regionOfVoxel,
  const std::vector<std::int32_t>& regions, const Phantom& p, int structure)
{
  std::uint64_t both = 0, inRegions = 0, inStructure = 0;
  for (std::size_t v = 0; v < regionOfVoxel.size(); ++v)
  {
    if (!p.scored[v] || regionOfVoxel[v] < 0)
    {
      continue;
    }
    const bool r = std::find(regions.begin(), regions.end(), regionOfVoxel[v]) != regions.end();
    const bool s = p.truth[v] == structure;
    both += r && s;
    inRegions += r;
    inStructure += s;
  }
  return inRegions + inStructure
           ? 2.0 * static_cast<double>(both) / static_cast<double>(inRegions + inStructure)
           : 0.0;
}

namespace
{

/// The regions whose union matches structure s best: by precision, while
/// adding one raises the union's F1 (optimal for unions of disjoint sets).
std::vector<std::int32_t> bestUnion(const std::vector<std::int32_t>& regionOfVoxel,
  const Phantom& p, int s, double* unionScore = nullptr)
{
  std::map<std::int32_t, std::pair<std::uint64_t, std::uint64_t>> hitSize;
  std::uint64_t truthCount = 0;
  for (std::size_t v = 0; v < regionOfVoxel.size(); ++v)
  {
    if (regionOfVoxel[v] < 0 || !p.scored[v])
    {
      continue;
    }
    auto& hs = hitSize[regionOfVoxel[v]];
    hs.first += p.truth[v] == s;
    ++hs.second;
    truthCount += p.truth[v] == s;
  }
  std::vector<std::pair<double, std::int32_t>> byPrecision;
  for (const auto& [r, hs] : hitSize)
  {
    if (hs.first > 0)
    {
      byPrecision.emplace_back(static_cast<double>(hs.first) / hs.second, r);
    }
  }
  std::sort(byPrecision.rbegin(), byPrecision.rend());
  std::vector<std::int32_t> chosen;
  std::uint64_t hit = 0, size = 0;
  double f1 = 0.0;
  for (const auto& [precision, r] : byPrecision)
  {
    (void)precision;
    const auto& hs = hitSize[r];
    const double next = 2.0 * static_cast<double>(hit + hs.first) /
                        static_cast<double>(size + hs.second + truthCount);
    if (next <= f1)
    {
      break;
    }
    f1 = next;
    hit += hs.first;
    size += hs.second;
    chosen.push_back(r);
  }
  if (unionScore)
  {
    *unionScore = f1;
  }
  return chosen;
}

} // namespace

double unionF1(const std::vector<std::int32_t>& regionOfVoxel, const Phantom& p, int s)
{
  double f1 = 0.0;
  bestUnion(regionOfVoxel, p, s, &f1);
  return f1;
}

std::vector<std::vector<std::int32_t>> isolateStructures(
  Exploration& e, const AnalysedPhantom& a, const std::vector<int>& structures)
{
  const Phantom& p = *a.phantom;
  std::vector<std::vector<std::int32_t>> found;
  for (const int s : structures)
  {
    // As a user would: split the region holding most of the structure, or
    // take its largest piece, whichever raises the F1 of the best union
    // more, while one does.
    double best = unionF1(regionsOfVoxels(e, a.access), p, s);
    for (int step = 0; step < 12 && best < 0.97; ++step)
    {
      const std::int32_t holder =
        matchStructure(regionsOfVoxels(e, a.access), p.truth.data(), p.scored.data(), s).holder;
      const std::set<std::int32_t> holders{ holder };
      Operation chosen;
      double next = best;
      for (const std::int32_t r : holders)
      {
        for (const auto kind : { Operation::Kind::Split, Operation::Kind::Components })
        {
          Operation op;
          op.kind = kind;
          op.region = r;
          if (e.apply(op))
          {
            continue;
          }
          const double f1 = unionF1(regionsOfVoxels(e, a.access), p, s);
          e.undo();
          if (f1 > next + 1e-6)
          {
            next = f1;
            chosen = op;
          }
        }
      }
      if (chosen.kind == Operation::Kind::None)
      {
        break;
      }
      e.apply(chosen);
      best = next;
    }
  }
  const auto regionOfVoxel = regionsOfVoxels(e, a.access);
  std::vector<std::int32_t> kept;
  for (const int s : structures)
  {
    found.push_back(bestUnion(regionOfVoxel, p, s));
    kept.insert(kept.end(), found.back().begin(), found.back().end());
  }
  for (const std::int32_t r : e.regions())
  {
    if (e.isVisible(r) && std::find(kept.begin(), kept.end(), r) == kept.end())
    {
      Operation del;
      del.kind = Operation::Kind::Delete;
      del.region = r;
      e.apply(del);
    }
  }
  for (const std::int32_t r : kept)
  {
    if (!e.isVisible(r))
    {
      Operation restore;
      restore.kind = Operation::Kind::Restore;
      restore.region = r;
      e.apply(restore);
    }
  }
  return found;
}

std::vector<OperationScore> evaluatePhantomOperations(
  const Phantom& p, const Configuration& c, int k, int maxOperations)
{
  const auto analysed = analysePhantom(p, c);
  const Analysis& a = analysed->analysis;
  const std::vector<std::int32_t>& cells = analysed->cells;
  const VoxelAccess& access = analysed->access;
  // A structure the hierarchy reaches within one split needs no search
  // (no sequence is shorter); the others are searched from the k-cut.
  const auto bySplits = scoreHierarchy(a.hierarchy, k, cells.data(), p.truth.data(),
    p.scored.data(), cells.size(), Phantom::StructureCount);
  std::vector<OperationScore> scores;
  for (int s = 1; s <= Phantom::StructureCount; ++s)
  {
    const StructureScore& split = bySplits[static_cast<std::size_t>(s - 1)];
    if (split.splits >= 0 && split.splits <= 1)
    {
      OperationScore known;
      known.operations = split.splits;
      known.f1 = split.f1;
      scores.push_back(known);
      continue;
    }
    scores.push_back(
      scoreOperations(a.hierarchy, k, access, p.truth.data(), p.scored.data(), s, maxOperations));
  }
  return scores;
}

} // namespace gve::testing
