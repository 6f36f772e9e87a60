// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Exploration.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace gve
{

/// Where a region made of voxels lies: its voxel count and the mean of its
/// voxels' positions in the whole grid, each axis as a share of the grid
/// (0: the first voxel's centre side, 1: the last's), so that volumes of
/// other sizes compare.
struct PieceCentre
{
  std::uint64_t voxels = 0;
  std::array<double, 3> at{ { 0.0, 0.0, 0.0 } };
};

/// The centres of the given voxel regions of e, or nothing when e has no
/// voxels to read. Collective under MPI: every rank calls it with the same
/// regions at the same point (with the volume in pieces the ranks' counted
/// voxels are summed; with one rank holding the volume its sums are
/// shared), and every rank gets the same answer.
std::optional<std::vector<PieceCentre>> voxelRegionCentres(
  const Exploration& e, const std::vector<std::int32_t>& regions);

/// The ids of e's voxel regions (components, refine), ascending.
std::vector<std::int32_t> voxelRegionIds(const Exploration& e);

/// How far apart two centres are, in shares of the grid.
double centreDistance(const std::array<double, 3>& a, const std::array<double, 3>& b);

} // namespace gve
