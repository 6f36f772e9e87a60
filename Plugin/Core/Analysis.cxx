// SPDX-License-Identifier: BSD-3-Clause
#include "Analysis.h"

namespace gve
{

Analysis analyzeHistogram(const Histogram2D& histogram, const HeightOptions& heightOptions,
  const WeightOptions& weightOptions)
{
  Analysis a;
  const auto heights =
    computeHeights(histogram.counts, histogram.nx(), histogram.ny(), heightOptions);
  a.segmentation = segmentHistogram(histogram.counts, heights, histogram.nx(), histogram.ny());
  a.edges = buildCellGraph(a.segmentation, weightOptions.saddle);
  a.hierarchy = buildHierarchy(a.segmentation, a.edges, weightOptions);
  return a;
}

} // namespace gve
