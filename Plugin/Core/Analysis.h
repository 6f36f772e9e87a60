// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "CellGraph.h"
#include "Heights.h"
#include "Hierarchy.h"
#include "Histogram.h"
#include "Segmentation.h"

#include <vector>

namespace gve
{

/// Everything computed from a histogram, in pipeline order. It does not
/// depend on k or on the user's operations, so callers cache it.
struct Analysis
{
  Segmentation segmentation;
  std::vector<CellEdge> edges;
  Hierarchy hierarchy;
};

/// Heights, cells, graph and the merge history of one histogram. The
/// segmentation's cells get their voxel counts from the histogram.
Analysis analyzeHistogram(const Histogram2D& histogram, const HeightOptions& heightOptions,
  const WeightOptions& weightOptions);

} // namespace gve
