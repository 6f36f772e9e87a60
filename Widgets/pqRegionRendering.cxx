// SPDX-License-Identifier: BSD-3-Clause
#include "pqRegionRendering.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include <QDateTime>
#include <QFile>
#include <QPointer>
#include <QTextStream>
#include <QTimer>

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkRenderWindow.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <string>
#include <vector>

namespace
{
/// The largest or smallest voxel spacing of the data (0 if unknown).
double voxelSize(vtkPVDataInformation* info, bool smallest)
{
  const double* b = info->GetBounds();
  const int* e = info->GetExtent();
  double size = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (e[2 * a + 1] > e[2 * a])
    {
      const double s = (b[2 * a + 1] - b[2 * a]) / (e[2 * a + 1] - e[2 * a]);
      size = size == 0.0 ? s : (smallest ? std::min(size, s) : std::max(size, s));
    }
  }
  return size;
}

/// Applies the lighting of the RegionRendering hint (prefix "" or "Flat"),
/// the same values the Python module's show_regions reads.
void applyLighting(vtkSMProxy* repr, vtkSMProxy* tf, const char* prefix)
{
  vtkPVXMLElement* hints = tf ? tf->GetHints() : nullptr;
  vtkPVXMLElement* element = hints ? hints->FindNestedElementByName("RegionRendering") : nullptr;
  if (!element)
  {
    return;
  }
  for (const char* key : { "Ambient", "Diffuse", "Specular", "SpecularPower" })
  {
    double value = 0.0;
    if (element->GetScalarAttribute((std::string(prefix) + key).c_str(), &value))
    {
      vtkSMPropertyHelper(repr, key).Set(value);
    }
  }
}

/// The x-axis array the filter read (its ScalarsUsed: the active scalars
/// when Scalars names none): the shaded view colours by it.
std::string scalarsName(vtkSMSourceProxy* producer)
{
  producer->UpdatePropertyInformation();
  const char* used = vtkSMPropertyHelper(producer, "ScalarsUsed").GetAsString();
  return used ? used : "";
}
} // namespace

vtkSMProxy* pqRegionRendering::transferFunction(pqPipelineSource* hierarchy)
{
  auto* producer = vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy());
  vtkSMSessionProxyManager* pxm = producer->GetSessionProxyManager();
  // The same name the Python module uses, so both find the same proxy.
  const std::string name = "RegionTransferFunction2D." + std::to_string(producer->GetGlobalID());
  vtkSMProxy* tf = pxm->GetProxy("transfer_2d_functions", name.c_str());
  if (!tf)
  {
    vtkSmartPointer<vtkSMProxy> created;
    created.TakeReference(pxm->NewProxy("transfer_2d_functions", "RegionTransferFunction2D"));
    if (!created)
    {
      return nullptr;
    }
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    controller->InitializeProxy(created);
    vtkSMPropertyHelper(created, "Hierarchy").Set(producer);
    created->UpdateVTKObjects();
    pxm->RegisterProxy("transfer_2d_functions", name.c_str(), created);
    tf = created;
  }
  return tf;
}

void pqRegionRendering::show(pqPipelineSource* hierarchy, pqView* view, Mode mode)
{
  if (!hierarchy || !view)
  {
    return;
  }
  // Setting up the display is part of showing the filter, not a step of
  // the exploration: it stays off Edit > Undo.
  BEGIN_UNDO_EXCLUDE();
  pqRegionRendering::setUp(hierarchy, view, mode);
  END_UNDO_EXCLUDE();
  view->resetDisplay();
  view->render();
}

void pqRegionRendering::setUp(pqPipelineSource* hierarchy, pqView* view, Mode mode)
{
  auto* producer = vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy());
  auto* viewProxy = view->getViewProxy();
  vtkSMPropertyHelper(producer, "OutputRegionColors").Set(mode == Flat ? 1 : 0);
  producer->UpdateVTKObjects();
  producer->UpdatePipeline();
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* existing = viewProxy->FindRepresentation(producer, 0);
  if (existing &&
      vtkSMPropertyHelper(existing, "UseTransfer2D").GetAsInt() != (mode == Flat ? 0 : 1))
  {
    // VTK 9.2's GPU mapper keeps sampling the old kind of transfer function
    // when a representation switches between 1D and 2D (as show_regions()
    // in the Python module): a switch of mode gets a new representation.
    controller->UnRegisterProxy(existing);
  }
  vtkSMProxy* repr = controller->Show(producer, 0, viewProxy);
  if (!repr)
  {
    return;
  }
  vtkSMProxy* tf = pqRegionRendering::transferFunction(hierarchy);
  // Whatever ParaView coloured by at Apply (and the legend it showed for it)
  // gives way to the region rendering; the filter is first shown as a plain
  // outline, which has none.
  if (vtkSMPropertyHelper(repr, "LookupTable").GetAsProxy())
  {
    vtkSMPVRepresentationProxy::SetScalarBarVisibility(repr, viewProxy, false);
  }
  vtkSMRepresentationProxy::SetRepresentationType(repr, "Volume");
  vtkPVDataInformation* info = hierarchy->getOutputPort(0)->getDataInformation();
  if (mode == Flat)
  {
    vtkSMPropertyHelper(repr, "UseTransfer2D").Set(0);
    vtkSMPVRepresentationProxy::SetScalarColoring(repr, "RegionColor", vtkDataObject::POINT);
    vtkSMPropertyHelper(repr, "MapScalars").Set(0);
    vtkSMPropertyHelper(repr, "MultiComponentsMapping").Set(1);
    vtkSMPropertyHelper(repr, "InterpolationType").Set(0); // nearest
    // The RGBA opacity's gradient is zero inside a region: shading would
    // turn translucent regions dark.
    vtkSMPropertyHelper(repr, "Shade").Set(0);
    applyLighting(repr, tf, "Flat");
    const double size = voxelSize(info, false);
    if (size > 0.0)
    {
      vtkSMPropertyHelper(repr, "ScalarOpacityUnitDistance").Set(size);
    }
    if (vtkSMProxy* lut = vtkSMPropertyHelper(repr, "LookupTable").GetAsProxy())
    {
      vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(-1); // never
      vtkSMTransferFunctionProxy::RescaleTransferFunction(lut, 0.0, 255.0);
      if (vtkSMProxy* opacity = vtkSMPropertyHelper(lut, "ScalarOpacityFunction").GetAsProxy())
      {
        const double points[8] = { 0.0, 0.0, 0.5, 0.0, 255.0, 1.0, 0.5, 0.0 };
        vtkSMPropertyHelper(opacity, "Points").Set(points, 8);
        opacity->UpdateVTKObjects();
      }
      lut->UpdateVTKObjects();
    }
  }
  else
  {
    vtkSMPVRepresentationProxy::SetScalarColoring(
      repr, scalarsName(producer).c_str(), vtkDataObject::POINT);
    vtkSMPropertyHelper(repr, "MapScalars").Set(1);
    vtkSMPropertyHelper(repr, "InterpolationType").Set(1); // linear
    vtkSMPropertyHelper(repr, "Shade").Set(1);
    applyLighting(repr, tf, "");
    vtkSMPropertyHelper(repr, "UseTransfer2D").Set(1);
    vtkSMPropertyHelper(repr, "UseGradientForTransfer2D").Set(0);
    std::string second = "GradientMagnitude";
    if (vtkSMPropertyHelper(producer, "SecondAxis").GetAsInt() == 1)
    {
      vtkSMPropertyHelper array(producer, "SecondArray");
      if (array.GetNumberOfElements() >= 5 && array.GetAsString(4) && *array.GetAsString(4))
      {
        second = array.GetAsString(4);
      }
    }
    vtkSMPropertyHelper color2(repr, "ColorArray2Name");
    color2.SetInputArrayToProcess(vtkDataObject::POINT, second.c_str());
    // Set after the colouring: SetScalarColoring resets the 2D function.
    vtkSMPropertyHelper(repr, "TransferFunction2D").Set(tf);
    const double size = voxelSize(info, true);
    if (size > 0.0)
    {
      vtkSMPropertyHelper(repr, "ScalarOpacityUnitDistance").Set(size);
    }
  }
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(repr, viewProxy, false);
  repr->UpdateVTKObjects();
  for (int i = 0; i < producer->GetNumberOfProducers(); ++i)
  {
    if (auto* input = vtkSMSourceProxy::SafeDownCast(producer->GetProducerProxy(i)))
    {
      controller->Hide(input, 0, viewProxy);
    }
  }
}

void pqRegionRendering::firstUpdate(pqPipelineSource* source, Mode mode)
{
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
  QPointer<pqPipelineSource> later(source);
  QTimer::singleShot(0, source,
    [later, mode]()
    {
      if (later)
      {
        pqRegionRendering::show(later, pqActiveObjects::instance().activeView(), mode);
      }
    });
}

namespace
{
/// Appends, once the view has drawn its next frame, the milliseconds from
/// a click to it.
class ClickTiming
{
public:
  ClickTiming(vtkRenderWindow* window, qint64 startedMs, const QString& log)
    : Window(window)
    , Started(startedMs)
    , Log(log)
  {
    this->Observer = window->AddObserver(vtkCommand::EndEvent, this, &ClickTiming::frameDrawn);
  }

private:
  void frameDrawn(vtkObject*, unsigned long, void*)
  {
    QFile file(this->Log);
    if (file.open(QIODevice::Append | QIODevice::Text))
    {
      QTextStream out(&file);
      const int* size = this->Window->GetSize();
      out << "image " << QDateTime::currentMSecsSinceEpoch() - this->Started << " view "
          << size[0] << "x" << size[1] << "\n";
    }
    this->Window->RemoveObserver(this->Observer);
    delete this;
  }

  vtkRenderWindow* Window;
  qint64 Started;
  QString Log;
  unsigned long Observer = 0;
};
} // namespace

void pqRegionRendering::renderAfterChange(qint64 startedMs)
{
  auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  const QString log = qEnvironmentVariable("GVE_CLICK_TIMING_LOG");
  if (view && !log.isEmpty())
  {
    new ClickTiming(view->getRenderViewProxy()->GetRenderWindow(), startedMs, log);
  }
  pqApplicationCore::instance()->render();
}
