// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyInternals.h"

#include "Histogram.h"
#include "Labeling.h"
#include "LargeBuffer.h"
#include "ParallelReductions.h"
#include "PieceBorders.h"
#include "VolumePasses.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <new>

// The analysis stages of vtkHistogramHierarchy: ranges, histogram, cells
// and hierarchy, each voxel's cell and the cells' statistics.

using namespace gve::vtkhelpers;

namespace
{

/// The x and y ranges over this piece's counted voxels, reduced over all
/// ranks (y: the gradient magnitude, whose pass also stores each voxel's
/// magnitude in bins for the binning pass; or the second array).
void measureRanges(const gve::Grid& grid, vtkDataArray* xArray, vtkDataArray* yArray, bool gradient,
  std::int32_t* bins, gve::Communicator& ranks, gve::ValueRange& xr, gve::ValueRange& yr)
{
  if (gradient)
  {
    const gve::GradientRanges r = gve::measureGradient(grid, scalarView(xArray), bins);
    xr = gve::reduceRange(ranks, r.x);
    yr = gve::reduceRange(ranks, r.y);
    return;
  }
  xr = gve::reduceRange(ranks, gve::fieldRange(grid, scalarView(xArray)));
  yr = gve::reduceRange(ranks, gve::fieldRange(grid, scalarView(yArray)));
}

/// The grid the core reads: the piece's dimensions and spacing, with the
/// ghost voxels other ranks own marked uncounted and hidden ones excluded
/// (the two masks live in the caller's vectors), and under MPI the box of
/// grid indices this rank counts (what components and refine count).
gve::Grid analysisGrid(vtkImageData* input, vtkInformation* inInfo, gve::Communicator& ranks,
  bool emptyPiece, std::vector<std::uint8_t>& uncounted, std::vector<std::uint8_t>& hidden,
  std::array<int, 6>& counted)
{
  int extent[6];
  input->GetExtent(extent);
  gve::Grid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    grid.spacing[a] = input->GetSpacing()[a];
  }
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const int piece = ranks.rank();
  const int pieces = ranks.size();
  // Ranks that hold the whole image (a serial reader's rank 0, or every
  // rank when a consumer asked each for everything) would count it more
  // than once: the first of them counts it, the others count nothing.
  // (A collective call: every rank makes it, empty or not.)
  const bool holdsWhole = !emptyPiece && std::equal(extent, extent + 6, whole);
  const int firstWhole = gve::firstRankWith(ranks, holdsWhole);
  counted = { { 0, 0, 0, 0, 0, 0 } };
  if (emptyPiece)
  {
    grid.dims = { 0, 1, 1 };
    return grid;
  }
  vtkDataArray* ghosts = input->GetPointGhostArray();
  if (firstWhole < pieces && piece != firstWhole)
  {
    uncounted.assign(grid.voxelCount(), 1);
  }
  else
  {
    uncounted = uncountedVoxels(extent, whole, piece, pieces, ghosts);
    counted = pieces > 1 && !holdsWhole
                ? countedBox(extent, whole, piece, pieces)
                : std::array<int, 6>{ { 0, grid.dims[0], 0, grid.dims[1], 0, grid.dims[2] } };
  }
  hidden = hiddenVoxels(ghosts);
  grid.uncounted = uncounted.empty() ? nullptr : uncounted.data();
  grid.excluded = hidden.empty() ? nullptr : hidden.data();
  return grid;
}

/// The per-voxel bins (a malloc'ed int32 buffer) relabelled into cells as
/// the CellId array: shrunk in place to 16 bits when every id fits (in the
/// relabelling pass), so the array costs 2 bytes a voxel and the peak never
/// holds two copies.
vtkSmartPointer<vtkDataArray> adoptCellIds(
  std::int32_t* cells, std::size_t voxels, const std::vector<std::int32_t>& cellOfBin, bool compact)
{
  const vtkIdType n = static_cast<vtkIdType>(voxels);
  if (!compact)
  {
    gve::relabelInPlace(cells, voxels, cellOfBin);
  }
  else
  {
    gve::relabelCompact(cells, voxels, cellOfBin);
    void* shrunk = std::realloc(cells, std::max<std::size_t>(1, voxels) * 2);
    auto* data = static_cast<short*>(shrunk ? shrunk : cells);
    auto a = vtkSmartPointer<vtkShortArray>::New();
    a->SetName("CellId");
    a->SetArray(data, n, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    return a;
  }
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName("CellId");
  a->SetArray(cells, n, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return a;
}

} // namespace

//------------------------------------------------------------------------------
/// Frees the previous labels' values now, even though ParaView's post filter
/// still holds their arrays until it re-runs: a re-analysis must not hold
/// old and new labels at once.
void vtkHistogramHierarchy::ReleaseLabels()
{
  Internals& in = *this->Internal;
  // Voxel regions and their bands belong to the old labels.
  in.Bands.forget();
  in.VoxelCache.clear();
  in.VoxelStatistics.forget();
  in.Access = gve::VoxelAccess();
  in.Session.releaseVoxelAccess();
  for (vtkDataArray* old :
    { static_cast<vtkDataArray*>(in.CellIds.Get()), static_cast<vtkDataArray*>(in.Gradient.Get()) })
  {
    if (old)
    {
      old->Initialize();
    }
  }
  in.Gradient = nullptr;
  in.CellIds = nullptr;
  in.GridRegionIds = nullptr;
  in.CompactRegionIdArrays.release();
  in.RegionIdArrays.release();
}

//------------------------------------------------------------------------------
/// The analysis properties, checked against their documented domains
/// (state files and scripts bypass the GUI's ranges): each value outside is
/// reported with what is used instead.
gve::CheckedAnalysisSettings vtkHistogramHierarchy::CheckedAnalysisProperties(const Arrays& arrays)
{
  gve::AnalysisSettings settings;
  settings.binsX = this->NumberOfBins[0];
  settings.binsY = this->NumberOfBins[1];
  settings.logHeights = this->HeightScale != LINEAR;
  settings.smoothingSigma = this->SmoothingSigma;
  settings.paperRules = this->HierarchyRules == PAPER_RULES;
  settings.representativeSaddle = this->RepresentativeSaddle;
  settings.noiseFraction = this->NoiseFraction;
  settings.noisePeakCount = this->NoisePeakCount;
  settings.useHeight = this->UseHeightFactor;
  settings.useArea = this->UseAreaFactor;
  settings.useDistance = this->UseDistanceFactor;
  gve::CheckedAnalysisSettings checked = gve::checkAnalysisSettings(settings);
  for (const std::string& warning : checked.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  vtkDataArray* scalars = arrays.Scalars;
  if (scalars && scalars->GetNumberOfComponents() > 1 &&
      (this->ScalarsComponent >= scalars->GetNumberOfComponents() || this->ScalarsComponent < -1))
  {
    vtkWarningMacro("Scalars Component " << this->ScalarsComponent << " does not exist in '"
                                         << arrays.ScalarsName << "' (components 0 to "
                                         << scalars->GetNumberOfComponents() - 1
                                         << "); using the magnitude.");
  }
  return checked;
}

//------------------------------------------------------------------------------
/// Under MPI: the piece the analysis reads, grown by its neighbours'
/// planes, exchanged again only when the input changed (inputChanged: on
/// any rank, agreed in RankLayout, as the exchange is collective); arrays
/// then point into it. nullptr (reported) when the ranks' arrays disagree.
vtkImageData* vtkHistogramHierarchy::GrowPiece(
  vtkInformationVector** inputVector, vtkImageData* input, bool inputChanged, Arrays& arrays)
{
  Internals& in = *this->Internal;
  vtkMultiProcessController* controller = in.Ranks.controller();
  if (inputChanged)
  {
    vtkLogScopeF(TRACE, "HistogramHierarchy: piece borders");
    in.Grown = nullptr; // the previous copy goes before the new one is made
    in.GrownCrops.Entries.clear();
    int whole[6];
    inputVector[0]->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    std::vector<vtkDataArray*> grown;
    std::string error;
    in.Grown = growPiece(input, whole,
      { arrays.Scalars, arrays.Second, input->GetPointGhostArray() }, controller, grown, error);
    if (!in.Grown)
    {
      vtkErrorMacro("Cannot exchange the voxels at the MPI piece borders: " << error << ".");
      return nullptr;
    }
    in.GrownArrays = { { grown[0], grown[1] } };
  }
  arrays.Scalars = in.GrownArrays[0];
  arrays.Second = in.GrownArrays[1];
  return in.Grown;
}

//------------------------------------------------------------------------------
/// Ranges, histogram, cells and hierarchy (and the gradient magnitude array
/// the region transfer function renders with), reduced over all ranks.
bool vtkHistogramHierarchy::Analyze(
  vtkInformationVector** inputVector, vtkImageData* input, const Arrays& arrays)
{
  Internals& in = *this->Internal;
  vtkMultiProcessController* controller = in.Ranks.controller();
  this->UpdateProgress(0.0);
  vtkDataArray* scalars = arrays.Scalars;
  const gve::CheckedAnalysisSettings settings = this->CheckedAnalysisProperties(arrays);

  std::vector<std::uint8_t> uncounted, hidden;
  // Scoped logs (no start/end pairs): an out-of-memory exception leaves
  // them closed on its way to RequestData's message.
  gve::Grid grid;
  {
    vtkLogScopeF(TRACE, "voxel masks");
    grid = analysisGrid(input, inputVector[0]->GetInformationObject(0), in.Ranks, arrays.EmptyPiece,
      uncounted, hidden, in.CountedBox);
  }

  vtkSmartPointer<vtkDataArray> x =
    scalars ? singleComponent(scalars, this->ScalarsComponent) : nullptr;
  vtkSmartPointer<vtkDataArray> y = arrays.Second ? singleComponent(arrays.Second, 0) : nullptr;
  // Without data on this rank, the reductions still need a type.
  vtkNew<vtkDoubleArray> none;
  vtkDataArray* xArray = x ? x.Get() : none.Get();
  vtkDataArray* yArray = y ? y.Get() : xArray;
  const bool gradient = this->SecondAxis == GRADIENT_MAGNITUDE;

  // The bin of every voxel (first, with the gradient, its magnitude), then
  // (relabelled in place) its cell: owned here until it becomes the CellId
  // array, so it can shrink to 16 bits in place.
  in.Session.forget(); // until this analysis completes (an abort leaves none)
  this->ReleaseLabels();
  const std::size_t voxelCount = grid.voxelCount();
  std::unique_ptr<std::int32_t, void (*)(void*)> binBuffer(
    static_cast<std::int32_t*>(gve::allocateLarge(voxelCount * 4)), std::free);
  if (!binBuffer)
  {
    vtkErrorMacro("Not enough memory for the cell id of " << voxelCount << " voxels.");
    // Through RequestData's handler: under MPI a rank that returned alone
    // would leave the others waiting in their next collective.
    throw std::bad_alloc();
  }

  // 1. Ranges, reduced over all ranks (with the gradient: the pass that
  // evaluates the stencil, once).
  gve::ValueRange xr, yr;
  {
    vtkLogScopeF(TRACE, "ranges");
    measureRanges(grid, xArray, yArray, gradient, binBuffer.get(), in.Ranks, xr, yr);
  }
  this->UpdateProgress(0.2);
  if (this->GetAbortExecute())
  {
    return false;
  }

  // 2. Bins of every voxel and the counts, reduced over all ranks.
  const bool integer[2] = { x && isIntegerType(x->GetDataType()),
    !gradient && y && isIntegerType(y->GetDataType()) };
  bool binned = false;
  {
    vtkLogScopeF(TRACE, "histogram");
    binned = this->BinVoxels(
      grid, xArray, yArray, xr, yr, integer, arrays.EmptyPiece, settings, binBuffer.get());
  }
  this->UpdateProgress(0.7);
  if (!binned || this->GetAbortExecute())
  {
    return false;
  }

  // 3. Cells, graph and hierarchy (identical on every rank), then each
  // voxel's cell and the cells' statistics.
  if (!this->BuildCells(input, grid, xArray, settings, binBuffer.release()))
  {
    in.Session.forget();
    return false;
  }
  if (in.Ranks.distributed())
  {
    // At the planes the ranks exchanged the stencil was one-sided: those
    // voxels take the cells and gradients their owners computed, so every
    // voxel a rank holds is the one-process one (components, refine and the
    // rendering bands read them).
    int whole[6];
    inputVector[0]->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    std::string error;
    if (!refreshGrownPlanes(vtkImageData::GetData(inputVector[0]), whole,
          { in.CellIds.Get(), in.Gradient.Get() }, controller, error))
    {
      vtkErrorMacro("Cannot exchange the cells at the MPI piece borders: " << error << ".");
      in.Session.forget();
      return false;
    }
  }
  this->ReportTally(arrays);
  in.AnalysisComputed.Modified();
  return true;
}

//------------------------------------------------------------------------------
/// Stage 2 of Analyze: the binnings from the global ranges, the binning
/// pass (with the gradient: the stored magnitudes become the 2D bins and the
/// quantised GradientMagnitude array), the counts reduced over all ranks.
bool vtkHistogramHierarchy::BinVoxels(const gve::Grid& grid, vtkDataArray* xArray,
  vtkDataArray* yArray, const gve::ValueRange& xr, const gve::ValueRange& yr, const bool integer[2],
  bool emptyPiece, const gve::CheckedAnalysisSettings& settings, std::int32_t* bins)
{
  Internals& in = *this->Internal;
  const bool distributed = in.Ranks.distributed();
  const bool gradient = this->SecondAxis == GRADIENT_MAGNITUDE;
  // Reduce the integer flags too, so empty ranks bin like the others.
  const bool globalFlags[2] = { in.Ranks.all(emptyPiece || integer[0]),
    in.Ranks.all(emptyPiece || integer[1]) };
  gve::Histogram2D& h = in.Session.histogram;
  h.x = gve::AxisBinning::fromRange(xr.min, xr.max, settings.binsX, globalFlags[0] != 0);
  h.y = gve::AxisBinning::fromRange(yr.min, yr.max, settings.binsY, globalFlags[1] != 0);
  const std::size_t voxelCount = grid.voxelCount();
  gve::VoxelTally tally;
  if (gradient)
  {
    // The y axis of the region transfer function: the same gradient as the
    // histogram's, stored in the same pass, 16 bits over the global range.
    in.Gradient = newLargeArray<vtkUnsignedShortArray>(
      GradientArrayName, 1, static_cast<vtkIdType>(voxelCount));
    if (!in.Gradient)
    {
      vtkErrorMacro("Not enough memory for the gradient magnitude of " << voxelCount << " voxels.");
      // Through RequestData's handler: under MPI a rank that returned alone
      // would leave the others waiting in their next collective.
      throw std::bad_alloc();
    }
    // Real gradients fill 0..RealGradientTop, the steepest at 0; the values
    // above are the bands of regions made of voxels (TransferImage.h).
    const auto span = gve::quantizedGradientSpan(yr.min, yr.max);
    const gve::QuantizedGradient quantized{ in.Gradient->GetPointer(0), span[0], span[1] };
    tally = gve::binWithGradient(grid, scalarView(xArray), h.x, h.y, bins, h.counts, quantized);
  }
  else
  {
    tally =
      gve::binWithAttribute(grid, scalarView(xArray), scalarView(yArray), h.x, h.y, bins, h.counts);
  }
  if (distributed)
  {
    gve::reduceCounts(in.Ranks, h.counts, tally);
  }
  in.Session.tally = tally;
  in.Session.scalarRange = xr;
  in.Session.secondRange = yr;
  return true;
}

//------------------------------------------------------------------------------
/// Stage 3 of Analyze: cells and hierarchy from the histogram, then the
/// bins buffer (ownership taken) relabelled into the CellId array, and the
/// cells' statistics.
bool vtkHistogramHierarchy::BuildCells(vtkImageData* input, const gve::Grid& grid,
  vtkDataArray* xArray, const gve::CheckedAnalysisSettings& settings, std::int32_t* bins)
{
  Internals& in = *this->Internal;
  {
    vtkLogScopeF(TRACE, "cells and hierarchy");
    in.Session.analyse(settings);
  }
  this->UpdateProgress(0.9);
  {
    vtkLogScopeF(TRACE, "cell ids");
    const gve::Analysis& a = in.Session.analysis();
    in.CellIds = adoptCellIds(bins, grid.voxelCount(), a.segmentation.cellOfBin,
      a.hierarchy.cellCount <= gve::MaximumCompactLabel + 1);
  }
  if (!in.CellIds)
  {
    vtkErrorMacro("Not enough memory for the cell ids.");
    // Through RequestData's handler: under MPI a rank that returned alone
    // would leave the others waiting in their next collective.
    throw std::bad_alloc();
  }
  vtkLogScopeF(TRACE, "cell statistics");
  this->MeasureCells(input, grid, xArray);
  return true;
}

/// Warns about the voxels an analysis left out.
void vtkHistogramHierarchy::ReportTally(const Arrays& arrays)
{
  const gve::VoxelTally& tally = this->Internal->Session.tally;
  if (tally.nonFinite > 0)
  {
    vtkWarningMacro(<< tally.nonFinite << " voxels were left out of the histogram: their value"
                    << (this->SecondAxis == GRADIENT_MAGNITUDE ? " or gradient magnitude" : "")
                    << " is NaN or infinite (a gradient overflows next to values near the "
                       "largest double).");
  }
  if (tally.binned == 0)
  {
    vtkWarningMacro(
      "No voxel of '" << arrays.ScalarsName << "' has a finite value: there are no regions.");
  }
}

//------------------------------------------------------------------------------
/// The sums behind the region statistics, per cell, over this piece's
/// counted voxels, then reduced over all ranks: regions merge their cells'
/// at every update without another pass over the voxels.
void vtkHistogramHierarchy::MeasureCells(
  vtkImageData* input, const gve::Grid& grid, vtkDataArray* values)
{
  Internals& in = *this->Internal;
  gve::StatisticsSource& st = in.Session.statistics;
  const std::size_t cellCount = static_cast<std::size_t>(in.Session.analysis().hierarchy.cellCount);
  st.shift = in.Session.scalarRange.valid
               ? 0.5 * (in.Session.scalarRange.min + in.Session.scalarRange.max)
               : 0.0;
  st.geometry = imageGeometryOf(input);
  int extent[6];
  input->GetExtent(extent);
  const std::array<int, 3> origin{ { extent[0], extent[2], extent[4] } };
  const bool empty = grid.voxelCount() == 0 || values->GetNumberOfTuples() == 0;
  st.moments.assign(cellCount, gve::CellMoments());
  if (!empty)
  {
    st.moments = gve::cellMoments(
      grid, scalarView(values), labelView(in.CellIds), cellCount, origin, st.shift);
  }
  if (in.Ranks.distributed())
  {
    gve::reduceMoments(in.Ranks, st.moments);
  }
}
