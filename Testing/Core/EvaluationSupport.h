// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Evaluation.h"
#include "Heights.h"
#include "Phantom.h"
#include "Weights.h"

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
