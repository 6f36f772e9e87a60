// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QColor>
#include <QVector>

class vtkSMProxy;

/// What the Histogram Explorer shows, read from a HistogramHierarchy proxy's
/// information-only properties: they reach a remote client without moving
/// the filter's outputs, and work the same in built-in and client-server
/// sessions.
struct pqHistogramHierarchySnapshot
{
  struct Region
  {
    int Id = -1;
    bool Visible = true;
    QColor Color;
    double Opacity = 1.0;
    double VoxelCount = 0.0;
    bool CanSplit = false;
    bool CanJoin = false;
    // Statistics of the scalar over the region's voxels (the filter's).
    double Volume = 0.0;
    double Minimum = 0.0;
    double Maximum = 0.0;
    double Mean = 0.0;
    double StandardDeviation = 0.0;
    double Median = 0.0;
    double IndexBox[6] = { 0, -1, 0, -1, 0, -1 }; ///< imin, imax, jmin, ...
    double Bounds[6] = { 0, -1, 0, -1, 0, -1 };   ///< world xmin, xmax, ...
    double Centroid[3] = { 0, 0, 0 };             ///< world
    /// Made by components (1) or refine (2) from Parent; 0: a histogram
    /// region (a union of cells, Parent -1).
    int Origin = 0;
    int Parent = -1;
  };

  int NX = 0;
  int NY = 0;
  double XOrigin = 0.0; ///< lower edge of bin 0, data units
  double XWidth = 1.0;
  double YOrigin = 0.0;
  double YWidth = 1.0;
  double TotalVoxels = 0.0;
  QVector<double> Counts; ///< per bin, x fastest
  QVector<int> Regions;   ///< per bin, the region it is drawn in; -1 empty
  QVector<int> BaseRegions; ///< per bin, its cell's histogram region (where borders go)
  QVector<Region> RegionList;

  bool isEmpty() const { return NX == 0 || NY == 0; }
  const Region* region(int id) const;

  /// Refreshes the information properties and reads them.
  static pqHistogramHierarchySnapshot fromProxy(vtkSMProxy* proxy);
};
