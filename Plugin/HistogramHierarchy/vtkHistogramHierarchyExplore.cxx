// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyInternals.h"

#include "Labeling.h"
#include "MaterialStart.h"
#include "ParallelReductions.h"

#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <new>

// The exploration stages of vtkHistogramHierarchy: the session's explore()
// with what it reads of the voxels, and the statistics of the regions.

using namespace gve::vtkhelpers;

//------------------------------------------------------------------------------
/// The exploration state from the k-cut, the start appearance and the
/// operations: cheap, redone on every update.
void vtkHistogramHierarchy::Explore(int rank, vtkImageData* input, const Arrays& arrays)
{
  Internals& in = *this->Internal;
  const int k = std::max(1, this->NumberOfRegions);
  if (k != this->NumberOfRegions && rank == 0)
  {
    vtkWarningMacro("Number Of Regions " << this->NumberOfRegions << " is below 1; using 1.");
  }
  this->PrepareVoxelAccess(input, arrays);
  std::array<double, 3> spacing;
  input->GetSpacing(spacing.data());
  const gve::ExploreOutcome outcome = in.Session.explore(
    k, static_cast<gve::StartChoice>(this->InitialOpacities),
    [this](const std::vector<std::int32_t>& regionOfCell)
    { return this->CountRunStarts(regionOfCell); },
    spacing, &in.Access, this->FollowedTime());
  in.Errors->Reset();
  in.ErrorLines->Reset();
  for (const auto& e : outcome.errors)
  {
    in.Errors->InsertNextValue(e.describe());
    in.ErrorLines->InsertNextValue(static_cast<int>(e.line));
  }
  in.RegionMap->Reset();
  for (const auto& line : outcome.regionMap)
  {
    in.RegionMap->InsertNextValue(line);
  }
  in.CarryOverReport->Reset();
  for (const auto& line : outcome.carryOverReport)
  {
    in.CarryOverReport->InsertNextValue(line);
  }
  if (rank == 0 && outcome.reportCarryOver)
  {
    vtkWarningMacro(<< outcome.carryOverMessage());
  }
  if (rank == 0 && outcome.reportErrors)
  {
    vtkErrorMacro(<< outcome.errorMessage());
  }
}

//------------------------------------------------------------------------------
/// The Materials start's pass over the voxels: each region's runs along the
/// axes over the voxels this rank counts, then agreed over the ranks
/// (summed over the pieces of a parallel reader, rank 0's when it holds the
/// whole volume), so every rank starts from the same regions and opacities.
std::vector<std::uint64_t> vtkHistogramHierarchy::CountRunStarts(
  const std::vector<std::int32_t>& regionOfCell)
{
  Internals& in = *this->Internal;
  vtkLogScopeF(TRACE, "HistogramHierarchy: start");
  const bool inPieces = in.Ranks.distributed() && in.Layout.volumeInPieces;
  const auto& d = in.Access.dims;
  const std::array<int, 6> counted =
    inPieces ? in.CountedBox : std::array<int, 6>{ { 0, d[0], 0, d[1], 0, d[2] } };
  std::vector<std::uint64_t> starts = gve::countRunStarts(in.Access, regionOfCell, counted);
  gve::agreeRunStarts(in.Ranks, starts, inPieces);
  return starts;
}

//------------------------------------------------------------------------------
/// The time step the input holds, when regions follow time (FollowRegions
/// and an input with time steps); nothing otherwise. Under MPI rank 0's
/// answer (a rank without voxels of a reader that is not parallel may get
/// a piece without a time step): ranks that followed differently would run
/// different operations and wait for each other in their collectives. The
/// time is the pipeline's input's: under MPI the filter explores a grown
/// copy of its piece, which carries no time step (FollowRegions then never
/// followed under MPI).
std::optional<double> vtkHistogramHierarchy::FollowedTime()
{
  vtkInformation* inInfo = this->GetInputInformation(0, 0);
  vtkDataObject* input = inInfo ? inInfo->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  vtkInformation* data = input ? input->GetInformation() : nullptr;
  double followed[2] = { 0.0, 0.0 }; // (whether, the time)
  if (this->FollowRegions && inInfo &&
      inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) && data &&
      data->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    followed[0] = 1.0;
    followed[1] = data->Get(vtkDataObject::DATA_TIME_STEP());
  }
  this->Internal->Ranks.broadcast(followed, sizeof followed, 0);
  return followed[0] != 0.0 ? std::optional<double>(followed[1]) : std::nullopt;
}

//------------------------------------------------------------------------------
/// What components and refine read: the cell ids and the axis values of
/// this process's voxels, or why they cannot run here.
void vtkHistogramHierarchy::PrepareVoxelAccess(vtkImageData* input, const Arrays& arrays)
{
  Internals& in = *this->Internal;
  const int ranks = in.Ranks.size();
  // Under MPI, either the volume in pieces (a parallel reader: every rank
  // counts its own voxels and the collectives of VoxelPieces merge them),
  // or rank 0 holding it all and each other rank all of it or nothing (a
  // reader that is not parallel: MetaImage, DICOM), where rank 0's voxels
  // decide and the others follow (agreeWithRankZero).
  std::string unavailable;
  const bool inPieces = ranks > 1 && in.Layout.volumeInPieces;
  const bool holds = in.Layout.holdsWholeVolume;
  if (this->SecondAxis != GRADIENT_MAGNITUDE)
  {
    unavailable = "and need Second Axis = Gradient Magnitude (the shaded rendering tells their "
                  "regions apart through the filter's own GradientMagnitude array)";
  }
  else if (vtkShortArray::SafeDownCast(in.CellIds) &&
           in.Session.analysis().hierarchy.cellCount + gve::MaxVoxelRegions >
             gve::MaximumCompactLabel + 1)
  {
    unavailable = "and this histogram has too many cells to give them 16-bit region ids";
  }
  int extent[6];
  input->GetExtent(extent);
  in.Access = voxelAccess(in.CellIds, extent, arrays.Scalars, this->ScalarsComponent,
    in.Session.scalarRange.min, in.Gradient, in.Session.secondRange, unavailable);
  in.Access.cache = &in.VoxelCache;
  if (inPieces)
  {
    this->ShareVoxelPieces(input, arrays, unavailable);
  }
  else if (ranks > 1 && unavailable.empty())
  {
    // A rank without voxels follows rank 0 (voxelAccess calls an empty
    // piece unavailable).
    if (!holds)
    {
      in.Access.unavailable.clear();
    }
    in.Access.holdsVoxels = holds;
    in.Access.agree = [&in](std::optional<std::string>& error, std::size_t& regions)
    { gve::agreeWithRankZero(in.Ranks, error, regions); };
    in.Access.fromHolder = [&in](std::vector<std::uint64_t>& v)
    { in.Ranks.broadcast(v.data(), v.size() * sizeof(std::uint64_t), 0); };
  }
  if (in.Access.sample)
  {
    // The bands stay in the gradient from update to update; a refine that
    // is not cached needs the true values back first.
    auto sample = in.Access.sample;
    in.Access.sample =
      [&in, sample](const gve::VoxelIndices& voxels, gve::VoxelSamples& x, gve::VoxelSamples& y)
    {
      gve::vtkhelpers::restoreBands(in.Bands, in.Gradient);
      sample(voxels, x, y);
    };
  }
  gve::RefineSettings& r = in.Access.refine;
  r.binsX = gve::clampBins(this->NumberOfBins[0]);
  r.binsY = gve::clampBins(this->NumberOfBins[1]);
  r.integerX = arrays.Scalars && isIntegerType(arrays.Scalars->GetDataType()) &&
               arrays.Scalars->GetNumberOfComponents() == 1;
  // The rules the analysis ran with: a region's own histogram is read the
  // same way as the whole one.
  r.heights = in.Session.heights();
  r.weights = in.Session.weights();
}

//------------------------------------------------------------------------------
/// The volume in pieces under MPI: this rank's place and counted voxels,
/// and the collectives, in the voxel access; a rank without voxels takes
/// part with none. When any rank cannot run voxel operations, every rank
/// refuses them (one all-reduce): a rank that refused alone would leave the
/// others waiting in a collective.
void vtkHistogramHierarchy::ShareVoxelPieces(
  vtkImageData* input, const Arrays& arrays, const std::string& refused)
{
  Internals& in = *this->Internal;
  gve::VoxelAccess& a = in.Access;
  // (voxelAccess calls a piece without voxels unavailable: here it takes
  // part with none, unless the properties refuse voxel operations anyway.)
  if (arrays.EmptyPiece && in.Session.hasAnalysis() && refused.empty())
  {
    a.unavailable.clear();
    a.dims = { { 0, 0, 0 } };
    a.sample = [](const gve::VoxelIndices&, gve::VoxelSamples& x, gve::VoxelSamples& y)
    {
      x.clear();
      y.clear();
    };
  }
  if (in.Ranks.any(!a.unavailable.empty()))
  {
    if (a.unavailable.empty())
    {
      a.unavailable = "which another MPI rank cannot read here";
    }
    return;
  }
  int extent[6], whole[6];
  input->GetExtent(extent);
  this->GetInputInformation(0, 0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  a.pieces = gve::voxelPieces(in.Ranks, extent, whole, in.CountedBox);
}

//------------------------------------------------------------------------------
/// The statistics of every current region: merged from the cells' moments
/// while every region is a union of cells, from the labels once components
/// or refine made regions of voxels (from the labels over the analysed
/// grid, input: under MPI the output's are cropped to the piece).
std::vector<gve::RegionStatistics> vtkHistogramHierarchy::CurrentStatistics(
  vtkImageData* input, const Arrays& arrays)
{
  Internals& in = *this->Internal;
  const gve::Exploration& e = in.Session.exploration();
  if (e.voxelRegions().empty())
  {
    return in.Session.cellRegionStatistics();
  }
  if (!in.Access.holdsVoxels)
  {
    // Under MPI, a rank without voxels while rank 0 holds them all: rank 0
    // outputs the tables; here one empty row a region keeps the shapes.
    return std::vector<gve::RegionStatistics>(e.regions().size());
  }
  vtkLogScopeF(TRACE, "voxel region statistics");
  const gve::VoxelPieces* pieces = in.Access.pieces ? &*in.Access.pieces : nullptr;
  // Out of memory here (on any rank): the regions, their labels and the
  // exports are whole; the update goes on without the numbers that did not
  // fit.
  auto without = [&]
  {
    in.VoxelStatistics = {};
    vtkWarningMacro("Not enough memory for the statistics of the regions made of voxels: the "
                    "Regions table leaves them empty until the memory is there.");
    return std::vector<gve::RegionStatistics>(e.regions().size());
  };
  try
  {
    // One collective section: a rank out of memory ends it on every rank.
    return gve::collectively(pieces,
      [&]
      {
        gve::vtkhelpers::updateVoxelStatistics(in.VoxelStatistics, e, in.GridRegionIds, in.CellIds,
          input, arrays.Scalars, this->ScalarsComponent, in.Session.histogram,
          in.Session.statistics.shift, in.Session.statistics.moments, pieces, &in.Ranks);
        return in.VoxelStatistics.statistics(
          e, in.Session.histogram, in.Session.analysis(), in.Session.statistics.shift);
      });
  }
  catch (const std::bad_alloc&)
  {
    return without();
  }
  catch (const gve::CollectiveAbandoned&)
  {
    return without();
  }
}
