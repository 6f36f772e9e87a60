// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Segmentation.h"
#include "Weights.h"

#include <cstdint>
#include <vector>

namespace gve
{

/// How the representative point of an edge was found.
enum class EdgeOrigin : std::uint8_t
{
  Saddle,    ///< the lowest 2-fold saddle between the two cells (paper, Sec. 4)
  Boundary,  ///< fallback: the cells touch but no saddle joins them
  Background ///< the cells are only neighbours across empty bins
};

/// Which of two candidate representatives of one edge to keep: a real
/// (saddle or boundary) point before an empty-bin crossing, then the lower
/// one (paper Sec. 4: the representative saddle is the lowest) or, with
/// SaddleRule::Highest, the higher one (topological persistence: where the
/// two cells' floods meet first).
inline bool isBetterRepresentative(const std::vector<double>& heights, std::int32_t bin,
  EdgeOrigin origin, std::int32_t otherBin, EdgeOrigin otherOrigin,
  SaddleRule rule = SaddleRule::Lowest)
{
  const bool background = origin == EdgeOrigin::Background;
  const bool otherBackground = otherOrigin == EdgeOrigin::Background;
  if (background != otherBackground)
  {
    return otherBackground;
  }
  return rule == SaddleRule::Lowest ? isAbove(heights, otherBin, bin)
                                    : isAbove(heights, bin, otherBin);
}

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
///
/// Real histograms have islands: bins cut off from the rest by empty bins
/// (stray voxels, sparse materials). The paper assumes one connected
/// histogram; islands would otherwise stay regions of their own however
/// small k is. Every empty bin is therefore given to the nearest cell
/// (breadth first over the mesh), and two cells whose territories touch
/// only across empty bins get a Background edge whose representative is an
/// empty bin, height 0: their persistence is the lower maximum, so a
/// one-voxel island is absorbed at once while a real material separated by
/// a gap joins late. The graph of a non-empty histogram is then connected.
std::vector<CellEdge> buildCellGraph(
  const Segmentation& s, SaddleRule rule = SaddleRule::Lowest);

} // namespace gve
