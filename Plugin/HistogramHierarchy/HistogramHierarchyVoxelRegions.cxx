// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyVoxelRegions.h"

#include "HistogramHierarchyPieces.h"
#include "Parallel.h"
#include "ParallelReductions.h"
#include "TransferImage.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace gve
{
namespace vtkhelpers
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

VoxelAccess voxelAccess(vtkDataArray* cellIds, const int extent[6], vtkDataArray* scalars,
  int component, double valueOrigin, vtkUnsignedShortArray* gradient,
  const ValueRange& gradientRange, const std::string& unavailable)
{
  VoxelAccess a;
  a.dims = { { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1 } };
  a.unavailable = unavailable;
  if (!a.unavailable.empty())
  {
    return a;
  }
  if (!cellIds || !scalars || !gradient ||
      cellIds->GetNumberOfTuples() != static_cast<vtkIdType>(a.voxelCount()) ||
      scalars->GetNumberOfTuples() != static_cast<vtkIdType>(a.voxelCount()))
  {
    a.unavailable = "which this update has not got (no analysis of this piece)";
    return a;
  }
  if (a.voxelCount() > std::numeric_limits<std::uint32_t>::max())
  {
    a.unavailable = "and a volume of more than 2^32 voxels is beyond them";
    return a;
  }
  if (auto* s = vtkShortArray::SafeDownCast(cellIds))
  {
    a.cells16 = s->GetPointer(0);
  }
  else if (auto* i = vtkIntArray::SafeDownCast(cellIds))
  {
    a.cells32 = i->GetPointer(0);
  }
  vtkSmartPointer<vtkDataArray> x = scalars;
  vtkSmartPointer<vtkUnsignedShortArray> g = gradient;
  const double g0 = gradientRange.min;
  const double gScale = (gradientRange.max - gradientRange.min) / RealGradientTop;
  // Samples are single precision, relative to the volume's lowest value:
  // refine bins them by their own range, so a shift changes nothing, while
  // a float of the absolute value loses an int32 at 2^24 + 1 or a float at
  // 1e4 + 1e-4 (17 % of a phantom's voxels moved with an offset of 2^24).
  // An integer origin keeps integer values integer.
  const double x0 = std::isfinite(valueOrigin) ? valueOrigin : 0.0;
  a.sample = [x, g, component, g0, gScale, x0](
               const VoxelIndices& voxels, VoxelSamples& xs, VoxelSamples& ys)
  {
    xs.resize(voxels.size());
    ys.resize(voxels.size());
    const std::uint16_t* q = g->GetPointer(0);
    const bool direct = x->GetNumberOfComponents() == 1 && x->HasStandardMemoryLayout();
    // Plain reads of two arrays: every worker takes a share of the list.
    gve::parallelFor(0, voxels.size(),
      [&](std::size_t b, std::size_t e, unsigned)
      {
        for (std::size_t i = b; i < e; ++i)
        {
          ys[i] = static_cast<float>(g0 + gScale * q[voxels[i]]);
        }
        if (direct)
        {
          switch (x->GetDataType())
          {
            vtkTemplateMacro(const auto* p = static_cast<const VTK_TT*>(x->GetVoidPointer(0));
                             for (std::size_t i = b; i < e; ++i) {
                               xs[i] = static_cast<float>(static_cast<double>(p[voxels[i]]) - x0);
                             });
          }
        }
      });
    if (!direct)
    {
      // Through vtkDataArray's virtual accessors, on one thread (not every
      // array layout promises thread-safe reads).
      for (std::size_t i = 0; i < voxels.size(); ++i)
      {
        xs[i] = static_cast<float>(componentValue(x, component, voxels[i]) - x0);
      }
    }
  };
  return a;
}

void restoreBands(GradientBands& bands, vtkUnsignedShortArray* gradient)
{
  if (bands.restore(gradient ? gradient->GetPointer(0) : nullptr))
  {
    gradient->Modified();
  }
}

void applyBands(GradientBands& bands, vtkUnsignedShortArray* gradient, const Exploration& e,
  const std::array<int, 3>& dims)
{
  try
  {
    if (bands.apply(gradient ? gradient->GetPointer(0) : nullptr,
          gradient ? static_cast<std::size_t>(gradient->GetNumberOfTuples()) : 0, e, dims))
    {
      gradient->Modified();
    }
  }
  catch (const std::bad_alloc&)
  {
    // The earlier bands were put back before the new ones failed.
    if (gradient)
    {
      gradient->Modified();
    }
    throw;
  }
}

void writeVoxelRegions(vtkDataArray* regionIds, vtkUnsignedCharArray* rgba, const Exploration& e,
  const std::vector<std::array<unsigned char, 4>>& rgbaOfVoxelRegion)
{
  if (auto* s = vtkShortArray::SafeDownCast(regionIds))
  {
    overwrite(s->GetPointer(0), e);
  }
  else if (auto* i = vtkIntArray::SafeDownCast(regionIds))
  {
    overwrite(i->GetPointer(0), e);
  }
  if (rgba)
  {
    auto* out = reinterpret_cast<std::array<unsigned char, 4>*>(rgba->GetPointer(0));
    for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
    {
      const auto& color = rgbaOfVoxelRegion.at(i);
      for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
      {
        out[v] = color;
      }
    }
  }
}

void VoxelRegionStatistics::update(const Exploration& e, vtkDataArray* regionIds,
  vtkDataArray* cellIds, vtkImageData* input, vtkDataArray* scalars, int component,
  const Histogram2D& h, double shift, const std::vector<CellMoments>& cells,
  const VoxelPieces* pieces, Communicator* ranks)
{
  if (!Moments.empty() && Key == e.membershipKey())
  {
    return;
  }
  Key = e.membershipKey();
  const std::size_t ids = static_cast<std::size_t>(e.cellCount()) + e.voxelRegions().size();
  int extent[6];
  input->GetExtent(extent);
  Grid grid;
  grid.dims = { { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 } };
  const std::array<int, 3> origin{ { extent[0], extent[2], extent[4] } };
  // A volume in pieces: each rank counts its own voxels, then the ranks
  // add up (the copies at piece borders are counted by their owners).
  const std::array<int, 6>* box = pieces ? &pieces->counted : nullptr;
  Moments.assign(ids, CellMoments());
  vtkSmartPointer<vtkDataArray> x = singleComponent(scalars, component);
  auto* shortIds = vtkShortArray::SafeDownCast(regionIds);
  auto* intIds = vtkIntArray::SafeDownCast(regionIds);
  const bool readable = x && (shortIds || intIds) && cellIds &&
                        x->GetNumberOfTuples() == regionIds->GetNumberOfTuples() &&
                        cellIds->GetNumberOfTuples() == regionIds->GetNumberOfTuples();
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
    vtkLogScopeF(TRACE, "moments");
    switch (x->GetDataType())
    {
      vtkTemplateMacro(
        const auto* v = static_cast<const VTK_TT*>(x->GetVoidPointer(0));
        Moments =
          shortIds ? cellMoments(grid, v, shortIds->GetPointer(0), ids, origin, shift, box, &wanted)
                   : cellMoments(grid, v, intIds->GetPointer(0), ids, origin, shift, box, &wanted));
    }
  }
  const std::int16_t* shortCells = vtkShortArray::SafeDownCast(cellIds)
                                     ? vtkShortArray::SafeDownCast(cellIds)->GetPointer(0)
                                     : nullptr;
  const std::int32_t* intCells = vtkIntArray::SafeDownCast(cellIds)
                                   ? vtkIntArray::SafeDownCast(cellIds)->GetPointer(0)
                                   : nullptr;
  // Value bins of the voxel regions' voxels, and per cell what they took
  // from it (the histogram counts the cell's voxels whoever holds them).
  const BinLookup bin(h.x);
  const std::size_t nx = static_cast<std::size_t>(std::max(0, h.nx()));
  vtkLogScopeF(TRACE, "value bins");
  OwnBins.assign(e.voxelRegions().size(), std::vector<double>(nx, 0.0));
  TakenBins.assign(static_cast<std::size_t>(e.cellCount()), {});
  for (std::size_t i = 0; readable && (shortCells || intCells) && i < e.voxelRegions().size(); ++i)
  {
    const VoxelIndices& voxels = *e.voxelRegions()[i].voxels;
    switch (x->GetDataType())
    {
      vtkTemplateMacro(const auto* values = static_cast<const VTK_TT*>(x->GetVoidPointer(0));
                       shortCells ? valueBins(values, shortCells, voxels, pieces, grid.dims, bin,
                                      nx, e.cellCount(), OwnBins[i], TakenBins)
                                  : valueBins(values, intCells, voxels, pieces, grid.dims, bin, nx,
                                      e.cellCount(), OwnBins[i], TakenBins));
    }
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

} // namespace vtkhelpers
} // namespace gve
