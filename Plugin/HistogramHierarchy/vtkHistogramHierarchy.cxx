// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHistogramHierarchy.h"

#include "Analysis.h"
#include "Exploration.h"
#include "Histogram.h"
#include "HistogramHierarchyArrays.h"
#include "HistogramHierarchyCommunicator.h"
#include "HistogramHierarchyHalo.h"
#include "HistogramHierarchyPieces.h"
#include "HistogramHierarchySession.h"
#include "HistogramHierarchyTables.h"
#include "HistogramHierarchyVoxelRegions.h"
#include "Labeling.h"
#include "LargeBuffer.h"
#include "MaterialStart.h"
#include "ParallelReductions.h"
#include "TransferImage.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <new>
#include <numeric>
#include <optional>

vtkStandardNewMacro(vtkHistogramHierarchy);

using namespace gve::vtkhelpers;

namespace
{

/// Identifies the input data the analysis read.
struct InputKey
{
  const void* Scalars = nullptr;
  vtkMTimeType ScalarsTime = 0;
  const void* Second = nullptr;
  vtkMTimeType SecondTime = 0;
  vtkMTimeType GhostTime = 0;
  std::array<int, 6> Extent{ { 0, -1, 0, -1, 0, -1 } };
  std::array<double, 3> Spacing{ { 0, 0, 0 } };

  static InputKey Of(vtkImageData* input, vtkDataArray* scalars, vtkDataArray* second)
  {
    InputKey k;
    k.Scalars = scalars;
    k.ScalarsTime = scalars ? scalars->GetMTime() : 0;
    k.Second = second;
    k.SecondTime = second ? second->GetMTime() : 0;
    k.GhostTime = input->GetPointGhostArray() ? input->GetPointGhostArray()->GetMTime() : 0;
    input->GetExtent(k.Extent.data());
    input->GetSpacing(k.Spacing.data());
    return k;
  }

  bool operator==(const InputKey& o) const
  {
    return Scalars == o.Scalars && ScalarsTime == o.ScalarsTime && Second == o.Second &&
           SecondTime == o.SecondTime && GhostTime == o.GhostTime && Extent == o.Extent &&
           Spacing == o.Spacing;
  }
};

} // namespace

struct vtkHistogramHierarchy::Internals
{
  /// The analysis, the exploration and their rules (VTK-free).
  gve::HistogramHierarchySession Session;
  ControllerCommunicator Ranks; ///< the ranks of this run (serial without MPI)
  vtkNew<vtkStringArray> RegionMap;
  vtkNew<vtkStringArray> CarryOverReport;
  vtkNew<vtkStringArray> Errors;
  vtkNew<vtkIntArray> ErrorLines; ///< Errors' line numbers
  vtkNew<vtkDoubleArray> HistogramAxes;
  vtkNew<vtkDoubleArray> RegionSummary;

  // What the cached analysis was computed from.
  vtkTimeStamp AnalysisChanged;
  vtkTimeStamp AnalysisComputed;
  InputKey Key;

  /// Cell of every input voxel: a vtkShortArray (2 bytes a voxel) when the
  /// histogram has at most 32768 cells, else a vtkIntArray.
  vtkSmartPointer<vtkDataArray> CellIds;
  vtkSmartPointer<vtkUnsignedShortArray> Gradient; ///< quantised, when the y axis is the gradient
  ArrayPool<vtkIntArray> RegionIdArrays;
  ArrayPool<vtkShortArray> CompactRegionIdArrays;
  ArrayPool<vtkUnsignedCharArray> RegionColorArrays;

  gve::TransferSource Source;
  vtkTimeStamp SourceTime;
  CropCache Crops; ///< the output's arrays cropped to a smaller update extent
  /// Under MPI: the piece grown by its neighbours' planes (the analysis'
  /// input), what it was grown from, its arrays (scalars, second) and the
  /// labels cropped back to the piece.
  vtkSmartPointer<vtkImageData> Grown;
  InputKey GrownKey;
  std::array<vtkDataArray*, 2> GrownArrays{ { nullptr, nullptr } };
  CropCache GrownCrops;
  gve::RankLayout Layout; ///< what the ranks agreed on at this update
  // Regions made of voxels (components, refine).
  gve::VoxelOperationCache VoxelCache;
  gve::VoxelAccess Access;
  /// The RegionId array over the analysed grid (the output's is cropped
  /// to the piece under MPI).
  vtkSmartPointer<vtkDataArray> GridRegionIds;
  /// Under MPI, the voxels of the analysed piece this rank counts.
  std::array<int, 6> CountedBox{ { 0, 0, 0, 0, 0, 0 } };
  GradientBands Bands;
  VoxelRegionStatistics VoxelStatistics;
};

namespace
{

/// The range of one array over this piece's counted voxels.
gve::ValueRange arrayRange(const gve::Grid& grid, vtkDataArray* array)
{
  gve::ValueRange r;
  switch (array->GetDataType())
  {
    vtkTemplateMacro(
      r = gve::fieldRange(grid, static_cast<const VTK_TT*>(array->GetVoidPointer(0))));
  }
  return r;
}

/// The x and y ranges over this piece's counted voxels, reduced over all
/// ranks (y: the gradient magnitude, whose pass also stores each voxel's
/// magnitude in bins for the binning pass; or the second array).
void measureRanges(const gve::Grid& grid, vtkDataArray* xArray, vtkDataArray* yArray, bool gradient,
  std::int32_t* bins, gve::Communicator& ranks, gve::ValueRange& xr, gve::ValueRange& yr)
{
  if (gradient)
  {
    gve::GradientRanges r;
    switch (xArray->GetDataType())
    {
      vtkTemplateMacro(r = gve::measureGradient(
                         grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)), bins));
    }
    xr = gve::reduceRange(ranks, r.x);
    yr = gve::reduceRange(ranks, r.y);
    return;
  }
  xr = gve::reduceRange(ranks, arrayRange(grid, xArray));
  yr = gve::reduceRange(ranks, arrayRange(grid, yArray));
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

/// Whether the input holds the extent asked of the volume port (nothing
/// asked counts as held).
bool holdsRequest(vtkImageData* input, vtkInformation* volumeInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (!volumeInfo->Has(SDDP::UPDATE_EXTENT()))
  {
    return true;
  }
  int asked[6], held[6];
  volumeInfo->Get(SDDP::UPDATE_EXTENT(), asked);
  input->GetExtent(held);
  if (asked[0] > asked[1] || asked[2] > asked[3] || asked[4] > asked[5])
  {
    return true;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (asked[2 * a] < held[2 * a] || asked[2 * a + 1] > held[2 * a + 1])
    {
      return false;
    }
  }
  return true;
}

/// The update's RankLayout: this rank's answers, reduced over the ranks.
gve::RankLayout agreeOnLayout(gve::Communicator& ranks, vtkImageData* input, vtkInformation* inInfo,
  vtkInformation* volumeInfo, bool inputChangedHere)
{
  int extent[6], whole[6];
  input->GetExtent(extent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const bool empty = input->GetNumberOfPoints() == 0;
  return gve::agreeOnLayout(ranks, !empty && std::equal(extent, extent + 6, whole), empty,
    holdsRequest(input, volumeInfo), inputChangedHere);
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
struct vtkHistogramHierarchy::Arrays
{
  vtkDataArray* Scalars = nullptr;
  vtkDataArray* Second = nullptr;
  std::string ScalarsName;
  bool EmptyPiece = false;
};

namespace
{

const char* associationName(int association)
{
  switch (association)
  {
    case vtkDataObject::FIELD_ASSOCIATION_CELLS:
      return "a cell array";
    case vtkDataObject::FIELD_ASSOCIATION_NONE:
      return "a field array";
    case vtkDataObject::FIELD_ASSOCIATION_ROWS:
      return "a row array";
    default:
      return "not a point array";
  }
}

std::string pointArrayNames(vtkImageData* input)
{
  std::string names;
  vtkPointData* pd = input->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetName() && array != input->GetPointGhostArray())
    {
      names += (names.empty() ? "'" : ", '") + std::string(array->GetName()) + "'";
    }
  }
  return names.empty() ? "none" : names;
}

} // namespace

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

//------------------------------------------------------------------------------
int vtkHistogramHierarchy::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // An allocation that does not fit is an error message and a failed
  // update, never an exception through ParaView that ends the session.
  try
  {
    return this->RunRequestData(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Not enough memory for this update of Histogram Hierarchy (operations: "
                  << this->Internal->Session.operations.size()
                  << " lines); the output is left empty.");
    this->Internal->Session.forget();
    return 0;
  }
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
  const bool stale =
    !in.Session.hasAnalysis() || in.AnalysisChanged > in.AnalysisComputed || !(key == in.Key);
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
    if (!this->Analyze(inputVector, source, arrays))
    {
      return 0;
    }
    in.Key = key;
  }

  vtkLogStartScope(TRACE, "HistogramHierarchy: explore");
  this->Explore(rank, source, arrays);
  vtkLogEndScope("HistogramHierarchy: explore");
  this->UpdateProgress(0.92);
  vtkLogStartScope(TRACE, "HistogramHierarchy: write volume");
  const bool written = this->WriteVolume(input, source, volume,
    outputVector->GetInformationObject(VOLUME_PORT), stale, in.Layout.everyRankHoldsRequest);
  vtkLogEndScope("HistogramHierarchy: write volume");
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
  vtkLogStartScope(TRACE, "HistogramHierarchy: tables");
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
  vtkLogEndScope("HistogramHierarchy: tables");
  this->UpdateProgress(1.0);
  return 1;
}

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
  vtkLogStartScope(TRACE, "voxel masks");
  const gve::Grid grid = analysisGrid(input, inputVector[0]->GetInformationObject(0), in.Ranks,
    arrays.EmptyPiece, uncounted, hidden, in.CountedBox);
  vtkLogEndScope("voxel masks");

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
    return false;
  }

  // 1. Ranges, reduced over all ranks (with the gradient: the pass that
  // evaluates the stencil, once).
  vtkLogStartScope(TRACE, "ranges");
  gve::ValueRange xr, yr;
  measureRanges(grid, xArray, yArray, gradient, binBuffer.get(), in.Ranks, xr, yr);
  vtkLogEndScope("ranges");
  this->UpdateProgress(0.2);
  if (this->GetAbortExecute())
  {
    return false;
  }

  // 2. Bins of every voxel and the counts, reduced over all ranks.
  const bool integer[2] = { x && isIntegerType(x->GetDataType()),
    !gradient && y && isIntegerType(y->GetDataType()) };
  vtkLogStartScope(TRACE, "histogram");
  const bool binned = this->BinVoxels(
    grid, xArray, yArray, xr, yr, integer, arrays.EmptyPiece, settings, binBuffer.get());
  vtkLogEndScope("histogram");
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
      return false;
    }
    // Real gradients fill 0..RealGradientTop; the values above are the
    // bands of regions made of voxels (TransferImage.h).
    const gve::QuantizedGradient quantized{ in.Gradient->GetPointer(0), yr.min,
      yr.min + (yr.max - yr.min) * gve::GradientRangeStretch };
    switch (xArray->GetDataType())
    {
      vtkTemplateMacro(
        tally = gve::binWithGradient(grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)),
          h.x, h.y, bins, h.counts, quantized));
    }
  }
  else
  {
    switch (xArray->GetDataType())
    {
      vtkTemplateMacro(tally = gve::assignScalarBins(
                         grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)), h.x, bins));
    }
    switch (yArray->GetDataType())
    {
      vtkTemplateMacro(
        tally += gve::addAttributeAxis(grid, static_cast<const VTK_TT*>(yArray->GetVoidPointer(0)),
          h.y, h.nx(), bins, h.counts));
    }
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
  vtkLogStartScope(TRACE, "cells and hierarchy");
  in.Session.analyse(settings);
  vtkLogEndScope("cells and hierarchy");
  this->UpdateProgress(0.9);
  vtkLogStartScope(TRACE, "cell ids");
  const gve::Analysis& a = in.Session.analysis();
  in.CellIds = adoptCellIds(bins, grid.voxelCount(), a.segmentation.cellOfBin,
    a.hierarchy.cellCount <= gve::MaximumCompactLabel + 1);
  vtkLogEndScope("cell ids");
  if (!in.CellIds)
  {
    vtkErrorMacro("Not enough memory for the cell ids.");
    return false;
  }
  vtkLogStartScope(TRACE, "cell statistics");
  this->MeasureCells(input, grid, xArray);
  vtkLogEndScope("cell statistics");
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
    auto* shortCells = vtkShortArray::SafeDownCast(in.CellIds);
    auto* intCells = vtkIntArray::SafeDownCast(in.CellIds);
    switch (values->GetDataType())
    {
      vtkTemplateMacro(
        const auto* v = static_cast<const VTK_TT*>(values->GetVoidPointer(0));
        st.moments =
          shortCells
            ? gve::cellMoments(grid, v, shortCells->GetPointer(0), cellCount, origin, st.shift)
            : gve::cellMoments(grid, v, intCells->GetPointer(0), cellCount, origin, st.shift));
    }
  }
  if (in.Ranks.distributed())
  {
    gve::reduceMoments(in.Ranks, st.moments);
  }
}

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
    spacing, &in.Access, this->FollowedTime(input));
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
    std::string all;
    for (const auto& line : outcome.carryOverReport)
    {
      all += "\n  " + line;
    }
    vtkWarningMacro("Carried regions not found in this volume:" << all);
  }
  if (rank == 0 && outcome.reportErrors)
  {
    std::string all;
    for (const auto& e : outcome.errors)
    {
      all += "\n  " + e.describe();
    }
    vtkErrorMacro("Operation" << (outcome.errors.size() > 1 ? "s" : "") << " not applied:" << all);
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
  if (in.Ranks.distributed() && !starts.empty())
  {
    if (inPieces)
    {
      const std::vector<std::uint64_t> mine(starts);
      in.Ranks.allReduce(mine.data(), starts.data(), starts.size(), gve::ReduceOp::Sum);
    }
    else
    {
      in.Ranks.broadcast(starts.data(), starts.size() * sizeof(std::uint64_t), 0);
    }
  }
  return starts;
}

//------------------------------------------------------------------------------
/// The time step the input holds, when regions follow time (FollowRegions
/// and an input with time steps); nothing otherwise.
std::optional<double> vtkHistogramHierarchy::FollowedTime(vtkImageData* input)
{
  vtkInformation* inInfo = this->GetInputInformation(0, 0);
  vtkInformation* data = input->GetInformation();
  if (!this->FollowRegions || !inInfo ||
      !inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) || !data ||
      !data->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    return std::nullopt;
  }
  return data->Get(vtkDataObject::DATA_TIME_STEP());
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
  }
  if (in.Access.sample)
  {
    // The bands stay in the gradient from update to update; a refine that
    // is not cached needs the true values back first.
    auto sample = in.Access.sample;
    in.Access.sample =
      [&in, sample](const gve::VoxelIndices& voxels, gve::VoxelSamples& x, gve::VoxelSamples& y)
    {
      in.Bands.restore(in.Gradient);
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
    return false;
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
  // The bands change only with the membership of the voxels (not with a
  // colour or an opacity).
  bool bandsChanged = false;
  if (in.Gradient && !voxelRegions.empty() && !in.Bands.holds(exploration.membershipKey()))
  {
    vtkLogScopeF(TRACE, "rendering bands");
    in.Bands.apply(in.Gradient, exploration, in.Access.dims); // (puts the previous ones back first)
    bandsChanged = true;
  }
  else if (voxelRegions.empty() && in.Bands.applied())
  {
    in.Bands.restore(in.Gradient);
    in.Bands.forget(); // (its buffers' memory too, now no region needs it)
    bandsChanged = true;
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
    const auto ranges = in.Session.labelRanges(withoutCell);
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
  for (const std::int32_t r : exploration.regions())
  {
    if (exploration.isVisible(r))
    {
      labelIds->InsertNextValue(r);
      labelColors->InsertNextTuple(exploration.color(r).data());
    }
  }
  volume->GetFieldData()->AddArray(labelIds);
  volume->GetFieldData()->AddArray(labelColors);
  if (in.Gradient)
  {
    vtkNew<vtkDoubleArray> gradientRange;
    gradientRange->SetName(GradientRangeArrayName);
    // What 0 and 65535 stand for (values above RealGradientTop are the
    // bands of regions made of voxels).
    gradientRange->InsertNextValue(in.Session.secondRange.min);
    gradientRange->InsertNextValue(in.Session.stretchedGradientTop());
    volume->GetFieldData()->AddArray(gradientRange);
  }
  return true;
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
  in.VoxelStatistics.update(e, in.GridRegionIds, in.CellIds, input, arrays.Scalars,
    this->ScalarsComponent, in.Session.histogram, in.Session.statistics.shift,
    in.Session.statistics.moments, in.Access.pieces ? &*in.Access.pieces : nullptr, &in.Ranks);
  return in.VoxelStatistics.statistics(
    e, in.Session.histogram, in.Session.analysis(), in.Session.statistics.shift);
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
