// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyVoxelRegions.h"

#include "ArrayAdapters.h"
#include "PieceMasks.h"
#include "TransferImage.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <limits>

namespace gve
{
namespace vtkhelpers
{

VoxelAccess voxelAccess(vtkDataArray* cellIds, const int extent[6], vtkDataArray* scalars,
  int component, double valueOrigin, vtkUnsignedShortArray* gradient,
  const ValueRange& gradientRange, const std::string& unavailable)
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
  const LabelView cells = labelView(cellIds);
  a.cells16 = cells.shorts;
  a.cells32 = cells.ints;
  vtkSmartPointer<vtkDataArray> x = scalars;
  vtkSmartPointer<vtkUnsignedShortArray> g = gradient;
  const auto span = quantizedGradientSpan(gradientRange.min, gradientRange.max);
  const double g0 = span[0];
  const double gScale = (span[1] - span[0]) / 65535.0;
  // Samples are single precision, relative to the volume's lowest value:
  // refine bins them by their own range, so a shift changes nothing, while
  // a float of the absolute value loses an int32 at 2^24 + 1 or a float at
  // 1e4 + 1e-4 (17 % of a phantom's voxels moved with an offset of 2^24).
  // An integer origin keeps integer values integer.
  const double x0 = std::isfinite(valueOrigin) ? valueOrigin : 0.0;
  a.sample = [x, g, component, g0, gScale, x0](
               const VoxelIndices& voxels, VoxelSamples& xs, VoxelSamples& ys)
  {
    const ScalarView view = x->HasStandardMemoryLayout() ? scalarView(x) : ScalarView();
    gve::sampleVoxels(voxels, view, g->GetPointer(0), g0, gScale, x0, xs, ys);
    if (!view)
    {
      // Through vtkDataArray's virtual accessors, on one thread (not every
      // array layout promises thread-safe reads).
      for (std::size_t i = 0; i < voxels.size(); ++i)
      {
        xs[i] = static_cast<float>(componentValue(x, component, voxels[i]) - x0);
      }
    }
  };
  return a;
}

void restoreBands(GradientBands& bands, vtkUnsignedShortArray* gradient)
{
  if (bands.restore(gradient ? gradient->GetPointer(0) : nullptr))
  {
    gradient->Modified();
  }
}

void applyBands(GradientBands& bands, vtkUnsignedShortArray* gradient, const Exploration& e,
  const std::array<int, 3>& dims)
{
  try
  {
    if (bands.apply(gradient ? gradient->GetPointer(0) : nullptr,
          gradient ? static_cast<std::size_t>(gradient->GetNumberOfTuples()) : 0, e, dims))
    {
      gradient->Modified();
    }
  }
  catch (const std::bad_alloc&)
  {
    // The earlier bands were put back before the new ones failed.
    if (gradient)
    {
      gradient->Modified();
    }
    throw;
  }
}

void writeVoxelRegions(vtkDataArray* regionIds, vtkUnsignedCharArray* rgba, const Exploration& e,
  const std::vector<std::array<unsigned char, 4>>& rgbaOfVoxelRegion)
{
  gve::writeVoxelRegions(mutableLabels(regionIds),
    rgba ? reinterpret_cast<std::array<unsigned char, 4>*>(rgba->GetPointer(0)) : nullptr, e,
    rgbaOfVoxelRegion);
}

void updateVoxelStatistics(VoxelRegionStatistics& statistics, const Exploration& e,
  vtkDataArray* regionIds, vtkDataArray* cellIds, vtkImageData* input, vtkDataArray* scalars,
  int component, const Histogram2D& h, double shift, const std::vector<CellMoments>& cells,
  const VoxelPieces* pieces, Communicator* ranks)
{
  if (statistics.holds(e.membershipKey()))
  {
    return; // (before copying a component out of the scalars)
  }
  vtkLogScopeF(TRACE, "voxel region statistics");
  std::array<int, 6> extent;
  input->GetExtent(extent.data());
  vtkSmartPointer<vtkDataArray> x = singleComponent(scalars, component);
  statistics.update(e, labelView(regionIds), labelView(cellIds), scalarView(x), extent, h, shift,
    cells, pieces, ranks);
}

} // namespace vtkhelpers
} // namespace gve
