// SPDX-License-Identifier: BSD-3-Clause
#include "pqHistogramExplorerDock.h"

#include "pqHierarchyTracker.h"
#include "pqHistogramCellsView.h"
#include "pqHistogramHierarchySnapshot.h"
#include "pqRegionPicking.h"
#include "pqRegionRendering.h"
#include "pqRegionTable.h"
#include "pqStatusLine.h"
#include "ui_pqHistogramExplorerDock.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMTrace.h"

#include <QColorDialog>
#include <QDateTime>
#include <QMenu>

namespace
{
QSet<int> toSet(const std::set<int>& ids)
{
  return QSet<int>(ids.begin(), ids.end());
}
} // namespace

pqHistogramExplorerDock::pqHistogramExplorerDock(const QString& title, QWidget* parent)
  : Superclass(title, parent)
  , Ui(new Ui::pqHistogramExplorerDock)
{
  this->build();
}

pqHistogramExplorerDock::pqHistogramExplorerDock(QWidget* parent, Qt::WindowFlags flags)
  : Superclass(parent, flags)
  , Ui(new Ui::pqHistogramExplorerDock)
{
  this->build();
}

pqHistogramExplorerDock::~pqHistogramExplorerDock() = default;

void pqHistogramExplorerDock::build()
{
  this->setWindowTitle(tr("Histogram Explorer"));
  this->setObjectName("HistogramExplorerDock");
  // The widgets and their names come from pqHistogramExplorerDock.ui.
  auto* body = new QWidget(this);
  Ui::pqHistogramExplorerDock& ui = *this->Ui;
  ui.setupUi(body);
  pqRegionTable::setUp(ui.RegionTable);
  ui.Splitter->setStretchFactor(0, 3);
  ui.Splitter->setStretchFactor(1, 2);
  // The largest N or K is the core's (the bands of the transfer function);
  // k's range is the filter's XML domain (setHierarchy).
  ui.ComponentsButtonCount->setRange(1, gve::MaxOperationCount);
  ui.RefineButtonCount->setRange(2, gve::MaxOperationCount);
  // Menus in the k row: a row of buttons would shrink the histogram.
  auto* selectMenu = new QMenu(ui.SelectionButton);
  selectMenu->setObjectName("SelectionMenu");
  selectMenu->addActions({ ui.OnlySelectedAction, ui.InvertSelectionAction });
  ui.SelectionButton->setMenu(selectMenu);
  auto* filesMenu = new QMenu(ui.ExplorationFilesButton);
  filesMenu->setObjectName("ExplorationFilesMenu");
  filesMenu->addActions({ ui.ExportAction, ui.SaveExplorationAction, ui.LoadExplorationAction,
    ui.ApplyExplorationAction });
  ui.ExplorationFilesButton->setMenu(filesMenu);
  this->setWidget(body);
  this->Picking = new pqRegionPicking(this);
  this->Tracker =
    new pqHierarchyTracker([this]() { return this->Ui->FlatRegionsCheckBox->isChecked(); }, this);
  this->connectWidgets();
  this->Tracker->adoptExisting();
  this->updateStatus();
}

void pqHistogramExplorerDock::connectWidgets()
{
  Ui::pqHistogramExplorerDock& ui = *this->Ui;
  using Dock = pqHistogramExplorerDock;
  const std::pair<QPushButton*, void (Dock::*)()> buttons[] = {
    { ui.SplitButton, &Dock::splitSelected }, { ui.JoinButton, &Dock::joinSelected },
    { ui.DeleteButton, &Dock::deleteSelected }, { ui.RestoreButton, &Dock::restoreSelected },
    { ui.UndoButton, &Dock::undo }, { ui.RedoButton, &Dock::redo },
    { ui.ResetButton, &Dock::reset }, { ui.ComponentsButton, &Dock::componentsOfSelected },
    { ui.RefineButton, &Dock::refineSelected }
  };
  for (const auto& b : buttons)
  {
    QObject::connect(b.first, &QPushButton::clicked, this, b.second);
  }
  const std::pair<QAction*, void (Dock::*)()> actions[] = { { ui.OnlySelectedAction,
                                                              &Dock::showOnlySelected },
    { ui.InvertSelectionAction, &Dock::invertSelection }, { ui.ExportAction, &Dock::exportRegions },
    { ui.SaveExplorationAction, &Dock::saveExploration },
    { ui.LoadExplorationAction, &Dock::loadExploration },
    { ui.ApplyExplorationAction, &Dock::applyExploration } };
  for (const auto& a : actions)
  {
    QObject::connect(a.first, &QAction::triggered, this, a.second);
  }
  QObject::connect(ui.HighlightButton, &QPushButton::toggled, this, &Dock::setHighlight);
  QObject::connect(ui.FlatRegionsCheckBox, &QCheckBox::toggled, this, &Dock::setFlatRendering);
  QObject::connect(ui.RegionCountSpinBox, QOverload<int>::of(&QSpinBox::valueChanged), this,
    &Dock::onNumberOfRegionsEdited);
  QObject::connect(ui.HistogramCellsView, &pqHistogramCellsView::selectionChanged, this,
    &Dock::setSelectedRegions);
  QObject::connect(ui.RegionTable, &QTableWidget::itemSelectionChanged, this,
    &Dock::onRegionTableSelectionChanged);
  QObject::connect(
    ui.RegionTable, &QTableWidget::cellChanged, this, &Dock::onRegionTableItemChanged);
  QObject::connect(this->Tracker, &pqHierarchyTracker::currentChanged, this, &Dock::setHierarchy);
  QObject::connect(this->Tracker, &pqHierarchyTracker::updated, this, &Dock::refresh);
  QObject::connect(this->Picking, &pqRegionPicking::picked, this, &Dock::onPicked);
}

QSet<int> pqHistogramExplorerDock::selectedRegions() const
{
  return toSet(this->Controller.selection());
}

pqPipelineSource* pqHistogramExplorerDock::hierarchy() const
{
  return this->Hierarchy;
}

void pqHistogramExplorerDock::setHierarchy(pqPipelineSource* source)
{
  if (source == this->Hierarchy)
  {
    return;
  }
  this->Hierarchy = source;
  this->Picking->setHierarchy(source);
  // Operations it already has (a state file, a script) are a step each.
  this->Controller.restart({}, this->operations());
  if (source)
  {
    // k's range: the filter's own (its XML domain), not a copy.
    const auto range = pqHistogramHierarchySnapshot::regionCountRange(source->getProxy());
    const bool wasUpdating = this->Updating;
    this->Updating = true;
    this->Ui->RegionCountSpinBox->setRange(range.first, range.second);
    this->Updating = wasUpdating;
  }
  this->refresh();
}

void pqHistogramExplorerDock::refresh()
{
  Ui::pqHistogramExplorerDock& ui = *this->Ui;
  this->Updating = true;
  this->Snapshot = pqHistogramHierarchySnapshot();
  if (this->Hierarchy)
  {
    vtkSMProxy* proxy = this->Hierarchy->getProxy();
    this->Snapshot = pqHistogramHierarchySnapshot::fromProxy(proxy);
    ui.TitleLabel->setText(tr("<b>%1</b>").arg(this->Hierarchy->getSMName().toHtmlEscaped()));
    const bool gradient = vtkSMPropertyHelper(proxy, "SecondAxis").GetAsInt() == 0;
    const QString scalars = vtkSMPropertyHelper(proxy, "Scalars").GetAsString(4);
    const QString second = vtkSMPropertyHelper(proxy, "SecondArray").GetAsString(4);
    ui.HistogramCellsView->setAxisTitles(scalars.isEmpty() ? tr("Scalar value") : scalars,
      gradient ? tr("Gradient magnitude") : second);
    ui.RegionCountSpinBox->setValue(vtkSMPropertyHelper(proxy, "NumberOfRegions").GetAsInt());
  }
  else
  {
    ui.TitleLabel->setText(tr("No Histogram Hierarchy filter"));
  }
  ui.HistogramCellsView->setSnapshot(this->Snapshot);
  this->Controller.show(this->Snapshot.RegionList, this->operations());
  ui.HistogramCellsView->setSelection(this->selectedRegions());
  this->rebuildRegionTable();
  this->updateStatus();
  this->Updating = false;
}

void pqHistogramExplorerDock::rebuildRegionTable()
{
  const bool wasUpdating = this->Updating;
  this->Updating = true;
  pqRegionTable::fill(
    this->Ui->RegionTable, this->Snapshot, this->Controller.selection(), this,
    [this](int id) { this->chooseColor(id); },
    [this](int id, double opacity) { this->setOpacity(id, opacity); });
  this->Updating = wasUpdating;
}

void pqHistogramExplorerDock::updateStatus()
{
  Ui::pqHistogramExplorerDock& ui = *this->Ui;
  const gve::ExplorationController& c = this->Controller;
  // Without a filter, how to get one: its menu entry stays greyed until a
  // volume is applied, and ParaView says nothing about why.
  ui.StatusLabel->setText(
    !this->Hierarchy
      ? tr("Open a volume and Apply it, then Filters > Graph Volume Explorer > Histogram Hierarchy")
      : tr("%1 regions, %2 deleted; %3; selected: %4")
          .arg(c.regions().size())
          .arg(c.deletedCount())
          .arg(this->operationCount())
          .arg(c.selection().empty() ? tr("none") : QString::fromStdString(c.selectionText())));
  const gve::ExplorationController::Enabled on = c.enabled();
  ui.UndoButton->setEnabled(on.undo);
  ui.RedoButton->setEnabled(on.redo);
  ui.ResetButton->setEnabled(on.reset);
  ui.OnlySelectedAction->setEnabled(on.onlySelected);
  ui.InvertSelectionAction->setEnabled(on.invertSelection);
  ui.SplitButton->setEnabled(on.split);
  ui.JoinButton->setEnabled(on.join);
  ui.DeleteButton->setEnabled(on.remove);
  ui.RestoreButton->setEnabled(on.restore);
  ui.ComponentsButton->setEnabled(on.components);
  ui.RefineButton->setEnabled(on.refine);
  ui.ExportAction->setEnabled(this->Hierarchy && on.exportRegions);
  ui.SaveExplorationAction->setEnabled(this->Hierarchy != nullptr);
  ui.LoadExplorationAction->setEnabled(this->Hierarchy != nullptr);
  ui.HighlightButton->setEnabled(ui.HighlightButton->isChecked() || !c.selection().empty());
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
  Ui::pqHistogramExplorerDock& ui = *this->Ui;
  this->Controller.select(std::set<int>(regions.begin(), regions.end()));
  ui.HistogramCellsView->setSelection(regions);
  const bool wasUpdating = this->Updating;
  this->Updating = true;
  pqRegionTable::select(ui.RegionTable, regions);
  this->Updating = wasUpdating;
  if (ui.HighlightButton->isChecked())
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
  this->setSelectedRegions(pqRegionTable::selectedRegions(this->Ui->RegionTable));
}

void pqHistogramExplorerDock::onRegionTableItemChanged(int row, int column)
{
  if (this->Updating || column != pqRegionTable::VisibleColumn)
  {
    return;
  }
  QTableWidget* table = this->Ui->RegionTable;
  const int id = table->item(row, pqRegionTable::RegionColumn)->data(Qt::UserRole).toInt();
  const bool visible = table->item(row, pqRegionTable::VisibleColumn)->checkState() == Qt::Checked;
  this->commitIfAny(
    this->Controller.setVisible(id, visible), visible ? tr("Restore Region") : tr("Delete Region"));
}

pqHistogramExplorerDock::Lines pqHistogramExplorerDock::operations() const
{
  Lines ops;
  if (this->Hierarchy)
  {
    vtkSMPropertyHelper helper(this->Hierarchy->getProxy(), "Operations");
    for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
    {
      ops.emplace_back(helper.GetAsString(i));
    }
  }
  return ops;
}

namespace
{
/// The Operations property, one line an element.
void writeOperations(vtkSMProxy* proxy, const std::vector<std::string>& operations)
{
  vtkSMPropertyHelper helper(proxy, "Operations");
  helper.SetNumberOfElements(static_cast<unsigned int>(operations.size()));
  for (std::size_t i = 0; i < operations.size(); ++i)
  {
    helper.Set(static_cast<unsigned int>(i), operations[i].c_str());
  }
}
} // namespace

void pqHistogramExplorerDock::commit(
  const Lines& operations, const QString& undoLabel, int numberOfRegions)
{
  if (!this->Hierarchy)
  {
    return;
  }
  const qint64 started = QDateTime::currentMSecsSinceEpoch();
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  this->Controller.committing();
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
  // Exploration changes take effect at once; no Apply needed.
  this->Hierarchy->updatePipeline();
  this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
  pqRegionRendering::renderAfterChange(this->Hierarchy, started);
  // What a split, components or refine made is selected, so the next click
  // (Delete, Only Selected, a colour) acts on it without finding it first.
  this->Snapshot = pqHistogramHierarchySnapshot::fromProxy(proxy);
  this->Controller.committed(this->Snapshot.RegionList, this->operations(), numberOfRegions > 0);
  this->refresh();
}

void pqHistogramExplorerDock::commitIfAny(
  const std::optional<Lines>& lines, const QString& undoLabel)
{
  if (lines)
  {
    this->commit(*lines, undoLabel);
  }
}

bool pqHistogramExplorerDock::hasSelection()
{
  if (this->Hierarchy && !this->Controller.selection().empty())
  {
    return true;
  }
  this->Ui->StatusLabel->setText(
    tr("Select a region first: click a cell in the histogram or a row in the table."));
  return false;
}

void pqHistogramExplorerDock::setOperationsQuietly(const Lines& operations)
{
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  writeOperations(proxy, operations);
  proxy->UpdateVTKObjects();
  this->Hierarchy->updatePipeline();
}

void pqHistogramExplorerDock::applyVoxelOperation(
  gve::Operation::Kind kind, int count, const QString& undoLabel)
{
  if (!this->hasSelection())
  {
    return;
  }
  const Lines before = this->operations();
  const auto after = this->Controller.actOnVoxels(kind, count);
  if (!after)
  {
    return;
  }
  // Try first: whether a region has several pieces (or peaks) is only known
  // once the filter has looked at its voxels.
  this->setOperationsQuietly(*after);
  vtkSMProxy* proxy = this->Hierarchy->getProxy();
  proxy->UpdatePropertyInformation();
  QStringList refused;
  vtkSMPropertyHelper errors(proxy, "OperationErrors");
  vtkSMPropertyHelper lines(proxy, "OperationErrorLines"); // from 1, over the whole list
  for (unsigned int i = 0; i < errors.GetNumberOfElements() && i < lines.GetNumberOfElements(); ++i)
  {
    if (lines.GetAsInt(i) > static_cast<int>(before.size()))
    {
      refused << QString::fromStdString(errors.GetAsString(i));
    }
  }
  this->setOperationsQuietly(before);
  if (!refused.isEmpty())
  {
    this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
    this->refresh();
    this->Ui->StatusLabel->setText(tr("Not applied: %1").arg(refused.join("; ")));
    return;
  }
  this->Controller.clearRedo();
  this->commit(*after, undoLabel);
}

void pqHistogramExplorerDock::componentsOfSelected()
{
  this->applyVoxelOperation(gve::Operation::Kind::Components,
    this->Ui->ComponentsButtonCount->value(), tr("Split Into Pieces"));
}

void pqHistogramExplorerDock::refineSelected()
{
  this->applyVoxelOperation(
    gve::Operation::Kind::Refine, this->Ui->RefineButtonCount->value(), tr("Refine Region"));
}

void pqHistogramExplorerDock::splitSelected()
{
  if (this->hasSelection())
  {
    this->commitIfAny(this->Controller.act(gve::Operation::Kind::Split), tr("Split Region"));
  }
}

void pqHistogramExplorerDock::joinSelected()
{
  if (this->hasSelection())
  {
    this->commitIfAny(this->Controller.act(gve::Operation::Kind::Join), tr("Join Region"));
  }
}

void pqHistogramExplorerDock::deleteSelected()
{
  if (this->hasSelection())
  {
    this->commitIfAny(this->Controller.act(gve::Operation::Kind::Delete), tr("Delete Region"));
  }
}

void pqHistogramExplorerDock::restoreSelected()
{
  if (this->hasSelection())
  {
    this->commitIfAny(this->Controller.act(gve::Operation::Kind::Restore), tr("Restore Region"));
  }
}

void pqHistogramExplorerDock::undo()
{
  // The list may have changed elsewhere (Edit > Undo, the Python shell).
  this->Controller.show(this->Snapshot.RegionList, this->operations());
  // One step: every line of the last action. (ParaView's Edit menu puts
  // "Undo " / "Redo " before the label.)
  this->commitIfAny(this->Controller.undo(), tr("Step Back in the Exploration"));
}

void pqHistogramExplorerDock::redo()
{
  this->Controller.show(this->Snapshot.RegionList, this->operations());
  this->commitIfAny(this->Controller.redo(), tr("Step Forward in the Exploration"));
}

void pqHistogramExplorerDock::showOnlySelected()
{
  this->commitIfAny(this->Controller.onlySelected(), tr("Show Only Selected Regions"));
}

void pqHistogramExplorerDock::invertSelection()
{
  this->Controller.invertSelection();
  this->setSelectedRegions(this->selectedRegions());
}

void pqHistogramExplorerDock::reset()
{
  this->commitIfAny(this->Controller.reset(), tr("Reset Exploration"));
}

void pqHistogramExplorerDock::onPicked(int region, double share, bool addToSelection)
{
  QSet<int> regions = addToSelection ? this->selectedRegions() : QSet<int>();
  if (region >= 0)
  {
    regions.insert(region);
  }
  this->setSelectedRegions(regions);
  this->Ui->StatusLabel->setText(
    this->Ui->StatusLabel->text() +
    (region >= 0 ? tr("; picked %1 (%2 % of the pixel)").arg(region).arg(100 * share, 0, 'f', 0)
                 : tr("; nothing visible there")));
}

void pqHistogramExplorerDock::onNumberOfRegionsEdited()
{
  if (this->Updating || !this->Hierarchy)
  {
    return;
  }
  const int k = this->Ui->RegionCountSpinBox->value();
  if (k == vtkSMPropertyHelper(this->Hierarchy->getProxy(), "NumberOfRegions").GetAsInt())
  {
    return;
  }
  // Operations name regions of the old k-cut, so a new k starts afresh.
  this->Controller.clearRedo();
  this->commit(Lines(), tr("Change Number Of Regions"), k);
}

void pqHistogramExplorerDock::chooseColor(int region)
{
  const auto* r = this->Snapshot.region(region);
  const QColor color =
    QColorDialog::getColor(r ? pqHistogramHierarchySnapshot::color(*r) : QColor(Qt::white), this,
      tr("Colour of region %1").arg(region));
  if (color.isValid())
  {
    this->commitIfAny(
      this->Controller.setColor(region, { { color.redF(), color.greenF(), color.blueF() } }),
      tr("Change Region Colour"));
  }
}

void pqHistogramExplorerDock::setOpacity(int region, double opacity)
{
  this->commitIfAny(this->Controller.setOpacity(region, opacity), tr("Change Region Opacity"));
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
  if (this->Ui->HighlightButton->isChecked())
  {
    const auto& selected = this->Controller.selection();
    regions.assign(selected.begin(), selected.end()); // (ascending)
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
  pqRegionRendering::renderAfterChange(this->Hierarchy, QDateTime::currentMSecsSinceEpoch());
}
