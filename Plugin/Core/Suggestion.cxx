// SPDX-License-Identifier: BSD-3-Clause
#include "Suggestion.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gve
{

StartAppearance suggestStart(const Hierarchy& hierarchy, const std::vector<Cell>& cells, int nx,
  std::int32_t k, StartMode mode)
{
  StartAppearance start;
  const std::size_t n = cells.size();
  if (mode == StartMode::Opaque || n == 0 || nx <= 0 ||
      static_cast<std::int32_t>(n) != hierarchy.cellCount)
  {
    return start;
  }
  const Exploration cut(hierarchy, k);
  const auto regions = cut.regions();
  const auto voxels = regionVoxelCounts(cells, cut);
  const std::uint64_t total = std::accumulate(voxels.begin(), voxels.end(), std::uint64_t{ 0 });
  // A region's id is its cell with the highest maximum: its peak.
  auto peakValue = [&](std::int32_t r) { return cells[r].maximumBin % nx; };
  std::vector<std::int32_t> byValue(regions);
  std::stable_sort(byValue.begin(), byValue.end(),
    [&](std::int32_t a, std::int32_t b) { return peakValue(a) < peakValue(b); });

  // With a single region there is nothing to see past: no background.
  std::int32_t background = -1;
  for (const std::int32_t r : byValue)
  {
    if (regions.size() > 1 && total > 0 && 10 * voxels[r] >= total)
    {
      background = r;
      break;
    }
  }
  if (background < 0 && regions.size() > 1)
  {
    background = byValue.front();
  }

  std::vector<double> regionOpacity(n, 1.0);
  std::vector<std::int32_t> shown;
  for (const std::int32_t r : byValue)
  {
    if (r != background)
    {
      shown.push_back(r);
    }
  }
  for (std::size_t i = 0; i < shown.size(); ++i)
  {
    const double rank = shown.size() > 1 ? static_cast<double>(i) / (shown.size() - 1) : 1.0;
    const double absorbed = 0.5 + (0.995 - 0.5) * rank * rank;
    const double depth = std::max(1.0, std::cbrt(static_cast<double>(voxels[shown[i]])));
    const double alpha = 1.0 - std::pow(1.0 - absorbed, 1.0 / depth);
    regionOpacity[shown[i]] = std::clamp(alpha, 0.005, 1.0);
  }
  start.opacity.resize(n);
  start.deleted.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c)
  {
    const std::int32_t r = cut.regionOfCell()[c];
    start.opacity[c] = regionOpacity[r];
    start.deleted[c] = r == background ? 1 : 0;
  }
  return start;
}

} // namespace gve
