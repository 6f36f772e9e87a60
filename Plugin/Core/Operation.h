// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Palette.h"

#include <cstdint>
#include <optional>
#include <string>

namespace gve
{

/// One exploration step, written as a line of text:
///   split R | join R | delete R | restore R | color R r g b | opacity R a
///   components R [N] | refine R [K]
/// R is a region id (a histogram region: the id of its cell with the highest
/// maximum; a region made by components or refine: an id above every cell
/// id); colour components and opacity are in [0, 1]. components moves the N
/// largest 3D connected pieces of R (6-neighbours; default 1) into regions of
/// their own; refine cuts R's own histogram into K regions (default 2), the
/// largest staying R. Blank lines and '#' comments are allowed and do
/// nothing.
struct Operation
{
  enum class Kind
  {
    None, ///< blank or comment
    Split,
    Join,
    Delete,
    Restore,
    SetColor,
    SetOpacity,
    Components,
    Refine
  };
  Kind kind = Kind::None;
  std::int32_t region = -1;
  Color color{ { 0.0, 0.0, 0.0 } };
  double opacity = 1.0;
  std::int32_t count = 1; ///< N of components, K of refine
  /// Which neighbours join a voxel to a piece for components: 6 (faces,
  /// the default a user's line has) or 26 (faces, edges and corners).
  std::int32_t connectivity = 6;

  /// Whether the operation reads the voxels (components, refine) rather
  /// than only the histogram.
  bool readsVoxels() const { return kind == Kind::Components || kind == Kind::Refine; }

  /// The canonical text of the operation (what parse reads back).
  std::string toString() const;
};

/// Parses one line; on failure returns nothing and sets error to the reason.
/// The largest N or K a line may ask for: every region these operations
/// make needs a band of its own in the region transfer function, and there
/// are 30 in all (VoxelRegions.h).
constexpr std::int32_t MaxOperationCount = 30;

std::optional<Operation> parseOperation(const std::string& line, std::string& error);

} // namespace gve
