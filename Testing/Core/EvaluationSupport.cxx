// SPDX-License-Identifier: BSD-3-Clause
#include "EvaluationSupport.h"

#include "Analysis.h"
#include "Evaluation.h"
#include "Labeling.h"
#include "Histogram.h"
#include "VoxelRegions.h"

#include <cmath>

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

namespace
{

/// The phantom's analysis under c and the cell of every voxel.
Analysis analysePhantom(const Phantom& p, const Configuration& c, std::vector<std::int32_t>& cells)
{
  Grid g;
  g.dims = { p.n, p.n, p.n };
  cells.resize(p.values.size());
  VoxelTally tally;
  const auto h = buildHistogram<std::uint8_t>(
    g, p.values.data(), nullptr, HistogramOptions{}, cells.data(), tally);
  Analysis a = analyzeHistogram(h, c.heights, c.weights);
  relabelInPlace(cells.data(), cells.size(), a.segmentation.cellOfBin);
  return a;
}

} // namespace

std::vector<StructureScore> evaluatePhantom(
  const Phantom& p, const Configuration& c, int k, std::vector<double>* reachable)
{
  std::vector<std::int32_t> cells;
  const Analysis a = analysePhantom(p, c, cells);
  if (reachable)
  {
    *reachable = reachableF1(a.hierarchy.cellCount, cells.data(), p.truth.data(), p.scored.data(),
      cells.size(), Phantom::StructureCount);
  }
  return scoreHierarchy(a.hierarchy, k, cells.data(), p.truth.data(), p.scored.data(), cells.size(),
    Phantom::StructureCount);
}

std::vector<OperationScore> evaluatePhantomOperations(
  const Phantom& p, const Configuration& c, int k, int maxOperations)
{
  Grid g;
  g.dims = { p.n, p.n, p.n };
  std::vector<std::int32_t> cells(p.values.size());
  VoxelTally tally;
  const auto h = buildHistogram<std::uint8_t>(
    g, p.values.data(), nullptr, HistogramOptions{}, cells.data(), tally);
  const auto a = analyzeHistogram(h, c.heights, c.weights);
  relabelInPlace(cells.data(), cells.size(), a.segmentation.cellOfBin);
  // The voxels as the filter gives them to the core: cell ids, and the
  // value and gradient magnitude (the histogram's stencil) of listed voxels.
  VoxelOperationCache cache;
  VoxelAccess access;
  access.dims = g.dims;
  access.cells32 = cells.data();
  access.cache = &cache;
  access.refine.integerX = true;
  access.refine.heights = c.heights;
  access.refine.weights = c.weights;
  const detail::GradientStencil<std::uint8_t> stencil(g, p.values.data());
  access.sample = [&](const VoxelIndices& voxels, VoxelSamples& x, VoxelSamples& y)
  {
    x.resize(voxels.size());
    y.resize(voxels.size());
    const std::size_t n = static_cast<std::size_t>(p.n);
    for (std::size_t i = 0; i < voxels.size(); ++i)
    {
      const std::size_t v = voxels[i];
      const int ijk[3] = { static_cast<int>(v % n), static_cast<int>(v / n % n), static_cast<int>(v / (n * n)) };
      x[i] = p.values[v];
      y[i] = std::sqrt(stencil.magnitudeSquared(v, ijk));
    }
  };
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
    scores.push_back(scoreOperations(
      a.hierarchy, k, access, p.truth.data(), p.scored.data(), s, maxOperations));
  }
  return scores;
}

} // namespace gve::testing
