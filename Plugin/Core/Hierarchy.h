// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "CellGraph.h"
#include "Segmentation.h"
#include "Weights.h"

#include <cstdint>
#include <vector>

namespace gve
{

/// One join of the modified Kruskal: the cell with the higher maximum keeps
/// its id, the other is absorbed.
struct Join
{
  std::int32_t kept = -1;
  std::int32_t absorbed = -1;
  std::int32_t saddleBin = -1;
  EdgeWeight weight;
};

/// The complete merge history, down to one root per connected component of
/// the cell graph, so any k is a prefix of it.
struct Hierarchy
{
  std::int32_t cellCount = 0;
  std::vector<Join> joins;

  /// Joins applied in the k-cut: the first n - k, or all of them when the
  /// cell graph has more than k connected components.
  std::int32_t joinsForRegions(std::int32_t k) const;
  /// Connected components of the cell graph (regions when everything is joined).
  std::int32_t componentCount() const
  {
    return cellCount - static_cast<std::int32_t>(joins.size());
  }
};

/// Kruskal with dynamic weights (paper Sec. 4.2). After each join the kept
/// cell's area grows, its edges to the absorbed cell's neighbours keep the
/// lower representative saddle, and the weights of all its edges are
/// recomputed. w2 can fall when a cell grows past a neighbour's area, so
/// the queue (an indexed heap) re-keys edges in both directions in place,
/// instead of relying on the paper's claim that weights only rise.
/// Ties are broken by (a, b) cell ids, so the result is deterministic.
Hierarchy buildHierarchy(
  const Segmentation& s, const std::vector<CellEdge>& edges, const WeightOptions& options);

} // namespace gve
