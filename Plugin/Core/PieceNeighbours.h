// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Exploration.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace gve
{

/// What lies beside a piece of voxels (face neighbours): how carry-over
/// finds an object's outer layer around its body (CarryOver.h,
/// CarryOverLayerWrap). Lists are ascending linear indices of e's grid (a
/// voxel region's, a trial run's); with the volume in pieces under MPI,
/// this rank's grid, whose ghost layer gives the neighbours across a piece
/// border. Both count each voxel once over the ranks and are collective as
/// voxelRegionCentres (PieceCentres.h): every rank calls them alike and
/// gets the same counts (a rank that follows the one holding the volume,
/// with no lists of its own, gets the holder's). Nothing when e has no
/// voxels to read. The work is in the size of the lists, not of the grid.

/// Per candidate list, how many of its voxels lie beside `piece` (a face
/// neighbour in it) without being in it.
std::optional<std::vector<std::uint64_t>> touchingVoxels(const Exploration& e,
  const VoxelIndices& piece, const std::vector<const VoxelIndices*>& candidates);

/// Per region id of e (histogram regions, then voxel regions), how many of
/// its voxels have a face neighbour in `piece` without being in it: what
/// wraps the piece.
std::optional<std::vector<std::uint64_t>> voxelsAround(
  const Exploration& e, const VoxelIndices& piece);

} // namespace gve
