// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyVoxelRegions.h"

#include "HistogramHierarchyPieces.h"
#include "TransferImage.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <limits>

namespace gve
{
namespace vtkhelpers
{

namespace
{

/// The histogram's x value of tuple t: the component, or the magnitude
/// when the component is out of range (as singleComponent).
double xValue(vtkDataArray* a, int component, vtkIdType t)
{
  const int nc = a->GetNumberOfComponents();
  if (nc == 1)
  {
    return a->GetComponent(t, 0);
  }
  if (component >= 0 && component < nc)
  {
    return a->GetComponent(t, component);
  }
  double m = 0.0;
  for (int c = 0; c < nc; ++c)
  {
    const double v = a->GetComponent(t, c);
    m += v * v;
  }
  return std::sqrt(m);
}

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

} // namespace

VoxelAccess voxelAccess(vtkDataArray* cellIds, const int extent[6], vtkDataArray* scalars,
  int component, vtkUnsignedShortArray* gradient, const ValueRange& gradientRange,
  const std::string& unavailable)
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
  a.sample = [x, g, component, g0, gScale](const std::vector<std::uint32_t>& voxels,
               std::vector<double>& xs, std::vector<double>& ys)
  {
    xs.resize(voxels.size());
    ys.resize(voxels.size());
    const std::uint16_t* q = g->GetPointer(0);
    for (std::size_t i = 0; i < voxels.size(); ++i)
    {
      xs[i] = xValue(x, component, voxels[i]);
      ys[i] = g0 + gScale * q[voxels[i]];
    }
  };
  return a;
}

void GradientBands::restore(vtkUnsignedShortArray* gradient)
{
  if (gradient && !Voxels.empty())
  {
    std::uint16_t* q = gradient->GetPointer(0);
    for (std::size_t i = 0; i < Voxels.size(); ++i)
    {
      q[Voxels[i]] = Saved[i];
    }
    gradient->Modified();
  }
  forget();
}

void GradientBands::apply(
  vtkUnsignedShortArray* gradient, const Exploration& e, const std::array<int, 3>& dims)
{
  static_assert(MaxVoxelRegions <= BandCount, "every voxel region needs a band");
  const std::size_t nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]),
                    nz = static_cast<std::size_t>(dims[2]);
  if (!gradient || e.voxelRegions().empty() ||
    static_cast<std::size_t>(gradient->GetNumberOfTuples()) != nx * ny * nz)
  {
    return;
  }
  std::uint16_t* q = gradient->GetPointer(0);
  // Voxels that are some voxel region's, or already some region's shell.
  std::vector<std::uint64_t> claimed((nx * ny * nz + 63) / 64, 0);
  auto isClaimed = [&](std::size_t v) { return (claimed[v >> 6] >> (v & 63)) & 1u; };
  auto claim = [&](std::size_t v) { claimed[v >> 6] |= std::uint64_t(1) << (v & 63); };
  auto write = [&](std::size_t v, std::uint16_t value)
  {
    Voxels.push_back(static_cast<std::uint32_t>(v));
    Saved.push_back(q[v]);
    q[v] = value;
  };
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    const std::uint16_t band = bandValue(static_cast<int>(i));
    for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
    {
      claim(v);
      write(v, band);
    }
  }
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    const std::uint16_t shell = bandShellValue(static_cast<int>(i));
    for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
    {
      const std::size_t x = v % nx, y = v / nx % ny, z = v / (nx * ny);
      for (std::size_t cz = z > 0 ? z - 1 : 0; cz <= std::min(z + 1, nz - 1); ++cz)
      {
        for (std::size_t cy = y > 0 ? y - 1 : 0; cy <= std::min(y + 1, ny - 1); ++cy)
        {
          const std::size_t row = (cz * ny + cy) * nx;
          for (std::size_t cx = x > 0 ? x - 1 : 0; cx <= std::min(x + 1, nx - 1); ++cx)
          {
            const std::size_t n = row + cx;
            if (!isClaimed(n))
            {
              claim(n);
              write(n, shell);
            }
          }
        }
      }
    }
  }
  gradient->Modified();
}

void GradientBands::forget()
{
  Voxels.clear();
  Saved.clear();
  Voxels.shrink_to_fit();
  Saved.shrink_to_fit();
}

void writeVoxelRegions(vtkDataArray* regionIds, vtkUnsignedCharArray* rgba, const Exploration& e,
  const std::vector<std::array<unsigned char, 4>>& rgbaOfRegion)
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
      const auto& color = rgbaOfRegion.at(static_cast<std::size_t>(e.cellCount()) + i);
      for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
      {
        out[v] = color;
      }
    }
  }
}

void VoxelRegionStatistics::update(const Exploration& e, vtkDataArray* regionIds,
  vtkDataArray* cellIds, vtkImageData* input, vtkDataArray* scalars, int component,
  const Histogram2D& h, double shift)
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
  grid.dims = { { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1 } };
  const std::array<int, 3> origin{ { extent[0], extent[2], extent[4] } };
  Moments.assign(ids, CellMoments());
  vtkSmartPointer<vtkDataArray> x = singleComponent(scalars, component);
  auto* shortIds = vtkShortArray::SafeDownCast(regionIds);
  auto* intIds = vtkIntArray::SafeDownCast(regionIds);
  if (!x || !(shortIds || intIds) || x->GetNumberOfTuples() != regionIds->GetNumberOfTuples() ||
    !cellIds || cellIds->GetNumberOfTuples() != regionIds->GetNumberOfTuples())
  {
    return;
  }
  // One pass over the labels the volume shows: every region's moments.
  switch (x->GetDataType())
  {
    vtkTemplateMacro(const auto* v = static_cast<const VTK_TT*>(x->GetVoidPointer(0));
                     Moments = shortIds
                       ? cellMoments(grid, v, shortIds->GetPointer(0), ids, origin, shift)
                       : cellMoments(grid, v, intIds->GetPointer(0), ids, origin, shift));
  }
  // Value bins of the voxel regions' voxels, and per cell what they took
  // from it (the histogram counts the cell's voxels whoever holds them).
  const BinLookup bin(h.x);
  const std::size_t nx = static_cast<std::size_t>(std::max(0, h.nx()));
  OwnBins.assign(e.voxelRegions().size(), std::vector<double>(nx, 0.0));
  TakenBins.assign(static_cast<std::size_t>(e.cellCount()), {});
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
    {
      const int b = bin(x->GetComponent(v, 0));
      const auto cell = static_cast<std::int64_t>(cellIds->GetComponent(v, 0));
      if (b < 0 || cell < 0 || cell >= e.cellCount())
      {
        continue;
      }
      OwnBins[i][static_cast<std::size_t>(b)] += 1.0;
      auto& taken = TakenBins[static_cast<std::size_t>(cell)];
      if (taken.empty())
      {
        taken.assign(nx, 0.0);
      }
      taken[static_cast<std::size_t>(b)] += 1.0;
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
    const CellMoments m =
      static_cast<std::size_t>(r) < Moments.size() ? Moments[static_cast<std::size_t>(r)] : CellMoments();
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
