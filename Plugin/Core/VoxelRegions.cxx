// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelRegions.h"

#include "Analysis.h"
#include "Binning.h"
#include "Exploration.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

namespace gve
{

const std::vector<VoxelList>* VoxelOperationCache::find(const std::string& key)
{
  for (auto it = Entries.begin(); it != Entries.end(); ++it)
  {
    if (it->first == key)
    {
      Entries.splice(Entries.begin(), Entries, it);
      return &Entries.front().second;
    }
  }
  return nullptr;
}

void VoxelOperationCache::store(const std::string& key, std::vector<VoxelList> result)
{
  Entries.emplace_front(key, std::move(result));
  while (Entries.size() > Capacity)
  {
    Entries.pop_back();
  }
}

namespace
{

template<typename Label>
void rowRuns(const Label* cells, std::size_t rowBegin, std::size_t rowEnd, int nx,
  const std::vector<std::uint8_t>& inCell, const std::vector<std::uint64_t>& taken,
  std::vector<VoxelRun>& out)
{
  const std::size_t cellCount = inCell.size();
  const bool anyTaken = !taken.empty();
  for (std::size_t row = rowBegin; row < rowEnd; ++row)
  {
    const std::size_t base = row * static_cast<std::size_t>(nx);
    const Label* line = cells + base;
    int x = 0;
    while (x < nx)
    {
      auto member = [&](int i)
      {
        const auto c = static_cast<std::int64_t>(line[i]);
        if (c < 0 || static_cast<std::size_t>(c) >= cellCount || !inCell[static_cast<std::size_t>(c)])
        {
          return false;
        }
        const std::size_t v = base + static_cast<std::size_t>(i);
        return !anyTaken || !((taken[v >> 6] >> (v & 63)) & 1u);
      };
      while (x < nx && !member(x))
      {
        ++x;
      }
      if (x == nx)
      {
        break;
      }
      const int x0 = x;
      while (x < nx && member(x))
      {
        ++x;
      }
      out.push_back(VoxelRun{ static_cast<std::uint32_t>(row), static_cast<std::uint32_t>(x0),
        static_cast<std::uint32_t>(x) });
    }
  }
}

} // namespace

std::vector<VoxelRun> cellRuns(
  const VoxelAccess& access, const std::vector<std::uint8_t>& inCell, const std::vector<std::uint64_t>& taken)
{
  const int nx = access.dims[0];
  const std::size_t rows = static_cast<std::size_t>(access.dims[1]) * static_cast<std::size_t>(access.dims[2]);
  // Contiguous row chunks per worker, concatenated in order: scan order.
  const unsigned workers = workerCount();
  std::vector<std::vector<VoxelRun>> parts(std::max(1u, workers));
  parallelFor(0, rows,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      if (access.cells16)
      {
        rowRuns(access.cells16, b, e, nx, inCell, taken, parts[w]);
      }
      else if (access.cells32)
      {
        rowRuns(access.cells32, b, e, nx, inCell, taken, parts[w]);
      }
    },
    workers);
  std::vector<VoxelRun> runs;
  std::size_t total = 0;
  for (const auto& p : parts)
  {
    total += p.size();
  }
  runs.reserve(total);
  for (const auto& p : parts)
  {
    runs.insert(runs.end(), p.begin(), p.end());
  }
  return runs;
}

std::vector<std::pair<std::int32_t, std::uint64_t>> cellsOfVoxels(
  const VoxelAccess& access, const std::vector<std::uint32_t>& voxels)
{
  std::map<std::int32_t, std::uint64_t> counts;
  for (const std::uint32_t v : voxels)
  {
    ++counts[access.cellOf(v)];
  }
  return { counts.begin(), counts.end() };
}

std::vector<std::vector<std::uint32_t>> refineVoxels(const std::vector<std::uint32_t>& voxels,
  const std::vector<double>& x, const std::vector<double>& y, const RefineSettings& settings, int k)
{
  std::vector<std::vector<std::uint32_t>> groups;
  if (voxels.empty() || x.size() != voxels.size() || y.size() != voxels.size())
  {
    return groups;
  }
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (std::size_t i = 0; i < voxels.size(); ++i)
  {
    if (std::isfinite(x[i]) && std::isfinite(y[i]))
    {
      xmin = std::min(xmin, x[i]);
      xmax = std::max(xmax, x[i]);
      ymin = std::min(ymin, y[i]);
      ymax = std::max(ymax, y[i]);
    }
  }
  if (!(xmin <= xmax))
  {
    return groups;
  }
  // The region's own ranges, at the analysis's bin counts: finer bins
  // where the region lies, which is what lets a shoulder of the whole
  // histogram become a peak of its own.
  Histogram2D h;
  h.x = AxisBinning::fromRange(xmin, xmax, settings.binsX, settings.integerX);
  h.y = AxisBinning::fromRange(ymin, ymax, settings.binsY, false);
  h.counts.assign(static_cast<std::size_t>(h.nx()) * static_cast<std::size_t>(h.ny()), 0);
  const BinLookup bx(h.x), by(h.y);
  std::vector<std::int32_t> binOfVoxel(voxels.size(), -1);
  for (std::size_t i = 0; i < voxels.size(); ++i)
  {
    const int i0 = bx(x[i]), j0 = by(y[i]);
    if (i0 >= 0 && j0 >= 0)
    {
      binOfVoxel[i] = j0 * h.nx() + i0;
      ++h.counts[static_cast<std::size_t>(binOfVoxel[i])];
    }
  }
  const Analysis a = analyzeHistogram(h, settings.heights, settings.weights);
  if (a.hierarchy.cellCount < 2)
  {
    return groups;
  }
  const Exploration cut(a.hierarchy, std::max(2, k));
  const auto regions = cut.regions();
  std::vector<std::int32_t> groupOfRegion(static_cast<std::size_t>(a.hierarchy.cellCount), -1);
  for (std::size_t g = 0; g < regions.size(); ++g)
  {
    groupOfRegion[static_cast<std::size_t>(regions[g])] = static_cast<std::int32_t>(g);
  }
  groups.resize(regions.size());
  std::vector<std::uint32_t> unbinned;
  for (std::size_t i = 0; i < voxels.size(); ++i)
  {
    const std::int32_t cell =
      binOfVoxel[i] >= 0 ? a.segmentation.cellOfBin[static_cast<std::size_t>(binOfVoxel[i])] : -1;
    const std::int32_t g = cell >= 0
      ? groupOfRegion[static_cast<std::size_t>(cut.regionOfCell()[static_cast<std::size_t>(cell)])]
      : -1;
    (g >= 0 ? groups[static_cast<std::size_t>(g)] : unbinned).push_back(voxels[i]);
  }
  groups.erase(std::remove_if(groups.begin(), groups.end(), [](const auto& g) { return g.empty(); }),
    groups.end());
  std::stable_sort(groups.begin(), groups.end(),
    [](const auto& a, const auto& b) { return a.size() > b.size(); });
  if (!groups.empty() && !unbinned.empty())
  {
    // Voxels without a bin (non-finite values) stay with the largest group.
    std::vector<std::uint32_t> merged;
    std::merge(groups[0].begin(), groups[0].end(), unbinned.begin(), unbinned.end(),
      std::back_inserter(merged));
    groups[0].swap(merged);
  }
  return groups;
}

} // namespace gve
