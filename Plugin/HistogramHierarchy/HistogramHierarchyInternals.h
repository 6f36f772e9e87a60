// SPDX-License-Identifier: BSD-3-Clause
// The state vtkHistogramHierarchy keeps between updates, shared by the
// files that implement its stages (private to the module).
#pragma once

#include "vtkHistogramHierarchy.h"

#include "ArrayAdapters.h"
#include "ControllerCommunicator.h"
#include "HistogramHierarchySession.h"
#include "HistogramHierarchyVoxelRegions.h"
#include "ImageAdapters.h"
#include "PieceMasks.h"
#include "VoxelRegions.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTimeStamp.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <array>
#include <string>

namespace gve
{
namespace vtkhelpers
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

} // namespace vtkhelpers
} // namespace gve

struct vtkHistogramHierarchy::Internals
{
  using ControllerCommunicator = gve::vtkhelpers::ControllerCommunicator;
  template<typename T>
  using ArrayPool = gve::vtkhelpers::ArrayPool<T>;
  using CropCache = gve::vtkhelpers::CropCache;
  using GradientBands = gve::GradientBands;
  using VoxelRegionStatistics = gve::VoxelRegionStatistics;

  /// The analysis, the exploration and their rules (VTK-free).
  gve::HistogramHierarchySession Session;
  /// What the update is doing, for the out-of-memory message.
  const char* Stage = "";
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
  gve::vtkhelpers::InputKey Key;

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
  gve::vtkhelpers::InputKey GrownKey;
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

struct vtkHistogramHierarchy::Arrays
{
  vtkDataArray* Scalars = nullptr;
  vtkDataArray* Second = nullptr;
  std::string ScalarsName;
  bool EmptyPiece = false;
};
