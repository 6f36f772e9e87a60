// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Segmentation.h"

#include <cstdint>
#include <vector>

namespace gve
{

/// How the representative point of an edge was found.
enum class EdgeOrigin : std::uint8_t
{
  Saddle,  ///< the lowest 2-fold saddle between the two cells (paper, Sec. 4)
  Boundary ///< fallback: the cells touch but no saddle joins them
};

/// Graph edge between two adjacent cells (a < b).
struct CellEdge
{
  std::int32_t a = -1;
  std::int32_t b = -1;
  std::int32_t saddleBin = -1; ///< representative point
  EdgeOrigin origin = EdgeOrigin::Saddle;
};

/// One edge per pair of adjacent cells, sorted by (a, b).
///
/// A saddle's upper link has k >= 2 pieces; each piece climbs to the cell
/// of its highest bin. The k-fold saddle is split into k-1 2-fold saddles,
/// each joining the saddle's own cell to one other piece's cell, so every
/// saddle edge joins cells that touch at the saddle.
///
/// Two cells can touch without a saddle between them (a monotone shared
/// boundary, or where empty bins cut links open). The fallback then takes
/// the highest point of their shared boundary, the lower end of the highest
/// mesh edge between them: where the two would meet first when flooding
/// from the top. Without a valley between them the persistence it gives is
/// small, so such cells merge early, which is what the missing saddle means.
std::vector<CellEdge> buildCellGraph(const Segmentation& s);

} // namespace gve
