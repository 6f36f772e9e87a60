// SPDX-License-Identifier: BSD-3-Clause
#include "EvaluationSupport.h"

#include "Analysis.h"
#include "Evaluation.h"
#include "Labeling.h"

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
  Grid g;
  g.dims = { p.n, p.n, p.n };
  std::vector<std::int32_t> cells(p.values.size());
  VoxelTally tally;
  const auto h = buildHistogram<std::uint8_t>(
    g, p.values.data(), nullptr, HistogramOptions{}, cells.data(), tally);
  const auto a = analyzeHistogram(h, c.heights, c.weights);
  relabelInPlace(cells.data(), cells.size(), a.segmentation.cellOfBin);
  if (reachable)
  {
    *reachable = reachableF1(a.hierarchy.cellCount, cells.data(), p.truth.data(), p.scored.data(),
      cells.size(), Phantom::StructureCount);
  }
  return scoreHierarchy(a.hierarchy, k, cells.data(), p.truth.data(), p.scored.data(), cells.size(),
    Phantom::StructureCount);
}

} // namespace gve::testing
