// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Exploration.h"
#include "Hierarchy.h"
#include "Segmentation.h"

#include <cstdint>
#include <vector>

namespace gve
{

/// How the exploration starts.
enum class StartMode
{
  Opaque,   ///< the paper: every region visible at opacity 1
  Suggested ///< background hidden, the others translucent (suggestStart)
};

/// Opacities that show something at the first Apply (the paper leaves them
/// to the user and suggests the hierarchy could guide them, Sec. 8).
///
/// Over the k initial regions:
/// - the background, the region whose peak has the lowest value among those
///   holding at least 10 % of the voxels (air in a CT, the dark surround of
///   an MRI), starts deleted (unless it is the only region); one restore
///   brings it back;
/// - every other region gets the opacity per voxel at which a ray crossing
///   its typical depth L = cbrt(voxels) absorbs T: 1 - (1 - T)^(1 / L), with
///   T rising with the rank of the region's peak value from 0.5 (lowest)
///   to 0.995 (highest). Large low-value regions (soft tissue) become a veil,
///   small dense ones (bone, metal) nearly opaque: the CT convention.
/// The values are per cell (each cell takes its region's), so a later
/// split gives both halves the parent's opacity.
StartAppearance suggestStart(const Hierarchy& hierarchy, const std::vector<Cell>& cells, int nx,
  std::int32_t k, StartMode mode);

} // namespace gve
