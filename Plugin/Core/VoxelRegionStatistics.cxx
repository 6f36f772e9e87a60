// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelRegionStatistics.h"

#include "Binning.h"
#include "Parallel.h"
#include "ParallelReductions.h"
#include "Volume.h"

#include <algorithm>
#include <optional>

namespace gve
{

namespace
{

template<typename Label>
void overwrite(Label* ids, const Exploration& e)
{
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    const auto id = static_cast<Label>(e.cellCount() + static_cast<std::int32_t>(i));
    for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
    {
      ids[v] = id;
    }
  }
}

/// Voxels per value bin of a voxel region, and the same per histogram cell
/// its voxels lie in (what it took from each cell), added to own and taken.
/// (With pieces, the voxels another rank counts are left out.) Every
/// worker counts a share of the list in integers; the shares are added in
/// worker order.
template<typename T, typename Label>
void valueBins(const T* values, const Label* cells, const VoxelIndices& voxels,
  const VoxelPieces* pieces, const std::array<int, 3>& dims, const BinLookup& bin, std::size_t nx,
  std::int32_t cellCount, std::vector<double>& own, std::vector<std::vector<double>>& taken)
{
  struct Share
  {
    std::vector<std::uint64_t> own;
    std::vector<std::vector<std::uint64_t>> taken; ///< per cell, empty until touched
  };
  std::vector<Share> shares(workerCount());
  parallelFor(0, voxels.size(),
    [&](std::size_t begin, std::size_t end, unsigned w)
    {
      Share& share = shares[w];
      share.own.assign(nx, 0);
      share.taken.resize(static_cast<std::size_t>(std::max(0, cellCount)));
      std::optional<CountedVoxels> counted;
      if (pieces)
      {
        counted.emplace(*pieces, dims);
      }
      std::uint64_t* row = nullptr;
      std::int64_t rowCell = -1;
      for (std::size_t i = begin; i < end; ++i)
      {
        const std::uint32_t v = voxels[i];
        if (counted && !(*counted)(v))
        {
          continue;
        }
        const int b = bin(static_cast<double>(values[v]));
        const std::int64_t cell = static_cast<std::int64_t>(cells[v]);
        if (b < 0 || cell < 0 || cell >= cellCount)
        {
          continue;
        }
        ++share.own[static_cast<std::size_t>(b)];
        // Neighbouring voxels mostly share a cell: look its row up once a run.
        if (cell != rowCell)
        {
          rowCell = cell;
          auto& r = share.taken[static_cast<std::size_t>(cell)];
          if (r.empty())
          {
            r.assign(nx, 0);
          }
          row = r.data();
        }
        ++row[static_cast<std::size_t>(b)];
      }
    });
  for (const Share& share : shares)
  {
    for (std::size_t b = 0; b < share.own.size(); ++b)
    {
      own[b] += static_cast<double>(share.own[b]);
    }
    for (std::size_t c = 0; c < share.taken.size(); ++c)
    {
      if (share.taken[c].empty())
      {
        continue;
      }
      if (taken[c].empty())
      {
        taken[c].assign(nx, 0.0);
      }
      for (std::size_t b = 0; b < nx; ++b)
      {
        taken[c][b] += static_cast<double>(share.taken[c][b]);
      }
    }
  }
}

/// Per histogram cell, whether some voxel region holds voxels of it (from
/// the regions' cellVoxels: the same on every MPI rank).
std::vector<std::uint8_t> cellsTakenFrom(const Exploration& e)
{
  std::vector<std::uint8_t> taken(static_cast<std::size_t>(std::max(0, e.cellCount())), 0);
  for (const VoxelRegion& v : e.voxelRegions())
  {
    for (const auto& [cell, count] : v.cellVoxels)
    {
      if (cell >= 0 && static_cast<std::size_t>(cell) < taken.size() && count > 0)
      {
        taken[static_cast<std::size_t>(cell)] = 1;
      }
    }
  }
  return taken;
}

} // namespace

void writeVoxelRegions(const MutableLabels& regionIds, std::array<unsigned char, 4>* rgba,
  const Exploration& e, const std::vector<std::array<unsigned char, 4>>& rgbaOfVoxelRegion)
{
  if (regionIds)
  {
    regionIds.visit([&e](auto* ids) { overwrite(ids, e); });
  }
  if (rgba)
  {
    for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
    {
      const auto& color = rgbaOfVoxelRegion.at(i);
      for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
      {
        rgba[v] = color;
      }
    }
  }
}

void VoxelRegionStatistics::update(const Exploration& e, const LabelView& regionIds,
  const LabelView& cellIds, const ScalarView& x, const std::array<int, 6>& extent,
  const Histogram2D& h, double shift, const std::vector<CellMoments>& cells,
  const VoxelPieces* pieces, Communicator* ranks)
{
  if (this->holds(e.membershipKey()))
  {
    return;
  }
  Key = e.membershipKey();
  const std::size_t ids = static_cast<std::size_t>(e.cellCount()) + e.voxelRegions().size();
  Grid grid;
  grid.dims = { { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 } };
  const std::array<int, 3> origin{ { extent[0], extent[2], extent[4] } };
  // A volume in pieces: each rank counts its own voxels, then the ranks
  // add up (the copies at piece borders are counted by their owners).
  const std::array<int, 6>* box = pieces ? &pieces->counted : nullptr;
  Moments.assign(ids, CellMoments());
  const std::size_t nx = static_cast<std::size_t>(std::max(0, h.nx()));
  // (Sized before anything can stop the update: statistics() reads them.)
  OwnBins.assign(e.voxelRegions().size(), std::vector<double>(nx, 0.0));
  TakenBins.assign(static_cast<std::size_t>(e.cellCount()), {});
  const bool readable =
    x && regionIds && cellIds && x.count == regionIds.count && cellIds.count == regionIds.count;
  if (!readable && !pieces)
  {
    return;
  }
  // A histogram region no voxel region took voxels from holds exactly its
  // cells' voxels: its moments are its cells' (merged as when there are no
  // voxel regions; under MPI already reduced). One pass over the labels the
  // volume shows gives the others': the voxel regions and the regions they
  // took from.
  const std::vector<std::int32_t>& regionOfCell = e.regionOfCell();
  const bool fromCells =
    cells.size() == static_cast<std::size_t>(e.cellCount()) && regionOfCell.size() == cells.size();
  std::vector<std::uint8_t> wanted(ids, fromCells ? 0 : 1);
  std::fill(wanted.begin() + e.cellCount(), wanted.end(), 1);
  const std::vector<std::uint8_t> taken = cellsTakenFrom(e);
  for (std::size_t c = 0; fromCells && c < taken.size(); ++c)
  {
    if (taken[c] && regionOfCell[c] >= 0)
    {
      wanted[static_cast<std::size_t>(regionOfCell[c])] = 1;
    }
  }
  if (readable)
  {
    visitScalars(x,
      [&](const auto* v)
      {
        regionIds.visit([&](const auto* labels)
          { Moments = cellMoments(grid, v, labels, ids, origin, shift, box, &wanted); });
      });
  }
  // Value bins of the voxel regions' voxels, and per cell what they took
  // from it (the histogram counts the cell's voxels whoever holds them).
  const BinLookup bin(h.x);
  for (std::size_t i = 0; readable && i < e.voxelRegions().size(); ++i)
  {
    const VoxelIndices& voxels = *e.voxelRegions()[i].voxels;
    visitScalars(x,
      [&](const auto* values)
      {
        cellIds.visit(
          [&](const auto* cellsOfVoxels)
          {
            valueBins(values, cellsOfVoxels, voxels, pieces, grid.dims, bin, nx, e.cellCount(),
              OwnBins[i], TakenBins);
          });
      });
  }
  if (pieces && ranks)
  {
    reduceOverPieces(e, *pieces, *ranks, nx);
  }
  for (std::size_t c = 0; fromCells && c < cells.size(); ++c)
  {
    const std::int32_t r = regionOfCell[c];
    if (r >= 0 && !wanted[static_cast<std::size_t>(r)])
    {
      Moments[static_cast<std::size_t>(r)].merge(cells[c]);
    }
  }
}

void VoxelRegionStatistics::reduceOverPieces(
  const Exploration& e, const VoxelPieces& pieces, Communicator& ranks, std::size_t nx)
{
  reduceMoments(ranks, Moments, &pieces); // (joins the section's agreement)
  // The value bins are voxel counts: summed as integers. The cells voxel
  // regions took from are the same on every rank (their cellVoxels are
  // reduced), so only those cells' rows travel.
  std::vector<std::uint8_t> touched = cellsTakenFrom(e);
  touched.resize(TakenBins.size(), 0);
  std::vector<std::uint64_t> bins;
  for (const auto& row : OwnBins)
  {
    bins.insert(bins.end(), row.begin(), row.end());
  }
  for (std::size_t c = 0; c < TakenBins.size(); ++c)
  {
    for (std::size_t b = 0; touched[c] && b < nx; ++b)
    {
      bins.push_back(b < TakenBins[c].size() ? static_cast<std::uint64_t>(TakenBins[c][b]) : 0);
    }
  }
  pieces.sum(bins);
  std::size_t at = 0;
  for (auto& row : OwnBins)
  {
    for (auto& b : row)
    {
      b = static_cast<double>(bins[at++]);
    }
  }
  for (std::size_t c = 0; c < TakenBins.size(); ++c)
  {
    TakenBins[c].assign(touched[c] ? nx : 0, 0.0);
    for (std::size_t b = 0; touched[c] && b < nx; ++b)
    {
      TakenBins[c][b] = static_cast<double>(bins[at++]);
    }
  }
}

std::vector<RegionStatistics> VoxelRegionStatistics::statistics(
  const Exploration& e, const Histogram2D& h, const Analysis& a, double shift) const
{
  std::vector<RegionStatistics> out;
  const std::size_t cells = static_cast<std::size_t>(e.cellCount());
  std::vector<std::uint8_t> inRegion(cells, 0);
  for (const std::int32_t r : e.regions())
  {
    const CellMoments m = static_cast<std::size_t>(r) < Moments.size()
                            ? Moments[static_cast<std::size_t>(r)]
                            : CellMoments();
    if (e.isVoxelRegion(r))
    {
      out.push_back(statisticsOf(m, shift, OwnBins.at(static_cast<std::size_t>(r) - cells), h.x));
      continue;
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      inRegion[c] = e.regionOfCell()[c] == r;
    }
    auto bins = valueBinsOfCells(h, a.segmentation.cellOfBin, inRegion);
    for (std::size_t c = 0; c < cells && c < TakenBins.size(); ++c)
    {
      for (std::size_t b = 0; inRegion[c] && b < TakenBins[c].size() && b < bins.size(); ++b)
      {
        bins[b] -= TakenBins[c][b];
      }
    }
    out.push_back(statisticsOf(m, shift, bins, h.x));
  }
  return out;
}

} // namespace gve
