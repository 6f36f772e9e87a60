// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRegionTransferFunction2D.h"

#include "TransferImage.h"
#include "vtkHistogramHierarchy.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkRegionTransferFunction2D);

vtkRegionTransferFunction2D::vtkRegionTransferFunction2D()
{
  // The GPU mapper resamples any other size with a Lanczos filter, whose
  // ringing would put halos around the regions.
  this->OutputDimensions[0] = 1024;
  this->OutputDimensions[1] = 1024;
}

vtkRegionTransferFunction2D::~vtkRegionTransferFunction2D()
{
  this->SetHierarchy(nullptr);
}

void vtkRegionTransferFunction2D::SetHierarchy(vtkHistogramHierarchy* hierarchy)
{
  if (this->Hierarchy == hierarchy)
  {
    return;
  }
  if (this->Hierarchy)
  {
    this->Hierarchy->RemoveObserver(this->ObserverTag);
    this->Hierarchy->UnRegister(this);
  }
  this->Hierarchy = hierarchy;
  if (this->Hierarchy)
  {
    this->Hierarchy->Register(this);
    // The filter runs before the representation renders: rebuilding at the
    // end of its execution puts the new regions into the next frame.
    this->ObserverTag = this->Hierarchy->AddObserver(
      vtkCommand::EndEvent, this, &vtkRegionTransferFunction2D::HierarchyExecuted);
  }
  this->Modified();
}

void vtkRegionTransferFunction2D::HierarchyExecuted()
{
  this->Build();
}

vtkMTimeType vtkRegionTransferFunction2D::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Hierarchy)
  {
    t = std::max(t, this->Hierarchy->GetTransferSourceTime());
  }
  return t;
}

void vtkRegionTransferFunction2D::Build()
{
  if (this->RegionBuildTime > this->GetMTime())
  {
    return;
  }
  const gve::TransferSource* source =
    this->Hierarchy ? &this->Hierarchy->GetTransferSource() : nullptr;
  if (source && source->valid())
  {
    // The superclass's Range describes the axes for ParaView's editor
    // (ascending: the y axis's data run from the steepest gradient down).
    const double range[4] = { source->xData[0], source->xData[1],
      std::min(source->yData[0], source->yData[1]), std::max(source->yData[0], source->yData[1]) };
    if (!std::equal(range, range + 4, this->Range))
    {
      std::copy(range, range + 4, this->Range);
    }
  }
  // Allocates the (transparent) image of OutputDimensions in place: the
  // volume property keeps a pointer to it.
  this->Superclass::Build();
  vtkImageData* image = this->GetFunction();
  auto* scalars =
    image ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars()) : nullptr;
  if (scalars && source && source->valid())
  {
    gve::TransferImageOptions options;
    options.width = this->OutputDimensions[0];
    options.height = this->OutputDimensions[1];
    options.borderSmoothing = this->BorderSmoothing;
    options.sampleToUnitRatio = 1.0 / this->OpacityUnitVoxels;
    const auto pixels = gve::buildTransferImage(*source, options);
    if (static_cast<vtkIdType>(pixels.size()) == scalars->GetNumberOfValues())
    {
      std::memcpy(scalars->GetPointer(0), pixels.data(), pixels.size() * sizeof(float));
    }
    scalars->Modified();
  }
  if (image)
  {
    image->Modified();
  }
  this->RegionBuildTime.Modified();
}

void vtkRegionTransferFunction2D::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Hierarchy: " << this->Hierarchy << "\n";
  os << indent << "OpacityUnitVoxels: " << this->OpacityUnitVoxels << "\n";
  os << indent << "BorderSmoothing: " << this->BorderSmoothing << "\n";
}
