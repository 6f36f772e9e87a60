// SPDX-License-Identifier: BSD-3-Clause
#include "pqRegionPicking.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqUndoStack.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

pqRegionPicking::pqRegionPicking(QObject* parent)
  : QObject(parent)
{
  QObject::connect(
    &pqActiveObjects::instance(), &pqActiveObjects::viewChanged, this, &pqRegionPicking::watch);
  this->watch(pqActiveObjects::instance().activeView());
}

pqRegionPicking::~pqRegionPicking()
{
  this->unwatch();
}

void pqRegionPicking::setHierarchy(pqPipelineSource* hierarchy)
{
  if (hierarchy != this->Hierarchy)
  {
    this->Hierarchy = hierarchy;
    this->Picker = nullptr; // one picker a filter, made on first use
  }
}

void pqRegionPicking::unwatch()
{
  if (this->Interactor && this->Observer)
  {
    this->Interactor->RemoveObserver(this->Observer);
  }
  this->Interactor = nullptr;
  this->Observer = 0;
}

void pqRegionPicking::watch(pqView* view)
{
  this->unwatch();
  this->View = qobject_cast<pqRenderView*>(view);
  vtkRenderWindowInteractor* interactor =
    this->View ? this->View->getRenderViewProxy()->GetInteractor() : nullptr;
  if (!interactor)
  {
    return;
  }
  // Before the interactor style (priority 1 over its 0), so a Ctrl+click
  // that picks does not also start a camera motion.
  this->Interactor = interactor;
  this->Observer = interactor->AddObserver(
    vtkCommand::LeftButtonPressEvent, this, &pqRegionPicking::onLeftButtonPress, 1.0f);
}

void pqRegionPicking::onLeftButtonPress(vtkObject* caller, unsigned long, void*)
{
  auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
  if (!interactor || !interactor->GetControlKey() || !this->Hierarchy || !this->View)
  {
    return;
  }
  const int* position = interactor->GetEventPosition();
  double share = 0.0;
  const int region = this->pick(this->View, position[0], position[1], &share);
  Q_EMIT this->picked(region, share, interactor->GetShiftKey() != 0);
  // The click was a pick: the camera stays.
  if (vtkCommand* command = interactor->GetCommand(this->Observer))
  {
    command->SetAbortFlag(1);
  }
}

int pqRegionPicking::pick(pqRenderView* view, int x, int y, double* share)
{
  if (!this->Hierarchy || !view)
  {
    return -1;
  }
  vtkSMRenderViewProxy* viewProxy = view->getRenderViewProxy();
  // Picking is not an exploration step: nothing here goes on Edit > Undo.
  BEGIN_UNDO_EXCLUDE();
  if (!this->Picker)
  {
    vtkSMSessionProxyManager* pxm = this->Hierarchy->proxyManager();
    this->Picker.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("graph_volume_explorer", "RegionPicker")));
    if (this->Picker)
    {
      vtkSMPropertyHelper(this->Picker, "Input").Set(this->Hierarchy->getProxy(), 0);
    }
  }
  if (!this->Picker)
  {
    END_UNDO_EXCLUDE();
    return -1;
  }
  vtkCamera* camera = viewProxy->GetActiveCamera();
  vtkSMPropertyHelper(this->Picker, "CameraPosition").Set(camera->GetPosition(), 3);
  vtkSMPropertyHelper(this->Picker, "CameraFocalPoint").Set(camera->GetFocalPoint(), 3);
  vtkSMPropertyHelper(this->Picker, "CameraViewUp").Set(camera->GetViewUp(), 3);
  vtkSMPropertyHelper(this->Picker, "CameraViewAngle").Set(camera->GetViewAngle());
  vtkSMPropertyHelper(this->Picker, "CameraParallelProjection")
    .Set(camera->GetParallelProjection());
  vtkSMPropertyHelper(this->Picker, "CameraParallelScale").Set(camera->GetParallelScale());
  vtkSMPropertyHelper(this->Picker, "ViewSize").Set(viewProxy->GetRenderWindow()->GetSize(), 2);
  const double pixel[2] = { static_cast<double>(x), static_cast<double>(y) };
  vtkSMPropertyHelper(this->Picker, "Pixel").Set(pixel, 2);
  // The opacity unit distance the region rendering uses.
  double unit = 0.0;
  if (pqDataRepresentation* shown = this->Hierarchy->getRepresentation(0, view))
  {
    vtkSMProxy* representation = shown->getProxy();
    if (representation->GetProperty("ScalarOpacityUnitDistance"))
    {
      unit = vtkSMPropertyHelper(representation, "ScalarOpacityUnitDistance").GetAsDouble();
    }
  }
  vtkSMPropertyHelper(this->Picker, "OpacityUnitDistance").Set(unit);
  this->Picker->UpdateVTKObjects();
  this->Picker->UpdatePipeline();
  this->Picker->UpdatePropertyInformation();
  END_UNDO_EXCLUDE();
  if (share)
  {
    *share = vtkSMPropertyHelper(this->Picker, "PickedShare").GetAsDouble();
  }
  return vtkSMPropertyHelper(this->Picker, "PickedRegion").GetAsInt();
}
