// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "LargeBuffer.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// A run of voxels [x0, x1) on one row (row = y + ny * z) of a grid: the
/// unit connected components are found on. A region of a CT is long
/// stretches of voxels, so runs are ~10-100x fewer than voxels, and a run
/// list needs no per-voxel mask.
struct VoxelRun
{
  std::uint32_t row = 0;
  std::uint32_t x0 = 0;
  std::uint32_t x1 = 0;
};

/// Ascending linear voxel indices (x fastest): a region made of voxels.
using VoxelIndices = LargeVector<std::uint32_t>;

/// Runs of a sorted list of linear voxel indices, in scan order.
std::vector<VoxelRun> runsOfVoxels(const std::uint32_t* voxels, std::size_t count, int nx);
template<typename Container>
std::vector<VoxelRun> runsOfVoxels(const Container& voxels, int nx)
{
  return runsOfVoxels(voxels.data(), voxels.size(), nx);
}

/// Appends the voxel indices of a run (ascending when the runs are in
/// scan order).
template<typename Container>
void appendVoxelsOfRun(const VoxelRun& run, int nx, Container& out)
{
  const std::uint32_t base = run.row * static_cast<std::uint32_t>(nx);
  for (std::uint32_t x = run.x0; x < run.x1; ++x)
  {
    out.push_back(base + x);
  }
}

/// The connected components of a set of runs given in scan order: per
/// run its component, components numbered by voxel count, largest first
/// (ties: the one that starts first in scan order).
struct Components
{
  std::vector<std::uint32_t> componentOfRun;
  std::vector<std::uint64_t> voxels; ///< per component
};

/// connectivity: 6 (faces) or 26 (faces, edges and corners).
Components connectedComponents(
  const std::vector<VoxelRun>& runs, const std::array<int, 3>& dims, int connectivity = 6);

} // namespace gve
