// SPDX-License-Identifier: BSD-3-Clause
// Input handling of vtkHistogramHierarchy under MPI and for odd arrays
// (private to the module).
#pragma once

#include "Volume.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <vector>

class vtkDataArray;
class vtkMultiProcessController;

namespace gve
{
namespace vtkhelpers
{

/// The scalars as a contiguous single-component array the core can read:
/// the array itself when it already is one, else a double copy of the
/// chosen component or the magnitude.
vtkSmartPointer<vtkDataArray> singleComponent(vtkDataArray* array, int component);

bool isIntegerType(int vtkType);

/// The range over all ranks (min and max reduced).
ValueRange reduceRange(vtkMultiProcessController* controller, const ValueRange& local);

/// Voxels this piece counts: under MPI, pieces overlap by their ghost
/// layers and share their boundary planes, so each voxel is counted by the
/// one piece whose ghost-free extent holds it, the upper plane going to the
/// next piece unless it is the whole extent's. Empty when all count.
std::vector<std::uint8_t> uncountedVoxels(
  const int dataExtent[6], const int wholeExtent[6], int piece, int pieces, vtkDataArray* ghosts);

/// Voxels marked hidden in the ghost array (empty when none is given).
std::vector<std::uint8_t> hiddenVoxels(vtkDataArray* ghosts);

/// Sums the histogram counts and the voxel tally over all ranks.
void reduceCounts(
  vtkMultiProcessController* controller, std::vector<std::uint64_t>& counts, VoxelTally& tally);

} // namespace vtkhelpers
} // namespace gve
