// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gve
{

/// labels[v] = table[labels[v]] in place, -1 staying -1. Turns the bin of
/// each voxel (as the histogram passes leave it) into its cell, so the
/// per-voxel cell array is the only per-voxel state the core keeps.
void relabelInPlace(
  std::int32_t* labels, std::size_t count, const std::vector<std::int32_t>& table);

/// out[v] = table[in[v]], -1 staying -1: the region of every voxel after an
/// operation, from the fixed cell of every voxel.
void relabel(const std::int32_t* in, std::size_t count, const std::vector<std::int32_t>& table,
  std::int32_t* out);

/// Voxels per entry of labels (entries < 0 are not counted).
std::vector<std::uint64_t> countLabels(
  const std::int32_t* labels, std::size_t count, std::size_t labelCount);

} // namespace gve
