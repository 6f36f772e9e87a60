// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Hierarchy.h"

#include <cstdint>
#include <vector>

namespace gve
{

/// How well the hierarchy lets a user isolate one ground-truth structure.
struct StructureScore
{
  int splits = -1;  ///< fewest splits from the k-cut to a region matching it; -1: never
  int deletes = -1; ///< deletes then needed to leave only that region visible
  double f1 = 0.0;  ///< F1 of the best region found (over scored voxels)
};

/// For each structure s (labels 1..structureCount; 0 is the rest), the fewest
/// splits, following the paper's split semantics (a split undoes the latest
/// join still in effect in a region), after which one region matches s with
/// F1 >= threshold, and the deletes then needed to leave it alone. Voxels
/// with scored[v] == 0 (e.g. near material borders, where partial volume
/// makes the truth ambiguous) and voxels without a cell are not scored.
std::vector<StructureScore> scoreHierarchy(const Hierarchy& hierarchy, std::int32_t k,
  const std::int32_t* cellOfVoxel, const std::uint8_t* truth, const std::uint8_t* scored,
  std::size_t voxelCount, int structureCount, double threshold = 0.9);

} // namespace gve

namespace gve
{

/// For each structure, the best F1 any union of histogram cells reaches (the
/// most a 2D-histogram classification can do, whatever the hierarchy): the
/// best prefix of the cells sorted by their share of the structure, which
/// is optimal for F1 over unions of disjoint cells.
std::vector<double> reachableF1(std::int32_t cellCount, const std::int32_t* cellOfVoxel,
  const std::uint8_t* truth, const std::uint8_t* scored, std::size_t voxelCount,
  int structureCount);

/// Shape of the split tree of a hierarchy (paper Sec. 4.2 aims for a
/// balanced tree: the shallower, the fewer splits an exploration needs).
struct HierarchyShape
{
  int height = 0;             ///< most splits from the root down to a single cell
  double meanLeafDepth = 0.0; ///< mean splits down to each cell
  int leaves = 0;             ///< cells under the roots
  int roots = 0;              ///< connected components
};

HierarchyShape hierarchyShape(const Hierarchy& hierarchy);

} // namespace gve
