// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace gve
{

/// Shape of a regular grid of voxels (x varies fastest), and which voxels
/// take no part in the histogram (ghosts from other MPI ranks, masked-out
/// voxels). A dimension of 1 is allowed: 2D images are flat volumes.
struct Grid
{
  std::array<int, 3> dims{ { 1, 1, 1 } };
  std::array<double, 3> spacing{ { 1.0, 1.0, 1.0 } };
  /// Optional, one byte per voxel; non-zero excludes the voxel: it gets no
  /// bin (and so no cell or region) and is not counted.
  const std::uint8_t* excluded = nullptr;
  /// Optional, one byte per voxel; non-zero voxels are binned (so they get a
  /// cell and a region) but neither counted nor used for ranges: ghost copies
  /// of voxels that another MPI piece owns and counts.
  const std::uint8_t* uncounted = nullptr;

  bool counts(std::size_t v) const { return !uncounted || !uncounted[v]; }

  /// True when none of the n voxels from first is excluded or uncounted
  /// (every row of a serial volume; all but the ghost rows of an MPI piece).
  bool plainRow(std::size_t first, std::size_t n) const
  {
    const auto none = [&](const std::uint8_t* mask)
    {
      std::uint8_t any = 0;
      for (std::size_t i = 0; mask && i < n; ++i)
      {
        any |= mask[first + i];
      }
      return any == 0;
    };
    return none(excluded) && none(uncounted);
  }

  std::size_t voxelCount() const
  {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
           static_cast<std::size_t>(dims[2]);
  }
};

/// A single-component scalar field over a Grid.
template<typename T>
struct Field
{
  const T* values = nullptr;
};

/// Per-voxel outcome counts of the binning passes.
struct VoxelTally
{
  std::uint64_t binned = 0;
  std::uint64_t nonFinite = 0;  ///< NaN or Inf in either attribute
  std::uint64_t excluded = 0;   ///< marked in Grid::excluded
  std::uint64_t outOfRange = 0; ///< outside a user-given range

  VoxelTally& operator+=(const VoxelTally& o)
  {
    binned += o.binned;
    nonFinite += o.nonFinite;
    excluded += o.excluded;
    outOfRange += o.outOfRange;
    return *this;
  }
};

struct ValueRange
{
  double min = 0.0;
  double max = 0.0;
  bool valid = false; ///< false when no voxel had a finite value

  void include(double v)
  {
    if (!valid)
    {
      min = max = v;
      valid = true;
    }
    else
    {
      min = v < min ? v : min;
      max = v > max ? v : max;
    }
  }
  void include(const ValueRange& o)
  {
    if (o.valid)
    {
      include(o.min);
      include(o.max);
    }
  }
};

} // namespace gve
