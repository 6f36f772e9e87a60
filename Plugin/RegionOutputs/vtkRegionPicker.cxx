// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRegionPicker.h"

#include "ControllerCommunicator.h"
#include "ImageAdapters.h"
#include "RayPick.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkRegionPicker);

vtkRegionPicker::vtkRegionPicker() = default;

int vtkRegionPicker::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

namespace
{

/// This piece's samples along the ray (none without voxels or labels).
std::vector<gve::RaySample> pieceSamples(
  vtkImageData* image, const gve::Ray& ray, double step, std::string& error)
{
  vtkDataArray* labels = image->GetPointData()->GetArray("RegionId");
  if (image->GetNumberOfPoints() == 0)
  {
    return {};
  }
  if (!labels || labels->GetNumberOfTuples() != image->GetNumberOfPoints() ||
      labels->GetNumberOfComponents() != 1)
  {
    error = "the input has no RegionId point array (is it Histogram Hierarchy's Volume output?)";
    return {};
  }
  int extent[6];
  image->GetExtent(extent);
  const std::array<int, 3> first{ { extent[0], extent[2], extent[4] } };
  const std::array<int, 3> dims{ { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 } };
  const gve::ImageGeometry g = gve::vtkhelpers::imageGeometryOf(image);
  if (auto* compact = vtkShortArray::SafeDownCast(labels))
  {
    return gve::sampleRay<std::int16_t>(ray, step, g, first, dims, compact->GetPointer(0));
  }
  if (auto* wide = vtkIntArray::SafeDownCast(labels))
  {
    return gve::sampleRay<std::int32_t>(ray, step, g, first, dims, wide->GetPointer(0));
  }
  error = "its RegionId array is neither 16- nor 32-bit integers";
  return {};
}

} // namespace

int vtkRegionPicker::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector);
  gve::vtkhelpers::ControllerCommunicator ranks;
  if (!image || !output)
  {
    vtkErrorMacro("Region Picker needs Histogram Hierarchy's Volume output (an image) as input.");
    return 0;
  }
  // Checked before anything is read: state files and scripts can set anything.
  const bool finite = std::isfinite(this->Pixel[0]) && std::isfinite(this->Pixel[1]) &&
                      std::isfinite(this->CameraViewAngle) &&
                      std::isfinite(this->CameraParallelScale);
  this->PickedRegion = -1;
  this->PickedShare = 0.0;
  if (!finite || this->ViewSize[0] < 1 || this->ViewSize[1] < 1 ||
      !(this->CameraViewAngle > 0.0 && this->CameraViewAngle < 180.0) ||
      !(this->OpacityUnitDistance >= 0.0))
  {
    vtkErrorMacro(
      "Region Picker: the view size must be at least 1 x 1 pixels, the view angle in "
      "(0, 180) degrees, the opacity unit distance 0 or more, and every number finite.");
    return 0;
  }
  double spacing[3];
  image->GetSpacing(spacing);
  double unit = this->OpacityUnitDistance;
  if (unit <= 0.0)
  {
    // The smallest spacing over the ranks (a rank may hold no voxels).
    double mine = image->GetNumberOfPoints() > 0
                    ? std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) })
                    : HUGE_VAL;
    ranks.allReduce(&mine, &unit, 1, gve::ReduceOp::Min);
    unit = std::isfinite(unit) && unit > 0.0 ? unit : 1.0;
  }
  gve::Camera camera;
  std::copy(this->CameraPosition, this->CameraPosition + 3, camera.position.begin());
  std::copy(this->CameraFocalPoint, this->CameraFocalPoint + 3, camera.focalPoint.begin());
  std::copy(this->CameraViewUp, this->CameraViewUp + 3, camera.viewUp.begin());
  camera.viewAngle = this->CameraViewAngle;
  camera.parallel = this->CameraParallelProjection;
  camera.parallelScale = this->CameraParallelScale;
  const gve::Ray ray =
    gve::cameraRay(camera, this->ViewSize[0], this->ViewSize[1], this->Pixel[0], this->Pixel[1]);
  const double step = 0.5 * unit;
  std::string error;
  const auto mine = pieceSamples(image, ray, step, error);
  // Every rank takes part in the exchange, whatever it found.
  if (ranks.any(!error.empty()))
  {
    vtkErrorMacro(
      "Region Picker: " << (error.empty() ? "another rank cannot read its piece" : error) << ".");
    return 0;
  }
  const auto all = gve::unpackSamples(ranks.allGather(gve::packSamples(mine)));
  // The opacities the rendering uses: the visible regions', as the filter drew them.
  std::map<std::int32_t, double> opacity;
  vtkDataArray* ids = image->GetFieldData()->GetArray("RegionLabelIds");
  vtkDataArray* alphas = image->GetFieldData()->GetArray("RegionLabelOpacities");
  for (vtkIdType i = 0;
       ids && alphas && i < ids->GetNumberOfTuples() && i < alphas->GetNumberOfTuples(); ++i)
  {
    opacity[static_cast<std::int32_t>(ids->GetTuple1(i))] = alphas->GetTuple1(i);
  }
  const gve::RayPick pick = gve::compositePick(all, step, unit,
    [&opacity](std::int32_t r)
    {
      const auto it = opacity.find(r);
      return it == opacity.end() ? 0.0 : it->second;
    });
  this->PickedRegion = pick.region;
  this->PickedShare = pick.share;
  for (int a = 0; a < 3; ++a)
  {
    this->PickedPoint[a] = ray.origin[a] + pick.t * ray.direction[a];
  }
  output->Initialize();
  if (ranks.rank() != 0)
  {
    return 1;
  }
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  region->InsertNextValue(pick.region);
  vtkNew<vtkDoubleArray> depth;
  depth->SetName("Depth");
  depth->InsertNextValue(pick.t);
  vtkNew<vtkDoubleArray> point;
  point->SetName("Point");
  point->SetNumberOfComponents(3);
  point->InsertNextTuple(this->PickedPoint);
  vtkNew<vtkDoubleArray> accumulated;
  accumulated->SetName("Opacity");
  accumulated->InsertNextValue(pick.accumulated);
  output->AddColumn(region);
  output->AddColumn(depth);
  output->AddColumn(point);
  vtkNew<vtkDoubleArray> share;
  share->SetName("Share");
  share->InsertNextValue(pick.share);
  output->AddColumn(accumulated);
  output->AddColumn(share);
  return 1;
}

void vtkRegionPicker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Pixel: " << this->Pixel[0] << " " << this->Pixel[1] << "\n";
  os << indent << "ViewSize: " << this->ViewSize[0] << " " << this->ViewSize[1] << "\n";
}
