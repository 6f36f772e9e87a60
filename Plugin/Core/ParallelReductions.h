// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Communicator.h"
#include "RegionStatistics.h"
#include "Volume.h"
#include "VoxelPieces.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// The range over all ranks (min and max reduced; ranks without a valid
/// range take no part in it).
ValueRange reduceRange(Communicator& ranks, const ValueRange& local);

/// Sums the histogram counts and the voxel tally over all ranks.
void reduceCounts(Communicator& ranks, std::vector<std::uint64_t>& counts, VoxelTally& tally);

/// Merges the per-cell moments of all ranks (sums add, bounds reduce).
/// (section: the collective section it runs in, if any, whose agreement it
/// joins once its buffers are allocated; see collectively().)
void reduceMoments(
  Communicator& ranks, std::vector<CellMoments>& moments, const VoxelPieces* section = nullptr);

/// The Materials start's run starts (countRunStarts) agreed over the ranks:
/// summed over the pieces of a parallel reader (inPieces), else rank 0's
/// (it holds the whole volume), so every rank starts from the same regions.
void agreeRunStarts(Communicator& ranks, std::vector<std::uint64_t>& starts, bool inPieces);

/// This rank's piece for components and refine: where the grid over
/// gridExtent lies in the whole extent, the box it counts, and the
/// collectives through ranks (which must outlive the result).
VoxelPieces voxelPieces(Communicator& ranks, const int gridExtent[6], const int wholeExtent[6],
  const std::array<int, 6>& counted);

} // namespace gve
