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
  /// How far its voxels lie from `at`: the root of their mean squared
  /// distance, in the same shares of the grid (a compact piece's is small;
  /// a region scattered over several objects' boundaries has a large one).
  double spread = 0.0;
};

/// Counts of this rank's counted voxels made every rank's, in place (equal
/// lengths on every rank): summed over the ranks with the volume in
/// pieces, the holder's on every rank with one rank holding it, unchanged
/// in one process. Collective.
void sumOverRanks(const VoxelAccess& access, std::vector<std::uint64_t>& counts);

/// The centres of the given voxel regions of e, or nothing when e has no
/// voxels to read. Collective under MPI: every rank calls it with the same
/// regions at the same point (with the volume in pieces the ranks' counted
/// voxels are summed; with one rank holding the volume its sums are
/// shared), and every rank gets the same answer.
std::optional<std::vector<PieceCentre>> voxelRegionCentres(
  const Exploration& e, const std::vector<std::int32_t>& regions);

/// Where each histogram cell's voxels lie in the whole grid: per cell,
/// integer sums of its voxels' positions and their squares (in cell
/// order), and the whole grid's voxels along each axis. They
/// change only with the analysis (which cell each voxel lies in).
struct CellPlaces
{
  std::vector<std::uint64_t> sums;
  std::array<int, 3> whole{ { 0, 0, 0 } };
};

/// The places of e's cells, or nothing when e has no voxels to read.
/// Collective under MPI, as voxelRegionCentres: one pass over the voxels.
std::optional<CellPlaces> cellPlaces(const Exploration& e);

/// Where the voxels of the cells of each histogram region lie (those that
/// components and refine took from it included), from places: indexed by
/// region id (0 .. cellCount - 1).
std::vector<PieceCentre> histogramRegionCentres(const Exploration& e, const CellPlaces& places);

/// The ids of e's voxel regions (components, refine), ascending.
std::vector<std::int32_t> voxelRegionIds(const Exploration& e);

/// How far apart two centres are, in shares of the grid.
double centreDistance(const std::array<double, 3>& a, const std::array<double, 3>& b);

} // namespace gve
