// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QList>
#include <QObject>
#include <QPointer>

#include <functional>

class pqPipelineSource;

/// Which Histogram Hierarchy filter the dock shows, following the session:
/// the filter made active (the last one stays while other objects are
/// active); another one, or none, when it is deleted (Edit > Reset Session,
/// Delete); the first one of a loaded state file (.pvsm) when none is
/// shown. Each new filter's first update sets up the region rendering
/// (pqRegionRendering::firstUpdate, in the mode flat() says).
class pqHierarchyTracker : public QObject
{
  Q_OBJECT

public:
  pqHierarchyTracker(std::function<bool()> flat, QObject* parent = nullptr);
  pqPipelineSource* current() const;
  /// Follows a filter that already exists (the dock opened after it was
  /// made, a state file loaded): the active one, else the first; none when
  /// there is none.
  void adoptExisting();
  /// The filters of the session, in the order the pipeline lists them.
  static QList<pqPipelineSource*> hierarchies();

Q_SIGNALS:
  /// The filter to show (nullptr: none is left).
  void currentChanged(pqPipelineSource* hierarchy);
  /// The current filter's outputs were updated.
  void updated();

private Q_SLOTS:
  void onActiveSourceChanged(pqPipelineSource* source);
  void onSourceAdded(pqPipelineSource* source);
  void onSourceRemoved(pqPipelineSource* source);
  void onDataUpdated(pqPipelineSource* source);

private:
  void setCurrent(pqPipelineSource* source);

  std::function<bool()> Flat;
  QPointer<pqPipelineSource> Current;
  QList<QPointer<pqPipelineSource>> AwaitingFirstUpdate;
};
