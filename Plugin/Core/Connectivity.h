// SPDX-License-Identifier: BSD-3-Clause
#pragma once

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

/// Runs of a sorted list of linear voxel indices (x fastest), in scan order.
std::vector<VoxelRun> runsOfVoxels(const std::vector<std::uint32_t>& voxels, int nx);

/// The voxel indices of runs, ascending when the runs are in scan order.
void appendVoxelsOfRun(const VoxelRun& run, int nx, std::vector<std::uint32_t>& out);

/// The 6-connected components of a set of runs given in scan order: per
/// run its component, components numbered by voxel count, largest first
/// (ties: the one that starts first in scan order).
struct Components
{
  std::vector<std::uint32_t> componentOfRun;
  std::vector<std::uint64_t> voxels; ///< per component
};

Components connectedComponents(const std::vector<VoxelRun>& runs, const std::array<int, 3>& dims);

} // namespace gve
