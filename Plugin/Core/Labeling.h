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

/// The same for 16-bit labels (volumes whose histogram has at most
/// MaximumCompactLabel + 1 cells, which is every real one measured here).
void relabel(const std::int16_t* in, std::size_t count, const std::vector<std::int32_t>& table,
  std::int16_t* out);

/// Largest label relabelCompact keeps.
constexpr std::int32_t MaximumCompactLabel = 32767;

/// relabelInPlace, then the result (every table entry -1 or
/// 0..MaximumCompactLabel) as 16-bit values in the first half of the same
/// buffer, so the caller can shrink it to half: the per-voxel cell ids then
/// cost 2 bytes instead of 4, and the peak never holds both. Parallel in
/// two steps that never write a slot still to be read: one worker relabels
/// and compacts the first half front to back while the others relabel the
/// second half in place; then all compact the second half, whose 16-bit
/// slots lie in the first half's spent bytes.
/// workers: 0 for workerCount() (the tests ask for more than the machine has).
void relabelCompact(std::int32_t* labels, std::size_t count, const std::vector<std::int32_t>& table,
  unsigned workers = 0);

/// Voxels per entry of labels (entries < 0 are not counted).
std::vector<std::uint64_t> countLabels(
  const std::int32_t* labels, std::size_t count, std::size_t labelCount);

} // namespace gve
