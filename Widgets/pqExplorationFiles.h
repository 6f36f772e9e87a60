// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QString>
#include <QStringList>

class pqPipelineSource;

/// The dock's file actions on a Histogram Hierarchy filter. The exploration
/// file (docs/exploration-file.md) is vtkSMExplorationFileHelper's, the
/// implementation the Python module's save_exploration / load_exploration /
/// apply_exploration run too.
namespace pqExplorationFiles
{

/// Writes the visible regions with the Region Label Map writer (on the
/// server, like File > Save Data). Returns "" or the reason it failed.
/// placement (if given) receives how the writer placed the label map when
/// that differs from what ParaView shows (the writer's Placement), else "".
QString exportRegions(
  pqPipelineSource* hierarchy, const QString& path, QString* placement = nullptr);

/// Writes the exploration as JSON on this machine. Returns "" or an error.
QString saveExploration(pqPipelineSource* hierarchy, const QString& path);

/// Reads an exploration file and sets the filter's properties and
/// operations (one undo step). Returns false with *error set, changing
/// nothing, when the file is not an exploration or holds a value the filter
/// refuses; else true, with *notes saying what no longer applies (another
/// volume, refused lines).
bool loadExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes);

/// Carries an exploration file to this volume (docs/carry-over.md): the
/// file's analysis properties (not its arrays), its region map as
/// CarriedRegions, no operations (one undo step). Returns false with
/// *error set, changing nothing, for a file that is not an exploration or
/// has no region map; else true, with *notes naming the saved regions this
/// volume does not have.
bool applyExploration(
  pqPipelineSource* hierarchy, const QString& path, QString* error, QStringList* notes);

} // namespace pqExplorationFiles
