// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>

namespace gve
{

/// Where the voxels are in space: index (i, j, k) lies at
/// origin + direction * (index * spacing), as vtkImageData places it.
struct ImageGeometry
{
  std::array<double, 3> origin{ { 0, 0, 0 } };
  std::array<double, 3> spacing{ { 1, 1, 1 } };
  std::array<double, 9> direction{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };

  std::array<double, 3> point(const std::array<double, 3>& index) const;
  /// The inverse of point: the continuous structured index of a world
  /// point, or (offset false) the index step of a world vector; false when
  /// the direction matrix or a spacing is singular.
  bool index(
    const std::array<double, 3>& world, std::array<double, 3>& index, bool offset = true) const;
  /// World bounds (xmin, xmax, ...) of an index box (imin, imax, ...).
  std::array<double, 6> worldBounds(const std::array<int, 6>& indexBox) const;
  /// The volume of one voxel.
  double voxelVolume() const;
};

} // namespace gve
