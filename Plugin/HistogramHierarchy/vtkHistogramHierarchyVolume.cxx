// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyInternals.h"

#include "Labeling.h"
#include "Parallel.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <new>

// Port 0 of vtkHistogramHierarchy: the labels, colours and the gradient
// bands, seeded with their ranges.

using namespace gve::vtkhelpers;

namespace
{

/// Each voxel's RGBA from its cell's (last entry: excluded voxels), for
/// the flat rendering.
template<typename Label>
void writeCellColors(const Label* cells, std::size_t voxels, std::size_t cellCount,
  std::array<unsigned char, 4>* out, const std::vector<std::array<unsigned char, 4>>& rgbaOfCell)
{
  gve::parallelFor(0, voxels,
    [&](std::size_t b, std::size_t e, unsigned)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        out[v] = rgbaOfCell[cells[v] < 0 ? cellCount : static_cast<std::size_t>(cells[v])];
      }
    });
}

} // namespace

//------------------------------------------------------------------------------
/// Port 0: the input with RegionId, CellId, the gradient magnitude and
/// (optionally) RegionColor, cropped to the requested piece.
bool vtkHistogramHierarchy::WriteVolume(vtkImageData* input, vtkImageData* source,
  vtkImageData* volume, vtkInformation* volumeInfo, bool analysed, bool cropToRequest)
{
  Internals& in = *this->Internal;
  const gve::Exploration& exploration = in.Session.exploration();
  const std::size_t voxels = static_cast<std::size_t>(in.CellIds->GetNumberOfTuples());
  // RegionId has the CellId's width: region ids are cell ids.
  auto* compactCells = vtkShortArray::SafeDownCast(in.CellIds);
  auto* wideCells = vtkIntArray::SafeDownCast(in.CellIds);
  const std::size_t cellCount = static_cast<std::size_t>(in.Session.analysis().hierarchy.cellCount);
  const auto rgbaOfCell = in.Session.cellColors();
  vtkUnsignedCharArray* rgba = this->OutputRegionColors ? in.RegionColorArrays.next("RegionColor",
                                                            4, static_cast<vtkIdType>(voxels))
                                                        : nullptr;
  if (!rgba)
  {
    in.RegionColorArrays.release(); // 4 bytes a voxel back when flat rendering ends
  }
  vtkDataArray* regionIds =
    compactCells ? static_cast<vtkDataArray*>(
                     in.CompactRegionIdArrays.next("RegionId", 1, static_cast<vtkIdType>(voxels)))
                 : static_cast<vtkDataArray*>(
                     in.RegionIdArrays.next("RegionId", 1, static_cast<vtkIdType>(voxels)));
  in.GridRegionIds = regionIds;
  if (!regionIds || (this->OutputRegionColors && !rgba))
  {
    vtkErrorMacro("Not enough memory for the region labels of " << voxels << " voxels.");
    // Through RequestData's handler: under MPI a rank that returned alone
    // would leave the others waiting in their next collective.
    throw std::bad_alloc();
  }
  const auto& table = exploration.regionOfCell();
  if (compactCells)
  {
    gve::relabel(compactCells->GetPointer(0), voxels, table,
      vtkShortArray::SafeDownCast(regionIds)->GetPointer(0));
  }
  else
  {
    gve::relabel(
      wideCells->GetPointer(0), voxels, table, vtkIntArray::SafeDownCast(regionIds)->GetPointer(0));
  }
  if (rgba)
  {
    auto* out = reinterpret_cast<std::array<unsigned char, 4>*>(rgba->GetPointer(0));
    compactCells ? writeCellColors(compactCells->GetPointer(0), voxels, cellCount, out, rgbaOfCell)
                 : writeCellColors(wideCells->GetPointer(0), voxels, cellCount, out, rgbaOfCell);
  }
  // Regions made of voxels: their ids and colours over the cells', and
  // their bands in the gradient the shaded rendering reads.
  const auto& voxelRegions = exploration.voxelRegions();
  std::vector<std::array<unsigned char, 4>> rgbaOfVoxelRegion(voxelRegions.size());
  for (std::size_t i = 0; i < voxelRegions.size(); ++i)
  {
    rgbaOfVoxelRegion[i] = in.Session.regionRgba(static_cast<int>(cellCount + i));
  }
  writeVoxelRegions(regionIds, rgba, exploration, rgbaOfVoxelRegion);
  // The bands change with the membership of the voxels and with which
  // regions need one (gve::bandKey: a hidden piece of hidden cells has
  // none), not with a colour or an opacity.
  bool bandsChanged = false;
  const std::string bandKey = gve::bandKey(exploration);
  if (in.Gradient && !voxelRegions.empty() && !in.Bands.holds(bandKey))
  {
    vtkLogScopeF(TRACE, "rendering bands");
    bandsChanged = true;
    try
    {
      gve::vtkhelpers::applyBands(
        in.Bands, in.Gradient, exploration, in.Access.dims); // (puts the previous ones back first)
    }
    catch (const std::bad_alloc&)
    {
      // The labels, the statistics and the exports are whole; only the
      // shaded rendering cannot tell the new regions from their cells.
      vtkWarningMacro(
        "Not enough memory for the rendering bands of "
        << voxelRegions.size()
        << " regions made of voxels: the shaded rendering shows them in their cells' colours "
           "until the memory is there.");
    }
  }
  else if (voxelRegions.empty() && in.Bands.applied())
  {
    gve::vtkhelpers::restoreBands(in.Bands, in.Gradient);
    in.Bands.forget(); // (its buffers' memory too, now no region needs it)
    bandsChanged = true;
  }
  // A band's lower row shows what lies around its region: the real row at
  // its shell's mean gradient, summed over every rank's piece so that all
  // ranks build one transfer function (the condition is the same on every
  // rank: the bands' key is).
  if (!voxelRegions.empty() && !in.Session.holdsShellGradients(bandKey))
  {
    const std::vector<double> mine = in.Bands.shellGradientSums(voxelRegions.size());
    std::vector<double> sums = mine;
    if (in.Ranks.distributed())
    {
      in.Ranks.allReduce(mine.data(), sums.data(), mine.size(), gve::ReduceOp::Sum);
    }
    std::vector<double> mean(voxelRegions.size(), -1.0);
    for (std::size_t i = 0; i < mean.size(); ++i)
    {
      mean[i] = sums[2 * i + 1] > 0.0 ? sums[2 * i] / sums[2 * i + 1] : -1.0;
    }
    in.Session.setShellGradients(mean, bandKey);
  }
  if (voxels > 0)
  {
    // Seeded from the cells that hold voxels anywhere: a superset of this
    // piece's ranges, the same on every rank, and no second pass over the
    // voxels to find them (-1: voxels without a cell; under MPI always
    // counted, as some rank may hold them).
    const gve::VoxelTally& tally = in.Session.tally;
    const bool withoutCell =
      tally.excluded + tally.nonFinite + tally.outOfRange > 0 || in.Ranks.distributed();
    const auto ranges = in.Session.labelRanges(withoutCell, rgbaOfCell);
    seedRanges(regionIds, { ranges.regionIds }, ranges.regionIds);
    if (rgba)
    {
      seedRanges(rgba, { ranges.rgba.begin(), ranges.rgba.end() }, ranges.rgbaNorm);
    }
    // The renderer normalises the y axis over the full 16 bits on every
    // rank, whatever its piece holds; writing or clearing bands modifies
    // the array, which drops the seeded range, so it is seeded again then.
    const std::array<double, 2> full{ { 0.0, 65535.0 } };
    if (in.Gradient && (bandsChanged || analysed))
    {
      seedRanges(in.Gradient, { full }, full);
    }
    if (analysed)
    {
      seedRanges(in.CellIds, { ranges.cellIds }, ranges.cellIds);
    }
  }

  // The input's arrays pass through; the labels cover the analysed grid,
  // under MPI the piece grown by its neighbours' planes, cropped back to
  // the piece (copies kept while their arrays do not change).
  vtkNew<vtkImageData> labels;
  labels->SetExtent(source->GetExtent());
  labels->GetPointData()->AddArray(regionIds);
  labels->GetPointData()->AddArray(in.CellIds);
  if (in.Gradient)
  {
    labels->GetPointData()->AddArray(in.Gradient);
  }
  if (rgba)
  {
    labels->GetPointData()->AddArray(rgba);
  }
  if (source != input && labels->GetNumberOfPoints() > 0)
  {
    cropImage(labels, input->GetExtent(), in.GrownCrops);
  }
  volume->ShallowCopy(input);
  for (int a = 0; a < labels->GetPointData()->GetNumberOfArrays(); ++a)
  {
    volume->GetPointData()->AddArray(labels->GetPointData()->GetArray(a));
  }
  if (cropToRequest && volumeInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int updateExtent[6], extent[6];
    input->GetExtent(extent);
    volumeInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), updateExtent);
    if (!std::equal(updateExtent, updateExtent + 6, extent) && volume->GetNumberOfPoints() > 0)
    {
      vtkLogScopeF(TRACE, "crop");
      cropImage(volume, updateExtent, in.Crops);
    }
  }
  volume->GetFieldData()->AddArray(in.Errors);
  // The visible regions and their colours, in order: what a label-map
  // export (vtkRegionLabelMapWriter) numbers 1..n.
  vtkNew<vtkIntArray> labelIds;
  labelIds->SetName("RegionLabelIds");
  vtkNew<vtkDoubleArray> labelColors;
  labelColors->SetName("RegionLabelColors");
  labelColors->SetNumberOfComponents(3);
  // The opacity each is drawn with (the highlight's too): what a pick in
  // the 3D view composites (vtkRegionPicker).
  vtkNew<vtkDoubleArray> labelOpacities;
  labelOpacities->SetName("RegionLabelOpacities");
  for (const std::int32_t r : exploration.regions())
  {
    if (exploration.isVisible(r))
    {
      labelIds->InsertNextValue(r);
      labelColors->InsertNextTuple(exploration.color(r).data());
      labelOpacities->InsertNextValue(in.Session.shownOpacity(r));
    }
  }
  volume->GetFieldData()->AddArray(labelIds);
  volume->GetFieldData()->AddArray(labelColors);
  volume->GetFieldData()->AddArray(labelOpacities);
  if (in.Gradient)
  {
    vtkNew<vtkDoubleArray> gradientRange;
    gradientRange->SetName(GradientRangeArrayName);
    // What 0 and 65535 stand for (reversed: 0 the steepest; values above
    // RealGradientTop are the bands of regions made of voxels).
    const auto span =
      gve::quantizedGradientSpan(in.Session.secondRange.min, in.Session.secondRange.max);
    gradientRange->InsertNextValue(span[0]);
    gradientRange->InsertNextValue(span[1]);
    volume->GetFieldData()->AddArray(gradientRange);
  }
  return true;
}
