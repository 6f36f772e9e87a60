// SPDX-License-Identifier: BSD-3-Clause
#include "pqRegionTable.h"

#include <QHeaderView>
#include <QPixmap>
#include <QSlider>
#include <QTableWidget>
#include <QToolButton>

#include <cmath>

namespace
{
QIcon swatch(const QColor& color)
{
  QPixmap p(16, 16);
  p.fill(color);
  return QIcon(p);
}
} // namespace

void pqRegionTable::setUp(QTableWidget* table)
{
  auto* header = table->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  header->setSectionResizeMode(OpacityColumn, QHeaderView::Stretch);
}

void pqRegionTable::fill(QTableWidget* table, const pqHistogramHierarchySnapshot& snapshot,
  const std::set<int>& selected, QObject* context, const std::function<void(int)>& chooseColor,
  const std::function<void(int, double)>& setOpacity)
{
  table->clearContents();
  table->setRowCount(static_cast<int>(snapshot.RegionList.size()));
  int row = 0;
  for (const auto& r : snapshot.RegionList)
  {
    auto* colorButton = new QToolButton(table);
    colorButton->setObjectName(QString("ColorButton%1").arg(r.id));
    colorButton->setIcon(swatch(pqHistogramHierarchySnapshot::color(r)));
    colorButton->setToolTip(QObject::tr("Change the colour of region %1").arg(r.id));
    const int id = r.id;
    QObject::connect(
      colorButton, &QToolButton::clicked, context, [chooseColor, id]() { chooseColor(id); });
    table->setCellWidget(row, ColorColumn, colorButton);

    auto* idItem = new QTableWidgetItem(QString::number(r.id));
    idItem->setData(Qt::UserRole, r.id);
    if (r.origin != gve::RegionSummaryRow::Histogram)
    {
      // Regions made of voxels: say where they came from.
      idItem->setText(QString("%1 (%2)").arg(r.id).arg(r.origin == gve::RegionSummaryRow::Components
                                                         ? QObject::tr("piece")
                                                         : QObject::tr("refined")));
      idItem->setToolTip(
        r.origin == gve::RegionSummaryRow::Components
          ? QObject::tr(
              "A 3D connected piece of region %1 (components): not part of the hierarchy, so "
              "it cannot be split or joined; it shares histogram cells with region %1, drawn "
              "in stripes")
              .arg(r.parent)
          : QObject::tr(
              "Part of region %1's own histogram (refine): not part of the hierarchy; its "
              "histogram cells are shared with region %1, drawn in stripes")
              .arg(r.parent));
    }
    table->setItem(row, RegionColumn, idItem);
    auto* visible = new QTableWidgetItem();
    visible->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    visible->setCheckState(r.visible ? Qt::Checked : Qt::Unchecked);
    table->setItem(row, VisibleColumn, visible);

    auto* slider = new QSlider(Qt::Horizontal, table);
    slider->setObjectName(QString("OpacitySlider%1").arg(r.id));
    // Quadratic: the opacities that matter for translucent regions are
    // small (per voxel), so the slider gives them most of its travel.
    slider->setRange(0, 1000);
    slider->setValue(static_cast<int>(std::lround(std::sqrt(r.opacity) * 1000)));
    slider->setToolTip(
      QObject::tr("Opacity of region %1: %2 per voxel").arg(r.id).arg(r.opacity, 0, 'g', 3));
    QObject::connect(slider, &QSlider::sliderReleased, context,
      [setOpacity, id, slider]()
      {
        const double t = slider->value() / 1000.0;
        setOpacity(id, t * t);
      });
    table->setCellWidget(row, OpacityColumn, slider);

    table->setItem(row, VoxelsColumn,
      new QTableWidgetItem(QString::number(static_cast<qlonglong>(r.voxelCount))));
    const double share =
      snapshot.TotalVoxels > 0 ? 100.0 * r.voxelCount / snapshot.TotalVoxels : 0.0;
    table->setItem(row, ShareColumn,
      new QTableWidgetItem(QString::number(share, 'f', share < 1 ? 2 : 1) + " %"));
    const auto value = [](double v)
    { return std::isfinite(v) ? QString::number(v, 'g', 5) : QString("-"); };
    table->setItem(row, VolumeColumn, new QTableWidgetItem(value(r.volume)));
    table->setItem(row, MeanColumn, new QTableWidgetItem(value(r.mean)));
    table->setItem(row, DeviationColumn, new QTableWidgetItem(value(r.standardDeviation)));
    table->setItem(row, MedianColumn, new QTableWidgetItem(value(r.median)));
    table->setItem(row, RangeColumn,
      new QTableWidgetItem(value(r.minimum) + QString::fromUtf8(" \u2013 ") + value(r.maximum)));
    auto* centroid = new QTableWidgetItem(
      r.voxelCount > 0 ? QString("%1, %2, %3")
                           .arg(value(r.centroid[0]), value(r.centroid[1]), value(r.centroid[2]))
                       : QString("-"));
    if (r.voxelCount > 0)
    {
      centroid->setToolTip(
        QObject::tr("Bounding box: index i %1-%2, j %3-%4, k %5-%6; world x %7 to %8, "
                    "y %9 to %10, z %11 to %12")
          .arg(r.indexBox[0])
          .arg(r.indexBox[1])
          .arg(r.indexBox[2])
          .arg(r.indexBox[3])
          .arg(r.indexBox[4])
          .arg(r.indexBox[5])
          .arg(value(r.bounds[0]), value(r.bounds[1]), value(r.bounds[2]), value(r.bounds[3]),
            value(r.bounds[4]), value(r.bounds[5])));
    }
    table->setItem(row, CentroidColumn, centroid);
    if (selected.count(r.id))
    {
      table->selectRow(row);
    }
    ++row;
  }
}

void pqRegionTable::select(QTableWidget* table, const QSet<int>& regions)
{
  table->clearSelection();
  for (int row = 0; row < table->rowCount(); ++row)
  {
    auto* item = table->item(row, RegionColumn);
    if (item && regions.contains(item->data(Qt::UserRole).toInt()))
    {
      table->selectionModel()->select(
        table->model()->index(row, 0), QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }
  }
}

QSet<int> pqRegionTable::selectedRegions(QTableWidget* table)
{
  QSet<int> regions;
  for (auto* item : table->selectedItems())
  {
    if (item->column() == RegionColumn)
    {
      regions.insert(item->data(Qt::UserRole).toInt());
    }
  }
  return regions;
}
