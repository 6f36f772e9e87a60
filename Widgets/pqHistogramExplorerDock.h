// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ExplorationController.h"
#include "pqHistogramHierarchySnapshot.h"

#include <QDockWidget>
#include <QList>
#include <QPointer>
#include <QSet>
#include <QStringList>

#include <optional>
#include <string>
#include <vector>

#include <memory>

class pqPipelineSource;
class pqHierarchyTracker;
class pqRegionPicking;
namespace Ui
{
class pqHistogramExplorerDock;
}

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
  QSet<int> selectedRegions() const;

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
  void onRegionTableSelectionChanged();
  void onRegionTableItemChanged(int row, int column);
  void onNumberOfRegionsEdited();
  /// A Ctrl+click in the render view picked this region (-1: none there).
  void onPicked(int region, double share, bool addToSelection);

private:
  using Lines = gve::ExplorationController::Lines;
  void build();
  void connectWidgets();
  /// The Operations property, one line an element.
  Lines operations() const;
  /// Sets Operations (and optionally k) as one undoable, traced change,
  /// then updates the filter and the views.
  void commit(const Lines& operations, const QString& undoLabel, int numberOfRegions = -1);
  /// commit when the controller's action did something.
  void commitIfAny(const std::optional<Lines>& lines, const QString& undoLabel);
  /// Whether a region is selected (else the status line says how to select one).
  bool hasSelection();
  /// "1 operation" / "N operations": the current list's length in words.
  QString operationCount() const;
  /// Says that a file action succeeded (ParaView's status bar).
  void confirmFile(const QString& message);
  void applyVoxelOperation(gve::Operation::Kind kind, int count, const QString& undoLabel);
  /// Sets Operations and updates, outside any undo set.
  void setOperationsQuietly(const Lines& operations);
  void pushHighlight();
  void rebuildRegionTable();
  void updateStatus();
  void chooseColor(int region);
  void setOpacity(int region, double opacity);
  void setFlatRendering(bool flat);

  QPointer<pqPipelineSource> Hierarchy;
  pqHistogramHierarchySnapshot Snapshot;
  /// The selection, the lines each click appends, undo and redo (VTK- and
  /// Qt-free: the core tests drive it).
  gve::ExplorationController Controller;
  bool Updating = false;
  std::unique_ptr<Ui::pqHistogramExplorerDock> Ui;
  pqRegionPicking* Picking = nullptr;
  pqHierarchyTracker* Tracker = nullptr;
};
