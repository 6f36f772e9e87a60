// SPDX-License-Identifier: BSD-3-Clause
#include "PieceNeighbours.h"
#include "PieceCentres.h"
#include "VoxelPieces.h"

#include <algorithm>

namespace gve
{

namespace
{

/// The face neighbours of voxel v inside the grid, appended to out.
void appendNeighbours(
  std::uint32_t v, const std::array<int, 3>& dims, std::vector<std::uint32_t>& out)
{
  const std::uint32_t nx = static_cast<std::uint32_t>(dims[0]);
  const std::uint32_t ny = static_cast<std::uint32_t>(dims[1]);
  const std::uint32_t nz = static_cast<std::uint32_t>(dims[2]);
  const std::uint32_t slab = nx * ny;
  const std::uint32_t x = v % nx, y = (v / nx) % ny, z = v / slab;
  if (x > 0)
  {
    out.push_back(v - 1);
  }
  if (x + 1 < nx)
  {
    out.push_back(v + 1);
  }
  if (y > 0)
  {
    out.push_back(v - nx);
  }
  if (y + 1 < ny)
  {
    out.push_back(v + nx);
  }
  if (z > 0)
  {
    out.push_back(v - slab);
  }
  if (z + 1 < nz)
  {
    out.push_back(v + slab);
  }
}

bool contains(const VoxelIndices& sorted, std::uint32_t v)
{
  return std::binary_search(sorted.begin(), sorted.end(), v);
}

/// Whether this rank counts voxel v (with the volume in pieces, a ghost
/// voxel is another rank's).
class Counter
{
public:
  explicit Counter(const VoxelAccess& access)
  {
    if (access.pieces)
    {
      Counted.emplace(*access.pieces, access.dims);
    }
  }
  bool operator()(std::uint32_t v) { return !Counted || (*Counted)(v); }

private:
  std::optional<CountedVoxels> Counted;
};

/// The voxels beside `piece` (a face neighbour in it) and not in it,
/// ascending: some 6x its size at most, the work's bound.
std::vector<std::uint32_t> voxelsBeside(const VoxelAccess& access, const VoxelIndices& piece)
{
  std::vector<std::uint32_t> around;
  for (const std::uint32_t v : piece)
  {
    appendNeighbours(v, access.dims, around);
  }
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  around.erase(std::remove_if(
                 around.begin(), around.end(), [&](std::uint32_t w) { return contains(piece, w); }),
    around.end());
  return around;
}

} // namespace

std::optional<std::vector<std::uint64_t>> touchingVoxels(const Exploration& e,
  const VoxelIndices& piece, const std::vector<const VoxelIndices*>& candidates)
{
  const VoxelAccess* access = e.voxelAccess();
  if (!access || !access->unavailable.empty())
  {
    return std::nullopt;
  }
  std::vector<std::uint64_t> counts(candidates.size(), 0);
  if (access->voxelCount() > 0 && !piece.empty())
  {
    const std::vector<std::uint32_t> around = voxelsBeside(*access, piece);
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
      Counter counted(*access);
      for (const std::uint32_t w : around)
      {
        counts[i] += candidates[i] && contains(*candidates[i], w) && counted(w) ? 1 : 0;
      }
    }
  }
  sumOverRanks(*access, counts);
  return counts;
}

std::optional<std::vector<std::uint64_t>> voxelsAround(
  const Exploration& e, const VoxelIndices& piece)
{
  const VoxelAccess* access = e.voxelAccess();
  if (!access || !access->unavailable.empty())
  {
    return std::nullopt;
  }
  std::vector<std::uint64_t> counts(
    static_cast<std::size_t>(e.cellCount()) + e.voxelRegions().size(), 0);
  if (access->voxelCount() > 0 && !piece.empty() && (access->cells16 || access->cells32))
  {
    const std::vector<std::uint32_t> around = voxelsBeside(*access, piece);
    // Each one's region: its cell's histogram region unless a voxel region
    // holds it.
    std::vector<std::int32_t> regionOf(around.size(), -1);
    const auto& table = e.regionOfCell();
    for (std::size_t i = 0; i < around.size(); ++i)
    {
      const std::int32_t c = access->cellOf(around[i]);
      regionOf[i] = c >= 0 && static_cast<std::size_t>(c) < table.size()
                      ? table[static_cast<std::size_t>(c)]
                      : -1;
    }
    for (std::size_t r = 0; r < e.voxelRegions().size(); ++r)
    {
      const VoxelList& voxels = e.voxelRegions()[r].voxels;
      for (std::size_t i = 0; voxels && i < around.size(); ++i)
      {
        if (contains(*voxels, around[i]))
        {
          regionOf[i] = e.cellCount() + static_cast<std::int32_t>(r);
        }
      }
    }
    Counter counted(*access);
    for (std::size_t i = 0; i < around.size(); ++i)
    {
      if (regionOf[i] >= 0 && counted(around[i]))
      {
        ++counts[static_cast<std::size_t>(regionOf[i])];
      }
    }
  }
  sumOverRanks(*access, counts);
  return counts;
}

} // namespace gve
