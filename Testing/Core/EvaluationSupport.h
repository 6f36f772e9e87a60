// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Analysis.h"
#include "Evaluation.h"
#include "Exploration.h"
#include "Heights.h"
#include "Phantom.h"
#include "VoxelRegions.h"
#include "Weights.h"

#include <memory>
#include <string>
#include <vector>

namespace gve::testing
{

struct Configuration
{
  std::string name;
  WeightOptions weights;
  HeightOptions heights;
};

/// The configurations compared in docs/exploration-quality.md.
std::vector<Configuration> standardConfigurations();

/// Scores of one phantom under one configuration (k = 6); with reachable,
/// also the best F1 any union of its histogram cells reaches per structure.
std::vector<StructureScore> evaluatePhantom(
  const Phantom& p, const Configuration& c, int k = 6, std::vector<double>* reachable = nullptr);

/// Fewest operations of any kind (split, components, refine; see
/// gve::scoreOperations) per structure of one phantom, from the k = 6 cut.
std::vector<OperationScore> evaluatePhantomOperations(
  const Phantom& p, const Configuration& c, int k = 6, int maxOperations = 3);

/// A phantom analysed as the filter analyses a volume: its histogram, the
/// analysis, every voxel's cell and the voxel access components and refine
/// read (which points into this object: keep it alive and in place).
struct AnalysedPhantom
{
  const Phantom* phantom = nullptr;
  Histogram2D histogram;
  Analysis analysis;
  std::vector<std::int32_t> cells;
  VoxelOperationCache cache;
  VoxelAccess access;
};
std::unique_ptr<AnalysedPhantom> analysePhantom(const Phantom& p, const Configuration& c);

/// Operations from exploration e's start that isolate each structure listed
/// (greedy splits and components while its best region's F1 rises), then
/// per structure the regions a user would keep for it (by precision, while
/// the union's F1 rises); every other region deleted. Applied to e.
/// Returns, per structure, the regions kept for it.
std::vector<std::vector<std::int32_t>> isolateStructures(
  Exploration& e, const AnalysedPhantom& a, const std::vector<int>& structures);

/// The best F1 any union of the regions reaches for one structure (scored
/// voxels only): what a partition into regions allows at most.
double unionF1(const std::vector<std::int32_t>& regionOfVoxel, const Phantom& p, int s);

/// F1 of a set of regions against one structure (scored voxels only).
double regionsF1(const std::vector<std::int32_t>& regionOfVoxel,
  const std::vector<std::int32_t>& regions, const Phantom& p, int structure);

/// The phantom family of docs/exploration-quality.md: 12 volumes, 64^3 to
/// 160^3, noise 3 to 12, several seeds.
struct PhantomCase
{
  int n;
  double noise;
  unsigned seed;
};
std::vector<PhantomCase> phantomFamily();

} // namespace gve::testing
