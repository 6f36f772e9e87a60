// SPDX-License-Identifier: BSD-3-Clause
#include "pqHistogramHierarchySnapshot.h"

#include "RegionSummary.h"

#include <algorithm>

#include "pqUndoStack.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSMIntRangeDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSmartPointer.h"

#include <limits>
#include <vector>

const pqHistogramHierarchySnapshot::Region* pqHistogramHierarchySnapshot::region(int id) const
{
  for (const Region& r : this->RegionList)
  {
    if (r.id == id)
    {
      return &r;
    }
  }
  return nullptr;
}

namespace
{
/// The filter's Histogram output as a client-side image.
vtkSmartPointer<vtkImageData> fetchHistogram(vtkSMProxy* proxy)
{
  auto* source = vtkSMSourceProxy::SafeDownCast(proxy);
  if (!source)
  {
    return nullptr;
  }
  // Reading is not an exploration step: nothing here goes on Edit > Undo.
  BEGIN_UNDO_EXCLUDE();
  vtkSMSessionProxyManager* pxm = source->GetSessionProxyManager();
  vtkSmartPointer<vtkSMSourceProxy> mover;
  mover.TakeReference(
    vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ClientServerMoveData")));
  if (mover)
  {
    vtkSMPropertyHelper(mover, "Input").Set(source, 1);
    vtkSMPropertyHelper(mover, "OutputDataType").Set(VTK_IMAGE_DATA);
    mover->UpdateVTKObjects();
    mover->UpdatePipeline();
  }
  END_UNDO_EXCLUDE();
  if (!mover)
  {
    return nullptr;
  }
  auto* algorithm = vtkAlgorithm::SafeDownCast(mover->GetClientSideObject());
  auto* image = algorithm ? vtkImageData::SafeDownCast(algorithm->GetOutputDataObject(0)) : nullptr;
  if (!image)
  {
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  return copy;
}
} // namespace

std::pair<int, int> pqHistogramHierarchySnapshot::regionCountRange(vtkSMProxy* proxy)
{
  vtkSMProperty* property = proxy ? proxy->GetProperty("NumberOfRegions") : nullptr;
  auto* domain = property
                   ? vtkSMIntRangeDomain::SafeDownCast(property->FindDomain("vtkSMIntRangeDomain"))
                   : nullptr;
  if (domain && domain->GetMinimumExists(0) && domain->GetMaximumExists(0))
  {
    return { domain->GetMinimum(0), domain->GetMaximum(0) };
  }
  return { 1, std::numeric_limits<int>::max() };
}

pqHistogramHierarchySnapshot pqHistogramHierarchySnapshot::fromProxy(vtkSMProxy* proxy)
{
  pqHistogramHierarchySnapshot s;
  if (!proxy)
  {
    return s;
  }
  proxy->UpdatePropertyInformation();
  const std::vector<double> axesValues =
    vtkSMPropertyHelper(proxy, "HistogramAxes").GetArray<double>();
  const auto axes = gve::HistogramAxesSummary::decode(axesValues.data(), axesValues.size());
  if (axesValues.size() < gve::HistogramAxesSummary::Width)
  {
    return s;
  }
  s.NX = axes.nx;
  s.NY = axes.ny;
  s.XOrigin = axes.xOrigin;
  s.XWidth = axes.xWidth;
  s.YOrigin = axes.yOrigin;
  s.YWidth = axes.yWidth;
  s.TotalVoxels = axes.countedVoxels;
  // The per-bin counts and regions come from the Histogram output port,
  // moved to the client the way ParaView's own 2D-histogram editor does
  // (ClientServerMoveData; rank 0 holds the whole histogram): information
  // properties would do it too, but ParaView saves those in state files
  // (5.9 MB for 256 x 256 bins).
  vtkSmartPointer<vtkImageData> image = fetchHistogram(proxy);
  if (!image)
  {
    s.NX = s.NY = 0;
    return s;
  }
  int dims[3];
  image->GetDimensions(dims);
  auto* counts = vtkDataArray::SafeDownCast(image->GetPointData()->GetArray("Count"));
  // The region each bin is drawn in: a cell divided by components or
  // refine shows stripes of every region holding its voxels.
  auto* regions = vtkDataArray::SafeDownCast(image->GetPointData()->GetArray("ShownRegionId"));
  auto* base = vtkDataArray::SafeDownCast(image->GetPointData()->GetArray("RegionId"));
  const vtkIdType bins = static_cast<vtkIdType>(dims[0]) * dims[1];
  if (!counts || !regions || counts->GetNumberOfTuples() != bins ||
      regions->GetNumberOfTuples() != bins || bins == 0)
  {
    s.NX = s.NY = 0;
    return s;
  }
  s.NX = dims[0];
  s.NY = dims[1];
  s.Counts.resize(static_cast<int>(bins));
  s.Regions.resize(static_cast<int>(bins));
  const bool hasBase = base && base->GetNumberOfTuples() == bins;
  s.BaseRegions.resize(hasBase ? static_cast<int>(bins) : 0);
  for (vtkIdType b = 0; b < bins; ++b)
  {
    s.Counts[static_cast<int>(b)] = counts->GetTuple1(b);
    s.Regions[static_cast<int>(b)] = static_cast<int>(regions->GetTuple1(b));
    if (hasBase)
    {
      s.BaseRegions[static_cast<int>(b)] = static_cast<int>(base->GetTuple1(b));
    }
  }
  const std::vector<double> summary =
    vtkSMPropertyHelper(proxy, "RegionSummary").GetArray<double>();
  s.RegionList = gve::decodeRegionSummary(summary.data(), summary.size());
  return s;
}
