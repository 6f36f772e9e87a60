// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHistogramHierarchy.h"

#include "Analysis.h"
#include "Exploration.h"
#include "Following.h"
#include "Histogram.h"
#include "HistogramHierarchyArrays.h"
#include "HistogramHierarchyHalo.h"
#include "HistogramHierarchyPieces.h"
#include "HistogramHierarchyTables.h"
#include "HistogramHierarchyVoxelRegions.h"
#include "Labeling.h"
#include "LargeBuffer.h"
#include "MaterialStart.h"
#include "Suggestion.h"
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

/// What the ranks decide together at each update. Each decision is a
/// collective every rank must reach, so they are taken in one all-reduce
/// at one place (agreeOnLayout); serial: this process's own answers.
struct RankLayout
{
  /// Some rank's input changed: the border planes are exchanged again.
  bool inputChanged = true;
  /// Every rank holds the extent asked of it, so the volume may be cropped
  /// to it: a reader that is not parallel (.mha, DICOM) gives rank 0 the
  /// whole volume and the others nothing, and cropping rank 0 to its piece
  /// dropped the rest of the volume from every picture.
  bool everyRankHoldsRequest = true;
  /// Some rank holds a proper piece of the volume (a parallel reader):
  /// voxel operations merge the ranks' pieces (VoxelPieces).
  bool volumeInPieces = false;
  /// This rank holds the whole volume.
  bool holdsWholeVolume = true;
};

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
  std::vector<std::string> Operations;
  std::vector<std::string> CarriedRegions;
  gve::RegionFollower Follower;
  vtkNew<vtkStringArray> RegionMap;
  vtkNew<vtkStringArray> CarryOverReport;
  std::optional<std::vector<std::string>> ReportedCarryOver;
  std::vector<int> Highlight;
  vtkNew<vtkStringArray> Errors;
  vtkNew<vtkIntArray> ErrorLines; ///< Errors' line numbers
  vtkNew<vtkDoubleArray> HistogramAxes;
  vtkNew<vtkDoubleArray> RegionSummary;

  // What the cached analysis was computed from.
  vtkTimeStamp AnalysisChanged;
  vtkTimeStamp AnalysisComputed;
  InputKey Key;

  bool HasAnalysis = false;
  gve::Histogram2D Histogram;
  gve::Analysis Analysis;
  gve::VoxelTally Tally;
  gve::ValueRange ScalarRange;           ///< global, of the x axis
  gve::ValueRange SecondRange;           ///< global, of the y axis
  std::vector<std::int32_t> NearestCell; ///< per bin (gve::nearestCellOfBins)
  /// Cell of every input voxel: a vtkShortArray (2 bytes a voxel) when the
  /// histogram has at most 32768 cells, else a vtkIntArray.
  vtkSmartPointer<vtkDataArray> CellIds;
  vtkSmartPointer<vtkUnsignedShortArray> Gradient; ///< quantised, when the y axis is the gradient
  ArrayPool<vtkIntArray> RegionIdArrays;
  ArrayPool<vtkShortArray> CompactRegionIdArrays;
  ArrayPool<vtkUnsignedCharArray> RegionColorArrays;

  std::unique_ptr<gve::Exploration> Explored; ///< the latest update's
  std::optional<std::vector<std::string>> ReportedOperations;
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
  RankLayout Layout;           ///< what the ranks agreed on at this update
  StatisticsSource Statistics; ///< per cell, reduced over ranks
  // Regions made of voxels (components, refine).
  gve::HeightOptions Heights; ///< what the analysis ran with
  gve::WeightOptions Weights;
  gve::VoxelOperationCache VoxelCache;
  gve::VoxelAccess Access;
  /// The RegionId array over the analysed grid (the output's is cropped
  /// to the piece under MPI).
  vtkSmartPointer<vtkDataArray> GridRegionIds;
  /// Under MPI, the voxels of the analysed piece this rank counts.
  std::array<int, 6> CountedBox{ { 0, 0, 0, 0, 0, 0 } };
  GradientBands Bands;
  VoxelRegionStatistics VoxelStatistics;
  /// The start appearance and what it was made for (analysis count, k,
  /// mode): the Materials start reads every voxel once per analysis, not
  /// at every update.
  gve::StartAppearance Start;
  std::array<int, 3> StartKey{ { -1, -1, -1 } };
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
  std::int32_t* bins, vtkMultiProcessController* controller, gve::ValueRange& xr,
  gve::ValueRange& yr)
{
  if (gradient)
  {
    gve::GradientRanges r;
    switch (xArray->GetDataType())
    {
      vtkTemplateMacro(r = gve::measureGradient(
                         grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)), bins));
    }
    xr = reduceRange(controller, r.x);
    yr = reduceRange(controller, r.y);
    return;
  }
  xr = reduceRange(controller, arrayRange(grid, xArray));
  yr = reduceRange(controller, arrayRange(grid, yArray));
}

/// The grid the core reads: the piece's dimensions and spacing, with the
/// ghost voxels other ranks own marked uncounted and hidden ones excluded
/// (the two masks live in the caller's vectors), and under MPI the box of
/// grid indices this rank counts (what components and refine count).
gve::Grid analysisGrid(vtkImageData* input, vtkInformation* inInfo,
  vtkMultiProcessController* controller, bool emptyPiece, std::vector<std::uint8_t>& uncounted,
  std::vector<std::uint8_t>& hidden, std::array<int, 6>& counted)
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
  const int piece = controller ? controller->GetLocalProcessId() : 0;
  const int pieces = controller ? controller->GetNumberOfProcesses() : 1;
  // Ranks that hold the whole image (a serial reader's rank 0, or every
  // rank when a consumer asked each for everything) would count it more
  // than once: the first of them counts it, the others count nothing.
  // (A collective call: every rank makes it, empty or not.)
  const bool holdsWhole = !emptyPiece && std::equal(extent, extent + 6, whole);
  int firstWhole = holdsWhole ? piece : pieces;
  if (pieces > 1)
  {
    const int mine = firstWhole;
    controller->AllReduce(&mine, &firstWhole, 1, vtkCommunicator::MIN_OP);
  }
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

/// Under MPI with rank 0 holding every voxel: rank 0's outcome of a voxel
/// operation (error or the number of new regions) for every rank.
void agreeWithRankZero(
  vtkMultiProcessController* controller, std::optional<std::string>& error, std::size_t& regions)
{
  long long header[2] = { error ? static_cast<long long>(error->size()) : -1,
    static_cast<long long>(regions) };
  controller->Broadcast(header, 2, 0);
  regions = static_cast<std::size_t>(header[1]);
  if (header[0] < 0)
  {
    error.reset();
    return;
  }
  std::string text = error ? *error : std::string();
  text.resize(static_cast<std::size_t>(header[0]));
  if (header[0] > 0)
  {
    controller->Broadcast(&text[0], static_cast<vtkIdType>(header[0]), 0);
  }
  error = text;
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
RankLayout agreeOnLayout(vtkMultiProcessController* controller, vtkImageData* input,
  vtkInformation* inInfo, vtkInformation* volumeInfo, bool inputChangedHere)
{
  int extent[6], whole[6];
  input->GetExtent(extent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const bool empty = input->GetNumberOfPoints() == 0;
  const bool first = !controller || controller->GetLocalProcessId() == 0;
  RankLayout here;
  here.holdsWholeVolume = !empty && std::equal(extent, extent + 6, whole);
  here.inputChanged = inputChangedHere;
  here.everyRankHoldsRequest = holdsRequest(input, volumeInfo);
  here.volumeInPieces = !here.holdsWholeVolume && (first || !empty);
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return here;
  }
  // All three as "any rank" flags: MAX over the ranks.
  const int mine[3] = { here.inputChanged, !here.everyRankHoldsRequest, here.volumeInPieces };
  int any[3] = { 0, 0, 0 };
  controller->AllReduce(mine, any, 3, vtkCommunicator::MAX_OP);
  RankLayout all = here;
  all.inputChanged = any[0] != 0;
  all.everyRankHoldsRequest = any[1] == 0;
  all.volumeInPieces = any[2] != 0;
  return all;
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
  Internals& in, const gve::Exploration& e, const std::vector<gve::RegionStatistics>& stats)
{
  const gve::Histogram2D& h = in.Histogram;
  const auto& seg = in.Analysis.segmentation;
  in.HistogramAxes->SetNumberOfValues(7);
  const double axes[7] = { static_cast<double>(h.nx()), static_cast<double>(h.ny()), h.x.origin,
    h.x.width, h.y.origin, h.y.width, static_cast<double>(in.Tally.binned) };
  for (int i = 0; i < 7; ++i)
  {
    in.HistogramAxes->SetValue(i, axes[i]);
  }
  const auto voxels = gve::regionVoxelCounts(seg.cells, e);
  const auto regions = e.regions();
  const auto& sp = in.Statistics.geometry.spacing;
  const double voxelVolume = std::abs(sp[0] * sp[1] * sp[2]);
  in.RegionSummary->SetNumberOfValues(static_cast<vtkIdType>(regions.size() * RegionSummaryWidth));
  vtkIdType k = 0;
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    const std::int32_t r = regions[i];
    const auto& col = e.color(r);
    const gve::RegionStatistics& st = stats[i];
    const auto box = in.Statistics.geometry.worldBounds(st.indexBounds);
    const auto centre = in.Statistics.geometry.point(st.centroidIndex);
    const auto& ib = st.indexBounds;
    const double row[RegionSummaryWidth] = { static_cast<double>(r), e.isVisible(r) ? 1.0 : 0.0,
      col[0], col[1], col[2], e.opacity(r), static_cast<double>(voxels[r]),
      e.canSplit(r) ? 1.0 : 0.0, e.canJoin(r) ? 1.0 : 0.0,
      static_cast<double>(st.voxels) * voxelVolume, st.min, st.max, st.mean, st.standardDeviation,
      st.median, static_cast<double>(ib[0]), static_cast<double>(ib[1]), static_cast<double>(ib[2]),
      static_cast<double>(ib[3]), static_cast<double>(ib[4]), static_cast<double>(ib[5]), box[0],
      box[1], box[2], box[3], box[4], box[5], centre[0], centre[1], centre[2],
      e.isVoxelRegion(r) ? static_cast<double>(e.voxelRegion(r).parent) : -1.0,
      e.isVoxelRegion(r) ? (e.voxelRegion(r).origin == gve::Operation::Kind::Refine ? 2.0 : 1.0)
                         : 0.0 };
    for (double v : row)
    {
      in.RegionSummary->SetValue(k++, v);
    }
  }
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
  this->Internal->Operations.emplace_back(line ? line : "");
  this->Modified();
}

void vtkHistogramHierarchy::ClearOperations()
{
  if (!this->Internal->Operations.empty())
  {
    this->Internal->Operations.clear();
    this->Modified();
  }
}

void vtkHistogramHierarchy::SetOperations(const std::vector<std::string>& lines)
{
  if (this->Internal->Operations != lines)
  {
    this->Internal->Operations = lines;
    this->Modified();
  }
}

int vtkHistogramHierarchy::GetNumberOfOperations() const
{
  return static_cast<int>(this->Internal->Operations.size());
}

const char* vtkHistogramHierarchy::GetOperation(int index) const
{
  return index >= 0 && index < this->GetNumberOfOperations()
           ? this->Internal->Operations[index].c_str()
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
  this->Internal->CarriedRegions.emplace_back(line ? line : "");
  this->Modified();
}

void vtkHistogramHierarchy::ClearCarriedRegions()
{
  if (!this->Internal->CarriedRegions.empty())
  {
    this->Internal->CarriedRegions.clear();
    this->Modified();
  }
}

void vtkHistogramHierarchy::AddHighlightRegion(int region)
{
  this->Internal->Highlight.push_back(region);
  this->Modified();
}

void vtkHistogramHierarchy::ClearHighlightRegions()
{
  if (!this->Internal->Highlight.empty())
  {
    this->Internal->Highlight.clear();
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool first = !controller || controller->GetLocalProcessId() == 0;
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool distributed = controller && controller->GetNumberOfProcesses() > 1;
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
                  << this->Internal->Operations.size() << " lines); the output is left empty.");
    this->Internal->HasAnalysis = false;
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  const bool distributed = controller && controller->GetNumberOfProcesses() > 1;
  // Ranks share the machine's cores: mpiexec -n 2 on two cores must not
  // run four threads. (Assumes the ranks share one machine; on a cluster
  // node with fewer ranks than cores this leaves cores idle.)
  gve::setWorkerLimit(distributed
                        ? std::max(1u, gve::systemWorkerCount() /
                                         static_cast<unsigned>(controller->GetNumberOfProcesses()))
                        : 0u);

  Arrays arrays;
  if (!distributed && input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input image has no voxels (did its reader fail?).");
    in.HasAnalysis = false;
    return 0;
  }
  if (!this->SelectArrays(input, arrays))
  {
    in.HasAnalysis = false;
    in.Source = gve::TransferSource();
    in.SourceTime.Modified();
    return 0;
  }

  // The data object's own MTime moves whenever the pipeline touches its
  // information, so the cache is keyed on what the analysis reads.
  const InputKey key = InputKey::Of(input, arrays.Scalars, arrays.Second);
  const bool stale =
    !in.HasAnalysis || in.AnalysisChanged > in.AnalysisComputed || !(key == in.Key);
  // Under MPI the analysis reads the piece grown by the planes of its
  // neighbours (exchanged here, not asked of the reader: see growPiece).
  in.Layout = agreeOnLayout(controller, input, this->GetInputInformation(0, 0),
    outputVector->GetInformationObject(VOLUME_PORT), !in.Grown || !(key == in.GrownKey));
  vtkImageData* source =
    distributed ? this->GrowPiece(inputVector, input, in.Layout.inputChanged, arrays) : input;
  if (!source)
  {
    in.HasAnalysis = false;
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
  if (distributed && shownScalars && in.Tally.binned > 0)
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
    const std::array<double, 2> xr{ { in.ScalarRange.min, in.ScalarRange.max } };
    std::vector<std::array<double, 2>> components(
      static_cast<std::size_t>(shownScalars->GetNumberOfComponents()), xr);
    seedRanges(shownScalars, components, xr);
  }
  vtkLogStartScope(TRACE, "HistogramHierarchy: tables");
  const auto statistics = this->CurrentStatistics(source, arrays);
  this->UpdateTransferSource(statistics);
  fillSummaries(in, *in.Explored, statistics);

  // Ports 1-3 hold the same data on every rank; only rank 0 outputs them so
  // parallel displays and fetches see one copy.
  histogram->Initialize();
  regions->Initialize();
  joins->Initialize();
  if (rank == 0)
  {
    const int outputBins[2] = { gve::clampBins(this->NumberOfBins[0]),
      gve::clampBins(this->NumberOfBins[1]) };
    fillHistogram(
      histogram, outputBins, in.Histogram, in.Analysis, *in.Explored, in.Source.binRgba);
    fillRegions(regions, in.Histogram, in.Analysis, *in.Explored, in.Tally, in.Statistics.geometry,
      statistics);
    fillHierarchy(joins, in.Analysis);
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
  if (in.Explored)
  {
    in.Explored->setVoxelAccess(nullptr);
  }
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
/// Warns about analysis properties outside their documented domain (state
/// files and scripts bypass the GUI's ranges); returns the smoothing sigma
/// to use.
double vtkHistogramHierarchy::CheckedAnalysisProperties(const Arrays& arrays)
{
  const int requestedX = this->NumberOfBins[0], requestedY = this->NumberOfBins[1];
  if (requestedX != gve::clampBins(requestedX) || requestedY != gve::clampBins(requestedY))
  {
    vtkWarningMacro("Number Of Bins " << requestedX << " x " << requestedY << " clamped to "
                                      << gve::clampBins(requestedX) << " x "
                                      << gve::clampBins(requestedY) << " (1 to "
                                      << gve::MaximumBinsPerAxis << " per axis).");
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
  double sigma = this->SmoothingSigma;
  if (!(sigma >= 0.0 && sigma <= MaximumSmoothingSigma))
  {
    const double clamped = sigma > MaximumSmoothingSigma ? MaximumSmoothingSigma : 0.0;
    vtkWarningMacro("Smoothing Sigma " << sigma << " is outside [0, " << MaximumSmoothingSigma
                                       << "]; using " << clamped << ".");
    sigma = clamped;
  }
  else if (sigma > 0.0 && sigma < MinimumSmoothingSigma)
  {
    // A kernel this narrow is the identity (1e-170 gave the unsmoothed
    // cells); say so rather than pretend to smooth.
    vtkWarningMacro("Smoothing Sigma " << sigma << " is below " << MinimumSmoothingSigma
                                       << " bins and has no effect; using 0 (no smoothing).");
    sigma = 0.0;
  }
  return sigma;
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  this->UpdateProgress(0.0);
  vtkDataArray* scalars = arrays.Scalars;
  const double sigma = this->CheckedAnalysisProperties(arrays);

  std::vector<std::uint8_t> uncounted, hidden;
  vtkLogStartScope(TRACE, "voxel masks");
  const gve::Grid grid = analysisGrid(input, inputVector[0]->GetInformationObject(0), controller,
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
  in.HasAnalysis = false; // until this analysis completes (an abort leaves none)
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
  measureRanges(grid, xArray, yArray, gradient, binBuffer.get(), controller, xr, yr);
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
  const bool binned =
    this->BinVoxels(grid, xArray, yArray, xr, yr, integer, arrays.EmptyPiece, binBuffer.get());
  vtkLogEndScope("histogram");
  this->UpdateProgress(0.7);
  if (!binned || this->GetAbortExecute())
  {
    return false;
  }

  // 3. Cells, graph and hierarchy (identical on every rank), then each
  // voxel's cell and the cells' statistics.
  if (!this->BuildCells(input, grid, xArray, sigma, binBuffer.release()))
  {
    return false;
  }
  if (controller && controller->GetNumberOfProcesses() > 1)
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
      return false;
    }
  }
  this->ReportTally(arrays);
  in.HasAnalysis = true;
  ++this->AnalysisCount;
  in.AnalysisComputed.Modified();
  in.ReportedOperations.reset();
  return true;
}

//------------------------------------------------------------------------------
/// Stage 2 of Analyze: the binnings from the global ranges, the binning
/// pass (with the gradient: the stored magnitudes become the 2D bins and the
/// quantised GradientMagnitude array), the counts reduced over all ranks.
bool vtkHistogramHierarchy::BinVoxels(const gve::Grid& grid, vtkDataArray* xArray,
  vtkDataArray* yArray, const gve::ValueRange& xr, const gve::ValueRange& yr, const bool integer[2],
  bool emptyPiece, std::int32_t* bins)
{
  Internals& in = *this->Internal;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool distributed = controller && controller->GetNumberOfProcesses() > 1;
  const bool gradient = this->SecondAxis == GRADIENT_MAGNITUDE;
  // Reduce the integer flags too, so empty ranks bin like the others.
  int globalFlags[2] = { integer[0], integer[1] };
  if (distributed)
  {
    int local[2] = { emptyPiece ? 1 : integer[0], emptyPiece ? 1 : integer[1] };
    controller->AllReduce(local, globalFlags, 2, vtkCommunicator::LOGICAL_AND_OP);
  }
  gve::Histogram2D& h = in.Histogram;
  h.x = gve::AxisBinning::fromRange(
    xr.min, xr.max, gve::clampBins(this->NumberOfBins[0]), globalFlags[0] != 0);
  h.y = gve::AxisBinning::fromRange(
    yr.min, yr.max, gve::clampBins(this->NumberOfBins[1]), globalFlags[1] != 0);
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
    reduceCounts(controller, h.counts, tally);
  }
  in.Tally = tally;
  in.ScalarRange = xr;
  in.SecondRange = yr;
  return true;
}

//------------------------------------------------------------------------------
/// Stage 3 of Analyze: cells and hierarchy from the histogram, then the
/// bins buffer (ownership taken) relabelled into the CellId array, and the
/// cells' statistics.
bool vtkHistogramHierarchy::BuildCells(vtkImageData* input, const gve::Grid& grid,
  vtkDataArray* xArray, double sigma, std::int32_t* bins)
{
  Internals& in = *this->Internal;
  gve::HeightOptions heightOptions;
  heightOptions.scale =
    this->HeightScale == LINEAR ? gve::HeightScale::Linear : gve::HeightScale::Log;
  heightOptions.smoothingSigma = sigma;
  const gve::WeightOptions weightOptions = this->HierarchyWeightOptions();
  in.Heights = heightOptions;
  in.Weights = weightOptions;
  in.Explored.reset();
  vtkLogStartScope(TRACE, "cells and hierarchy");
  in.Analysis = gve::analyzeHistogram(in.Histogram, heightOptions, weightOptions);
  in.NearestCell = gve::nearestCellOfBins(
    in.Analysis.segmentation.cellOfBin, in.Histogram.nx(), in.Histogram.ny());
  vtkLogEndScope("cells and hierarchy");
  this->UpdateProgress(0.9);
  vtkLogStartScope(TRACE, "cell ids");
  in.CellIds = adoptCellIds(bins, grid.voxelCount(), in.Analysis.segmentation.cellOfBin,
    in.Analysis.hierarchy.cellCount <= gve::MaximumCompactLabel + 1);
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
  const gve::VoxelTally& tally = this->Internal->Tally;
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
  StatisticsSource& st = in.Statistics;
  const std::size_t cellCount = static_cast<std::size_t>(in.Analysis.hierarchy.cellCount);
  st.shift = in.ScalarRange.valid ? 0.5 * (in.ScalarRange.min + in.ScalarRange.max) : 0.0;
  st.geometry = ImageGeometry::Of(input);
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    reduceMoments(controller, st.moments);
  }
}

//------------------------------------------------------------------------------
/// The join rules from the properties, each checked against its domain
/// (scripts and state files bypass the GUI's ranges).
gve::WeightOptions vtkHistogramHierarchy::HierarchyWeightOptions()
{
  gve::WeightOptions w;
  if (this->HierarchyRules == PAPER_RULES)
  {
    return w; // the core's defaults are the paper's
  }
  w.useHeight = this->UseHeightFactor;
  w.useArea = this->UseAreaFactor;
  w.useDistance = this->UseDistanceFactor;
  w.saddle = this->RepresentativeSaddle == LOWEST_SADDLE ? gve::SaddleRule::Lowest
                                                         : gve::SaddleRule::Highest;
  if (this->RepresentativeSaddle != LOWEST_SADDLE && this->RepresentativeSaddle != HIGHEST_SADDLE)
  {
    vtkWarningMacro("Representative Saddle "
                    << this->RepresentativeSaddle
                    << " is neither 0 (Lowest) nor 1 (Highest); using Highest.");
  }
  w.noiseFraction = this->NoiseFraction;
  if (!(w.noiseFraction >= 0.0 && w.noiseFraction <= 0.5))
  {
    w.noiseFraction = w.noiseFraction > 0.5 ? 0.5 : 0.0;
    vtkWarningMacro("Noise Fraction " << this->NoiseFraction << " is outside [0, 0.5]; using "
                                      << w.noiseFraction << ".");
  }
  w.noisePeakCount = std::max(0, this->NoisePeakCount);
  if (this->NoisePeakCount < 0)
  {
    vtkWarningMacro("Noise Peak Count " << this->NoisePeakCount << " is negative; using 0 (off).");
  }
  return w;
}

//------------------------------------------------------------------------------
/// The exploration state from the k-cut, the start appearance and the
/// operations: cheap, redone on every update.
void vtkHistogramHierarchy::Explore(int rank, vtkImageData* input, const Arrays& arrays)
{
  Internals& in = *this->Internal;
  const auto& seg = in.Analysis.segmentation;
  const int k = std::max(1, this->NumberOfRegions);
  if (k != this->NumberOfRegions && rank == 0)
  {
    vtkWarningMacro("Number Of Regions " << this->NumberOfRegions << " is below 1; using 1.");
  }
  this->PrepareVoxelAccess(input, arrays);
  const std::array<int, 3> startKey{ { this->AnalysisCount, k, this->InitialOpacities } };
  if (in.StartKey != startKey)
  {
    in.Start = this->StartAppearance(input, k);
    in.StartKey = startKey;
  }
  in.Explored = std::make_unique<gve::Exploration>(in.Analysis.hierarchy, k, in.Start);
  in.Explored->setVoxelAccess(&in.Access);
  const auto followed = in.Follower.explore(*in.Explored, in.Histogram, seg, in.CarriedRegions,
    in.Operations, this->FollowedTime(input), this->AnalysisCount);
  const auto& errors = followed.errors;
  in.Errors->Reset();
  in.ErrorLines->Reset();
  for (const auto& e : errors)
  {
    in.Errors->InsertNextValue(e.describe());
    in.ErrorLines->InsertNextValue(static_cast<int>(e.line));
  }
  in.RegionMap->Reset();
  for (std::size_t b = 0, e = 0; b < followed.map.size(); b = e + 1)
  {
    e = followed.map.find('\n', b);
    e = e == std::string::npos ? followed.map.size() : e;
    in.RegionMap->InsertNextValue(followed.map.substr(b, e - b));
  }
  in.CarryOverReport->Reset();
  for (const auto& line : followed.report)
  {
    in.CarryOverReport->InsertNextValue(line);
  }
  if (rank == 0 && !followed.report.empty() && in.ReportedCarryOver != followed.report)
  {
    std::string all;
    for (const auto& line : followed.report)
    {
      all += "\n  " + line;
    }
    vtkWarningMacro("Carried regions not found in this volume:" << all);
  }
  in.ReportedCarryOver = followed.report;
  // Report the bad lines once per change of the list, not at every update
  // (a highlight or a render would repeat them).
  if (rank == 0 && !errors.empty() &&
      (!in.ReportedOperations || *in.ReportedOperations != in.Operations))
  {
    std::string all;
    for (const auto& e : errors)
    {
      all += "\n  " + e.describe();
    }
    vtkErrorMacro("Operation" << (errors.size() > 1 ? "s" : "") << " not applied:" << all);
  }
  in.ReportedOperations = in.Operations;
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
/// How the regions look before any operation (InitialOpacities). The
/// Materials start counts each region's runs along the axes over the voxels
/// this rank counts; the ranks then agree on the counts (summed over the
/// pieces of a parallel reader, rank 0's when it holds the whole volume), so
/// every rank starts from the same regions and opacities.
gve::StartAppearance vtkHistogramHierarchy::StartAppearance(vtkImageData* input, int k)
{
  Internals& in = *this->Internal;
  const auto& seg = in.Analysis.segmentation;
  const int nx = in.Histogram.nx();
  if (this->InitialOpacities != MATERIALS)
  {
    return gve::suggestStart(in.Analysis.hierarchy, seg.cells, nx, k,
      this->InitialOpacities == SUGGESTED ? gve::StartMode::Suggested : gve::StartMode::Opaque);
  }
  vtkLogScopeF(TRACE, "HistogramHierarchy: start");
  const auto plan = gve::planMaterialStart(
    in.Analysis.hierarchy, seg.cells, in.Histogram.counts, seg.cellOfBin, nx, k);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  const bool inPieces = ranks > 1 && in.Layout.volumeInPieces;
  const auto& d = in.Access.dims;
  const std::array<int, 6> counted =
    inPieces ? in.CountedBox : std::array<int, 6>{ { 0, d[0], 0, d[1], 0, d[2] } };
  std::vector<std::uint64_t> starts = gve::countRunStarts(in.Access, plan.regionOfCell, counted);
  if (ranks > 1 && !starts.empty())
  {
    static_assert(sizeof(vtkTypeUInt64) == sizeof(std::uint64_t), "64-bit counts");
    auto* data = reinterpret_cast<vtkTypeUInt64*>(starts.data());
    const vtkIdType count = static_cast<vtkIdType>(starts.size());
    if (inPieces)
    {
      std::vector<std::uint64_t> mine(starts);
      controller->AllReduce(
        reinterpret_cast<vtkTypeUInt64*>(mine.data()), data, count, vtkCommunicator::SUM_OP);
    }
    else
    {
      controller->Broadcast(data, count, 0);
    }
  }
  double spacing[3];
  input->GetSpacing(spacing);
  double smallest = 0.0;
  for (const double s : spacing)
  {
    smallest =
      (std::abs(s) > 0.0 && (smallest == 0.0 || std::abs(s) < smallest)) ? std::abs(s) : smallest;
  }
  std::array<double, 3> ratio{ { 1.0, 1.0, 1.0 } };
  for (int a = 0; a < 3 && smallest > 0.0; ++a)
  {
    ratio[a] = std::abs(spacing[a]) > 0.0 ? std::abs(spacing[a]) / smallest : 1.0;
  }
  return gve::materialStart(plan, seg.cells, nx, starts, ratio);
}

//------------------------------------------------------------------------------
/// What components and refine read: the cell ids and the axis values of
/// this process's voxels, or why they cannot run here.
void vtkHistogramHierarchy::PrepareVoxelAccess(vtkImageData* input, const Arrays& arrays)
{
  Internals& in = *this->Internal;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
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
           in.Analysis.hierarchy.cellCount + gve::MaxVoxelRegions > gve::MaximumCompactLabel + 1)
  {
    unavailable = "and this histogram has too many cells to give them 16-bit region ids";
  }
  int extent[6];
  input->GetExtent(extent);
  in.Access = voxelAccess(in.CellIds, extent, arrays.Scalars, this->ScalarsComponent,
    in.ScalarRange.min, in.Gradient, in.SecondRange, unavailable);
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
    in.Access.agree = [controller](std::optional<std::string>& error, std::size_t& regions)
    { agreeWithRankZero(controller, error, regions); };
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
  r.heights = in.Heights;
  r.weights = in.Weights;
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
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  gve::VoxelAccess& a = in.Access;
  // (voxelAccess calls a piece without voxels unavailable: here it takes
  // part with none, unless the properties refuse voxel operations anyway.)
  if (arrays.EmptyPiece && in.HasAnalysis && refused.empty())
  {
    a.unavailable.clear();
    a.dims = { { 0, 0, 0 } };
    a.sample = [](const gve::VoxelIndices&, gve::VoxelSamples& x, gve::VoxelSamples& y)
    {
      x.clear();
      y.clear();
    };
  }
  const int mine = a.unavailable.empty() ? 0 : 1;
  int any = 0;
  controller->AllReduce(&mine, &any, 1, vtkCommunicator::MAX_OP);
  if (any)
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
  a.pieces = voxelPieces(controller, extent, whole, in.CountedBox);
}

//------------------------------------------------------------------------------
/// Port 0: the input with RegionId, CellId, the gradient magnitude and
/// (optionally) RegionColor, cropped to the requested piece.
bool vtkHistogramHierarchy::WriteVolume(vtkImageData* input, vtkImageData* source,
  vtkImageData* volume, vtkInformation* volumeInfo, bool analysed, bool cropToRequest)
{
  Internals& in = *this->Internal;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const gve::Exploration& exploration = *in.Explored;
  const std::size_t voxels = static_cast<std::size_t>(in.CellIds->GetNumberOfTuples());
  // RegionId has the CellId's width: region ids are cell ids.
  auto* compactCells = vtkShortArray::SafeDownCast(in.CellIds);
  auto* wideCells = vtkIntArray::SafeDownCast(in.CellIds);
  const std::size_t cellCount = static_cast<std::size_t>(in.Analysis.hierarchy.cellCount);
  const auto rgbaOfCell = this->CellColors();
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
  // The output arrays' ranges, from the cells that hold voxels anywhere
  // (last entry: -1, for voxels without a cell): a superset of this piece's,
  // the same on every rank, and no second pass over the voxels to find them.
  std::vector<std::uint8_t> present(cellCount + 1, 0);
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    present[c] = in.Analysis.segmentation.cells[c].voxelCount > 0;
  }
  const gve::VoxelTally& tally = in.Tally;
  present[cellCount] = tally.excluded + tally.nonFinite + tally.outOfRange > 0 ||
                       (controller && controller->GetNumberOfProcesses() > 1);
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
    rgbaOfVoxelRegion[i] = this->RegionRgba(static_cast<int>(cellCount + i));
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
    std::vector<double> cellValue(cellCount + 1), regionValue(cellCount + 1), norm(cellCount + 1);
    std::vector<std::vector<double>> channel(4, std::vector<double>(cellCount + 1));
    for (std::size_t c = 0; c <= cellCount; ++c)
    {
      cellValue[c] = c < cellCount ? static_cast<double>(c) : -1.0;
      regionValue[c] = c < cellCount ? exploration.regionOfCell()[c] : -1.0;
      double n2 = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        channel[k][c] = rgbaOfCell[c][k];
        n2 += channel[k][c] * channel[k][c];
      }
      norm[c] = std::sqrt(n2);
    }
    auto regionRange = rangeOver(present, regionValue);
    if (!voxelRegions.empty())
    {
      regionRange[1] = static_cast<double>(cellCount + voxelRegions.size() - 1);
    }
    seedRanges(regionIds, { regionRange }, regionRange);
    if (rgba)
    {
      std::vector<std::array<double, 2>> channelRanges;
      for (int k = 0; k < 4; ++k)
      {
        channelRanges.push_back(rangeOver(present, channel[k]));
      }
      auto normRange = rangeOver(present, norm);
      for (std::size_t i = 0; i < voxelRegions.size(); ++i)
      {
        double n2 = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          const double c = rgbaOfVoxelRegion[i][k];
          channelRanges[k] = { { std::min(channelRanges[k][0], c),
            std::max(channelRanges[k][1], c) } };
          n2 += c * c;
        }
        normRange = { { std::min(normRange[0], std::sqrt(n2)),
          std::max(normRange[1], std::sqrt(n2)) } };
      }
      seedRanges(rgba, channelRanges, normRange);
    }
    if (in.Gradient && bandsChanged)
    {
      // Writing or clearing bands modifies the array, which drops the
      // seeded range: seed it again (the renderer normalises the y axis
      // over it).
      const std::array<double, 2> full{ { 0.0, 65535.0 } };
      seedRanges(in.Gradient, { full }, full);
    }
    if (analysed)
    {
      const auto cellRange = rangeOver(present, cellValue);
      seedRanges(in.CellIds, { cellRange }, cellRange);
      if (in.Gradient)
      {
        // The renderer normalises the y axis over this range: the full
        // 16 bits on every rank, whatever its piece holds.
        const std::array<double, 2> full{ { 0.0, 65535.0 } };
        seedRanges(in.Gradient, { full }, full);
      }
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
    gradientRange->InsertNextValue(in.SecondRange.min);
    gradientRange->InsertNextValue(
      in.SecondRange.min + (in.SecondRange.max - in.SecondRange.min) * gve::GradientRangeStretch);
    volume->GetFieldData()->AddArray(gradientRange);
  }
  return true;
}

//------------------------------------------------------------------------------
/// RGBA of every cell (last entry: excluded voxels) as the volume shows it:
/// region colour, opacity x 255, 0 for deleted regions; with a highlight,
/// the highlighted regions opaque and the other visible ones faint.
std::vector<std::array<unsigned char, 4>> vtkHistogramHierarchy::CellColors() const
{
  const Internals& in = *this->Internal;
  const gve::Exploration& exploration = *in.Explored;
  const std::size_t cellCount = static_cast<std::size_t>(in.Analysis.hierarchy.cellCount);
  std::vector<std::array<unsigned char, 4>> rgbaOfCell(cellCount + 1, { { 0, 0, 0, 0 } });
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    rgbaOfCell[c] = this->RegionRgba(exploration.regionOfCell()[c]);
  }
  return rgbaOfCell;
}

std::array<unsigned char, 4> vtkHistogramHierarchy::RegionRgba(int region) const
{
  const auto& color = this->Internal->Explored->color(region);
  std::array<unsigned char, 4> rgba;
  for (int i = 0; i < 3; ++i)
  {
    rgba[i] = static_cast<unsigned char>(std::lround(255.0 * color[i]));
  }
  rgba[3] = static_cast<unsigned char>(std::lround(255.0 * this->ShownOpacity(region)));
  return rgba;
}

double vtkHistogramHierarchy::ShownOpacity(int region) const
{
  const Internals& in = *this->Internal;
  const gve::Exploration& exploration = *in.Explored;
  double alpha = exploration.isVisible(region) ? exploration.opacity(region) : 0.0;
  if (!in.Highlight.empty() && alpha > 0.0)
  {
    const bool lit =
      std::find(in.Highlight.begin(), in.Highlight.end(), region) != in.Highlight.end();
    alpha = lit ? 1.0 : 0.12 * alpha;
  }
  return alpha;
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
  const gve::Exploration& e = *in.Explored;
  if (e.voxelRegions().empty())
  {
    return currentRegionStatistics(in.Histogram, in.Analysis, e, in.Statistics);
  }
  if (!in.Access.holdsVoxels)
  {
    // Under MPI, a rank without voxels while rank 0 holds them all: rank 0
    // outputs the tables; here one empty row a region keeps the shapes.
    return std::vector<gve::RegionStatistics>(e.regions().size());
  }
  vtkLogScopeF(TRACE, "voxel region statistics");
  in.VoxelStatistics.update(e, in.GridRegionIds, in.CellIds, input, arrays.Scalars,
    this->ScalarsComponent, in.Histogram, in.Statistics.shift, in.Statistics.moments,
    in.Access.pieces ? &*in.Access.pieces : nullptr,
    vtkMultiProcessController::GetGlobalController());
  return in.VoxelStatistics.statistics(e, in.Histogram, in.Analysis, in.Statistics.shift);
}

//------------------------------------------------------------------------------
/// The colour of every bin for the region transfer function: empty bins
/// take their nearest cell's region, deleted regions are transparent.
void vtkHistogramHierarchy::UpdateTransferSource(
  const std::vector<gve::RegionStatistics>& statistics)
{
  Internals& in = *this->Internal;
  gve::TransferSource& s = in.Source;
  s.x = in.Histogram.x;
  s.y = in.Histogram.y;
  s.xData = { { in.ScalarRange.min, in.ScalarRange.max } };
  s.yData = { { in.SecondRange.min, in.SecondRange.max } };
  s.reservesBands = in.Gradient != nullptr;
  s.bands.clear();
  if (s.reservesBands)
  {
    // The gradient's 16 bits span the stretched range (real gradients
    // below RealGradientTop, bands above).
    s.yData[1] =
      in.SecondRange.min + (in.SecondRange.max - in.SecondRange.min) * gve::GradientRangeStretch;
    const auto regions = in.Explored->regions();
    for (std::size_t i = 0; i < regions.size() && i < statistics.size(); ++i)
    {
      const int r = regions[i];
      if (!in.Explored->isVoxelRegion(r))
      {
        continue;
      }
      gve::TransferBand band;
      band.slot = r - in.Explored->cellCount();
      const auto& color = in.Explored->color(r);
      band.rgba = { { static_cast<float>(color[0]), static_cast<float>(color[1]),
        static_cast<float>(color[2]), static_cast<float>(this->ShownOpacity(r)) } };
      s.bands.push_back(band);
    }
  }
  const std::size_t bins = in.NearestCell.size();
  s.binRgba.assign(4 * bins, 0.0f);
  if (in.Tally.binned == 0)
  {
    s.binRgba.clear();
  }
  const gve::Exploration& exploration = *in.Explored;
  for (std::size_t b = 0; b < bins && !s.binRgba.empty(); ++b)
  {
    const std::int32_t c = in.NearestCell[b];
    if (c < 0)
    {
      continue;
    }
    const std::int32_t r = exploration.regionOfCell()[c];
    const auto& color = exploration.color(r);
    for (int k = 0; k < 3; ++k)
    {
      s.binRgba[4 * b + k] = static_cast<float>(color[k]);
    }
    s.binRgba[4 * b + 3] = static_cast<float>(this->ShownOpacity(r));
  }
  in.SourceTime.Modified();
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
  os << indent << "Operations: " << this->Internal->Operations.size() << "\n";
}
