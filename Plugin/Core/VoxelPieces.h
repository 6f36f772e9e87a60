// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Communicator.h"
#include "Connectivity.h"

#include <array>
#include <cstdint>
#include <functional>
#include <new>
#include <type_traits>
#include <vector>

namespace gve
{

/// One rank's piece of a volume that a parallel reader split over MPI ranks:
/// where the rank's grid lies in the whole grid, which of its voxels it
/// counts (every voxel of the volume is counted by exactly one rank; the
/// others hold copies at their borders), and the collectives through which
/// components and refine on every rank give the one-process result.
///
/// The filter implements the collectives with its MPI controller (the core
/// stays free of MPI). Every rank calls them at the same points of an
/// operation and in the same order, and every decision that could end an
/// operation early is taken on their results, so no rank waits for a
/// collective another rank skipped.
struct VoxelPieces
{
  std::array<int, 3> offset{ { 0, 0, 0 } };    ///< of the grid's first voxel in the whole grid
  std::array<int, 3> wholeDims{ { 0, 0, 0 } }; ///< voxels of the whole grid along x, y, z
  /// The voxels this rank counts: [lo, hi) along x, y and z, in grid
  /// indices (an empty range on a rank without voxels).
  std::array<int, 6> counted{ { 0, 0, 0, 0, 0, 0 } };
  /// Element-wise sums over the ranks, in place (equal lengths on every rank).
  std::function<void(std::vector<std::uint64_t>&)> sum;
  /// Element-wise minima over the ranks, in place (maxima: negate).
  std::function<void(std::vector<double>&)> minimum;
  /// Every rank's vector concatenated in rank order, on every rank.
  std::function<void(std::vector<std::uint32_t>&)> gather;
  /// Whether every rank can go on (an all-reduce of ok). sum and minimum
  /// call it first (gather's allGather agrees itself) and throw
  /// CollectiveAbandoned when a rank could not: see collectively().
  std::function<bool(bool)> agree;

  /// Whether this rank counts the voxel at (x, y, z) of its grid.
  bool counts(int x, int y, int z) const
  {
    return x >= counted[0] && x < counted[1] && y >= counted[2] && y < counted[3] &&
           z >= counted[4] && z < counted[5];
  }
  /// The same for a linear index of a grid of the given dimensions.
  bool counts(std::uint32_t v, const std::array<int, 3>& dims) const;
};

/// Runs a section of collectives (an operation on the voxels, their
/// statistics) so that running out of memory on one rank ends it on every
/// rank, instead of leaving the others waiting in the next collective for
/// a rank that left: a rank that catches std::bad_alloc says so once, at the
/// other ranks' next agreement (the next collective's, or the section's
/// last), and rethrows; those ranks throw CollectiveAbandoned. Without
/// pieces (one process, or one rank holding the whole volume) it is fn().
/// Sections must not nest.
template<typename Fn>
auto collectively(const VoxelPieces* pieces, Fn&& fn) -> decltype(fn())
{
  if (!pieces || !pieces->agree)
  {
    return fn();
  }
  try
  {
    if constexpr (std::is_void_v<decltype(fn())>)
    {
      fn();
      if (!pieces->agree(true))
      {
        throw CollectiveAbandoned();
      }
    }
    else
    {
      auto result = fn();
      if (!pieces->agree(true))
      {
        throw CollectiveAbandoned();
      }
      return result;
    }
  }
  catch (const std::bad_alloc&)
  {
    pieces->agree(false);
    throw;
  }
}

/// Whether voxels of a grid, given by linear index mostly in ascending
/// order (voxel lists), are counted by this rank: the row is found once
/// per row rather than per voxel.
class CountedVoxels
{
public:
  CountedVoxels(const VoxelPieces& pieces, const std::array<int, 3>& dims);
  bool operator()(std::uint32_t v)
  {
    if (v < RowBegin || v - RowBegin >= Nx)
    {
      seek(v);
    }
    const std::uint32_t x = v - RowBegin;
    return RowCounted && x >= X0 && x < X1;
  }

private:
  void seek(std::uint32_t v);

  const VoxelPieces& Pieces;
  std::uint32_t Nx, Ny;
  std::uint32_t X0, X1;
  std::uint32_t RowBegin = UINT32_MAX; ///< no row yet: the first call seeks
  bool RowCounted = false;
};

/// The runs (in the whole grid's rows and x) of every rank's counted
/// voxels among the given runs of its own grid: collective. Sorted in scan
/// order, runs that meet on a row (a piece border along x) merged into one,
/// so they are the runs the one-process run would have.
std::vector<VoxelRun> gatherCountedRuns(
  const VoxelPieces& pieces, const std::vector<VoxelRun>& local, const std::array<int, 3>& dims);

/// Appends, as ascending linear indices of this rank's grid (of shape
/// dims), the voxels of a whole-grid run that the grid holds.
void appendHeldVoxels(const VoxelPieces& pieces, const VoxelRun& global,
  const std::array<int, 3>& dims, VoxelIndices& out);

/// How many voxels of the runs of its own grid each rank counts, summed
/// over the ranks (collective).
std::uint64_t countedVoxelCount(
  const VoxelPieces& pieces, const std::vector<VoxelRun>& local, const std::array<int, 3>& dims);

} // namespace gve
