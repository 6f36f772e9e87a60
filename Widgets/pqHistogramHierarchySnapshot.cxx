// SPDX-License-Identifier: BSD-3-Clause
#include "pqHistogramHierarchySnapshot.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <vector>

const pqHistogramHierarchySnapshot::Region* pqHistogramHierarchySnapshot::region(int id) const
{
  for (const Region& r : this->RegionList)
  {
    if (r.Id == id)
    {
      return &r;
    }
  }
  return nullptr;
}

pqHistogramHierarchySnapshot pqHistogramHierarchySnapshot::fromProxy(vtkSMProxy* proxy)
{
  pqHistogramHierarchySnapshot s;
  if (!proxy)
  {
    return s;
  }
  proxy->UpdatePropertyInformation();
  vtkSMPropertyHelper axes(proxy, "HistogramAxes");
  if (axes.GetNumberOfElements() < 7)
  {
    return s;
  }
  s.NX = axes.GetAsInt(0);
  s.NY = axes.GetAsInt(1);
  s.XOrigin = axes.GetAsDouble(2);
  s.XWidth = axes.GetAsDouble(3);
  s.YOrigin = axes.GetAsDouble(4);
  s.YWidth = axes.GetAsDouble(5);
  s.TotalVoxels = axes.GetAsDouble(6);
  const std::vector<double> counts =
    vtkSMPropertyHelper(proxy, "HistogramCounts").GetArray<double>();
  const std::vector<int> regions = vtkSMPropertyHelper(proxy, "HistogramRegions").GetArray<int>();
  if (counts.size() != static_cast<std::size_t>(s.NX) * s.NY || regions.size() != counts.size())
  {
    s.NX = s.NY = 0;
    return s;
  }
  s.Counts = QVector<double>(counts.begin(), counts.end());
  s.Regions = QVector<int>(regions.begin(), regions.end());
  const std::vector<double> summary =
    vtkSMPropertyHelper(proxy, "RegionSummary").GetArray<double>();
  for (std::size_t i = 0; i + 6 < summary.size(); i += 7)
  {
    Region r;
    r.Id = static_cast<int>(summary[i]);
    r.Visible = summary[i + 1] != 0.0;
    r.Color = QColor::fromRgbF(summary[i + 2], summary[i + 3], summary[i + 4]);
    r.Opacity = summary[i + 5];
    r.VoxelCount = summary[i + 6];
    s.RegionList.push_back(r);
  }
  return s;
}
