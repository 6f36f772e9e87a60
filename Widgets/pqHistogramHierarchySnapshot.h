// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "RegionSummary.h"

#include <QColor>
#include <QVector>

#include <utility>
#include <vector>

class vtkSMProxy;

/// What the Histogram Explorer shows, read from a HistogramHierarchy proxy's
/// information-only properties: they reach a remote client without moving
/// the filter's outputs, and work the same in built-in and client-server
/// sessions.
struct pqHistogramHierarchySnapshot
{
  /// One current region: the filter's RegionSummary row (its layout is
  /// the core's, gve::RegionSummaryRow).
  using Region = gve::RegionSummaryRow;

  int NX = 0;
  int NY = 0;
  double XOrigin = 0.0; ///< lower edge of bin 0, data units
  double XWidth = 1.0;
  double YOrigin = 0.0;
  double YWidth = 1.0;
  double TotalVoxels = 0.0;
  QVector<double> Counts;   ///< per bin, x fastest
  QVector<int> Regions;     ///< per bin, the region it is drawn in; -1 empty
  QVector<int> BaseRegions; ///< per bin, its cell's histogram region (where borders go)
  std::vector<Region> RegionList;

  bool isEmpty() const { return NX == 0 || NY == 0; }
  const Region* region(int id) const;
  static QColor color(const Region& r)
  {
    return QColor::fromRgbF(r.color[0], r.color[1], r.color[2]);
  }

  /// NumberOfRegions' range, from the proxy's XML domain (1 and up without one).
  static std::pair<int, int> regionCountRange(vtkSMProxy* proxy);

  /// Refreshes the information properties and reads them.
  static pqHistogramHierarchySnapshot fromProxy(vtkSMProxy* proxy);
};
