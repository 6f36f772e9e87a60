// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "pqHistogramHierarchySnapshot.h"

#include <QImage>
#include <QSet>
#include <QString>
#include <QWidget>

/// The 2D histogram drawn as the paper's "cells window": every bin in its
/// region's colour, brighter where log(count) is higher, deleted regions
/// grey, lines where regions meet, axes in data units. Click selects the
/// region under the cursor, Ctrl+click adds or removes it; hovering shows
/// the bin and its region in a tooltip.
class pqHistogramCellsView : public QWidget
{
  Q_OBJECT

public:
  explicit pqHistogramCellsView(QWidget* parent = nullptr);

  void setSnapshot(const pqHistogramHierarchySnapshot& snapshot);
  void setAxisTitles(const QString& x, const QString& y);
  void setSelection(const QSet<int>& regions);
  const QSet<int>& selection() const { return this->Selection; }

  /// Region under a widget position, -1 for none.
  int regionAt(const QPoint& position) const;

  QSize sizeHint() const override { return QSize(360, 320); }
  QSize minimumSizeHint() const override { return QSize(160, 140); }

Q_SIGNALS:
  void selectionChanged(const QSet<int>& regions);

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;
  bool event(QEvent* event) override;

private:
  QRect plotRect() const;
  int binAt(const QPoint& position) const;
  void rebuildImage();

  pqHistogramHierarchySnapshot Snapshot;
  QImage Image;
  QSet<int> Selection;
  QString XTitle = tr("Scalar value");
  QString YTitle = tr("Gradient magnitude");
};
