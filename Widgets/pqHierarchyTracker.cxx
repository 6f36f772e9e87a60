// SPDX-License-Identifier: BSD-3-Clause
#include "pqHierarchyTracker.h"

#include "pqRegionRendering.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"

#include "vtkPVXMLElement.h"
#include "vtkSMProxy.h"
#include "vtkSMProxyLocator.h"

namespace
{
bool isHierarchy(pqPipelineSource* source)
{
  return source && source->getProxy() &&
         QString(source->getProxy()->GetXMLName()) == "HistogramHierarchy";
}
} // namespace

pqHierarchyTracker::pqHierarchyTracker(std::function<bool()> flat, QObject* parent)
  : QObject(parent)
  , Flat(std::move(flat))
{
  pqApplicationCore* core = pqApplicationCore::instance();
  pqServerManagerModel* model = core->getServerManagerModel();
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqHierarchyTracker::onActiveSourceChanged);
  QObject::connect(
    model, &pqServerManagerModel::sourceAdded, this, &pqHierarchyTracker::onSourceAdded);
  // (Before the source goes: the dock lets it go while it can still read it.)
  QObject::connect(
    model, &pqServerManagerModel::preSourceRemoved, this, &pqHierarchyTracker::onSourceRemoved);
  // A state file's filters are made before the dock could follow them.
  QObject::connect(core, &pqApplicationCore::stateLoaded, this,
    [this]()
    {
      if (!this->Current)
      {
        this->adoptExisting();
      }
    });
}

pqPipelineSource* pqHierarchyTracker::current() const
{
  return this->Current;
}

QList<pqPipelineSource*> pqHierarchyTracker::hierarchies()
{
  QList<pqPipelineSource*> found;
  for (pqPipelineSource* source :
    pqApplicationCore::instance()->getServerManagerModel()->findItems<pqPipelineSource*>())
  {
    if (isHierarchy(source))
    {
      found.push_back(source);
    }
  }
  return found;
}

void pqHierarchyTracker::setCurrent(pqPipelineSource* source)
{
  if (source == this->Current)
  {
    return;
  }
  if (this->Current)
  {
    QObject::disconnect(this->Current, nullptr, this, nullptr);
  }
  this->Current = source;
  if (source)
  {
    QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
      &pqHierarchyTracker::onDataUpdated, Qt::UniqueConnection);
  }
  Q_EMIT this->currentChanged(source);
}

void pqHierarchyTracker::onActiveSourceChanged(pqPipelineSource* source)
{
  // Keep showing the last filter while other objects are active, so the
  // dock stays usable while the user clicks around the pipeline.
  if (isHierarchy(source))
  {
    this->setCurrent(source);
  }
}

void pqHierarchyTracker::onSourceAdded(pqPipelineSource* source)
{
  if (isHierarchy(source))
  {
    // Set up the region rendering once, when the filter is first applied.
    this->AwaitingFirstUpdate.push_back(source);
    QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
      &pqHierarchyTracker::onDataUpdated);
  }
}

void pqHierarchyTracker::onSourceRemoved(pqPipelineSource* source)
{
  this->AwaitingFirstUpdate.removeAll(source);
  if (source != this->Current)
  {
    return;
  }
  pqPipelineSource* next = nullptr;
  for (pqPipelineSource* other : hierarchies())
  {
    next = other != source ? other : next;
  }
  this->setCurrent(next);
}

void pqHierarchyTracker::adoptExisting()
{
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  const QList<pqPipelineSource*> found = hierarchies();
  this->setCurrent(isHierarchy(active) ? active : found.isEmpty() ? nullptr : found.front());
}

void pqHierarchyTracker::onDataUpdated(pqPipelineSource* source)
{
  const int index = this->AwaitingFirstUpdate.indexOf(source);
  if (source && index >= 0)
  {
    this->AwaitingFirstUpdate.removeAt(index);
    pqRegionRendering::firstUpdate(
      source, this->Flat() ? pqRegionRendering::Flat : pqRegionRendering::Shaded);
  }
  if (source == this->Current)
  {
    Q_EMIT this->updated();
  }
}
