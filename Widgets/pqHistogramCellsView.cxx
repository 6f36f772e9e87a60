// SPDX-License-Identifier: BSD-3-Clause
#include "pqHistogramCellsView.h"

#include "HistogramShading.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace
{
constexpr int LeftMargin = 56;
constexpr int BottomMargin = 38;
constexpr int TopMargin = 8;
constexpr int RightMargin = 10;

QString formatValue(double v)
{
  return QString::number(v, 'g', 4);
}
}

pqHistogramCellsView::pqHistogramCellsView(QWidget* parent)
  : QWidget(parent)
{
  this->setObjectName("HistogramCellsView");
  this->setMouseTracking(true);
  this->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void pqHistogramCellsView::setSnapshot(const pqHistogramHierarchySnapshot& snapshot)
{
  this->Snapshot = snapshot;
  QSet<int> kept;
  for (int r : this->Selection)
  {
    if (this->Snapshot.region(r))
    {
      kept.insert(r);
    }
  }
  this->Selection = kept;
  this->rebuildImage();
  this->update();
}

void pqHistogramCellsView::setAxisTitles(const QString& x, const QString& y)
{
  this->XTitle = x;
  this->YTitle = y;
  this->update();
}

void pqHistogramCellsView::setSelection(const QSet<int>& regions)
{
  if (regions != this->Selection)
  {
    this->Selection = regions;
    this->rebuildImage();
    this->update();
  }
}

void pqHistogramCellsView::rebuildImage()
{
  const auto& s = this->Snapshot;
  if (s.isEmpty())
  {
    this->Image = QImage();
    return;
  }
  // The one shading rule of the project (core), as the filter's Display
  // array and the Python module's PNG draw it.
  const std::vector<double> counts(s.Counts.begin(), s.Counts.end());
  const auto shading = gve::HistogramShading::forCounts(counts);
  // One pixel per bin, row 0 at the top (highest second-axis value); drawn
  // scaled without smoothing, so it stays crisp at any dock size.
  this->Image = QImage(s.NX, s.NY, QImage::Format_RGB32);
  for (int j = 0; j < s.NY; ++j)
  {
    QRgb* line = reinterpret_cast<QRgb*>(this->Image.scanLine(s.NY - 1 - j));
    for (int i = 0; i < s.NX; ++i)
    {
      const int b = j * s.NX + i;
      const int r = s.Regions[b];
      const auto* region = r >= 0 ? s.region(r) : nullptr;
      if (!region)
      {
        line[i] = qRgb(255, 255, 255);
        continue;
      }
      const gve::Color color{ { region->color[0], region->color[1], region->color[2] } };
      const bool dim = !this->Selection.isEmpty() && !this->Selection.contains(r);
      const auto rgb = shading.shade(s.Counts[b], color, region->visible, dim);
      line[i] = qRgb(rgb[0], rgb[1], rgb[2]);
    }
  }
}

QRect pqHistogramCellsView::plotRect() const
{
  return QRect(LeftMargin, TopMargin, std::max(1, this->width() - LeftMargin - RightMargin),
    std::max(1, this->height() - TopMargin - BottomMargin));
}

int pqHistogramCellsView::binAt(const QPoint& p) const
{
  const auto& s = this->Snapshot;
  const QRect plot = this->plotRect();
  if (s.isEmpty() || !plot.contains(p))
  {
    return -1;
  }
  const int i = std::min(s.NX - 1, (p.x() - plot.left()) * s.NX / plot.width());
  const int row = std::min(s.NY - 1, (p.y() - plot.top()) * s.NY / plot.height());
  return (s.NY - 1 - row) * s.NX + i;
}

int pqHistogramCellsView::regionAt(const QPoint& p) const
{
  const int b = this->binAt(p);
  return b < 0 || this->Snapshot.Counts[b] <= 0 ? -1 : this->Snapshot.Regions[b];
}

void pqHistogramCellsView::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.fillRect(this->rect(), this->palette().window());
  const QRect plot = this->plotRect();
  const auto& s = this->Snapshot;
  if (s.isEmpty())
  {
    painter.drawText(plot, Qt::AlignCenter | Qt::TextWordWrap,
      tr("Select a Histogram Hierarchy filter in the Pipeline Browser."));
    return;
  }
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(plot, this->Image);

  // Region borders at screen resolution where two populated bins of
  // different regions meet (not around empty bins, which would outline
  // every stray voxel): thin, or thick next to a selected region.
  const double bw = static_cast<double>(plot.width()) / s.NX;
  const double bh = static_cast<double>(plot.height()) / s.NY;
  QVector<QLineF> thin, thick;
  auto xAt = [&](int i) { return plot.left() + i * bw; };
  auto yAt = [&](int j) { return plot.top() + (s.NY - j) * bh; };
  // Borders follow the histogram regions: the stripes of a cell that
  // components or refine divided are not borders.
  const QVector<int>& owner = s.BaseRegions.size() == s.Regions.size() ? s.BaseRegions : s.Regions;
  for (int j = 0; j < s.NY; ++j)
  {
    for (int i = 0; i < s.NX; ++i)
    {
      const int r = owner[j * s.NX + i];
      if (i + 1 < s.NX)
      {
        const int q = owner[j * s.NX + i + 1];
        if (q != r && q >= 0 && r >= 0)
        {
          const QLineF l(xAt(i + 1), yAt(j), xAt(i + 1), yAt(j + 1));
          (this->Selection.contains(r) || this->Selection.contains(q) ? thick : thin).push_back(l);
        }
      }
      if (j + 1 < s.NY)
      {
        const int q = owner[(j + 1) * s.NX + i];
        if (q != r && q >= 0 && r >= 0)
        {
          const QLineF l(xAt(i), yAt(j + 1), xAt(i + 1), yAt(j + 1));
          (this->Selection.contains(r) || this->Selection.contains(q) ? thick : thin).push_back(l);
        }
      }
    }
  }
  painter.setPen(QPen(QColor(40, 40, 40, 150), 1.0));
  painter.drawLines(thin);
  painter.setPen(QPen(QColor(0, 0, 0), 2.0));
  painter.drawLines(thick);
  painter.setPen(this->palette().color(QPalette::WindowText));
  painter.drawRect(plot.adjusted(0, 0, -1, -1));

  // Axes in data units: five ticks each.
  const QFontMetrics fm(painter.font());
  for (int t = 0; t <= 4; ++t)
  {
    const double f = t / 4.0;
    const int x = plot.left() + static_cast<int>(f * plot.width());
    painter.drawLine(x, plot.bottom(), x, plot.bottom() + 4);
    const QString xl = formatValue(s.XOrigin + f * s.NX * s.XWidth);
    painter.drawText(QRect(x - 40, plot.bottom() + 5, 80, fm.height()), Qt::AlignHCenter, xl);
    const int y = plot.bottom() - static_cast<int>(f * plot.height());
    painter.drawLine(plot.left() - 4, y, plot.left(), y);
    const QString yl = formatValue(s.YOrigin + f * s.NY * s.YWidth);
    // Between the rotated axis title (one line high at the left edge) and
    // the tick; a label wider than that gap ("340.5") is drawn smaller
    // rather than over the title. (The margin itself stays: the plot's
    // position is where the GUI test's clicks land.)
    const int titleBand = fm.height() + 3;
    const int gap = LeftMargin - 6 - titleBand;
    QFont font = painter.font();
    while (QFontMetrics(font).horizontalAdvance(yl) > gap && font.pointSizeF() > 5.5)
    {
      font.setPointSizeF(font.pointSizeF() - 0.5);
    }
    painter.save();
    painter.setFont(font);
    painter.drawText(QRect(titleBand, y - fm.height() / 2, gap, fm.height()),
      Qt::AlignRight | Qt::AlignVCenter, yl);
    painter.restore();
  }
  painter.drawText(QRect(plot.left(), this->height() - fm.height() - 2, plot.width(), fm.height()),
    Qt::AlignHCenter, this->XTitle);
  painter.save();
  painter.translate(1, plot.center().y());
  painter.rotate(-90);
  painter.drawText(
    QRect(-plot.height() / 2, 0, plot.height(), fm.height()), Qt::AlignHCenter, this->YTitle);
  painter.restore();
}

void pqHistogramCellsView::mousePressEvent(QMouseEvent* event)
{
  if (event->button() != Qt::LeftButton)
  {
    return;
  }
  const int r = this->regionAt(event->pos());
  QSet<int> selection = this->Selection;
  if (event->modifiers() & Qt::ControlModifier)
  {
    if (r >= 0)
    {
      if (selection.contains(r))
      {
        selection.remove(r);
      }
      else
      {
        selection.insert(r);
      }
    }
  }
  else
  {
    selection.clear();
    if (r >= 0)
    {
      selection.insert(r);
    }
  }
  this->setSelection(selection);
  Q_EMIT this->selectionChanged(this->Selection);
}

bool pqHistogramCellsView::event(QEvent* event)
{
  if (event->type() == QEvent::ToolTip)
  {
    auto* help = static_cast<QHelpEvent*>(event);
    const int b = this->binAt(help->pos());
    const auto& s = this->Snapshot;
    if (b < 0)
    {
      QToolTip::hideText();
      return true;
    }
    const int i = b % s.NX, j = b / s.NX;
    QString text = tr("%1 %2 to %3\n%4 %5 to %6\n%7 voxels in this bin")
                     .arg(this->XTitle)
                     .arg(formatValue(s.XOrigin + i * s.XWidth))
                     .arg(formatValue(s.XOrigin + (i + 1) * s.XWidth))
                     .arg(this->YTitle)
                     .arg(formatValue(s.YOrigin + j * s.YWidth))
                     .arg(formatValue(s.YOrigin + (j + 1) * s.YWidth))
                     .arg(static_cast<qlonglong>(s.Counts[b]));
    if (s.Counts[b] > 0 && s.Regions[b] >= 0)
    {
      const auto* region = s.region(s.Regions[b]);
      text.prepend(tr("Region %1%2: %3 voxels\n")
                     .arg(s.Regions[b])
                     .arg(region && !region->visible ? tr(" (deleted)") : QString())
                     .arg(region ? static_cast<qlonglong>(region->voxelCount) : 0));
    }
    QToolTip::showText(help->globalPos(), text, this);
    return true;
  }
  return QWidget::event(event);
}
