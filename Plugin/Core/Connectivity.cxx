// SPDX-License-Identifier: BSD-3-Clause
#include "Connectivity.h"

#include <algorithm>
#include <numeric>

namespace gve
{

std::vector<VoxelRun> runsOfVoxels(const std::uint32_t* voxels, std::size_t count, int nx)
{
  std::vector<VoxelRun> runs;
  const std::uint32_t w = static_cast<std::uint32_t>(std::max(1, nx));
  for (std::size_t i = 0; i < count;)
  {
    const std::uint32_t row = voxels[i] / w, x0 = voxels[i] % w;
    // Consecutive indices on the same row continue the run (the row's end
    // once per run: no division per voxel).
    const std::uint64_t end = std::uint64_t(voxels[i]) + (w - x0);
    std::size_t j = i + 1;
    while (j < count && voxels[j] == voxels[j - 1] + 1 && voxels[j] < end)
    {
      ++j;
    }
    runs.push_back(VoxelRun{ row, x0, x0 + static_cast<std::uint32_t>(j - i) });
    i = j;
  }
  return runs;
}

namespace
{

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t a)
{
  while (parent[a] != a)
  {
    parent[a] = parent[parent[a]]; // path halving
    a = parent[a];
  }
  return a;
}

void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b)
{
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  // The lower run index is the root: the component's first run in scan order.
  if (a < b)
  {
    parent[b] = a;
  }
  else if (b < a)
  {
    parent[a] = b;
  }
}

/// Unites the touching runs of two rows (each sorted by x): face neighbours
/// across rows share an x; with reach 1, also the runs one x apart (edge
/// and corner neighbours).
void uniteRows(const std::vector<VoxelRun>& runs, std::size_t a0, std::size_t a1, std::size_t b0,
  std::size_t b1, std::vector<std::uint32_t>& parent, std::uint32_t reach)
{
  std::size_t i = a0, j = b0;
  while (i < a1 && j < b1)
  {
    if (runs[i].x0 < runs[j].x1 + reach && runs[j].x0 < runs[i].x1 + reach)
    {
      unite(parent, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
    // Advance the run that ends first; the other may overlap the next one.
    if (runs[i].x1 < runs[j].x1)
    {
      ++i;
    }
    else
    {
      ++j;
    }
  }
}

} // namespace

Components connectedComponents(
  const std::vector<VoxelRun>& runs, const std::array<int, 3>& dims, int connectivity)
{
  Components out;
  const std::size_t n = runs.size();
  if (n == 0)
  {
    return out;
  }
  const std::uint32_t ny = static_cast<std::uint32_t>(std::max(1, dims[1]));
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  // The runs of each row; rows without runs are skipped.
  std::vector<std::size_t> rowBegin, rowEnd;
  std::vector<std::uint32_t> rowOf;
  for (std::size_t i = 0; i < n;)
  {
    std::size_t j = i + 1;
    while (j < n && runs[j].row == runs[i].row)
    {
      ++j;
    }
    rowOf.push_back(runs[i].row);
    rowBegin.push_back(i);
    rowEnd.push_back(j);
    i = j;
  }
  // Neighbour rows earlier in scan order: y - 1 (same z) and z - 1 (same
  // y); with 26-connectivity also (y - 1, z - 1) and (y + 1, z - 1), and
  // runs one x apart touch. Found by binary search in the (ascending) list
  // of rows.
  const bool all = connectivity == 26;
  const std::uint32_t reach = all ? 1 : 0;
  for (std::size_t r = 0; r < rowOf.size(); ++r)
  {
    const std::uint32_t row = rowOf[r], y = row % ny;
    const bool below = row >= ny;
    const std::uint32_t previous[4] = { y > 0 ? row - 1 : UINT32_MAX, below ? row - ny : UINT32_MAX,
      all && below && y > 0 ? row - ny - 1 : UINT32_MAX,
      all && below && y + 1 < ny ? row - ny + 1 : UINT32_MAX };
    for (const std::uint32_t p : previous)
    {
      if (p == UINT32_MAX)
      {
        continue;
      }
      const auto it =
        std::lower_bound(rowOf.begin(), rowOf.begin() + static_cast<std::ptrdiff_t>(r), p);
      if (it != rowOf.begin() + static_cast<std::ptrdiff_t>(r) && *it == p)
      {
        const std::size_t q = static_cast<std::size_t>(it - rowOf.begin());
        uniteRows(runs, rowBegin[r], rowEnd[r], rowBegin[q], rowEnd[q], parent, reach);
      }
    }
  }
  // Roots in scan order, then numbered by size (largest first, stable).
  std::vector<std::uint32_t> rootIndex(n, UINT32_MAX);
  std::vector<std::uint64_t> size;
  out.componentOfRun.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint32_t root = findRoot(parent, static_cast<std::uint32_t>(i));
    if (rootIndex[root] == UINT32_MAX)
    {
      rootIndex[root] = static_cast<std::uint32_t>(size.size());
      size.push_back(0);
    }
    out.componentOfRun[i] = rootIndex[root];
    size[rootIndex[root]] += runs[i].x1 - runs[i].x0;
  }
  std::vector<std::uint32_t> order(size.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
    [&](std::uint32_t a, std::uint32_t b) { return size[a] > size[b]; });
  std::vector<std::uint32_t> rank(size.size());
  out.voxels.resize(size.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    rank[order[i]] = static_cast<std::uint32_t>(i);
    out.voxels[i] = size[order[i]];
  }
  for (auto& c : out.componentOfRun)
  {
    c = rank[c];
  }
  return out;
}

} // namespace gve
