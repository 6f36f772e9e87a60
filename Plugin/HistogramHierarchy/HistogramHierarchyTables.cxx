// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyTables.h"

#include "ArrayAdapters.h"

#include "HistogramShading.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

namespace gve
{
namespace vtkhelpers
{
namespace
{

template<typename ArrayT>
vtkSmartPointer<ArrayT> column(const char* name, vtkIdType rows, int components = 1)
{
  return newArrayOrThrow<ArrayT>(name, components, rows);
}

/// The statistics columns of fillRegions.
void addStatisticsColumns(vtkTable* table, const gve::Analysis& a, const gve::Exploration& e,
  const ImageGeometry& g, const std::vector<RegionStatistics>& stats)
{
  // Rows are region ids: the cells, then the regions made of voxels.
  const vtkIdType n = static_cast<vtkIdType>(a.segmentation.cells.size() + e.voxelRegions().size());
  auto volume = column<vtkDoubleArray>("Volume", n);
  auto minimum = column<vtkDoubleArray>("Minimum", n);
  auto maximum = column<vtkDoubleArray>("Maximum", n);
  auto mean = column<vtkDoubleArray>("Mean", n);
  auto deviation = column<vtkDoubleArray>("StandardDeviation", n);
  auto median = column<vtkDoubleArray>("Median", n);
  auto indexBounds = column<vtkIntArray>("IndexBounds", n, 6);
  auto bounds = column<vtkDoubleArray>("Bounds", n, 6);
  auto centroid = column<vtkDoubleArray>("Centroid", n, 3);
  for (vtkDoubleArray* col : { volume.Get(), minimum.Get(), maximum.Get(), mean.Get(),
         deviation.Get(), median.Get(), bounds.Get(), centroid.Get() })
  {
    col->Fill(NAN);
  }
  indexBounds->Fill(0);
  const double voxelVolume = std::abs(g.spacing[0] * g.spacing[1] * g.spacing[2]);
  const auto regions = e.regions();
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    const vtkIdType row = regions[i];
    const RegionStatistics& s = stats[i];
    volume->SetValue(row, static_cast<double>(s.voxels) * voxelVolume);
    minimum->SetValue(row, s.min);
    maximum->SetValue(row, s.max);
    mean->SetValue(row, s.mean);
    deviation->SetValue(row, s.standardDeviation);
    median->SetValue(row, s.median);
    if (s.voxels == 0)
    {
      continue;
    }
    for (int c = 0; c < 6; ++c)
    {
      indexBounds->SetTypedComponent(row, c, s.indexBounds[c]);
    }
    const auto box = g.worldBounds(s.indexBounds);
    for (int c = 0; c < 6; ++c)
    {
      bounds->SetTypedComponent(row, c, box[c]);
    }
    const auto p = g.point(s.centroidIndex);
    centroid->SetTuple3(row, p[0], p[1], p[2]);
  }
  for (vtkAbstractArray* col : std::initializer_list<vtkAbstractArray*>{
         volume, minimum, maximum, mean, deviation, median, indexBounds, bounds, centroid })
  {
    table->AddColumn(col);
  }
}

} // namespace

/// The histogram as an image of exactly the requested bins, so its extent is
/// known before the data is read (RequestInformation announces it); bins
/// the data does not reach (integer data with fewer values than bins) are
/// empty: Count 0, CellId and RegionId -1.
void fillHistogram(vtkImageData* image, const int outputBins[2], const Histogram2D& h,
  const Analysis& a, const Exploration& e, const std::vector<float>& binRgba)
{
  const int nx = outputBins[0], ny = outputBins[1];
  image->SetExtent(0, nx - 1, 0, ny - 1, 0, 0);
  image->SetOrigin(h.x.center(0), h.y.center(0), 0.0);
  image->SetSpacing(h.x.width, h.y.width, 1.0);
  const vtkIdType n = static_cast<vtkIdType>(nx) * ny;
  auto count = column<vtkIdTypeArray>("Count", n);
  auto height = column<vtkDoubleArray>("Height", n);
  auto cellId = column<vtkIntArray>("CellId", n);
  auto regionId = column<vtkIntArray>("RegionId", n);
  auto visible = column<vtkUnsignedCharArray>("Visible", n);
  auto color = column<vtkUnsignedCharArray>("RegionColor", n, 4);
  // What the Histogram Explorer and the Python module's PNG draw.
  auto display = column<vtkUnsignedCharArray>("Display", n, 3);
  // The regions as a 2D transfer function at bin resolution (what the
  // region transfer function upsamples and smooths): export_transfer_function.
  auto transfer = column<vtkFloatArray>("TransferFunction", n, 4);
  const bool hasTransfer = binRgba.size() == 4 * h.counts.size();
  // A cell components or refine divided is drawn in stripes of every
  // region holding its voxels; ShownRegionId says which a bin shows (what
  // the dock draws and clicks).
  auto shownRegion = column<vtkIntArray>("ShownRegionId", n);
  const auto holders = e.voxelRegions().empty() ? std::vector<std::vector<std::int32_t>>()
                                                : regionsOfCells(a.segmentation.cells, e);
  const auto shading = HistogramShading::forCounts(h.counts);
  const auto& seg = a.segmentation;
  for (vtkIdType out = 0; out < n; ++out)
  {
    const int i = static_cast<int>(out % nx), j = static_cast<int>(out / nx);
    const bool inData = i < h.nx() && j < h.ny() && !seg.cellOfBin.empty();
    const vtkIdType b = static_cast<vtkIdType>(j) * h.nx() + i;
    const std::int32_t c = inData ? seg.cellOfBin[b] : -1;
    const std::int32_t base = c >= 0 ? e.regionOfCell()[c] : -1;
    const std::int32_t r =
      c >= 0 && !holders.empty() ? HistogramShading::stripedRegion(i, j, holders[c]) : base;
    shownRegion->SetValue(out, r);
    count->SetValue(out, inData ? static_cast<vtkIdType>(h.counts[b]) : 0);
    height->SetValue(out, inData ? seg.heights[b] : 0.0);
    cellId->SetValue(out, c);
    regionId->SetValue(out, base);
    visible->SetValue(out, r >= 0 && e.isVisible(r));
    unsigned char rgba[4] = { 0, 0, 0, 0 };
    std::array<std::uint8_t, 3> shown{ { 255, 255, 255 } };
    if (r >= 0)
    {
      const auto& col = e.color(r);
      // Deleted regions stay in the histogram, greyed.
      const double grey = HistogramShading::deletedGrey(col);
      for (int k = 0; k < 3; ++k)
      {
        const double v = e.isVisible(r) ? col[k] : grey;
        rgba[k] = static_cast<unsigned char>(std::lround(255.0 * v));
      }
      rgba[3] = 255;
      shown = shading.shade(static_cast<double>(h.counts[b]), col, e.isVisible(r));
    }
    display->SetTypedTuple(out, shown.data());
    color->SetTypedTuple(out, rgba);
    const float none[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    transfer->SetTypedTuple(out, inData && hasTransfer ? binRgba.data() + 4 * b : none);
  }
  auto* pd = image->GetPointData();
  pd->AddArray(count);
  pd->AddArray(height);
  pd->AddArray(cellId);
  pd->AddArray(regionId);
  pd->AddArray(shownRegion);
  pd->AddArray(visible);
  pd->AddArray(color);
  pd->AddArray(display);
  pd->AddArray(transfer);
  pd->SetActiveScalars("Height");
}

void fillRegions(vtkTable* table, const gve::Histogram2D& h, const gve::Analysis& a,
  const gve::Exploration& e, const gve::VoxelTally& tally, const ImageGeometry& geometry,
  const std::vector<RegionStatistics>& statistics)
{
  const auto& cells = a.segmentation.cells;
  const vtkIdType n = static_cast<vtkIdType>(cells.size());
  // Regions made by components and refine: one row each after the cells
  // (row = region id), with no cell and no peak of their own.
  const vtkIdType rows = n + static_cast<vtkIdType>(e.voxelRegions().size());
  const auto regionVoxels = regionVoxelCounts(cells, e);
  auto cellId = column<vtkIntArray>("CellId", rows);
  auto regionId = column<vtkIntArray>("RegionId", rows);
  auto active = column<vtkUnsignedCharArray>("Active", rows);
  auto visible = column<vtkUnsignedCharArray>("Visible", rows);
  auto color = column<vtkDoubleArray>("Color", rows, 3);
  auto opacity = column<vtkDoubleArray>("Opacity", rows);
  auto voxelCount = column<vtkIdTypeArray>("VoxelCount", rows);
  auto cellVoxels = column<vtkIdTypeArray>("CellVoxelCount", rows);
  auto maxBin = column<vtkIntArray>("MaxBin", rows, 2);
  auto maxValue = column<vtkDoubleArray>("MaxValue", rows, 2);
  auto maxHeight = column<vtkDoubleArray>("MaxHeight", rows);
  auto area = column<vtkIdTypeArray>("Area", rows);
  const int nx = std::max(1, h.nx());
  for (vtkIdType c = 0; c < n; ++c)
  {
    const std::int32_t r = e.regionOfCell()[c];
    const bool isActive = r == c;
    cellId->SetValue(c, static_cast<int>(c));
    regionId->SetValue(c, r);
    active->SetValue(c, isActive);
    visible->SetValue(c, e.isVisible(r));
    const auto& col = e.color(isActive ? r : static_cast<std::int32_t>(c));
    color->SetTuple3(c, col[0], col[1], col[2]);
    opacity->SetValue(c, e.opacity(isActive ? r : static_cast<std::int32_t>(c)));
    voxelCount->SetValue(c, isActive ? static_cast<vtkIdType>(regionVoxels[c]) : 0);
    cellVoxels->SetValue(c, static_cast<vtkIdType>(cells[c].voxelCount));
    const int bx = cells[c].maximumBin % nx, by = cells[c].maximumBin / nx;
    maxBin->SetTypedComponent(c, 0, bx);
    maxBin->SetTypedComponent(c, 1, by);
    maxValue->SetTypedComponent(c, 0, h.x.center(bx));
    maxValue->SetTypedComponent(c, 1, h.y.center(by));
    maxHeight->SetValue(c, cells[c].maximumHeight);
    area->SetValue(c, static_cast<vtkIdType>(cells[c].area));
  }
  auto origin = vtkSmartPointer<vtkStringArray>::New();
  origin->SetName("Origin");
  origin->SetNumberOfValues(rows);
  auto parent = column<vtkIntArray>("Parent", rows);
  for (vtkIdType c = 0; c < n; ++c)
  {
    origin->SetValue(c, "histogram");
    parent->SetValue(c, -1);
  }
  for (vtkIdType row = n; row < rows; ++row)
  {
    const std::int32_t r = static_cast<std::int32_t>(row);
    const VoxelRegion& v = e.voxelRegion(r);
    cellId->SetValue(row, -1);
    regionId->SetValue(row, r);
    active->SetValue(row, 1);
    visible->SetValue(row, e.isVisible(r));
    const auto& col = e.color(r);
    color->SetTuple3(row, col[0], col[1], col[2]);
    opacity->SetValue(row, e.opacity(r));
    voxelCount->SetValue(row, static_cast<vtkIdType>(v.totalVoxelCount()));
    cellVoxels->SetValue(row, 0);
    maxBin->SetTypedComponent(row, 0, -1);
    maxBin->SetTypedComponent(row, 1, -1);
    maxValue->SetTuple2(row, NAN, NAN);
    maxHeight->SetValue(row, NAN);
    area->SetValue(row, 0);
    origin->SetValue(row, v.origin == Operation::Kind::Refine ? "refine" : "components");
    parent->SetValue(row, v.parent);
  }
  for (vtkAbstractArray* col :
    std::initializer_list<vtkAbstractArray*>{ cellId, regionId, active, visible, color, opacity,
      voxelCount, cellVoxels, maxBin, maxValue, maxHeight, area, origin, parent })
  {
    table->AddColumn(col);
  }
  addStatisticsColumns(table, a, e, geometry, statistics);
  vtkNew<vtkIdTypeArray> counts;
  counts->SetName("VoxelTally");
  counts->SetNumberOfComponents(4);
  counts->SetComponentName(0, "Binned");
  counts->SetComponentName(1, "NonFinite");
  counts->SetComponentName(2, "Excluded");
  counts->SetComponentName(3, "OutOfRange");
  const vtkIdType t[4] = { static_cast<vtkIdType>(tally.binned),
    static_cast<vtkIdType>(tally.nonFinite), static_cast<vtkIdType>(tally.excluded),
    static_cast<vtkIdType>(tally.outOfRange) };
  counts->InsertNextTypedTuple(t);
  table->GetFieldData()->AddArray(counts);
}

void fillHierarchy(vtkTable* table, const gve::Analysis& a)
{
  const auto& joins = a.hierarchy.joins;
  const vtkIdType n = static_cast<vtkIdType>(joins.size());
  auto step = column<vtkIntArray>("Step", n);
  auto kept = column<vtkIntArray>("Kept", n);
  auto absorbed = column<vtkIntArray>("Absorbed", n);
  auto weight = column<vtkDoubleArray>("Weight", n);
  auto persistence = column<vtkDoubleArray>("Persistence", n);
  auto w1 = column<vtkDoubleArray>("W1", n);
  auto w2 = column<vtkDoubleArray>("W2", n);
  auto w3 = column<vtkDoubleArray>("W3", n);
  auto saddle = column<vtkIntArray>("SaddleBin", n);
  for (vtkIdType s = 0; s < n; ++s)
  {
    const auto& j = joins[s];
    step->SetValue(s, static_cast<int>(s));
    kept->SetValue(s, j.kept);
    absorbed->SetValue(s, j.absorbed);
    weight->SetValue(s, j.weight.total);
    persistence->SetValue(s, j.weight.persistence);
    w1->SetValue(s, j.weight.w1);
    w2->SetValue(s, j.weight.w2);
    w3->SetValue(s, j.weight.w3);
    saddle->SetValue(s, j.saddleBin);
  }
  for (vtkAbstractArray* col : std::initializer_list<vtkAbstractArray*>{
         step, kept, absorbed, weight, persistence, w1, w2, w3, saddle })
  {
    table->AddColumn(col);
  }
}

} // namespace vtkhelpers
} // namespace gve
