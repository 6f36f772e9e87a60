// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHistogramHierarchy.h"

#include "Analysis.h"
#include "Exploration.h"
#include "Histogram.h"
#include "HistogramHierarchyArrays.h"
#include "HistogramHierarchyPieces.h"
#include "HistogramHierarchyTables.h"
#include "Labeling.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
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
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>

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
  std::vector<std::string> Operations;
  std::vector<int> Highlight;
  vtkNew<vtkStringArray> Errors;
  vtkNew<vtkDoubleArray> HistogramAxes;
  vtkNew<vtkDoubleArray> HistogramCounts;
  vtkNew<vtkIntArray> HistogramRegions;
  vtkNew<vtkDoubleArray> RegionSummary;

  // What the cached analysis was computed from.
  vtkTimeStamp AnalysisChanged;
  vtkTimeStamp AnalysisComputed;
  InputKey Key;

  bool HasAnalysis = false;
  gve::Histogram2D Histogram;
  gve::Analysis Analysis;
  gve::VoxelTally Tally;
  vtkSmartPointer<vtkIntArray> CellIds; ///< cell of every input voxel
  ArrayPool<vtkIntArray> RegionIdArrays;
  ArrayPool<vtkUnsignedCharArray> RegionColorArrays;
};

namespace
{

template<typename T>
gve::ValueRange secondRangeOf(const gve::Grid& g, const T* values, bool gradient)
{
  return gradient ? gve::gradientMagnitudeRange(g, values) : gve::fieldRange(g, values);
}

} // namespace

void vtkHistogramHierarchy::fillSummaries(Internals& in, const gve::Exploration& e)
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
  const vtkIdType bins = static_cast<vtkIdType>(h.counts.size());
  in.HistogramCounts->SetNumberOfValues(bins);
  in.HistogramRegions->SetNumberOfValues(bins);
  for (vtkIdType b = 0; b < bins; ++b)
  {
    in.HistogramCounts->SetValue(b, static_cast<double>(h.counts[b]));
    const std::int32_t c = seg.cellOfBin.empty() ? -1 : seg.cellOfBin[b];
    in.HistogramRegions->SetValue(b, c >= 0 ? e.regionOfCell()[c] : -1);
  }
  const auto voxels = gve::regionVoxelCounts(seg.cells, e);
  const auto regions = e.regions();
  in.RegionSummary->SetNumberOfValues(static_cast<vtkIdType>(regions.size() * 7));
  vtkIdType k = 0;
  for (const std::int32_t r : regions)
  {
    const auto& col = e.color(r);
    const double row[7] = { static_cast<double>(r), e.isVisible(r) ? 1.0 : 0.0, col[0], col[1],
      col[2], e.opacity(r), static_cast<double>(voxels[r]) };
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
  this->Internal->AnalysisChanged.Modified();
}

vtkHistogramHierarchy::~vtkHistogramHierarchy() = default;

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

vtkDoubleArray* vtkHistogramHierarchy::GetHistogramCounts()
{
  return this->Internal->HistogramCounts;
}

vtkIntArray* vtkHistogramHierarchy::GetHistogramRegions()
{
  return this->Internal->HistogramRegions;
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
  const int histogramExtent[6] = { 0, nx - 1, 0, ny - 1, 0, 0 };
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
  // One more ghost layer than asked for, so central differences at piece
  // borders see the neighbouring piece's voxels. Piece requests (not an
  // explicit extent) are what ParaView's parallel readers split themselves.
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), piece);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), pieces);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), pieces > 1 ? ghosts + 1 : 0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHistogramHierarchy::RequestData(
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

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars)
  {
    // No selection (e.g. a script that never set Scalars): what a user
    // expects is the active scalars, else the first numeric point array.
    scalars = input->GetPointData()->GetScalars();
    for (int a = 0; !scalars && a < input->GetPointData()->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* candidate = input->GetPointData()->GetArray(a);
      if (candidate && candidate != input->GetPointGhostArray())
      {
        scalars = candidate;
      }
    }
  }
  vtkDataArray* second =
    this->SecondAxis == POINT_ARRAY ? this->GetInputArrayToProcess(1, inputVector) : nullptr;
  // Every rank takes part in the reductions, even one whose piece is empty.
  const bool emptyPiece = input->GetNumberOfPoints() == 0;
  if (!scalars && !emptyPiece)
  {
    vtkErrorMacro("Histogram Hierarchy needs a point scalar array: the input has none selected.");
    return 0;
  }
  if (this->SecondAxis == POINT_ARRAY && !second && !emptyPiece)
  {
    vtkErrorMacro("Second Axis is 'Point Array' but no second point array is selected.");
    return 0;
  }
  const std::string scalarsName = scalars && scalars->GetName() ? scalars->GetName() : "";
  const std::string secondName = second && second->GetName() ? second->GetName() : "";
  int extent[6];
  input->GetExtent(extent);

  // The data object's own MTime moves whenever the pipeline touches its
  // information, so the cache is keyed on what the analysis reads.
  const InputKey key = InputKey::Of(input, scalars, second);
  const bool stale =
    !in.HasAnalysis || in.AnalysisChanged > in.AnalysisComputed || !(key == in.Key);
  if (stale)
  {
    this->UpdateProgress(0.0);
    const int requestedX = this->NumberOfBins[0], requestedY = this->NumberOfBins[1];
    if (requestedX != gve::clampBins(requestedX) || requestedY != gve::clampBins(requestedY))
    {
      vtkWarningMacro("Number Of Bins " << requestedX << " x " << requestedY << " clamped to "
                                        << gve::clampBins(requestedX) << " x "
                                        << gve::clampBins(requestedY) << " (1 to "
                                        << gve::MaximumBinsPerAxis << " per axis).");
    }
    if (scalars && scalars->GetNumberOfComponents() > 1 &&
        this->ScalarsComponent >= scalars->GetNumberOfComponents())
    {
      vtkWarningMacro("Scalars Component " << this->ScalarsComponent << " does not exist in '"
                                           << scalarsName << "'; using the magnitude.");
    }

    gve::Grid grid;
    for (int a = 0; a < 3; ++a)
    {
      grid.dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
      grid.spacing[a] = input->GetSpacing()[a];
    }
    if (emptyPiece)
    {
      grid.dims = { 0, 1, 1 };
    }
    vtkDataArray* ghosts = input->GetPointGhostArray();
    int whole[6];
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    const int piece = controller ? rank : 0;
    const int pieces = controller ? controller->GetNumberOfProcesses() : 1;
    const auto uncounted = emptyPiece ? std::vector<std::uint8_t>()
                                      : uncountedVoxels(extent, whole, piece, pieces, ghosts);
    const auto hidden = emptyPiece ? std::vector<std::uint8_t>() : hiddenVoxels(ghosts);
    grid.uncounted = uncounted.empty() ? nullptr : uncounted.data();
    grid.excluded = hidden.empty() ? nullptr : hidden.data();

    vtkSmartPointer<vtkDataArray> x =
      scalars ? singleComponent(scalars, this->ScalarsComponent) : nullptr;
    vtkSmartPointer<vtkDataArray> y = second ? singleComponent(second, 0) : nullptr;
    // Without data on this rank, the reductions still need a type.
    vtkNew<vtkDoubleArray> none;
    vtkDataArray* xArray = x ? x.Get() : none.Get();
    vtkDataArray* yArray = y ? y.Get() : xArray;
    const bool gradient = this->SecondAxis == GRADIENT_MAGNITUDE;

    // 1. Ranges, reduced over all ranks.
    gve::ValueRange xr, yr;
    switch (xArray->GetDataType())
    {
      vtkTemplateMacro(
        xr = gve::fieldRange(grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0))));
    }
    if (gradient)
    {
      switch (xArray->GetDataType())
      {
        vtkTemplateMacro(
          yr = secondRangeOf(grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)), true));
      }
    }
    else
    {
      switch (yArray->GetDataType())
      {
        vtkTemplateMacro(
          yr = secondRangeOf(grid, static_cast<const VTK_TT*>(yArray->GetVoidPointer(0)), false));
      }
    }
    xr = reduceRange(controller, xr);
    yr = reduceRange(controller, yr);
    this->UpdateProgress(0.2);

    // 2. Bins of every voxel (in the future CellId array) and the counts.
    gve::Histogram2D& h = in.Histogram;
    const bool integerX = x ? isIntegerType(x->GetDataType()) : false;
    const bool integerY = !gradient && y ? isIntegerType(y->GetDataType()) : false;
    // Reduce the integer flag too, so empty ranks bin like the others.
    int flags[2] = { integerX, integerY }, globalFlags[2] = { integerX, integerY };
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      int local[2] = { emptyPiece ? 1 : flags[0], emptyPiece ? 1 : flags[1] };
      controller->AllReduce(local, globalFlags, 2, vtkCommunicator::LOGICAL_AND_OP);
    }
    h.x =
      gve::AxisBinning::fromRange(xr.min, xr.max, gve::clampBins(requestedX), globalFlags[0] != 0);
    h.y =
      gve::AxisBinning::fromRange(yr.min, yr.max, gve::clampBins(requestedY), globalFlags[1] != 0);
    in.CellIds = vtkSmartPointer<vtkIntArray>::New();
    in.CellIds->SetName("CellId");
    in.CellIds->SetNumberOfTuples(static_cast<vtkIdType>(grid.voxelCount()));
    std::int32_t* bins = in.CellIds->GetPointer(0);
    gve::VoxelTally tally;
    switch (xArray->GetDataType())
    {
      vtkTemplateMacro(tally = gve::assignScalarBins(
                         grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)), h.x, bins));
    }
    this->UpdateProgress(0.4);
    if (gradient)
    {
      switch (xArray->GetDataType())
      {
        vtkTemplateMacro(
          tally += gve::addGradientAxis(grid, static_cast<const VTK_TT*>(xArray->GetVoidPointer(0)),
            h.y, h.nx(), bins, h.counts));
      }
    }
    else
    {
      switch (yArray->GetDataType())
      {
        vtkTemplateMacro(
          tally += gve::addAttributeAxis(grid,
            static_cast<const VTK_TT*>(yArray->GetVoidPointer(0)), h.y, h.nx(), bins, h.counts));
      }
    }
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      std::vector<unsigned long long> local(h.counts.begin(), h.counts.end()),
        global(h.counts.size());
      controller->AllReduce(
        local.data(), global.data(), static_cast<vtkIdType>(local.size()), vtkCommunicator::SUM_OP);
      std::copy(global.begin(), global.end(), h.counts.begin());
      unsigned long long t[4] = { tally.binned, tally.nonFinite, tally.excluded, tally.outOfRange },
                         gt[4];
      controller->AllReduce(t, gt, 4, vtkCommunicator::SUM_OP);
      tally.binned = gt[0];
      tally.nonFinite = gt[1];
      tally.excluded = gt[2];
      tally.outOfRange = gt[3];
    }
    in.Tally = tally;
    this->UpdateProgress(0.7);

    // 3. Cells, graph and hierarchy: identical on every rank.
    gve::HeightOptions heightOptions;
    heightOptions.scale =
      this->HeightScale == LINEAR ? gve::HeightScale::Linear : gve::HeightScale::Log;
    heightOptions.smoothingSigma = std::max(0.0, this->SmoothingSigma);
    gve::WeightOptions weightOptions{ this->UseHeightFactor, this->UseAreaFactor,
      this->UseDistanceFactor };
    in.Analysis = gve::analyzeHistogram(h, heightOptions, weightOptions);
    this->UpdateProgress(0.9);
    gve::relabelInPlace(bins, grid.voxelCount(), in.Analysis.segmentation.cellOfBin);

    if (tally.nonFinite > 0)
    {
      vtkWarningMacro(<< tally.nonFinite
                      << " voxels with NaN or infinite values were left out of the histogram.");
    }
    if (tally.binned == 0)
    {
      vtkWarningMacro(
        "No voxel of '" << scalarsName << "' has a finite value: there are no regions.");
    }
    in.HasAnalysis = true;
    ++this->AnalysisCount;
    in.AnalysisComputed.Modified();
    in.Key = key;
  }

  // 4. The exploration state: cheap, redone on every update.
  const gve::Analysis& analysis = in.Analysis;
  gve::Exploration exploration(analysis.hierarchy, this->NumberOfRegions);
  const auto errors = exploration.applyLines(in.Operations);
  in.Errors->Reset();
  for (const auto& e : errors)
  {
    in.Errors->InsertNextValue(e.describe());
    if (rank == 0)
    {
      vtkErrorMacro("Operation not applied, " << e.describe());
    }
  }

  const std::size_t voxels = static_cast<std::size_t>(in.CellIds->GetNumberOfTuples());
  vtkIntArray* regionIds = in.RegionIdArrays.next("RegionId", 1, static_cast<vtkIdType>(voxels));
  gve::relabel(
    in.CellIds->GetPointer(0), voxels, exploration.regionOfCell(), regionIds->GetPointer(0));

  // Colour and opacity of each region as RGBA, for direct volume rendering
  // without a transfer function (MapScalars off); deleted regions and
  // excluded voxels are transparent.
  const std::size_t cellCount = static_cast<std::size_t>(analysis.hierarchy.cellCount);
  std::vector<std::array<unsigned char, 4>> rgbaOfCell(cellCount + 1, { { 0, 0, 0, 0 } });
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    const std::int32_t r = exploration.regionOfCell()[c];
    const auto& color = exploration.color(r);
    double alpha = exploration.isVisible(r) ? exploration.opacity(r) : 0.0;
    if (!in.Highlight.empty() && alpha > 0.0)
    {
      const bool lit = std::find(in.Highlight.begin(), in.Highlight.end(), r) != in.Highlight.end();
      alpha = lit ? 1.0 : 0.12 * alpha;
    }
    for (int i = 0; i < 3; ++i)
    {
      rgbaOfCell[c][i] = static_cast<unsigned char>(std::lround(255.0 * color[i]));
    }
    rgbaOfCell[c][3] = static_cast<unsigned char>(std::lround(255.0 * alpha));
  }
  vtkUnsignedCharArray* rgba =
    in.RegionColorArrays.next("RegionColor", 4, static_cast<vtkIdType>(voxels));
  // Which cells (last entry: excluded voxels) occur in this piece, to know
  // the output arrays' ranges without another pass.
  std::vector<std::uint8_t> present(cellCount + 1, 0);
  {
    const std::int32_t* cells = in.CellIds->GetPointer(0);
    auto* out = reinterpret_cast<std::array<unsigned char, 4>*>(rgba->GetPointer(0));
    std::vector<std::vector<std::uint8_t>> seen(gve::workerCount());
    gve::parallelFor(0, voxels,
      [&](std::size_t b, std::size_t e, unsigned w)
      {
        auto& mine = seen[w];
        mine.assign(cellCount + 1, 0);
        for (std::size_t v = b; v < e; ++v)
        {
          const std::size_t c = cells[v] < 0 ? cellCount : static_cast<std::size_t>(cells[v]);
          out[v] = rgbaOfCell[c];
          mine[c] = 1;
        }
      });
    for (const auto& mine : seen)
    {
      for (std::size_t c = 0; c < mine.size(); ++c)
      {
        present[c] |= mine.empty() ? 0 : mine[c];
      }
    }
  }
  std::vector<double> cellValue(cellCount + 1), regionValue(cellCount + 1);
  std::vector<std::vector<double>> channel(4, std::vector<double>(cellCount + 1));
  std::vector<double> norm(cellCount + 1);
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
  if (voxels > 0)
  {
    const auto regionRange = rangeOver(present, regionValue);
    seedRanges(regionIds, { regionRange }, regionRange);
    std::vector<std::array<double, 2>> channelRanges;
    for (int k = 0; k < 4; ++k)
    {
      channelRanges.push_back(rangeOver(present, channel[k]));
    }
    seedRanges(rgba, channelRanges, rangeOver(present, norm));
    if (stale)
    {
      const auto cellRange = rangeOver(present, cellValue);
      seedRanges(in.CellIds, { cellRange }, cellRange);
    }
  }
  this->UpdateProgress(0.95);

  // Port 0: the input with the labels, cropped to the requested piece.
  volume->ShallowCopy(input);
  volume->GetPointData()->AddArray(regionIds);
  volume->GetPointData()->AddArray(in.CellIds);
  volume->GetPointData()->AddArray(rgba);
  vtkInformation* volumeInfo = outputVector->GetInformationObject(VOLUME_PORT);
  if (volumeInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int updateExtent[6];
    volumeInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), updateExtent);
    if (!std::equal(updateExtent, updateExtent + 6, extent) && volume->GetNumberOfPoints() > 0)
    {
      volume->Crop(updateExtent);
    }
  }
  volume->GetFieldData()->AddArray(in.Errors);

  fillSummaries(in, exploration);

  // Ports 1-3 hold the same data on every rank; only rank 0 outputs them so
  // parallel displays and fetches see one copy.
  histogram->Initialize();
  regions->Initialize();
  joins->Initialize();
  if (rank == 0)
  {
    const int outputBins[2] = { gve::clampBins(this->NumberOfBins[0]),
      gve::clampBins(this->NumberOfBins[1]) };
    fillHistogram(histogram, outputBins, in.Histogram, analysis, exploration);
    fillRegions(regions, in.Histogram, analysis, exploration, in.Tally);
    fillHierarchy(joins, analysis);
  }
  regions->GetFieldData()->AddArray(in.Errors);
  this->UpdateProgress(1.0);
  return 1;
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
