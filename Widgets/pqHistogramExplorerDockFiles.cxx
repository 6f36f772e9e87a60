// SPDX-License-Identifier: BSD-3-Clause
// The Histogram Explorer dock's file actions: export the regions, save,
// load and apply an exploration (the formats live in pqExplorationFiles).
#include "pqHistogramExplorerDock.h"

#include "pqExplorationFiles.h"
#include "pqRegionRendering.h"
#include "pqStatusLine.h"
#include "ui_pqHistogramExplorerDock.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqFileDialog.h"
#include "pqPipelineSource.h"
#include "pqServer.h"

#include <QDateTime>
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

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
  return QString::fromStdString(this->Controller.operationCount());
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
  QString placement;
  const QString error = path.isEmpty()
                          ? QString()
                          : pqExplorationFiles::exportRegions(this->Hierarchy, path, &placement);
  if (!error.isEmpty())
  {
    QMessageBox::warning(this, tr("Export Regions"), error);
  }
  else if (!path.isEmpty())
  {
    const int visible =
      static_cast<int>(this->Controller.regions().size()) - this->Controller.deletedCount();
    // Where the label map lies when that is not where ParaView shows the
    // volume (the source file's orientation), or why it could not be.
    this->confirmFile(tr("Exported %1 visible regions to %2").arg(visible).arg(path) +
                      (placement.isEmpty() ? QString() : QStringLiteral(", ") + placement));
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
  this->Controller.clearRedo(); // (what redo held belongs to the list before)
  this->Hierarchy->setModifiedState(pqProxy::UNMODIFIED);
  // Drawn now: the 3D view stayed as it was until it was dragged.
  pqRegionRendering::renderAfterChange(this->Hierarchy, QDateTime::currentMSecsSinceEpoch());
  this->refresh();
  this->confirmFile(
    carry ? tr("Applied the exploration from %1 to this volume").arg(path)
          : tr("Loaded the exploration (%1) from %2").arg(this->operationCount()).arg(path));
  if (!notes.isEmpty())
  {
    // Said in the status line, not a popup: a replay on another volume is
    // expected to leave some lines behind, a carry-over some regions.
    this->Ui->StatusLabel->setToolTip(notes.join("\n"));
    this->Ui->StatusLabel->setText(
      this->Ui->StatusLabel->text() +
      (carry ? tr("; applied, %n note(s) (see tooltip)", "", notes.size())
             : tr("; loaded, %n note(s) (see tooltip)", "", notes.size())));
  }
}
