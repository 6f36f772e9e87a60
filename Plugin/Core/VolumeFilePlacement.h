// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "LabelMapFile.h"

#include <array>
#include <string>
#include <vector>

namespace gve
{

/// Where a NRRD or MetaImage file places its voxels in the world, as ITK
/// (the code 3D Slicer reads files with) reads it, in LPS coordinates.
/// ParaView 5.11's NRRD and MetaImage readers keep only the spacing (the
/// directions' lengths) and the origin as written: they drop negative,
/// permuted and oblique directions, a TransformMatrix and a RAS space, and a
/// one-voxel axis. A label map computed on what ParaView shows is put back
/// into the file's frame with this before it is written (issue 25).
struct VolumeFilePlacement
{
  std::vector<int> sizes;                      ///< per file axis, the fastest first
  std::vector<double> spacing;                 ///< per file axis
  std::array<double, 3> origin{ { 0, 0, 0 } }; ///< LPS
  std::array<double, 9> direction{ { 1, 0, 0, 0, 1, 0, 0, 0,
    1 } }; ///< row-major, column a = axis a (LPS)
  std::array<double, 3> statedOrigin{ { 0, 0,
    0 } };             ///< the origin's numbers as the file writes them
  bool stated = false; ///< the file states directions (or a transform)
  /// VTK's NRRD reader reads the rows of a left-anterior-superior (or
  /// 3D-left-handed) file bottom-up: what ParaView shows is mirrored in y.
  bool rowsReversed = false;
  std::string space; ///< the file's space ("" when it names none)
};

/// Reads the placement from a .nrrd / .nhdr or .mha / .mhd header. Returns
/// "" or why the file's placement cannot be read (not such a file, no
/// sizes, a non-spatial axis, a space other than LPS, RAS or LAS).
std::string readVolumeFilePlacement(const std::string& path, VolumeFilePlacement& placement);

/// True when the placement differs from what ParaView shows of the file
/// (identity directions in the file's own numbers, every axis kept).
bool placementDiffersFromShown(const VolumeFilePlacement& placement);

/// Puts map (computed on the image ParaView read from the file: its
/// dims, spacing and origin as map has them, identity directions) into the
/// file's frame: its sizes, spacing, LPS directions and origin, the voxels
/// in the file's order (rows put back when ParaView reversed them). Returns "" or why the image is
/// not the file's grid as ParaView reads it (then map is unchanged): another size, spacing or
/// origin (a filter resampled or cropped it between the reader and the
/// label map), or a rotated image.
std::string placeLikeFile(const VolumeFilePlacement& placement, LabelMap& map);

} // namespace gve
