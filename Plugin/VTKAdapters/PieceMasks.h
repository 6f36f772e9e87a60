// SPDX-License-Identifier: BSD-3-Clause
// Input handling of vtkHistogramHierarchy under MPI and for odd arrays:
// the pieces the ranks hold, the voxels each counts, the arrays' checks
// (the plugin's VTK adapters).
#pragma once

#include "Communicator.h"
#include "RegionStatistics.h"
#include "Volume.h"
#include "VoxelPieces.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkInformation;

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

/// What an array of this association is ("a cell array", "a field
/// array"...), for the message naming why it cannot be the scalars.
const char* associationName(int association);

/// The input's point arrays by name ("'a', 'b'", or "none"), for messages.
std::string pointArrayNames(vtkImageData* input);

/// The update's RankLayout: this rank's answers (it holds the whole
/// extent, it has no voxels, it holds what the volume port asked),
/// reduced over the ranks. Collective.
RankLayout agreeOnLayout(Communicator& ranks, vtkImageData* input, vtkInformation* inInfo,
  vtkInformation* volumeInfo, bool inputChangedHere);

} // namespace vtkhelpers
} // namespace gve
