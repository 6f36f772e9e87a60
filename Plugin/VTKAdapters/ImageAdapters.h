// SPDX-License-Identifier: BSD-3-Clause
// vtkImageData in the core's terms: its geometry, and crops that keep the
// arrays' cached ranges.
#pragma once

#include "ImageGeometry.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <vector>

class vtkDataArray;
class vtkImageData;

namespace gve
{
namespace vtkhelpers
{

/// The image's origin, spacing and direction matrix.
ImageGeometry imageGeometryOf(vtkImageData* image);

/// The cropped copies of the latest cropImage call: an update that only
/// changed RegionId copies only RegionId again.
struct CropCache
{
  struct Entry
  {
    const void* Source = nullptr;
    vtkMTimeType SourceTime = 0;
    std::array<int, 12> Extents{};
    vtkSmartPointer<vtkDataArray> Copy;
  };
  std::vector<Entry> Entries;
};

/// Crops the image's point and cell arrays to extent (inside its own), copying rows with
/// memcpy into huge-page buffers and keeping every array's cached ranges:
/// vtkImageData::Crop copies tuple by tuple (1.9 s for the engine's piece in
/// Debian's -O0 VTK, on every update under MPI) and drops the ranges the
/// filter seeded. Arrays without a standard memory layout, and non-numeric
/// ones, go through vtkImageData::Crop.
void cropImage(vtkImageData* image, const int extent[6], CropCache& cache);

} // namespace vtkhelpers
} // namespace gve
