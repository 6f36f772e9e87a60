// SPDX-License-Identifier: BSD-3-Clause
// The one-voxel halo the gradient stencil needs at MPI piece borders,
// exchanged between ranks (the plugin's VTK adapters).
#pragma once

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkMultiProcessController;

namespace gve
{
namespace vtkhelpers
{

/// An image of this rank's piece grown by one voxel plane along every axis
/// where the whole extent continues, holding copies of the given point
/// arrays (same names, the point ghost array included if listed), the new
/// planes filled from the ranks whose pieces hold them.
///
/// Why not ask the pipeline for a ghost layer: a reader that already ran
/// for the piece (ParaView runs it once before any filter, for its data
/// information) reads the whole piece again for the one extra plane, which
/// cost more than the analysis itself under MPI (measured on the engine).
/// Sending one plane between neighbours costs a memcpy of the piece.
///
/// Collective: every rank calls it, empty pieces included (input may then
/// have no points and arrays may be empty). Voxels of the grown planes that
/// no rank holds (pieces that do not tile the whole extent) repeat the
/// nearest voxel of the piece. Returns nullptr on every rank, with error
/// set, when the ranks' arrays do not agree in type or components. grown
/// receives the image's arrays in the order of arrays (nullptr for a
/// nullptr). A rank whose piece needs no plane gets its input's arrays
/// themselves (no copy).
vtkSmartPointer<vtkImageData> growPiece(vtkImageData* input, const int wholeExtent[6],
  const std::vector<vtkDataArray*>& arrays, vtkMultiProcessController* controller,
  std::vector<vtkDataArray*>& grown, std::string& error);

/// After the analysis of grown pieces: the voxels of each rank's grown
/// planes take the values their owners computed (arrays laid out over the
/// piece grown as growPiece grows it, e.g. the cell ids and the gradient
/// magnitude: at a grown plane the stencil is one-sided, at the owner it
/// is the one-process value). Collective; false, with error, on every
/// rank when the ranks' arrays disagree in type.
bool refreshGrownPlanes(vtkImageData* piece, const int wholeExtent[6],
  const std::vector<vtkDataArray*>& arrays, vtkMultiProcessController* controller,
  std::string& error);

} // namespace vtkhelpers
} // namespace gve
