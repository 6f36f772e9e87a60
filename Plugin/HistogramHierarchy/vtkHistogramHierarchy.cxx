// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHistogramHierarchy.h"

#include "HistogramHierarchyInternals.h"
#include "HistogramHierarchyTables.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cstdlib>
#include <new>

vtkStandardNewMacro(vtkHistogramHierarchy);

using namespace gve::vtkhelpers;

void vtkHistogramHierarchy::fillSummaries(
  Internals& in, const std::vector<gve::RegionStatistics>& stats)
{
  const auto axes = in.Session.axesSummary().encode();
  in.HistogramAxes->SetNumberOfValues(static_cast<vtkIdType>(axes.size()));
  std::copy(axes.begin(), axes.end(), in.HistogramAxes->GetPointer(0));
  const auto rows = gve::encodeRegionSummary(in.Session.summaryRows(stats));
  in.RegionSummary->SetNumberOfValues(static_cast<vtkIdType>(rows.size()));
  std::copy(rows.begin(), rows.end(), in.RegionSummary->GetPointer(0));
}

//------------------------------------------------------------------------------
vtkHistogramHierarchy::vtkHistogramHierarchy()
  : Internal(new Internals)
{
  const gve::AnalysisSettings defaults;
  this->NumberOfBins[0] = defaults.binsX;
  this->NumberOfBins[1] = defaults.binsY;
  this->HeightScale = defaults.logHeights ? LOG : LINEAR;
  this->SmoothingSigma = defaults.smoothingSigma;
  this->HierarchyRules = defaults.paperRules ? PAPER_RULES : CUSTOM_RULES;
  this->RepresentativeSaddle = defaults.representativeSaddle;
  this->NoiseFraction = defaults.noiseFraction;
  this->NoisePeakCount = defaults.noisePeakCount;
  this->UseHeightFactor = defaults.useHeight;
  this->UseAreaFactor = defaults.useArea;
  this->UseDistanceFactor = defaults.useDistance;
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->Internal->Errors->SetName("OperationErrors");
  this->Internal->RegionMap->SetName("RegionMap");
  this->Internal->CarryOverReport->SetName("CarryOverReport");
  this->Internal->AnalysisChanged.Modified();
}

vtkHistogramHierarchy::~vtkHistogramHierarchy()
{
  this->SetScalarsUsed(nullptr);
}

void vtkHistogramHierarchy::AnalysisModified()
{
  this->Internal->AnalysisChanged.Modified();
  this->Modified();
}

#define gveAnalysisSetter(name, type)                                                              \
  void vtkHistogramHierarchy::Set##name(type value)                                                \
  {                                                                                                \
    if (this->name != value)                                                                       \
    {                                                                                              \
      this->name = value;                                                                          \
      this->AnalysisModified();                                                                    \
    }                                                                                              \
  }
gveAnalysisSetter(ScalarsComponent, int);
gveAnalysisSetter(HeightScale, int);
gveAnalysisSetter(SmoothingSigma, double);
gveAnalysisSetter(RepresentativeSaddle, int);
gveAnalysisSetter(NoiseFraction, double);
gveAnalysisSetter(NoisePeakCount, int);
gveAnalysisSetter(HierarchyRules, int);
gveAnalysisSetter(UseHeightFactor, bool);
gveAnalysisSetter(UseAreaFactor, bool);
gveAnalysisSetter(UseDistanceFactor, bool);
#undef gveAnalysisSetter

void vtkHistogramHierarchy::SetSecondAxis(int mode)
{
  mode = mode == POINT_ARRAY ? POINT_ARRAY : GRADIENT_MAGNITUDE;
  if (this->SecondAxis != mode)
  {
    this->SecondAxis = mode;
    this->AnalysisModified();
  }
}

void vtkHistogramHierarchy::SetNumberOfBins(int nx, int ny)
{
  if (this->NumberOfBins[0] != nx || this->NumberOfBins[1] != ny)
  {
    this->NumberOfBins[0] = nx;
    this->NumberOfBins[1] = ny;
    this->AnalysisModified();
  }
}

void vtkHistogramHierarchy::AddOperation(const char* line)
{
  this->Internal->Session.operations.emplace_back(line ? line : "");
  this->Modified();
}

void vtkHistogramHierarchy::ClearOperations()
{
  if (!this->Internal->Session.operations.empty())
  {
    this->Internal->Session.operations.clear();
    this->Modified();
  }
}

void vtkHistogramHierarchy::SetOperations(const std::vector<std::string>& lines)
{
  if (this->Internal->Session.operations != lines)
  {
    this->Internal->Session.operations = lines;
    this->Modified();
  }
}

int vtkHistogramHierarchy::GetNumberOfOperations() const
{
  return static_cast<int>(this->Internal->Session.operations.size());
}

const char* vtkHistogramHierarchy::GetOperation(int index) const
{
  return index >= 0 && index < this->GetNumberOfOperations()
           ? this->Internal->Session.operations[index].c_str()
           : nullptr;
}

vtkStringArray* vtkHistogramHierarchy::GetOperationErrors()
{
  return this->Internal->Errors;
}

vtkIntArray* vtkHistogramHierarchy::GetOperationErrorLines()
{
  return this->Internal->ErrorLines;
}

void vtkHistogramHierarchy::AddCarriedRegionsLine(const char* line)
{
  this->Internal->Session.carriedRegions.emplace_back(line ? line : "");
  this->Modified();
}

void vtkHistogramHierarchy::ClearCarriedRegions()
{
  if (!this->Internal->Session.carriedRegions.empty())
  {
    this->Internal->Session.carriedRegions.clear();
    this->Modified();
  }
}

void vtkHistogramHierarchy::AddHighlightRegion(int region)
{
  this->Internal->Session.highlight.push_back(region);
  this->Modified();
}

void vtkHistogramHierarchy::ClearHighlightRegions()
{
  if (!this->Internal->Session.highlight.empty())
  {
    this->Internal->Session.highlight.clear();
    this->Modified();
  }
}

vtkDoubleArray* vtkHistogramHierarchy::GetHistogramAxes()
{
  return this->Internal->HistogramAxes;
}

vtkDoubleArray* vtkHistogramHierarchy::GetRegionSummary()
{
  return this->Internal->RegionSummary;
}

//------------------------------------------------------------------------------
int vtkHistogramHierarchy::GetAnalysisCount() const
{
  return this->Internal->Session.analysisCount();
}

int vtkHistogramHierarchy::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkHistogramHierarchy::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(),
    port == REGIONS_PORT || port == HIERARCHY_PORT ? "vtkTable" : "vtkImageData");
  return 1;
}

int vtkHistogramHierarchy::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* volumeInfo = outputVector->GetInformationObject(VOLUME_PORT);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  volumeInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  volumeInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);

  // The histogram image always has the requested (clamped) bins.
  vtkInformation* histogramInfo = outputVector->GetInformationObject(HISTOGRAM_PORT);
  const int nx = gve::clampBins(this->NumberOfBins[0]), ny = gve::clampBins(this->NumberOfBins[1]);
  // Only rank 0 outputs ports 1-3. The other ranks announce an empty
  // histogram, so that updating port 1 does not re-execute the filter there
  // to fill an extent they leave empty (it did, on every update).
  const bool first = ControllerCommunicator().rank() == 0;
  const int histogramExtent[6] = { 0, first ? nx - 1 : -1, 0, first ? ny - 1 : -1, 0,
    first ? 0 : -1 };
  histogramInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), histogramExtent, 6);
  histogramInfo->Remove(vtkDataObject::ORIGIN());
  histogramInfo->Remove(vtkDataObject::SPACING());
  return 1;
}

int vtkHistogramHierarchy::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int port = request->Get(vtkExecutive::FROM_OUTPUT_PORT());
  port = port < 0 ? VOLUME_PORT : port;
  vtkInformation* outInfo = outputVector->GetInformationObject(port);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int piece =
    outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
                       ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
                       : 1;
  const int ghosts = port == VOLUME_PORT && outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
                       ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
                       : 0;
  // Piece requests (not an explicit extent) are what ParaView's parallel
  // readers split themselves. Central differences at piece borders need the
  // neighbouring piece's voxels: under MPI the ranks exchange that plane
  // (growPiece); a piece asked for in one process (streaming) gets it as
  // one more ghost layer than asked for.
  const bool distributed = ControllerCommunicator().distributed();
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), piece);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), pieces);
  inInfo->Set(
    SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), pieces > 1 ? (distributed ? ghosts : ghosts + 1) : 0);
  return 1;
}

//------------------------------------------------------------------------------
/// Resolves the arrays the user chose (input arrays 0 and 1) and checks
/// them before anything reads them: traces and state files can name any
/// array of any association, not only what the GUI lists.
bool vtkHistogramHierarchy::SelectArrays(vtkImageData* input, Arrays& arrays)
{
  arrays.EmptyPiece = input->GetNumberOfPoints() == 0;
  const bool needSecond = this->SecondAxis == POINT_ARRAY;
  for (int idx = 0; idx < (needSecond ? 2 : 1); ++idx)
  {
    const char* role = idx == 0 ? "Scalars" : "Second Array";
    vtkInformation* info = this->GetInputArrayInformation(idx);
    const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
                         ? info->Get(vtkDataObject::FIELD_NAME())
                         : nullptr;
    const int association = info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
                              ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
                              : vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* array = nullptr;
    if (name && *name)
    {
      if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
          association != vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS)
      {
        vtkErrorMacro(<< role << " '" << name << "' is " << associationName(association)
                      << "; Histogram Hierarchy needs a point array (one value per voxel).");
        return false;
      }
      array = input->GetPointData()->GetArray(name);
      if (!array && !arrays.EmptyPiece)
      {
        const bool other = input->GetPointData()->GetAbstractArray(name) != nullptr;
        vtkErrorMacro(<< role << " '" << name << "' "
                      << (other ? "is not a numeric array" : "is not a point array of the input")
                      << "; the input's numeric point arrays: " << pointArrayNames(input) << ".");
        return false;
      }
    }
    else if (idx == 0)
    {
      // Nothing chosen (a script that never set Scalars): the active
      // scalars, else the first numeric point array, as ParaView's filters do.
      array = input->GetPointData()->GetScalars();
      for (int a = 0; !array && a < input->GetPointData()->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* candidate = input->GetPointData()->GetArray(a);
        if (candidate && candidate != input->GetPointGhostArray())
        {
          array = candidate;
        }
      }
      if (!array && !arrays.EmptyPiece)
      {
        vtkErrorMacro("Histogram Hierarchy needs a numeric point array: the input has none.");
        return false;
      }
    }
    else if (!arrays.EmptyPiece)
    {
      vtkErrorMacro("Second Axis is 'Point Array' but no Second Array is chosen.");
      return false;
    }
    if (array && array->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      vtkErrorMacro(<< role << " '" << (array->GetName() ? array->GetName() : "") << "' has "
                    << array->GetNumberOfTuples() << " values for " << input->GetNumberOfPoints()
                    << " voxels.");
      return false;
    }
    (idx == 0 ? arrays.Scalars : arrays.Second) = array;
  }
  arrays.ScalarsName = arrays.Scalars && arrays.Scalars->GetName() ? arrays.Scalars->GetName() : "";
  if (!arrays.EmptyPiece)
  {
    this->SetScalarsUsed(arrays.ScalarsName.c_str());
  }
  return true;
}

namespace
{
const char* const AnalysisStage = "while analysing the histogram";
}

//------------------------------------------------------------------------------
int vtkHistogramHierarchy::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // An allocation that does not fit is an error message and a failed
  // update, never an exception through ParaView that ends the session.
  bool here = true;
  try
  {
    return this->RunRequestData(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
  }
  catch (const gve::CollectiveAbandoned& abandoned)
  {
    // A collective outside an operation's section that a rank could not
    // hold the buffers of (every rank throws: here on that one).
    here = abandoned.here;
  }
  const int ranks = this->Internal->Ranks.size();
  if (ranks > 1)
  {
    // Outside an operation (whose collectives every rank leaves together,
    // gve::collectively) the other ranks would wait for this one in their
    // next collective for ever: the job ends, saying why, rather than hang.
    // The rank out of memory ends it; the others only fail this update, so
    // that its message is out before the job is torn down.
    if (!here)
    {
      vtkErrorMacro("Another MPI rank had not enough memory for this update of Histogram "
                    "Hierarchy ("
                    << this->Internal->Stage << "); it ends the MPI job.");
      return 0;
    }
    vtkErrorMacro(
      "Not enough memory on MPI rank "
      << this->Internal->Ranks.rank() << " of " << ranks
      << " for this update of Histogram Hierarchy (" << this->Internal->Stage
      << "): the other ranks cannot go on without it; ending the MPI job. Use more ranks or "
         "nodes, or a smaller volume.");
    std::abort();
  }
  vtkErrorMacro("Not enough memory for this update of Histogram Hierarchy ("
                << this->Internal->Stage
                << "; operations: " << this->Internal->Session.operations.size()
                << " lines); the output is left empty.");
  // A half-built analysis is dropped; after it (the operations are
  // transactional, the outputs are rebuilt each update) it is kept, so the
  // next update does not need the memory of a whole analysis again.
  if (this->Internal->Stage == AnalysisStage)
  {
    this->Internal->Session.forget();
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkHistogramHierarchy::RunRequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* volume = vtkImageData::GetData(outputVector, VOLUME_PORT);
  vtkImageData* histogram = vtkImageData::GetData(outputVector, HISTOGRAM_PORT);
  vtkTable* regions = vtkTable::GetData(outputVector, REGIONS_PORT);
  vtkTable* joins = vtkTable::GetData(outputVector, HIERARCHY_PORT);
  if (!input || !volume || !histogram || !regions || !joins)
  {
    vtkErrorMacro("Histogram Hierarchy needs an image (vtkImageData) as input.");
    return 0;
  }
  Internals& in = *this->Internal;
  in.Stage = "while reading the input";
  const int rank = in.Ranks.rank();
  const bool distributed = in.Ranks.distributed();
  // Ranks share the machine's cores: mpiexec -n 2 on two cores must not
  // run four threads. (Assumes the ranks share one machine; on a cluster
  // node with fewer ranks than cores this leaves cores idle.)
  gve::setWorkerLimit(
    distributed ? std::max(1u, gve::systemWorkerCount() / static_cast<unsigned>(in.Ranks.size()))
                : 0u);

  Arrays arrays;
  if (!distributed && input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input image has no voxels (did its reader fail?).");
    in.Session.forget();
    return 0;
  }
  if (!this->SelectArrays(input, arrays))
  {
    in.Session.forget();
    in.Source = gve::TransferSource();
    in.SourceTime.Modified();
    return 0;
  }

  // The data object's own MTime moves whenever the pipeline touches its
  // information, so the cache is keyed on what the analysis reads.
  const InputKey key = InputKey::Of(input, arrays.Scalars, arrays.Second);
  // Agreed by the ranks (the analysis is collective): a rank that follows
  // the one holding the volume reads an empty piece at every time step, so
  // its own key does not change when the holder's does.
  const bool localStale =
    !in.Session.hasAnalysis() || in.AnalysisChanged > in.AnalysisComputed || !(key == in.Key);
  const bool stale = distributed ? in.Ranks.any(localStale) : localStale;
  // Under MPI the analysis reads the piece grown by the planes of its
  // neighbours (exchanged here, not asked of the reader: see growPiece).
  in.Layout = agreeOnLayout(in.Ranks, input, this->GetInputInformation(0, 0),
    outputVector->GetInformationObject(VOLUME_PORT), !in.Grown || !(key == in.GrownKey));
  vtkImageData* source =
    distributed ? this->GrowPiece(inputVector, input, in.Layout.inputChanged, arrays) : input;
  if (!source)
  {
    in.Session.forget();
    return 0;
  }
  in.GrownKey = key;
  if (stale)
  {
    // The previous labels are about to be replaced: let them go first, so a
    // re-analysis never holds the old arrays and the new ones at once.
    volume->Initialize();
    // Stage timings: pvpython/pvbatch --verbosity=9 (TRACE; or
    // vtkLogger.SetStderrVerbosity) prints each scope's duration.
    vtkLogScopeF(TRACE, "HistogramHierarchy: analysis");
    in.Stage = AnalysisStage;
    if (!this->Analyze(inputVector, source, arrays))
    {
      return 0;
    }
    in.Key = key;
  }

  // Scoped logs (not start/end pairs): an out-of-memory exception leaves
  // them closed on its way to RequestData's message.
  {
    vtkLogScopeF(TRACE, "HistogramHierarchy: explore");
    in.Stage = "while applying the operations";
    this->Explore(rank, source, arrays);
  }
  this->UpdateProgress(0.92);
  bool written = false;
  {
    vtkLogScopeF(TRACE, "HistogramHierarchy: write volume");
    in.Stage = "while writing the region volume";
    written = this->WriteVolume(input, source, volume,
      outputVector->GetInformationObject(VOLUME_PORT), stale, in.Layout.everyRankHoldsRequest);
  }
  if (!written)
  {
    volume->Initialize();
    return 0;
  }
  vtkDataArray* shownScalars = arrays.Scalars && !arrays.ScalarsName.empty()
                                 ? volume->GetPointData()->GetArray(arrays.ScalarsName.c_str())
                                 : nullptr;
  if (distributed && shownScalars && in.Session.tally.binned > 0)
  {
    // Each rank's renderer maps the scalars over the array's range; give
    // every rank the global one, so all ranks use the same transfer function
    // (on an array object of the output's own, sharing the input's values:
    // the reader's array keeps its own range).
    if (shownScalars == input->GetPointData()->GetArray(arrays.ScalarsName.c_str()))
    {
      auto own = vtkSmartPointer<vtkDataArray>::Take(shownScalars->NewInstance());
      own->ShallowCopy(shownScalars);
      volume->GetPointData()->AddArray(own); // replaces it, in the same slot
      shownScalars = own;
    }
    const std::array<double, 2> xr{ { in.Session.scalarRange.min, in.Session.scalarRange.max } };
    std::vector<std::array<double, 2>> components(
      static_cast<std::size_t>(shownScalars->GetNumberOfComponents()), xr);
    seedRanges(shownScalars, components, xr);
  }
  vtkLogScopeF(TRACE, "HistogramHierarchy: tables");
  in.Stage = "while writing the statistics and tables";
  const auto statistics = this->CurrentStatistics(source, arrays);
  in.Source = in.Session.transferSource(in.Gradient != nullptr);
  in.SourceTime.Modified();
  fillSummaries(in, statistics);

  // Ports 1-3 hold the same data on every rank; only rank 0 outputs them so
  // parallel displays and fetches see one copy.
  histogram->Initialize();
  regions->Initialize();
  joins->Initialize();
  if (rank == 0)
  {
    const int outputBins[2] = { gve::clampBins(this->NumberOfBins[0]),
      gve::clampBins(this->NumberOfBins[1]) };
    fillHistogram(histogram, outputBins, in.Session.histogram, in.Session.analysis(),
      in.Session.exploration(), in.Source.binRgba);
    fillRegions(regions, in.Session.histogram, in.Session.analysis(), in.Session.exploration(),
      in.Session.tally, in.Session.statistics.geometry, statistics);
    fillHierarchy(joins, in.Session.analysis());
  }
  regions->GetFieldData()->AddArray(in.Errors);
  regions->GetFieldData()->AddArray(in.RegionMap);
  regions->GetFieldData()->AddArray(in.CarryOverReport);
  this->UpdateProgress(1.0);
  return 1;
}

const gve::TransferSource& vtkHistogramHierarchy::GetTransferSource() const
{
  return this->Internal->Source;
}

vtkMTimeType vtkHistogramHierarchy::GetTransferSourceTime() const
{
  return this->Internal->SourceTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkHistogramHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBins: " << this->NumberOfBins[0] << " " << this->NumberOfBins[1] << "\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "SecondAxis: " << this->SecondAxis << "\n";
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
  os << indent << "UseHeightFactor: " << this->UseHeightFactor << "\n";
  os << indent << "UseAreaFactor: " << this->UseAreaFactor << "\n";
  os << indent << "UseDistanceFactor: " << this->UseDistanceFactor << "\n";
  os << indent << "Operations: " << this->Internal->Session.operations.size() << "\n";
}
