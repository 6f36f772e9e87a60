// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "pqHistogramHierarchySnapshot.h"

#include <QSet>

#include <functional>
#include <set>

class QObject;
class QTableWidget;

/// The Histogram Explorer's region table: one row per current region, its
/// colour button, id, visibility, opacity slider and statistics.
namespace pqRegionTable
{
enum Columns
{
  ColorColumn,
  RegionColumn, ///< Qt::UserRole holds the region id
  VisibleColumn,
  OpacityColumn,
  VoxelsColumn,
  ShareColumn,
  VolumeColumn,
  MeanColumn,
  DeviationColumn,
  MedianColumn,
  RangeColumn,
  CentroidColumn,
  ColumnCount
};

/// The columns' sizes: fitted to their contents, the opacity's stretched.
void setUp(QTableWidget* table);
/// Rebuilds the rows (the columns and their headers come from the dock's
/// .ui); selected rows are selected. The callbacks run, with context as
/// the connections' context, when a colour button is clicked or an opacity
/// slider released.
void fill(QTableWidget* table, const pqHistogramHierarchySnapshot& snapshot,
  const std::set<int>& selected, QObject* context, const std::function<void(int)>& chooseColor,
  const std::function<void(int, double)>& setOpacity);
/// Selects the rows of these regions (and no other).
void select(QTableWidget* table, const QSet<int>& regions);
/// The regions of the selected rows.
QSet<int> selectedRegions(QTableWidget* table);
}
