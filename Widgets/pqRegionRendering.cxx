// SPDX-License-Identifier: BSD-3-Clause
#include "pqRegionRendering.h"

#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqView.h"

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMViewProxy.h"

#include <algorithm>

namespace
{
double voxelSize(vtkPVDataInformation* info)
{
  const double* b = info->GetBounds();
  const int* e = info->GetExtent();
  double size = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (e[2 * a + 1] > e[2 * a])
    {
      size = std::max(size, (b[2 * a + 1] - b[2 * a]) / (e[2 * a + 1] - e[2 * a]));
    }
  }
  return size;
}
}

void pqRegionRendering::show(pqPipelineSource* hierarchy, pqView* view)
{
  if (!hierarchy || !view)
  {
    return;
  }
  auto* producer = vtkSMSourceProxy::SafeDownCast(hierarchy->getProxy());
  auto* viewProxy = view->getViewProxy();
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* repr = controller->Show(producer, 0, viewProxy);
  if (!repr)
  {
    return;
  }
  vtkSMRepresentationProxy::SetRepresentationType(repr, "Volume");
  vtkSMPVRepresentationProxy::SetScalarColoring(repr, "RegionColor", vtkDataObject::POINT);
  vtkSMPropertyHelper(repr, "MapScalars").Set(0);
  vtkSMPropertyHelper(repr, "MultiComponentsMapping").Set(1);
  vtkSMPropertyHelper(repr, "InterpolationType").Set(0); // nearest
  // Shading darkens translucent regions (their opacity gradient is zero),
  // so it starts off, as ParaView's volumes do.
  vtkSMPropertyHelper(repr, "Shade").Set(0);
  vtkSMPropertyHelper(repr, "Ambient").Set(0.35);
  vtkSMPropertyHelper(repr, "Diffuse").Set(0.75);
  vtkSMPropertyHelper(repr, "Specular").Set(0.2);
  const double size = voxelSize(hierarchy->getOutputPort(0)->getDataInformation());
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
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(repr, viewProxy, false);
  repr->UpdateVTKObjects();
  for (int i = 0; i < producer->GetNumberOfProducers(); ++i)
  {
    if (auto* input = vtkSMSourceProxy::SafeDownCast(producer->GetProducerProxy(i)))
    {
      controller->Hide(input, 0, viewProxy);
    }
  }
  view->resetDisplay();
  view->render();
}
