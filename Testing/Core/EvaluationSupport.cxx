// SPDX-License-Identifier: BSD-3-Clause
#include "EvaluationSupport.h"

#include "Analysis.h"
#include "Labeling.h"

namespace gve::testing
{

std::vector<Configuration> standardConfigurations()
{
  const HeightOptions logSmooth{ HeightScale::Log, 1.0 };
  const HeightOptions logRaw{ HeightScale::Log, 0.0 };
  const HeightOptions linearSmooth{ HeightScale::Linear, 1.0 };
  const HeightOptions linearRaw{ HeightScale::Linear, 0.0 };
  return {
    { "all three factors, log, sigma 1 (default)", { true, true, true }, logSmooth },
    { "persistence only (Wang), log, sigma 1", { false, false, false }, logSmooth },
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

std::vector<StructureScore> evaluatePhantom(const Phantom& p, const Configuration& c, int k)
{
  Grid g;
  g.dims = { p.n, p.n, p.n };
  std::vector<std::int32_t> cells(p.values.size());
  VoxelTally tally;
  const auto h = buildHistogram<std::uint8_t>(
    g, p.values.data(), nullptr, HistogramOptions{}, cells.data(), tally);
  const auto a = analyzeHistogram(h, c.heights, c.weights);
  relabelInPlace(cells.data(), cells.size(), a.segmentation.cellOfBin);
  return scoreHierarchy(a.hierarchy, k, cells.data(), p.truth.data(), p.scored.data(), cells.size(),
    Phantom::StructureCount);
}

} // namespace gve::testing
