// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Hierarchy.h"
#include "VoxelRegions.h"

#include <cstdint>
#include <string>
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

/// The best region of an exploration state for one structure.
struct RegionMatch
{
  std::int32_t region = -1; ///< best F1
  double f1 = 0.0;
  std::int32_t holder = -1; ///< the region holding most of the structure
};

/// F1 of every region against structure s (scored voxels only; labels -1
/// are not scored), the best one and the one holding most of s.
RegionMatch matchStructure(const std::vector<std::int32_t>& regionOfVoxel,
  const std::uint8_t* truth, const std::uint8_t* scored, int structure);

/// How few operations of any kind reach a structure.
struct OperationScore
{
  int operations = -1;            ///< -1: not within the search depth
  double f1 = 0.0;                ///< of the best region at the end
  std::vector<std::string> lines; ///< the sequence found
};

/// Fewest operations from the k-cut (split, components R 1 or 2, refine R
/// 2 or 3, each on the region holding most of the structure or on the best
/// match) until one region matches structure s with F1 >= threshold: a beam
/// search (width 4) up to maxOperations deep. Operation lines go through
/// gve::Exploration, exactly as the filter applies them.
OperationScore scoreOperations(const Hierarchy& hierarchy, std::int32_t k, const VoxelAccess& access,
  const std::uint8_t* truth, const std::uint8_t* scored, int structure, int maxOperations = 3,
  double threshold = 0.9);

} // namespace gve
