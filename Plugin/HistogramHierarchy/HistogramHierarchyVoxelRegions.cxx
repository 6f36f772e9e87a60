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

/// Bit masks of a grid's voxels with every row starting on a 64-bit word.
struct RowBits
{
  std::size_t nx;
  std::size_t count; ///< rows
  std::size_t perRow = (nx + 63) / 64;

  std::size_t words() const { return count * perRow; }
  /// Sets the bits of x in [x0, x1) on a row.
  void set(LargeVector<std::uint64_t>& bits, std::size_t row, std::size_t x0, std::size_t x1) const
  {
    std::uint64_t* w = bits.data() + row * perRow;
    for (std::size_t k = x0 >> 6; x0 < x1 && k <= (x1 - 1) >> 6; ++k)
    {
      const std::size_t lo = std::max(x0, k << 6) - (k << 6);
      const std::size_t hi = std::min(x1, (k + 1) << 6) - (k << 6);
      w[k] |= (hi == 64 ? ~std::uint64_t(0) : ((std::uint64_t(1) << hi) - 1)) &
              ~((std::uint64_t(1) << lo) - 1);
    }
  }
  void clear(LargeVector<std::uint64_t>& bits, std::size_t row) const
  {
    std::fill_n(bits.data() + row * perRow, perRow, 0);
  }
};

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

void GradientBands::restore(vtkUnsignedShortArray* gradient)
{
  if (gradient && Applied)
  {
    std::uint16_t* q = gradient->GetPointer(0);
    std::size_t at = 0;
    for (const VoxelList& list : Lists)
    {
      const std::uint32_t* voxel = list->data();
      const std::uint16_t* saved = ListSaved.data() + at;
      // The lists are disjoint: every worker puts back a share.
      parallelFor(0, list->size(),
        [&](std::size_t b, std::size_t e, unsigned)
        {
          for (std::size_t i = b; i < e; ++i)
          {
            q[voxel[i]] = saved[i];
          }
        });
      at += list->size();
    }
    for (std::size_t i = 0; i < ShellVoxels.size(); ++i)
    {
      q[ShellVoxels[i]] = ShellSaved[i];
    }
    gradient->Modified();
  }
  // The buffers' memory stays for the next apply: written again at once,
  // it is not faulted in again.
  Applied = false;
  Key.clear();
  Lists.clear();
  ListSaved.clear();
  ShellVoxels.clear();
  ShellSaved.clear();
}

void GradientBands::apply(
  vtkUnsignedShortArray* gradient, const Exploration& e, const std::array<int, 3>& dims)
{
  static_assert(MaxVoxelRegions <= BandCount, "every voxel region needs a band");
  const std::size_t voxels = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
                             static_cast<std::size_t>(dims[2]);
  restore(gradient); // the previous bands, if any
  if (!gradient || e.voxelRegions().empty() ||
      static_cast<std::size_t>(gradient->GetNumberOfTuples()) != voxels)
  {
    return;
  }
  std::uint16_t* q = gradient->GetPointer(0);
  // From here restore() puts back whatever was written: out of memory half
  // way leaves the gradient as it was, not half banded for good.
  Applied = true;
  try
  {
    const auto runs = writeRegionBands(q, e, dims);
    // The edges, region by region: the first region to reach a voxel takes it.
    ShellVoxels.clear();
    ShellSaved.clear();
    // (Reserved, not written: a compact region's edge is a fraction of it.)
    ShellVoxels.reserve(ListSaved.size() / 2);
    ShellSaved.reserve(ListSaved.size() / 2);
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      writeEdge(q, runs[i], bandShellValue(static_cast<int>(i)), dims);
    }
  }
  catch (const std::bad_alloc&)
  {
    // (A voxel is recorded, then its old value, then it is written.)
    ShellVoxels.resize(std::min(ShellVoxels.size(), ShellSaved.size()));
    restore(gradient);
    throw;
  }
  Key = e.membershipKey();
  gradient->Modified();
}

std::vector<std::vector<VoxelRun>> GradientBands::writeRegionBands(
  std::uint16_t* q, const Exploration& e, const std::array<int, 3>& dims)
{
  std::size_t inRegions = 0;
  for (const VoxelRegion& r : e.voxelRegions())
  {
    inRegions += r.voxels->size();
  }
  // Bit masks whose rows start on a word: a row's words line up with its
  // neighbour rows', so writeEdge ORs whole words.
  const RowBits rows{ static_cast<std::size_t>(dims[0]),
    static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]) };
  ListSaved.resize(inRegions);
  Claimed.assign(rows.words(), 0);
  std::vector<std::vector<VoxelRun>> runs(e.voxelRegions().size());
  // A list joins Lists (what restore() puts back) once it is written, and
  // that push cannot throw.
  Lists.reserve(e.voxelRegions().size());
  std::size_t at = 0;
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    const VoxelList& list = e.voxelRegions()[i].voxels;
    const std::uint16_t band = bandValue(static_cast<int>(i));
    const std::uint32_t* voxel = list->data();
    std::uint16_t* saved = ListSaved.data() + at;
    parallelFor(0, list->size(),
      [&](std::size_t b, std::size_t end, unsigned)
      {
        for (std::size_t j = b; j < end; ++j)
        {
          saved[j] = q[voxel[j]];
          q[voxel[j]] = band;
        }
      });
    Lists.push_back(list);
    at += list->size();
    runs[i] = runsOfVoxels(*list, dims[0]);
    for (const VoxelRun& run : runs[i])
    {
      rows.set(Claimed, run.row, run.x0, run.x1);
    }
  }
  return runs;
}

void GradientBands::writeEdge(std::uint16_t* q, const std::vector<VoxelRun>& runs,
  std::uint16_t shell, const std::array<int, 3>& dims)
{
  const std::size_t nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]),
                    nz = static_cast<std::size_t>(dims[2]);
  const RowBits rows{ nx, ny * nz };
  // (All zero between calls: the rows written are cleared after use.)
  if (Widened.size() != rows.words())
  {
    Widened.assign(rows.words(), 0);
  }
  // Each run widened by one voxel along x on its own row; the rows within
  // one row and one plane of a run's (26-neighbours) are the targets.
  std::vector<std::uint8_t> isTarget(rows.count, 0);
  std::vector<std::uint32_t> targets;
  std::size_t lastRow = SIZE_MAX;
  for (const VoxelRun& run : runs)
  {
    rows.set(Widened, run.row, run.x0 > 0 ? run.x0 - 1 : 0, std::min<std::size_t>(run.x1 + 1, nx));
    if (run.row == lastRow)
    {
      continue; // (the runs are in scan order: a row's nine targets once)
    }
    lastRow = run.row;
    const std::size_t y = run.row % ny, z = run.row / ny;
    for (std::size_t cz = z > 0 ? z - 1 : 0; cz <= std::min(z + 1, nz - 1); ++cz)
    {
      for (std::size_t cy = y > 0 ? y - 1 : 0; cy <= std::min(y + 1, ny - 1); ++cy)
      {
        const std::size_t r = cz * ny + cy;
        if (!isTarget[r])
        {
          isTarget[r] = 1;
          targets.push_back(static_cast<std::uint32_t>(r));
        }
      }
    }
  }
  std::sort(targets.begin(), targets.end());
  // Every target row takes the union of its nine neighbour rows' widened
  // runs, less what is claimed, a word at a time.
  for (const std::uint32_t r : targets)
  {
    const std::size_t y = r % ny, z = r / ny;
    std::uint64_t* claimed = Claimed.data() + r * rows.perRow;
    for (std::size_t k = 0; k < rows.perRow; ++k)
    {
      std::uint64_t near = 0;
      for (std::size_t sz = z > 0 ? z - 1 : 0; sz <= std::min(z + 1, nz - 1); ++sz)
      {
        for (std::size_t sy = y > 0 ? y - 1 : 0; sy <= std::min(y + 1, ny - 1); ++sy)
        {
          near |= Widened[(sz * ny + sy) * rows.perRow + k];
        }
      }
      std::uint64_t fresh = near & ~claimed[k];
      claimed[k] |= fresh;
      while (fresh)
      {
        const std::size_t v = r * nx + k * 64 + static_cast<std::size_t>(__builtin_ctzll(fresh));
        ShellVoxels.push_back(static_cast<std::uint32_t>(v));
        ShellSaved.push_back(q[v]);
        q[v] = shell;
        fresh &= fresh - 1;
      }
    }
  }
  for (const VoxelRun& run : runs)
  {
    rows.clear(Widened, run.row);
  }
}

void GradientBands::forget()
{
  Applied = false;
  Key.clear();
  Lists = {};
  ListSaved = {};
  ShellVoxels = {};
  ShellSaved = {};
  Claimed = {};
  Widened = {};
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
