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

/// Scores of one phantom under one configuration (k = 6).
std::vector<StructureScore> evaluatePhantom(const Phantom& p, const Configuration& c, int k = 6);

} // namespace gve::testing
