// SPDX-License-Identifier: BSD-3-Clause
#include "PieceCentres.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace gve
{

namespace
{

/// Integer sums per region or cell: count, x, y, z, x^2, y^2, z^2 of its
/// voxels' positions in the whole grid (exact, and summed over the ranks
/// in the same order everywhere; squares of positions below 2^16 times
/// counts below 2^32 stay below 2^64).
constexpr std::size_t SumsPer = 7;

/// Adds one voxel at whole-grid position (x, y, z), or n along x from x.
void addRun(std::uint64_t* sum, std::uint64_t x, std::uint64_t y, std::uint64_t z, std::uint64_t n)
{
  const std::uint64_t sx = n * x + n * (n - 1) / 2; // x + (x + 1) + ... + (x + n - 1)
  const std::uint64_t sxx = n * x * x + x * n * (n - 1) + (n - 1) * n * (2 * n - 1) / 6;
  sum[0] += n;
  sum[1] += sx;
  sum[2] += n * y;
  sum[3] += n * z;
  sum[4] += sxx;
  sum[5] += n * y * y;
  sum[6] += n * z * z;
}

/// sumOverRanks with the whole grid's size (a rank that follows the holder
/// has no grid of its own: it gets the holder's).
void reduceSums(
  const VoxelAccess& access, std::vector<std::uint64_t>& sums, std::array<int, 3>& whole)
{
  const bool fromHolder = !access.pieces && access.agree && access.fromHolder;
  const std::size_t n = sums.size();
  if (fromHolder)
  {
    for (const int d : whole)
    {
      sums.push_back(static_cast<std::uint64_t>(std::max(d, 0)));
    }
  }
  sumOverRanks(access, sums);
  if (fromHolder)
  {
    for (std::size_t a = 0; a < 3; ++a)
    {
      whole[a] = static_cast<int>(sums[n + a]);
    }
    sums.resize(n);
  }
}

PieceCentre centreOfSums(const std::uint64_t* sum, const std::array<int, 3>& whole)
{
  PieceCentre out;
  out.voxels = sum[0];
  if (sum[0] == 0)
  {
    return out;
  }
  const double n = static_cast<double>(sum[0]);
  double spread = 0.0;
  for (std::size_t a = 0; a < 3; ++a)
  {
    const double mean = static_cast<double>(sum[1 + a]) / n;
    const double w = whole[a] > 0 ? static_cast<double>(whole[a]) : 1.0;
    out.at[a] = whole[a] > 0 ? (mean + 0.5) / w : 0.0;
    spread += std::max(0.0, static_cast<double>(sum[4 + a]) / n - mean * mean) / (w * w);
  }
  out.spread = std::sqrt(spread);
  return out;
}

} // namespace

void sumOverRanks(const VoxelAccess& access, std::vector<std::uint64_t>& counts)
{
  if (access.pieces && access.pieces->sum)
  {
    access.pieces->sum(counts);
  }
  else if (!access.pieces && access.agree && access.fromHolder)
  {
    access.fromHolder(counts);
  }
}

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
  std::vector<std::uint64_t> sums(SumsPer * regions.size(), 0);
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    if (!e.isVoxelRegion(regions[i]) || !e.voxelRegion(regions[i]).voxels)
    {
      continue;
    }
    const VoxelIndices& voxels = *e.voxelRegion(regions[i]).voxels;
    std::uint64_t* sum = &sums[SumsPer * i];
    if (pieces && !voxels.empty())
    {
      CountedVoxels counted(*pieces, access->dims);
      for (const std::uint32_t v : voxels)
      {
        if (counted(v)) // (not a copy of a voxel another rank counts)
        {
          addRun(sum, v % nx + static_cast<std::uint64_t>(offset[0]),
            (v / nx) % ny + static_cast<std::uint64_t>(offset[1]),
            v / (nx * ny) + static_cast<std::uint64_t>(offset[2]), 1);
        }
      }
      continue;
    }
    // One process: by runs along x (a list is mostly runs), so that the
    // divisions are per run, not per voxel.
    std::size_t a = 0;
    while (a < voxels.size())
    {
      const std::uint64_t row = voxels[a] / nx, x0 = voxels[a] % nx;
      std::size_t b = a + 1;
      while (b < voxels.size() && voxels[b] == voxels[b - 1] + 1 && x0 + (b - a) < nx)
      {
        ++b;
      }
      addRun(sum, x0, row % ny, row / ny, b - a);
      a = b;
    }
  }
  reduceSums(*access, sums, whole);
  std::vector<PieceCentre> out(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    out[i] = centreOfSums(&sums[SumsPer * i], whole);
  }
  return out;
}

std::optional<CellPlaces> cellPlaces(const Exploration& e)
{
  const VoxelAccess* access = e.voxelAccess();
  if (!access || !access->unavailable.empty())
  {
    return std::nullopt;
  }
  const VoxelPieces* pieces = access->pieces ? &*access->pieces : nullptr;
  CellPlaces out;
  out.whole = pieces ? pieces->wholeDims : access->dims;
  const std::array<int, 3> offset = pieces ? pieces->offset : std::array<int, 3>{ { 0, 0, 0 } };
  const std::size_t cells = static_cast<std::size_t>(std::max(0, e.cellCount()));
  out.sums.assign(SumsPer * cells, 0);
  // (A rank that follows the holder has no grid of its own.)
  const bool own = access->holdsVoxels && (access->cells16 || access->cells32);
  const std::array<int, 3> dims = own ? access->dims : std::array<int, 3>{ { 0, 0, 0 } };
  // Slabs of z on every worker, each with sums of its own (merged in worker
  // order: integers, so the order changes nothing), and runs of one cell
  // along x added at once: a 256^3 cube took 46 ms a voxel at a time on one
  // thread, against an analysis of 103 ms.
  const unsigned workers = std::max(1u, workerCount());
  std::vector<std::vector<std::uint64_t>> partial(workers);
  const std::size_t nx = static_cast<std::size_t>(std::max(dims[0], 0));
  const std::size_t ny = static_cast<std::size_t>(std::max(dims[1], 0));
  parallelFor(
    0, static_cast<std::size_t>(std::max(dims[2], 0)),
    [&](std::size_t z0, std::size_t z1, unsigned w)
    {
      std::vector<std::uint64_t>& sums = partial[w];
      sums.assign(SumsPer * cells, 0);
      for (std::size_t z = z0; z < z1; ++z)
      {
        for (std::size_t y = 0; y < ny; ++y)
        {
          const std::size_t row = (z * ny + y) * nx;
          // Along x, the counted voxels of this row (all without pieces).
          std::size_t lo = 0, hi = nx;
          if (pieces)
          {
            const bool counted =
              pieces->counts(pieces->counted[0], static_cast<int>(y), static_cast<int>(z));
            lo = counted ? static_cast<std::size_t>(std::max(pieces->counted[0], 0)) : 0;
            hi =
              counted ? std::min(nx, static_cast<std::size_t>(std::max(pieces->counted[1], 0))) : 0;
          }
          std::size_t x = lo;
          while (x < hi)
          {
            const std::int32_t c = access->cellOf(static_cast<std::uint32_t>(row + x));
            std::size_t end = x + 1;
            while (end < hi && access->cellOf(static_cast<std::uint32_t>(row + end)) == c)
            {
              ++end;
            }
            if (c >= 0 && static_cast<std::size_t>(c) < cells)
            {
              addRun(&sums[SumsPer * static_cast<std::size_t>(c)],
                static_cast<std::uint64_t>(x) + static_cast<std::uint64_t>(offset[0]),
                static_cast<std::uint64_t>(y) + static_cast<std::uint64_t>(offset[1]),
                static_cast<std::uint64_t>(z) + static_cast<std::uint64_t>(offset[2]), end - x);
            }
            x = end;
          }
        }
      }
    },
    workers);
  for (const auto& sums : partial)
  {
    for (std::size_t i = 0; i < sums.size(); ++i)
    {
      out.sums[i] += sums[i];
    }
  }
  reduceSums(*access, out.sums, out.whole);
  return out;
}

std::vector<PieceCentre> histogramRegionCentres(const Exploration& e, const CellPlaces& places)
{
  // One pass over the cells, summing each into its region.
  const auto& regionOfCell = e.regionOfCell();
  const std::size_t regions = static_cast<std::size_t>(std::max(0, e.cellCount()));
  std::vector<std::uint64_t> sums(SumsPer * regions, 0);
  for (std::size_t c = 0; c < regionOfCell.size() && SumsPer * (c + 1) <= places.sums.size(); ++c)
  {
    const std::int32_t r = regionOfCell[c];
    if (r < 0 || static_cast<std::size_t>(r) >= regions)
    {
      continue;
    }
    for (std::size_t a = 0; a < SumsPer; ++a)
    {
      sums[SumsPer * static_cast<std::size_t>(r) + a] += places.sums[SumsPer * c + a];
    }
  }
  std::vector<PieceCentre> out(regions);
  for (std::size_t r = 0; r < regions; ++r)
  {
    out[r] = centreOfSums(&sums[SumsPer * r], places.whole);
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
