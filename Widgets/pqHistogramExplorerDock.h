// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "OperationSteps.h"
#include "pqHistogramHierarchySnapshot.h"

#include <QDockWidget>
#include <QList>
#include <QPointer>
#include <QSet>
#include <QStringList>

class pqHistogramCellsView;
class pqPipelineSource;
class QAction;
class QCheckBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

/// The "Histogram Explorer" dock: the active Histogram Hierarchy's cells,
/// its regions, and the exploration actions. Every action edits the
/// filter's proxy properties (Operations, NumberOfRegions,
/// HighlightRegions) inside an undo set, so Edit > Undo undoes it, a trace
/// records it, and it works the same against a remote pvserver.
class pqHistogramExplorerDock : public QDockWidget
{
  Q_OBJECT
  typedef QDockWidget Superclass;

public:
  pqHistogramExplorerDock(const QString& title, QWidget* parent = nullptr);
  pqHistogramExplorerDock(QWidget* parent = nullptr, Qt::WindowFlags flags = Qt::WindowFlags());
  ~pqHistogramExplorerDock() override;

  /// The filter the dock shows and drives (null when none).
  pqPipelineSource* hierarchy() const;
  QSet<int> selectedRegions() const { return this->Selection; }

public Q_SLOTS:
  void setHierarchy(pqPipelineSource* source);
  void refresh();
  void setSelectedRegions(const QSet<int>& regions);

  void splitSelected();
  void joinSelected();
  void deleteSelected();
  void restoreSelected();
  /// Only the selected regions visible: the others deleted, the selected
  /// deleted ones restored (one step).
  void showOnlySelected();
  /// Every other current region selected instead.
  void invertSelection();
  /// Beyond the histogram: the selected region's N largest 3D connected
  /// pieces become regions (components R N), or its own histogram is cut
  /// into K regions (refine R K). A line the filter refuses is taken back
  /// and its reason shown, leaving no undo entry.
  void componentsOfSelected();
  void refineSelected();
  void undo();
  void redo();
  void reset();
  void setHighlight(bool on);
  /// File > Save Data for the regions: a label map (.seg.nrrd for 3D
  /// Slicer, .nrrd, .mha), asked for with a file dialog on the server.
  void exportRegions();
  /// The exploration as a file on this machine, and back.
  void saveExploration();
  void loadExploration();
  void applyExploration();
  /// Load Exploration (replay) or, with carry, Apply Exploration to This Volume.
  void readExploration(bool carry);

private Q_SLOTS:
  void onActiveSourceChanged(pqPipelineSource* source);
  void onSourceAdded(pqPipelineSource* source);
  void onDataUpdated(pqPipelineSource* source);
  void onRegionTableSelectionChanged();
  void onRegionTableItemChanged(int row, int column);
  void onNumberOfRegionsEdited();

private:
  void build();
  QStringList operations() const;
  /// Sets Operations (and optionally k) as one undoable, traced change,
  /// then updates the filter and the views.
  void commit(const QStringList& operations, const QString& undoLabel, int numberOfRegions = -1);
  /// Brings Steps in line with the Operations property (changed here or elsewhere).
  void followSteps();
  void applyToSelection(const QString& verb, const QString& undoLabel);
  /// "1 operation" / "N operations": the current list's length in words.
  QString operationCount() const;
  /// Says that a file action succeeded (ParaView's status bar).
  void confirmFile(const QString& message);
  void applyVoxelOperation(const QString& verb, int count, const QString& undoLabel);
  /// Sets Operations and updates, outside any undo set.
  void setOperationsQuietly(const QStringList& operations);
  void pushHighlight();
  void rebuildRegionTable();
  void updateStatus();
  void chooseColor(int region);
  void setOpacity(int region, double opacity);
  /// The selected regions the verb (split, join, delete, restore) applies to.
  QList<int> applicable(const QString& verb) const;
  void setFlatRendering(bool flat);

  QPointer<pqPipelineSource> Hierarchy;
  /// What the filter reported at the last refresh: one read of its
  /// information properties (a server round trip) serves every widget.
  pqHistogramHierarchySnapshot Snapshot;
  QList<QPointer<pqPipelineSource>> AwaitingFirstUpdate;
  QSet<int> Selection;
  /// The selection before an action selected what it made: given back when
  /// those regions go again (Undo, a join).
  QSet<int> SelectionBeforeMade;
  /// Steps the dock's Undo took back, newest last (each the lines of one action).
  QList<QStringList> RedoSteps;
  /// How the Operations list divides into the user's actions.
  gve::OperationSteps Steps;
  bool Updating = false;

  pqHistogramCellsView* CellsView = nullptr;
  QTableWidget* RegionTable = nullptr;
  QLabel* Title = nullptr;
  QLabel* Status = nullptr;
  QSpinBox* RegionCount = nullptr;
  QPushButton* HighlightButton = nullptr;
  QPushButton* UndoButton = nullptr;
  QPushButton* RedoButton = nullptr;
  QPushButton* ResetButton = nullptr;
  QPushButton* SplitButton = nullptr;
  QPushButton* JoinButton = nullptr;
  QPushButton* DeleteButton = nullptr;
  QPushButton* RestoreButton = nullptr;
  QPushButton* ComponentsButton = nullptr;
  QSpinBox* ComponentsCount = nullptr;
  QPushButton* RefineButton = nullptr;
  QSpinBox* RefineCount = nullptr;
  QAction* ExportAction = nullptr;
  QAction* SaveExplorationAction = nullptr;
  QAction* LoadExplorationAction = nullptr;
  QAction* OnlySelectedAction = nullptr;
  QAction* InvertSelectionAction = nullptr;
  QAction* ApplyExplorationAction = nullptr;
  QCheckBox* FlatButton = nullptr;
};
