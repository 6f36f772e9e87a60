// SPDX-License-Identifier: BSD-3-Clause
#include "pqHistogramExplorerDock.h"

#include "pqExplorationFiles.h"
#include "pqHistogramCellsView.h"
#include "pqHistogramHierarchySnapshot.h"
#include "pqRegionRendering.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqFileDialog.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include "vtkDataObject.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMTrace.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QHelpEvent>
#include <QToolTip>
#include <QPainter>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace
{
/// The dock's status line: always one line. A longer text (a refusal, load
/// notes) is elided, with the whole text as its tooltip, instead of
/// wrapping: a second line moved the buttons and the histogram by a line's
/// height under the cursor.
class StatusLine : public QLabel
{
public:
  using QLabel::QLabel;

protected:
  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    const QRect r = this->contentsRect();
    painter.setPen(this->palette().color(QPalette::WindowText));
    painter.drawText(r, Qt::AlignLeft | Qt::AlignVCenter,
      this->fontMetrics().elidedText(this->text(), Qt::ElideRight, r.width()));
  }
  bool event(QEvent* e) override
  {
    if (e->type() == QEvent::ToolTip && this->toolTip().isEmpty() &&
      this->fontMetrics().horizontalAdvance(this->text()) > this->contentsRect().width())
    {
      QToolTip::showText(static_cast<QHelpEvent*>(e)->globalPos(), this->text(), this);
      return true;
    }
    return QLabel::event(e);
  }
};
} // namespace

namespace
{

std::vector<std::string> toLines(const QStringList& operations)
{
  std::vector<std::string> lines;
  for (const QString& line : operations)
  {
    lines.push_back(line.toStdString());
  }
  return lines;
}

enum Columns
{
  ColorColumn,
  RegionColumn,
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

bool isHierarchy(pqPipelineSource* source)
{
  return source && source->getProxy() &&
         QString(source->getProxy()->GetXMLName()) == "HistogramHierarchy";
}

QIcon swatch(const QColor& color)
{
  QPixmap p(16, 16);
  p.fill(color);
  return QIcon(p);
}
}

pqHistogramExplorerDock::pqHistogramExplorerDock(const QString& title, QWidget* parent)
  : Superclass(title, parent)
{
  this->build();
}

pqHistogramExplorerDock::pqHistogramExplorerDock(QWidget* parent, Qt::WindowFlags flags)
  : Superclass(parent, flags)
{
  this->build();
}

pqHistogramExplorerDock::~pqHistogramExplorerDock() = default;

void pqHistogramExplorerDock::build()
{
  this->setWindowTitle(tr("Histogram Explorer"));
  this->setObjectName("HistogramExplorerDock");
  // Stable object names: GUI tests (ParaView's XML playback) address
  // widgets by path, e.g. pqClientMainWindow/pqHistogramExplorerDock/Body/...
  auto* body = new QWidget(this);
  body->setObjectName("Body");
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);

  this->Title = new QLabel(tr("No Histogram Hierarchy filter"), body);
  this->Title->setObjectName("TitleLabel");
  layout->addWidget(this->Title);

  auto* splitter = new QSplitter(Qt::Vertical, body);
  splitter->setObjectName("Splitter");
  this->CellsView = new pqHistogramCellsView(splitter);
  this->RegionTable = new QTableWidget(0, ColumnCount, splitter);
  this->RegionTable->setObjectName("RegionTable");
  this->RegionTable->setHorizontalHeaderLabels(
    { tr("Colour"), tr("Region"), tr("Visible"), tr("Opacity"), tr("Voxels"), tr("Share"),
      tr("Volume"), tr("Mean"), tr("Std dev"), tr("Median"), tr("Min - max"), tr("Centroid") });
  const QStringList headerTips = { tr("The region's colour, here and in the volume"),
    tr("Region id"), tr("Shown in the volume"), tr("Opacity per voxel"), tr("Voxels in the region"),
    tr("Share of the counted voxels"), tr("Voxels times the spacing cubed (e.g. mm^3)"),
    tr("Mean of the scalar over the region"), tr("Standard deviation of the scalar (population)"),
    tr("Median of the scalar, interpolated within its histogram bin"),
    tr("Smallest and largest scalar value in the region"),
    tr("Centre of the region's voxels in world coordinates (the tooltip gives its bounding box)") };
  for (int c = 0; c < headerTips.size(); ++c)
  {
    this->RegionTable->horizontalHeaderItem(c)->setToolTip(headerTips[c]);
  }
  this->RegionTable->verticalHeader()->hide();
  this->RegionTable->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->RegionTable->setSelectionMode(QAbstractItemView::ExtendedSelection);
  this->RegionTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->RegionTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  this->RegionTable->horizontalHeader()->setSectionResizeMode(OpacityColumn, QHeaderView::Stretch);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  layout->addWidget(splitter, 1);

  auto* buttons = new QGridLayout();
  auto addButton = [&](const QString& name, const QString& text, const QString& tip, int row,
                     int column, void (pqHistogramExplorerDock::*slot)())
  {
    auto* b = new QPushButton(text, body);
    b->setObjectName(name);
    b->setToolTip(tip);
    buttons->addWidget(b, row, column);
    QObject::connect(b, &QPushButton::clicked, this, slot);
    return b;
  };
  this->SplitButton = addButton("SplitButton", tr("Split"),
    tr("Undo the latest join into each selected region: a region that the hierarchy had "
       "joined into it appears in a colour of its own"),
    0, 0, &pqHistogramExplorerDock::splitSelected);
  this->JoinButton =
    addButton("JoinButton", tr("Join"), tr("Redo the latest split of each selected region"), 0, 1,
      &pqHistogramExplorerDock::joinSelected);
  this->DeleteButton = addButton("DeleteButton", tr("Delete"),
    tr("Hide the selected regions in the volume (they stay grey in the histogram)"), 0, 2,
    &pqHistogramExplorerDock::deleteSelected);
  this->RestoreButton = addButton("RestoreButton", tr("Restore"),
    tr("Show the selected deleted regions again"), 0, 3, &pqHistogramExplorerDock::restoreSelected);
  this->UndoButton = addButton("UndoButton", tr("Undo"), tr("Take back the last operation"), 1, 0,
    &pqHistogramExplorerDock::undo);
  this->RedoButton = addButton("RedoButton", tr("Redo"),
    tr("Apply the last undone operation again"), 1, 1, &pqHistogramExplorerDock::redo);
  this->ResetButton = addButton("ResetButton", tr("Reset"),
    tr("Back to the initial k regions (every operation is cleared; Edit > Undo brings them back)"),
    1, 2, &pqHistogramExplorerDock::reset);
  this->HighlightButton = new QPushButton(tr("Highlight"), body);
  this->HighlightButton->setObjectName("HighlightButton");
  this->HighlightButton->setCheckable(true);
  this->HighlightButton->setToolTip(
    tr("While on, the selected regions are opaque and the others faint (not an operation)"));
  buttons->addWidget(this->HighlightButton, 1, 3);
  QObject::connect(
    this->HighlightButton, &QPushButton::toggled, this, &pqHistogramExplorerDock::setHighlight);
  // What no 2D histogram separates: connectivity, and a region's own
  // histogram; each with its count beside it (a third row of the grid, so
  // the dock keeps its width).
  auto addCountedButton = [&](const QString& name, const QString& text, const QString& tip,
                            int column, int least, int initial, const QString& countTip,
                            void (pqHistogramExplorerDock::*slot)(), QSpinBox*& count)
  {
    QPushButton* b = addButton(name, text, tip, 2, column, slot);
    count = new QSpinBox(body);
    count->setObjectName(name + "Count");
    count->setRange(least, 30);
    count->setValue(initial);
    count->setToolTip(countTip);
    buttons->addWidget(count, 2, column + 1);
    return b;
  };
  this->ComponentsButton = addCountedButton("ComponentsButton", tr("Pieces"),
    tr("Split the selected region into its 3D connected pieces: the N largest become regions "
       "of their own, the rest stays (e.g. a skull apart from the scanner's headrest)"),
    0, 1, 1, tr("N: how many of the largest pieces become regions"),
    &pqHistogramExplorerDock::componentsOfSelected, this->ComponentsCount);
  this->RefineButton = addCountedButton("RefineButton", tr("Refine"),
    tr("Re-segment the selected region with a histogram of its own voxels (finer bins over its "
       "range) cut into K regions; the largest keeps the region's id"),
    2, 2, 2, tr("K: how many regions the region's own histogram is cut into"),
    &pqHistogramExplorerDock::refineSelected, this->RefineCount);
  layout->addLayout(buttons);

  auto* kRow = new QHBoxLayout();
  kRow->addWidget(new QLabel(tr("Initial regions (k):"), body));
  this->RegionCount = new QSpinBox(body);
  this->RegionCount->setObjectName("RegionCountSpinBox");
  this->RegionCount->setRange(1, 64);
  this->RegionCount->setValue(6);
  this->RegionCount->setKeyboardTracking(false);
  this->RegionCount->setToolTip(tr("Changing k restarts the exploration from the new k regions"));
  kRow->addWidget(this->RegionCount);
  kRow->addStretch(1);
  // Menus in this row: a row of buttons would shrink the histogram.
  auto menuButton =
    [&](const QString& name, const QString& text, const QString& tip, const QString& menuName)
  {
    auto* button = new QToolButton(body);
    button->setObjectName(name);
    button->setText(text);
    button->setToolTip(tip);
    button->setPopupMode(QToolButton::InstantPopup);
    auto* m = new QMenu(button);
    m->setObjectName(menuName);
    button->setMenu(m);
    kRow->addWidget(button);
    return m;
  };
  auto addAction = [&](QMenu* menu, const QString& name, const QString& text, const QString& tip,
                     void (pqHistogramExplorerDock::*slot)())
  {
    QAction* a = menu->addAction(text);
    a->setObjectName(name);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    QObject::connect(a, &QAction::triggered, this, slot);
    return a;
  };
  // Choosing regions by the others.
  QMenu* selectMenu = menuButton("SelectionButton", tr("Select"),
    tr("Show only the selected regions, or select the others"), "SelectionMenu");
  this->OnlySelectedAction = addAction(selectMenu, "OnlySelectedAction", tr("Show Only Selected"),
    tr("Every other region is deleted and the selected deleted ones restored, in one step (Undo "
       "brings everything back)"),
    &pqHistogramExplorerDock::showOnlySelected);
  this->InvertSelectionAction =
    addAction(selectMenu, "InvertSelectionAction", tr("Invert Selection"),
      tr("Select every region that is not selected, and none of those that are"),
      &pqHistogramExplorerDock::invertSelection);
  // The results that leave the plugin.
  QMenu* menu = menuButton("ExplorationFilesButton", tr("Files"),
    tr("Export the regions as a label map; save, load or apply the exploration"),
    "ExplorationFilesMenu");
  this->ExportAction = addAction(menu, "ExportAction", tr("Export Regions..."),
    tr("Write the visible regions as a label map: .seg.nrrd opens in 3D Slicer (File > Add "
       "Data), .nrrd and .mha come with a .regions.json naming labels and colours"),
    &pqHistogramExplorerDock::exportRegions);
  this->SaveExplorationAction = addAction(menu, "SaveExplorationAction", tr("Save Exploration..."),
    tr("Save the operations, k and every analysis property as a small JSON file a colleague can "
       "replay on the same volume"),
    &pqHistogramExplorerDock::saveExploration);
  this->LoadExplorationAction = addAction(menu, "LoadExplorationAction", tr("Load Exploration..."),
    tr("Replay a saved exploration on this filter (Edit > Undo takes it back)"),
    &pqHistogramExplorerDock::loadExploration);
  this->ApplyExplorationAction = addAction(menu, "ApplyExplorationAction",
    tr("Apply Exploration to This Volume..."),
    tr(
      "Find a saved exploration's regions in this volume (another scan of the same kind, another "
      "time step) and give them their colours, opacities and deletions; regions it cannot find are "
      "named (Edit > Undo takes it back)"),
    &pqHistogramExplorerDock::applyExploration);
  this->FlatButton = new QCheckBox(tr("Flat regions"), body);
  this->FlatButton->setObjectName("FlatRegionsCheckBox");
  this->FlatButton->setToolTip(
    tr("Show each voxel in its region's flat colour (fast on slow CPUs, blocky) instead of the "
       "shaded rendering of the original scalars through the regions' 2D transfer function"));
  kRow->addWidget(this->FlatButton);
  QObject::connect(
    this->FlatButton, &QCheckBox::toggled, this, &pqHistogramExplorerDock::setFlatRendering);
  layout->addLayout(kRow);
  QObject::connect(this->RegionCount, QOverload<int>::of(&QSpinBox::valueChanged), this,
    &pqHistogramExplorerDock::onNumberOfRegionsEdited);

  this->Status = new StatusLine(body);
  this->Status->setObjectName("StatusLabel");
  this->Status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  layout->addWidget(this->Status);
  this->setWidget(body);

  QObject::connect(this->CellsView, &pqHistogramCellsView::selectionChanged, this,
    &pqHistogramExplorerDock::setSelectedRegions);
  QObject::connect(this->RegionTable, &QTableWidget::itemSelectionChanged, this,
    &pqHistogramExplorerDock::onRegionTableSelectionChanged);
  QObject::connect(this->RegionTable, &QTableWidget::cellChanged, this,
    &pqHistogramExplorerDock::onRegionTableItemChanged);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqHistogramExplorerDock::onActiveSourceChanged);
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(),
    &pqServerManagerModel::sourceAdded, this, &pqHistogramExplorerDock::onSourceAdded);
  this->onActiveSourceChanged(pqActiveObjects::instance().activeSource());
  this->updateStatus();
}

pqPipelineSource* pqHistogramExplorerDock::hierarchy() const
{
  return this->Hierarchy;
}

void pqHistogramExplorerDock::onActiveSourceChanged(pqPipelineSource* source)
{
  // Keep showing the last filter while other objects are active, so the
  // dock stays usable while the user clicks around the pipeline.
  if (isHierarchy(source))
  {
    this->setHierarchy(source);
  }
}

void pqHistogramExplorerDock::onSourceAdded(pqPipelineSource* source)
{
  if (isHierarchy(source))
  {
    // Set up the region rendering once, when the filter is first applied.
    this->AwaitingFirstUpdate.push_back(source);
    QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
      &pqHistogramExplorerDock::onDataUpdated);
  }
}

void pqHistogramExplorerDock::onDataUpdated(pqPipelineSource* source)
{
  const int index = this->AwaitingFirstUpdate.indexOf(source);
  if (source && index >= 0)
  {
    this->AwaitingFirstUpdate.removeAt(index);
    // A filter made before its input was updated has an empty Scalars
    // (ParaView's array domain saw no arrays); show the array it read.
    vtkSMProxy* proxy = source->getProxy();
    vtkSMPropertyHelper scalars(proxy, "Scalars");
    const char* chosen = scalars.GetNumberOfElements() >= 5 ? scalars.GetAsString(4) : nullptr;
    if (!chosen || !*chosen)
    {
      proxy->UpdatePropertyInformation();
      const char* used = vtkSMPropertyHelper(proxy, "ScalarsUsed").GetAsString();
      if (used && *used)
      {
        BEGIN_UNDO_EXCLUDE();
        scalars.SetInputArrayToProcess(vtkDataObject::POINT, used);
        proxy->UpdateVTKObjects();
        END_UNDO_EXCLUDE();
        source->setModifiedState(pqProxy::UNMODIFIED);
      }
    }
    // After the Apply has finished: ParaView's apply behaviour would
    // otherwise show a colour legend for the scalars over our set-up.
    QPointer<pqPipelineSource> later(source);
    QTimer::singleShot(0, this,
      [this, later]()
      {
        if (later)
        {
          pqRegionRendering::show(later, pqActiveObjects::instance().activeView(),
            this->FlatButton->isChecked() ? pqRegionRendering::Flat : pqRegionRendering::Shaded);
        }
      });
  }
  if (source == this->Hierarchy)
  {
    this->refresh();
  }
}

void pqHistogramExplorerDock::setHierarchy(pqPipelineSource* source)
{
  if (source == this->Hierarchy)
  {
    return;
  }
  if (this->Hierarchy)
  {
    QObject::disconnect(this->Hierarchy, nullptr, this, nullptr);
  }
  this->Hierarchy = source;
  this->Selection.clear();
  this->RedoSteps.clear();
  // Operations it already has (a state file, a script) are a step each.
  this->Steps.restart(toLines(this->operations()));
  if (source)
  {
    QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
      &pqHistogramExplorerDock::onDataUpdated, Qt::UniqueConnection);
  }
  this->refresh();
}

void pqHistogramExplorerDock::refresh()
{
  this->Updating = true;
  this->Snapshot = pqHistogramHierarchySnapshot();
  if (this->Hierarchy)
  {
    vtkSMProxy* proxy = this->Hierarchy->getProxy();
    this->Snapshot = pqHistogramHierarchySnapshot::fromProxy(proxy);
    this->Title->setText(tr("<b>%1</b>").arg(this->Hierarchy->getSMName().toHtmlEscaped()));
    const bool gradient = vtkSMPropertyHelper(proxy, "SecondAxis").GetAsInt() == 0;
    const QString scalars = vtkSMPropertyHelper(proxy, "Scalars").GetAsString(4);
    const QString second = vtkSMPropertyHelper(proxy, "SecondArray").GetAsString(4);
    this->CellsView->setAxisTitles(scalars.isEmpty() ? tr("Scalar value") : scalars,
      gradient ? tr("Gradient magnitude") : second);
    this->RegionCount->setValue(vtkSMPropertyHelper(proxy, "NumberOfRegions").GetAsInt());
  }
  else
  {
    this->Title->setText(tr("No Histogram Hierarchy filter"));
  }
  this->CellsView->setSnapshot(this->Snapshot);
  QSet<int> kept;
  for (int r : this->Selection)
  {
    if (this->Snapshot.region(r))
    {
      kept.insert(r);
    }
  }
  if (kept.isEmpty() && !this->Selection.isEmpty())
  {
    // The selected regions went (Undo of the split that made them): the
    // selection they replaced comes back, where its regions still exist.
    for (int r : this->SelectionBeforeMade)
    {
      if (this->Snapshot.region(r))
      {
        kept.insert(r);
      }
    }
  }
  this->Selection = kept;
  this->CellsView->setSelection(kept);
  this->rebuildRegionTable();
  this->updateStatus();
  this->Updating = false;
}

void pqHistogramExplorerDock::rebuildRegionTable()
{
  const bool wasUpdating = this->Updating;
  this->Updating = true;
  const pqHistogramHierarchySnapshot& snapshot = this->Snapshot;
  auto* table = this->RegionTable;
  table->clearContents();
  table->setRowCount(snapshot.RegionList.size());
  int row = 0;
  for (const auto& r : snapshot.RegionList)
  {
    auto* colorButton = new QToolButton(table);
    colorButton->setObjectName(QString("ColorButton%1").arg(r.Id));
    colorButton->setIcon(swatch(r.Color));
    colorButton->setToolTip(tr("Change the colour of region %1").arg(r.Id));
    const int id = r.Id;
    QObject::connect(
      colorButton, &QToolButton::clicked, this, [this, id]() { this->chooseColor(id); });
    table->setCellWidget(row, ColorColumn, colorButton);

    auto* idItem = new QTableWidgetItem(QString::number(r.Id));
    idItem->setData(Qt::UserRole, r.Id);
    if (r.Origin != 0)
    {
      // Regions made of voxels: say where they came from.
      idItem->setText(
        QString("%1 (%2)").arg(r.Id).arg(r.Origin == 1 ? tr("piece") : tr("refined")));
      idItem->setToolTip(
        r.Origin == 1
          ? tr("A 3D connected piece of region %1 (components): not part of the hierarchy, so "
               "it cannot be split or joined; it shares histogram cells with region %1, drawn "
               "in stripes")
              .arg(r.Parent)
          : tr("Part of region %1's own histogram (refine): not part of the hierarchy; its "
               "histogram cells are shared with region %1, drawn in stripes")
              .arg(r.Parent));
    }
    table->setItem(row, RegionColumn, idItem);
    auto* visible = new QTableWidgetItem();
    visible->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    visible->setCheckState(r.Visible ? Qt::Checked : Qt::Unchecked);
    table->setItem(row, VisibleColumn, visible);

    auto* slider = new QSlider(Qt::Horizontal, table);
    slider->setObjectName(QString("OpacitySlider%1").arg(r.Id));
    // Quadratic: the opacities that matter for translucent regions are
    // small (per voxel), so the slider gives them most of its travel.
    slider->setRange(0, 1000);
    slider->setValue(static_cast<int>(std::lround(std::sqrt(r.Opacity) * 1000)));
    slider->setToolTip(
      tr("Opacity of region %1: %2 per voxel").arg(r.Id).arg(r.Opacity, 0, 'g', 3));
    QObject::connect(slider, &QSlider::sliderReleased, this,
      [this, id, slider]()
      {
        const double t = slider->value() / 1000.0;
        this->setOpacity(id, t * t);
      });
    table->setCellWidget(row, OpacityColumn, slider);

    table->setItem(row, VoxelsColumn,
      new QTableWidgetItem(QString::number(static_cast<qlonglong>(r.VoxelCount))));
    const double share =
      snapshot.TotalVoxels > 0 ? 100.0 * r.VoxelCount / snapshot.TotalVoxels : 0.0;
    table->setItem(row, ShareColumn,
      new QTableWidgetItem(QString::number(share, 'f', share < 1 ? 2 : 1) + " %"));
    const auto value = [](double v)
    { return std::isfinite(v) ? QString::number(v, 'g', 5) : QString("-"); };
    table->setItem(row, VolumeColumn, new QTableWidgetItem(value(r.Volume)));
    table->setItem(row, MeanColumn, new QTableWidgetItem(value(r.Mean)));
    table->setItem(row, DeviationColumn, new QTableWidgetItem(value(r.StandardDeviation)));
    table->setItem(row, MedianColumn, new QTableWidgetItem(value(r.Median)));
    table->setItem(row, RangeColumn,
      new QTableWidgetItem(value(r.Minimum) + QString::fromUtf8(" \u2013 ") + value(r.Maximum)));
    auto* centroid = new QTableWidgetItem(
      r.VoxelCount > 0 ? QString("%1, %2, %3")
                           .arg(value(r.Centroid[0]), value(r.Centroid[1]), value(r.Centroid[2]))
                       : QString("-"));
    if (r.VoxelCount > 0)
    {
      centroid->setToolTip(tr("Bounding box: index i %1-%2, j %3-%4, k %5-%6; world x %7 to %8, "
                              "y %9 to %10, z %11 to %12")
                             .arg(r.IndexBox[0])
                             .arg(r.IndexBox[1])
                             .arg(r.IndexBox[2])
                             .arg(r.IndexBox[3])
                             .arg(r.IndexBox[4])
                             .arg(r.IndexBox[5])
                             .arg(value(r.Bounds[0]), value(r.Bounds[1]), value(r.Bounds[2]),
                               value(r.Bounds[3]), value(r.Bounds[4]), value(r.Bounds[5])));
    }
    table->setItem(row, CentroidColumn, centroid);
    if (this->Selection.contains(r.Id))
    {
      table->selectRow(row);
    }
    ++row;
  }
  this->Updating = wasUpdating;
}

void pqHistogramExplorerDock::updateStatus()
{
  const QStringList ops = this->operations();
  const int regions = this->Snapshot.RegionList.size();
  int deleted = 0;
  for (const auto& r : this->Snapshot.RegionList)
  {
    deleted += r.Visible ? 0 : 1;
  }
  QStringList selected;
  QList<int> sorted = this->Selection.values();
  std::sort(sorted.begin(), sorted.end());
  for (int r : sorted)
  {
    selected << QString::number(r);
  }
  this->Status->setText(tr("%1 regions, %2 deleted; %3; selected: %4")
                          .arg(regions)
                          .arg(deleted)
                          .arg(this->operationCount())
                          .arg(selected.isEmpty() ? tr("none") : selected.join(" ")));
  this->UndoButton->setEnabled(!ops.isEmpty());
  this->RedoButton->setEnabled(!this->RedoSteps.isEmpty());
  this->OnlySelectedAction->setEnabled(
    !this->Selection.isEmpty() &&
    std::any_of(this->Snapshot.RegionList.begin(), this->Snapshot.RegionList.end(),
      [this](const auto& r) { return r.Visible != this->Selection.contains(r.Id); }));
  this->InvertSelectionAction->setEnabled(!this->Snapshot.RegionList.empty());
  this->ResetButton->setEnabled(!ops.isEmpty());
  // A button is enabled only when it applies to some selected region, so
  // a click never ends in an error message.
  this->SplitButton->setEnabled(!this->applicable("split").isEmpty());
  this->JoinButton->setEnabled(!this->applicable("join").isEmpty());
  this->DeleteButton->setEnabled(!this->applicable("delete").isEmpty());
  this->RestoreButton->setEnabled(!this->applicable("restore").isEmpty());
  // Whether a region has several pieces or several peaks is only known by
  // trying: enabled with any selection (a refusal is taken back).
  this->ComponentsButton->setEnabled(!this->Selection.isEmpty());
  this->RefineButton->setEnabled(!this->Selection.isEmpty());
  const bool anyVisible = std::any_of(this->Snapshot.RegionList.begin(),
    this->Snapshot.RegionList.end(), [](const auto& r) { return r.Visible; });
  this->ExportAction->setEnabled(this->Hierarchy && anyVisible);
  this->SaveExplorationAction->setEnabled(this->Hierarchy != nullptr);
  this->LoadExplorationAction->setEnabled(this->Hierarchy != nullptr);
  this->HighlightButton->setEnabled(
    this->HighlightButton->isChecked() || !this->Selection.isEmpty());
}

QList<int> pqHistogramExplorerDock::applicable(const QString& verb) const
{
  QList<int> regions;
  for (int id : this->Selection)
  {
    const auto* r = this->Snapshot.region(id);
    if (!r)
    {
      continue;
    }
    const bool applies = verb == "split"    ? r->CanSplit
                         : verb == "join"   ? r->CanJoin
                         : verb == "delete" ? r->Visible
                                            : !r->Visible;
    if (applies)
    {
      regions.push_back(id);
    }
  }
  std::sort(regions.begin(), regions.end());
  return regions;
}

void pqHistogramExplorerDock::setFlatRendering(bool flat)
{
  if (this->Hierarchy)
  {
    pqRegionRendering::show(this->Hierarchy, pqActiveObjects::instance().activeView(),
      flat ? pqRegionRendering::Flat : pqRegionRendering::Shaded);
  }
}

void pqHistogramExplorerDock::setSelectedRegions(const QSet<int>& regions)
{
  this->Selection = regions;
  this->CellsView->setSelection(regions);
  const bool wasUpdating = this->Updating;
  this->Updating = true;
  this->RegionTable->clearSelection();
  for (int row = 0; row < this->RegionTable->rowCount(); ++row)
  {
    auto* item = this->RegionTable->item(row, RegionColumn);
    if (item && regions.contains(item->data(Qt::UserRole).toInt()))
    {
      this->RegionTable->selectionModel()->select(this->RegionTable->model()->index(row, 0),
        QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }
  }
  this->Updating = wasUpdating;
  if (this->HighlightButton->isChecked())
  {
    this->pushHighlight();
  }
  this->updateStatus();
}

void pqHistogramExplorerDock::onRegionTableSelectionChanged()
{
  if (this->Updating)
  {
    return;
  }
  QSet<int> regions;
  for (auto* item : this->RegionTable->selectedItems())
  {
    if (item->column() == RegionColumn)
    {
      regions.insert(item->data(Qt::UserRole).toInt());
    }
  }
  this->setSelectedRegions(regions);
}

void pqHistogramExplorerDock::onRegionTableItemChanged(int row, int column)
{
  if (this->Updating || column != VisibleColumn)
  {
    return;
  }
  const int id = this->RegionTable->item(row, RegionColumn)->data(Qt::UserRole).toInt();
  const bool visible = this->RegionTable->item(row, VisibleColumn)->checkState() == Qt::Checked;
  QStringList ops = this->operations();
  ops << QString("%1 %2").arg(visible ? "restore" : "delete").arg(id);
  this->commit(ops, visible ? tr("Restore Region") : tr("Delete Region"));
}

QStringList pqHistogramExplorerDock::operations() const
{
  QStringList ops;
  if (this->Hierarchy)
  {
    vtkSMPropertyHelper helper(this->Hierarchy->getProxy(), "Operations");
    for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
    {
      ops << helper.GetAsString(i);
    }
  }
  return ops;
}

namespace
{
/// The Operations property, one line an element.
void writeOperations(vtkSMProxy* proxy, const QStringList& operations)
{
  vtkSMPropertyHelper helper(proxy, "Operations");
  helper.SetNumberOfElements(static_cast<unsigned int>(operations.size()));
  for (int i = 0; i < operations.size(); ++i)
  {
    helper.Set(static_cast<unsigned int>(i), operations[i].toStdString().c_str());
  }
}
} // namespace

void pqHistogramExplorerDock::commit(
  const QStringList& operations, const QString& undoLabel, int numberOfRegions)
{
  if (!this->Hierarchy)
  {
    return;
  }
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  QSet<int> before;
  for (const auto& r : this->Snapshot.RegionList)
  {
    before.insert(r.Id);
  }
  const QSet<int> selected = this->Selection;
  {
    pqScopedUndoSet undo(undoLabel);
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    writeOperations(proxy, operations);
    if (numberOfRegions > 0)
    {
      vtkSMPropertyHelper(proxy, "NumberOfRegions").Set(numberOfRegions);
    }
    proxy->UpdateVTKObjects();
  }
  this->followSteps();
  // Exploration changes take effect at once; no Apply needed.
  this->Hierarchy->updatePipeline();
  this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
  pqApplicationCore::instance()->render();
  this->refresh();
  // What a split, components or refine made is selected, so the next click
  // (Delete, Only Selected, a colour) acts on it without finding it first.
  QSet<int> made;
  for (const auto& r : this->Snapshot.RegionList)
  {
    if (!before.contains(r.Id))
    {
      made.insert(r.Id);
    }
  }
  if (!made.isEmpty() && numberOfRegions <= 0) // a new k re-cuts: no action on the selection
  {
    this->SelectionBeforeMade = selected;
    this->setSelectedRegions(made);
  }
}

void pqHistogramExplorerDock::applyToSelection(const QString& verb, const QString& undoLabel)
{
  if (this->Selection.isEmpty())
  {
    this->Status->setText(
      tr("Select a region first: click a cell in the histogram or a row in the table."));
    return;
  }
  // Only the regions the operation applies to (a mixed selection of
  // deleted and visible regions restores only the deleted ones).
  const QList<int> regions = this->applicable(verb);
  if (regions.isEmpty())
  {
    return;
  }
  QStringList ops = this->operations();
  for (int r : regions)
  {
    ops << QString("%1 %2").arg(verb).arg(r);
  }
  this->RedoSteps.clear();
  this->commit(ops, undoLabel);
}

void pqHistogramExplorerDock::setOperationsQuietly(const QStringList& operations)
{
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  writeOperations(proxy, operations);
  proxy->UpdateVTKObjects();
  this->Hierarchy->updatePipeline();
}

void pqHistogramExplorerDock::applyVoxelOperation(
  const QString& verb, int count, const QString& undoLabel)
{
  if (!this->Hierarchy || this->Selection.isEmpty())
  {
    this->Status->setText(
      tr("Select a region first: click a cell in the histogram or a row in the table."));
    return;
  }
  QList<int> regions = this->Selection.values();
  std::sort(regions.begin(), regions.end());
  const QStringList before = this->operations();
  QStringList after = before;
  for (int r : regions)
  {
    after << QString("%1 %2 %3").arg(verb).arg(r).arg(count);
  }
  // Try first: whether a region has several pieces (or peaks) is only known
  // once the filter has looked at its voxels.
  this->setOperationsQuietly(after);
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  proxy->UpdatePropertyInformation();
  QStringList refused;
  vtkSMPropertyHelper errors(proxy, "OperationErrors");
  vtkSMPropertyHelper lines(proxy, "OperationErrorLines"); // from 1, over the whole list
  for (unsigned int i = 0; i < errors.GetNumberOfElements() && i < lines.GetNumberOfElements(); ++i)
  {
    if (lines.GetAsInt(i) > before.size())
    {
      refused << QString::fromStdString(errors.GetAsString(i));
    }
  }
  this->setOperationsQuietly(before);
  if (!refused.isEmpty())
  {
    this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
    this->refresh();
    this->Status->setText(tr("Not applied: %1").arg(refused.join("; ")));
    return;
  }
  this->RedoSteps.clear();
  this->commit(after, undoLabel);
}

void pqHistogramExplorerDock::componentsOfSelected()
{
  this->applyVoxelOperation("components", this->ComponentsCount->value(), tr("Split Into Pieces"));
}

void pqHistogramExplorerDock::refineSelected()
{
  this->applyVoxelOperation("refine", this->RefineCount->value(), tr("Refine Region"));
}

void pqHistogramExplorerDock::splitSelected()
{
  this->applyToSelection("split", tr("Split Region"));
}

void pqHistogramExplorerDock::joinSelected()
{
  this->applyToSelection("join", tr("Join Region"));
}

void pqHistogramExplorerDock::deleteSelected()
{
  this->applyToSelection("delete", tr("Delete Region"));
}

void pqHistogramExplorerDock::restoreSelected()
{
  this->applyToSelection("restore", tr("Restore Region"));
}

void pqHistogramExplorerDock::followSteps()
{
  this->Steps.follow(toLines(this->operations()));
}

void pqHistogramExplorerDock::undo()
{
  // The list may have changed elsewhere (Edit > Undo, the Python shell).
  this->followSteps();
  QStringList ops = this->operations();
  const int n =
    std::min(static_cast<int>(this->Steps.lastStepSize()), static_cast<int>(ops.size()));
  if (n == 0)
  {
    return;
  }
  // One step: every line of the last action.
  this->RedoSteps.push_back(ops.mid(ops.size() - n));
  ops = ops.mid(0, ops.size() - n);
  // (ParaView's Edit menu puts "Undo " / "Redo " before the label.)
  this->commit(ops, tr("Step Back in the Exploration"));
}

void pqHistogramExplorerDock::redo()
{
  if (this->RedoSteps.isEmpty())
  {
    return;
  }
  this->followSteps();
  QStringList ops = this->operations();
  ops << this->RedoSteps.takeLast();
  this->commit(ops, tr("Step Forward in the Exploration"));
}

void pqHistogramExplorerDock::showOnlySelected()
{
  QStringList lines;
  for (const auto& r : this->Snapshot.RegionList)
  {
    if (r.Visible && !this->Selection.contains(r.Id))
    {
      lines << QString("delete %1").arg(r.Id);
    }
    else if (!r.Visible && this->Selection.contains(r.Id))
    {
      lines << QString("restore %1").arg(r.Id);
    }
  }
  if (lines.isEmpty())
  {
    return;
  }
  this->RedoSteps.clear();
  this->commit(this->operations() + lines, tr("Show Only Selected Regions"));
}

void pqHistogramExplorerDock::invertSelection()
{
  QSet<int> inverted;
  for (const auto& r : this->Snapshot.RegionList)
  {
    if (!this->Selection.contains(r.Id))
    {
      inverted.insert(r.Id);
    }
  }
  this->setSelectedRegions(inverted);
}

void pqHistogramExplorerDock::reset()
{
  this->RedoSteps.clear();
  this->commit(QStringList(), tr("Reset Exploration"));
}

void pqHistogramExplorerDock::onNumberOfRegionsEdited()
{
  if (this->Updating || !this->Hierarchy)
  {
    return;
  }
  const int k = this->RegionCount->value();
  if (k == vtkSMPropertyHelper(this->Hierarchy->getProxy(), "NumberOfRegions").GetAsInt())
  {
    return;
  }
  // Operations name regions of the old k-cut, so a new k starts afresh.
  this->RedoSteps.clear();
  this->commit(QStringList(), tr("Change Number Of Regions"), k);
}

void pqHistogramExplorerDock::chooseColor(int region)
{
  const auto* r = this->Snapshot.region(region);
  const QColor color = QColorDialog::getColor(
    r ? r->Color : QColor(Qt::white), this, tr("Colour of region %1").arg(region));
  if (!color.isValid())
  {
    return;
  }
  QStringList ops = this->operations();
  ops << QString("color %1 %2 %3 %4")
           .arg(region)
           .arg(color.redF(), 0, 'g', 4)
           .arg(color.greenF(), 0, 'g', 4)
           .arg(color.blueF(), 0, 'g', 4);
  this->RedoSteps.clear();
  this->commit(ops, tr("Change Region Colour"));
}

void pqHistogramExplorerDock::setOpacity(int region, double opacity)
{
  QStringList ops = this->operations();
  ops << QString("opacity %1 %2").arg(region).arg(opacity, 0, 'g', 3);
  this->RedoSteps.clear();
  this->commit(ops, tr("Change Region Opacity"));
}

void pqHistogramExplorerDock::setHighlight(bool)
{
  this->pushHighlight();
}

void pqHistogramExplorerDock::pushHighlight()
{
  if (!this->Hierarchy)
  {
    return;
  }
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  std::vector<int> regions;
  if (this->HighlightButton->isChecked())
  {
    regions.assign(this->Selection.begin(), this->Selection.end());
    std::sort(regions.begin(), regions.end());
  }
  vtkSMPropertyHelper helper(proxy, "HighlightRegions");
  helper.SetNumberOfElements(static_cast<unsigned int>(regions.size()));
  for (unsigned int i = 0; i < regions.size(); ++i)
  {
    helper.Set(i, regions[i]);
  }
  proxy->UpdateVTKObjects();
  this->Hierarchy->updatePipeline();
  this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
  pqApplicationCore::instance()->render();
}

//------------------------------------------------------------------------------
namespace
{
/// One file from a ParaView file dialog (on the server's file system when
/// server is given), or "" when the user cancelled.
QString askForFile(QWidget* parent, pqServer* server, const QString& title, const QString& filter,
  const char* name, pqFileDialog::FileMode mode)
{
  pqFileDialog dialog(server, parent, title, QString(), filter);
  dialog.setObjectName(name);
  dialog.setFileMode(mode);
  return dialog.exec() == QDialog::Accepted && !dialog.getSelectedFiles().isEmpty()
           ? dialog.getSelectedFiles()[0]
           : QString();
}
} // namespace

QString pqHistogramExplorerDock::operationCount() const
{
  // "1 operation", "2 operations" (Qt's %n plurals need a translation file).
  const int n = this->operations().size();
  return n == 1 ? tr("1 operation") : tr("%1 operations").arg(n);
}

void pqHistogramExplorerDock::confirmFile(const QString& message)
{
  // In ParaView's status bar, where the user looks after a file action,
  // not in the dock's status line (a longer line wraps and moves the
  // buttons); kept as the dock's "fileMessage" property for the GUI test.
  this->setProperty("fileMessage", message);
  if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
  {
    window->statusBar()->showMessage(message, 15000);
  }
}

void pqHistogramExplorerDock::exportRegions()
{
  if (!this->Hierarchy)
  {
    return;
  }
  // On the server's file system, where the writer runs (as File > Save Data).
  const QString path = askForFile(this, this->Hierarchy->getServer(), tr("Export Regions"),
    tr("3D Slicer segmentation (*.seg.nrrd);;NRRD label map (*.nrrd);;MetaImage label map (*.mha)"),
    "ExportRegionsDialog", pqFileDialog::AnyFile);
  const QString error =
    path.isEmpty() ? QString() : pqExplorationFiles::exportRegions(this->Hierarchy, path);
  if (!error.isEmpty())
  {
    QMessageBox::warning(this, tr("Export Regions"), error);
  }
  else if (!path.isEmpty())
  {
    int visible = 0;
    for (const auto& r : this->Snapshot.RegionList)
    {
      visible += r.Visible ? 1 : 0;
    }
    this->confirmFile(tr("Exported %1 visible regions to %2").arg(visible).arg(path));
  }
}

void pqHistogramExplorerDock::saveExploration()
{
  if (!this->Hierarchy)
  {
    return;
  }
  const QString path = askForFile(this, nullptr, tr("Save Exploration"),
    tr("Graph Volume Explorer exploration (*.json)"), "SaveExplorationDialog",
    pqFileDialog::AnyFile);
  const QString error =
    path.isEmpty() ? QString() : pqExplorationFiles::saveExploration(this->Hierarchy, path);
  if (!error.isEmpty())
  {
    QMessageBox::warning(this, tr("Save Exploration"), error);
  }
  else if (!path.isEmpty())
  {
    this->confirmFile(tr("Saved the exploration (%1) to %2").arg(this->operationCount()).arg(path));
  }
}

void pqHistogramExplorerDock::loadExploration()
{
  this->readExploration(false);
}

void pqHistogramExplorerDock::applyExploration()
{
  this->readExploration(true);
}

void pqHistogramExplorerDock::readExploration(bool carry)
{
  if (!this->Hierarchy)
  {
    return;
  }
  const QString title = carry ? tr("Apply Exploration") : tr("Load Exploration");
  const QString path =
    askForFile(this, nullptr, title, tr("Graph Volume Explorer exploration (*.json)"),
      carry ? "ApplyExplorationDialog" : "LoadExplorationDialog", pqFileDialog::ExistingFile);
  if (path.isEmpty())
  {
    return;
  }
  QString error;
  QStringList notes;
  const bool done = carry
                      ? pqExplorationFiles::applyExploration(this->Hierarchy, path, &error, &notes)
                      : pqExplorationFiles::loadExploration(this->Hierarchy, path, &error, &notes);
  if (!done)
  {
    QMessageBox::warning(this, title, error);
    return;
  }
  this->RedoSteps.clear();
  this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
  this->followSteps();
  // Drawn now: the 3D view stayed as it was until it was dragged.
  pqApplicationCore::instance()->render();
  this->refresh();
  this->confirmFile(carry ? tr("Applied the exploration from %1 to this volume").arg(path)
                          : tr("Loaded the exploration (%1) from %2")
                              .arg(this->operationCount())
                              .arg(path));
  if (!notes.isEmpty())
  {
    // Said in the status line, not a popup: a replay on another volume is
    // expected to leave some lines behind, a carry-over some regions.
    this->Status->setToolTip(notes.join("\n"));
    this->Status->setText(
      this->Status->text() + (carry ? tr("; applied, %n note(s) (see tooltip)", "", notes.size())
                                    : tr("; loaded, %n note(s) (see tooltip)", "", notes.size())));
  }
}
