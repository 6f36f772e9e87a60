// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMRegionRenderingHelper.h"

#include "RegionSessionProxies.h"

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVDataInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSession.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"

#include <algorithm>

vtkStandardNewMacro(vtkSMRegionRenderingHelper);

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

/// Applies the lighting of the RegionRendering hint (prefix "" or "Flat").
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

/// The y axis of the 2D transfer function: the filter's second array, or
/// the gradient magnitude it outputs.
std::string secondArrayName(vtkSMSourceProxy* producer)
{
  if (vtkSMPropertyHelper(producer, "SecondAxis").GetAsInt() == 1)
  {
    vtkSMPropertyHelper array(producer, "SecondArray");
    if (array.GetNumberOfElements() >= 5 && array.GetAsString(4) && *array.GetAsString(4))
    {
      return array.GetAsString(4);
    }
  }
  return "GradientMagnitude";
}

void setUpFlat(vtkSMProxy* repr, vtkSMProxy* tf, vtkPVDataInformation* info, int shade)
{
  vtkSMPropertyHelper(repr, "UseTransfer2D").Set(0);
  vtkSMPVRepresentationProxy::SetScalarColoring(repr, "RegionColor", vtkDataObject::POINT);
  // RGBA rendered as it is: colours straight from the array, the alpha
  // through an identity opacity function (0..255 -> 0..1) that must not be
  // rescaled to the data range.
  vtkSMPropertyHelper(repr, "MapScalars").Set(0);
  vtkSMPropertyHelper(repr, "MultiComponentsMapping").Set(1);
  vtkSMPropertyHelper(repr, "InterpolationType").Set(0); // nearest
  // The RGBA opacity's gradient is zero inside a region: shading would
  // turn translucent regions dark, so it is off unless asked for.
  vtkSMPropertyHelper(repr, "Shade").Set(shade == 1 ? 1 : 0);
  applyLighting(repr, tf, "Flat");
  const double size = voxelSize(info, false);
  if (size > 0.0)
  {
    // Opacity is per voxel: a region at opacity 1 is opaque one voxel deep.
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

void setUpShaded(vtkSMSourceProxy* producer, vtkSMProxy* repr, vtkSMProxy* tf,
  vtkPVDataInformation* info, int shade, double borderSmoothing)
{
  vtkSMPVRepresentationProxy::SetScalarColoring(
    repr, scalarsName(producer).c_str(), vtkDataObject::POINT);
  vtkSMPropertyHelper(repr, "MapScalars").Set(1);
  vtkSMPropertyHelper(repr, "InterpolationType").Set(1); // linear
  vtkSMPropertyHelper(repr, "Shade").Set(shade == 0 ? 0 : 1);
  applyLighting(repr, tf, "");
  vtkSMPropertyHelper(repr, "UseTransfer2D").Set(1);
  vtkSMPropertyHelper(repr, "UseGradientForTransfer2D").Set(0);
  vtkSMPropertyHelper color2(repr, "ColorArray2Name");
  color2.SetInputArrayToProcess(vtkDataObject::POINT, secondArrayName(producer).c_str());
  if (borderSmoothing >= 0.0)
  {
    vtkSMPropertyHelper(tf, "BorderSmoothing").Set(borderSmoothing);
    tf->UpdateVTKObjects();
  }
  // Set after the colouring: SetScalarColoring resets the 2D function.
  vtkSMPropertyHelper(repr, "TransferFunction2D").Set(tf);
  const double size = voxelSize(info, true);
  if (size > 0.0)
  {
    vtkSMPropertyHelper(repr, "ScalarOpacityUnitDistance").Set(size);
  }
}

/// vtkTransparentSampleSkipping: rays cross what the regions leave empty
/// with only the scalar and opacity reads on Mesa's llvmpipe, as on a GPU
/// (the same picture). Registered as the representation's helper proxy, as
/// ParaView registers a representation's own helpers: a state file saves it
/// and its loading makes it again for the restored representation (else a
/// restored exploration renders at VTK's speed, the same picture), and it
/// is unregistered with the representation.
void skipTransparentSamples(vtkSMProxy* repr)
{
  vtkSMSessionProxyManager* pxm = repr->GetSessionProxyManager();
  const std::string group = vtkSMParaViewPipelineController::GetHelperProxyGroupName(repr);
  const char* name = "TransparentSampleSkipping";
  vtkSmartPointer<vtkSMProxy> skipping = pxm->GetProxy(group.c_str(), name);
  if (!skipping)
  {
    skipping.TakeReference(pxm->NewProxy("graph_volume_explorer", name));
    if (!skipping)
    {
      return;
    }
    skipping->SetLocation(repr->GetLocation());
    vtkSMPropertyHelper(skipping, "Representation").Set(repr);
    pxm->RegisterProxy(group.c_str(), name, skipping);
    skipping->UpdateVTKObjects();
    return;
  }
  // Again on a set-up of the same representation: its volume may be new.
  skipping->UpdateProperty("Representation", 1);
}
} // namespace

vtkSMProxy* vtkSMRegionRenderingHelper::FindOrCreateTransferFunction(vtkSMSourceProxy* hierarchy)
{
  vtkSMSessionProxyManager* pxm = hierarchy->GetSessionProxyManager();
  const std::string name = "RegionTransferFunction2D." + std::to_string(hierarchy->GetGlobalID());
  if (vtkSMProxy* tf = pxm->GetProxy("transfer_2d_functions", name.c_str()))
  {
    return tf;
  }
  vtkSmartPointer<vtkSMProxy> created;
  created.TakeReference(pxm->NewProxy("transfer_2d_functions", "RegionTransferFunction2D"));
  if (!created)
  {
    return nullptr;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  controller->InitializeProxy(created);
  vtkSMPropertyHelper(created, "Hierarchy").Set(hierarchy);
  created->UpdateVTKObjects();
  pxm->RegisterProxy("transfer_2d_functions", name.c_str(), created);
  return created;
}

vtkSMProxy* vtkSMRegionRenderingHelper::SetUp(vtkSMSourceProxy* producer, vtkSMViewProxy* view,
  int mode, int shade, double borderSmoothing, bool hideInputs, std::string& error)
{
  error.clear();
  if (!producer || !producer->GetProperty("OutputRegionColors"))
  {
    error = "the regions are shown for a Histogram Hierarchy filter, and this is none";
    return nullptr;
  }
  if (!view || !view->GetProperty("CameraPosition"))
  {
    error = "the regions are shown in a render view, and this is none";
    return nullptr;
  }
  if (mode != SHADED && mode != FLAT)
  {
    error = "the mode is shaded (0) or flat (1), not " + std::to_string(mode);
    return nullptr;
  }
  if (shade < -1 || shade > 1)
  {
    error = "shade is -1 (the mode's own), 0 or 1, not " + std::to_string(shade);
    return nullptr;
  }
  if (!(borderSmoothing <= 8.0))
  {
    error = "the border smoothing is at most 8 bins (< 0: as it is), not " +
            std::to_string(borderSmoothing);
    return nullptr;
  }
  vtkSMPropertyHelper(producer, "OutputRegionColors").Set(mode == FLAT ? 1 : 0);
  producer->UpdateVTKObjects();
  producer->UpdatePipeline();
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* existing = view->FindRepresentation(producer, 0);
  if (existing &&
      vtkSMPropertyHelper(existing, "UseTransfer2D").GetAsInt() != (mode == FLAT ? 0 : 1))
  {
    // VTK 9.2's GPU mapper keeps sampling the old kind of transfer function
    // when a representation switches between 1D and 2D: a switch of mode
    // gets a new representation.
    controller->UnRegisterProxy(existing);
  }
  vtkSMProxy* repr = controller->Show(producer, 0, view);
  vtkSMProxy* tf = FindOrCreateTransferFunction(producer);
  if (!repr || !tf)
  {
    error = repr ? "the RegionTransferFunction2D proxy could not be created"
                 : "the view cannot show the filter's Volume output";
    return nullptr;
  }
  // Whatever ParaView coloured by at Apply (and the legend it showed for
  // it) gives way to the region rendering; the filter is first shown as a
  // plain outline, which has none.
  if (vtkSMPropertyHelper(repr, "LookupTable").GetAsProxy())
  {
    vtkSMPVRepresentationProxy::SetScalarBarVisibility(repr, view, false);
  }
  vtkSMRepresentationProxy::SetRepresentationType(repr, "Volume");
  vtkPVDataInformation* info = producer->GetDataInformation(0);
  if (mode == FLAT)
  {
    setUpFlat(repr, tf, info, shade);
  }
  else
  {
    setUpShaded(producer, repr, tf, info, shade, borderSmoothing);
  }
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(repr, view, false);
  repr->UpdateVTKObjects();
  skipTransparentSamples(repr);
  if (hideInputs)
  {
    for (unsigned int i = 0; i < producer->GetNumberOfProducers(); ++i)
    {
      if (auto* input = vtkSMSourceProxy::SafeDownCast(producer->GetProducerProxy(i)))
      {
        controller->Hide(input, 0, view);
      }
    }
  }
  return repr;
}

void vtkSMRegionRenderingHelper::Show()
{
  using gve::regionsession::proxyWithId;
  SetUp(proxyWithId<vtkSMSourceProxy>(this->HierarchyID), proxyWithId<vtkSMViewProxy>(this->ViewID),
    this->Mode, this->Shade, this->BorderSmoothing, this->HideInputs != 0, this->Error);
}

void vtkSMRegionRenderingHelper::CreateTransferFunction()
{
  auto* hierarchy = gve::regionsession::proxyWithId<vtkSMSourceProxy>(this->HierarchyID);
  this->Error.clear();
  if (!hierarchy || !hierarchy->GetProperty("OutputRegionColors"))
  {
    this->Error =
      "a region transfer function belongs to a Histogram Hierarchy filter, and this is none";
  }
  else if (!FindOrCreateTransferFunction(hierarchy))
  {
    this->Error = "the RegionTransferFunction2D proxy could not be created";
  }
}

void vtkSMRegionRenderingHelper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HierarchyID: " << this->HierarchyID << "\n";
  os << indent << "ViewID: " << this->ViewID << "\n";
  os << indent << "Mode: " << this->Mode << "\n";
}
