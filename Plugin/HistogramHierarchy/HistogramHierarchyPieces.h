// SPDX-License-Identifier: BSD-3-Clause
// Input handling of vtkHistogramHierarchy under MPI and for odd arrays
// (private to the module).
#pragma once

#include "RegionStatistics.h"
#include "Volume.h"
#include "VoxelPieces.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <cstdint>
#include <vector>

class vtkDataArray;
class vtkImageData;

namespace gve
{
namespace vtkhelpers
{

/// The scalars as a contiguous single-component array the core can read:
/// the array itself when it already is one, else a double copy of the
/// chosen component or the magnitude.
vtkSmartPointer<vtkDataArray> singleComponent(vtkDataArray* array, int component);

/// The value of one tuple the histogram reads: the component, or the
/// magnitude when the component is out of range (what singleComponent copies).
double componentValue(vtkDataArray* array, int component, vtkIdType tuple);

bool isIntegerType(int vtkType);

/// The box [lo, hi) of grid indices along x, y and z (the grid covering
/// dataExtent) whose voxels the piece counts: its ghost-free extent, the
/// upper plane going to the next piece unless it is the whole extent's.
std::array<int, 6> countedBox(
  const int dataExtent[6], const int wholeExtent[6], int piece, int pieces);

/// Voxels this piece counts: under MPI, pieces overlap by their ghost
/// layers and share their boundary planes, so each voxel is counted by the
/// one piece whose ghost-free extent holds it, the upper plane going to the
/// next piece unless it is the whole extent's. Empty when all count.
std::vector<std::uint8_t> uncountedVoxels(
  const int dataExtent[6], const int wholeExtent[6], int piece, int pieces, vtkDataArray* ghosts);

/// Voxels marked hidden in the ghost array (empty when none is given or
/// none is hidden).
std::vector<std::uint8_t> hiddenVoxels(vtkDataArray* ghosts);

/// One flag per voxel: the ghost array's value has the given bit
/// (vtkDataSetAttributes' DUPLICATEPOINT, HIDDENPOINT...); empty when no
/// voxel has it, so the core takes its unmasked path.
std::vector<std::uint8_t> ghostFlags(vtkDataArray* ghosts, int flag);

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
