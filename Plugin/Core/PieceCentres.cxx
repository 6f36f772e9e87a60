// SPDX-License-Identifier: BSD-3-Clause
#include "PieceCentres.h"

#include <algorithm>
#include <cmath>

namespace gve
{

std::optional<std::vector<PieceCentre>> voxelRegionCentres(
  const Exploration& e, const std::vector<std::int32_t>& regions)
{
  const VoxelAccess* access = e.voxelAccess();
  if (!access || !access->unavailable.empty())
  {
    return std::nullopt;
  }
  const VoxelPieces* pieces = access->pieces ? &*access->pieces : nullptr;
  std::array<int, 3> whole = pieces ? pieces->wholeDims : access->dims;
  const std::array<int, 3> offset = pieces ? pieces->offset : std::array<int, 3>{ { 0, 0, 0 } };
  const std::uint64_t nx = static_cast<std::uint64_t>(std::max(access->dims[0], 1));
  const std::uint64_t ny = static_cast<std::uint64_t>(std::max(access->dims[1], 1));
  // Integer sums (count, x, y, z) per region: exact, and summed over the
  // ranks in the same order everywhere.
  std::vector<std::uint64_t> sums(4 * regions.size(), 0);
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    if (!e.isVoxelRegion(regions[i]) || !e.voxelRegion(regions[i]).voxels)
    {
      continue;
    }
    const VoxelIndices& voxels = *e.voxelRegion(regions[i]).voxels;
    std::uint64_t* sum = &sums[4 * i];
    if (pieces && !voxels.empty())
    {
      CountedVoxels counted(*pieces, access->dims);
      for (const std::uint32_t v : voxels)
      {
        if (counted(v)) // (not a copy of a voxel another rank counts)
        {
          sum[0] += 1;
          sum[1] += v % nx + static_cast<std::uint64_t>(offset[0]);
          sum[2] += (v / nx) % ny + static_cast<std::uint64_t>(offset[1]);
          sum[3] += v / (nx * ny) + static_cast<std::uint64_t>(offset[2]);
        }
      }
      continue;
    }
    // One process: by runs along x (a list is mostly runs), so that the
    // divisions are per run, not per voxel.
    for (std::size_t a = 0; a < voxels.size();)
    {
      const std::uint64_t row = voxels[a] / nx, x0 = voxels[a] - row * nx;
      std::size_t b = a + 1;
      while (b < voxels.size() && voxels[b] == voxels[b - 1] + 1 && x0 + (b - a) < nx)
      {
        ++b;
      }
      const std::uint64_t n = b - a;
      sum[0] += n;
      sum[1] += n * x0 + n * (n - 1) / 2;
      sum[2] += n * (row % ny);
      sum[3] += n * (row / ny);
      a = b;
    }
  }
  if (pieces && pieces->sum)
  {
    pieces->sum(sums);
  }
  else if (access->agree && access->fromHolder)
  {
    // A rank that follows the holder has no grid of its own: the holder's
    // dimensions come with its sums.
    for (const int d : whole)
    {
      sums.push_back(static_cast<std::uint64_t>(std::max(d, 0)));
    }
    access->fromHolder(sums);
    for (int a = 0; a < 3; ++a)
    {
      whole[static_cast<std::size_t>(a)] = static_cast<int>(sums[4 * regions.size() + a]);
    }
  }
  std::vector<PieceCentre> out(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    out[i].voxels = sums[4 * i];
    for (int a = 0; a < 3 && sums[4 * i] > 0; ++a)
    {
      const double mean =
        static_cast<double>(sums[4 * i + 1 + a]) / static_cast<double>(sums[4 * i]);
      out[i].at[static_cast<std::size_t>(a)] = whole[a] > 0 ? (mean + 0.5) / whole[a] : 0.0;
    }
  }
  return out;
}

std::vector<std::int32_t> voxelRegionIds(const Exploration& e)
{
  std::vector<std::int32_t> ids;
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    ids.push_back(e.cellCount() + static_cast<std::int32_t>(i));
  }
  return ids;
}

double centreDistance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace gve
