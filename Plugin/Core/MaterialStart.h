// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Exploration.h"
#include "Hierarchy.h"
#include "Segmentation.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// The start a volume nobody tuned the defaults on gets (StartMode::Materials):
/// its first regions keep every material apart from the background, and its
/// first picture shows every visible region. Two stages, because the second
/// reads the voxels (the filter reduces its counts over MPI ranks between them):
///
/// 1. planMaterialStart, from the histogram alone. The k-cut's background
///    candidate (the largest region holding >= 10 % of the voxels whose
///    peak value lies below Otsu's threshold of the value histogram) is
///    hidden only when it is one material, and with it the regions whose
///    peak lies below its own (padding outside a scanner's field of view) or
///    that lie within the air's value range (more air). In value x gradient the
///    partial-volume arc from the air to a material is a ridge the hierarchy
///    joins early, so the k-cut's lowest region can hold the air and a thin
///    wall and an object's rim above it (a pot on foam, measured: 79 % of the
///    foreground hidden). The plan undoes, one at a time, the join inside
///    that region whose absorbed part holds the most voxels above the air's
///    value range (less the air voxels it would take along), while more than
///    0.5 % of the region's voxels lie above that range and such a part takes
///    at least 0.5 % of them (at most 8 joins); each undone join's part
///    becomes a visible region of its own. A region still more than 5 %
///    above the range is a mix, not background: nothing is hidden.
///    The air's range: the region's value marginal from its peak to where
///    it falls below 1 % of the peak (the noise of one material), capped at
///    Otsu's threshold (a material close above the air keeps it higher).
///    Then every visible region holding >= 5 % of the voxels is checked for
///    a second material: its main material's range is its value marginal's
///    peak widened by 3 half widths at half maximum on each side, and when
///    more than 5 % of its voxels lie outside it, the joins inside it whose
///    parts take those voxels apart are undone the same way (while more
///    than 5 % lie outside; parts of at least 3 % of the region). A CT's
///    bone has no histogram peak of its own (headsq: a plateau of values
///    above the soft tissue's peak) and the k-cut joined it into the soft
///    tissue's region, which a first picture shows as a faint veil.
/// 2. materialStart, with each region's mean chord (voxels crossed by an
///    axis-aligned ray, countRunStarts): every visible region's opacity per
///    unit distance makes a ray crossing its chord absorb a share chosen so
///    each of the m visible regions, nested by value (the lowest outermost,
///    as in CT), takes an equal share of the picture's accumulated opacity:
///    the i-th lowest absorbs 1 / (m - i), at least 0.55 (equal shares of
///    many regions left the outer ones a faint veil), the densest 0.995.
///    Shells and plates (a skull, a pot's wall) are a few voxels thick, so
///    they get a high opacity per voxel; the cube root of the voxel count
///    (StartMode::Suggested) took them for blocks and left them faint.

struct MaterialStartPlan
{
  std::vector<std::int32_t> openJoins;    ///< joins of the k-cut left undone
  std::vector<std::int32_t> regionOfCell; ///< the start's region of each cell
  std::int32_t background = -1;           ///< the region hidden at start, or -1
  /// Regions hidden with the background: those whose peak value lies below
  /// its own (a scanner's padding outside its field of view) and those with
  /// at most 0.5 % of their voxels above the air's range (more air).
  std::vector<std::int32_t> alsoHidden;
  int airTopBin = -1; ///< the top of the air's value range (bins)

  bool hides(std::int32_t region) const
  {
    return region >= 0 && (region == background || std::find(alsoHidden.begin(), alsoHidden.end(),
                                                     region) != alsoHidden.end());
  }
};

/// Otsu's threshold of a histogram: the first bin of the upper class (the
/// split that maximises the between-class variance); histogram.size() when
/// it has fewer than two non-empty bins.
int otsuThreshold(const std::vector<double>& histogram);

/// Stage 1 (histogram only: equal on every MPI rank). counts and cellOfBin
/// are the histogram's (nx * ny); an inconsistent input gives the k-cut
/// with no background.
MaterialStartPlan planMaterialStart(const Hierarchy& hierarchy, const std::vector<Cell>& cells,
  const std::vector<std::uint64_t>& counts, const std::vector<std::int32_t>& cellOfBin, int nx,
  std::int32_t k);

/// Per region id (regionOfCell's values) and axis, index 3 * r + axis: how
/// many of the counted voxels begin a run of their region along that axis
/// (the voxel before it along the axis is outside the grid or in another
/// region). Voxels of no cell (-1) belong to no region. counted: [lo, hi) per
/// axis of the voxels this process counts (with MPI pieces, its own box, the
/// grid holding the neighbour planes): the sums over ranks are the
/// one-process counts.
std::vector<std::uint64_t> countRunStarts(const VoxelAccess& access,
  const std::vector<std::int32_t>& regionOfCell, const std::array<int, 6>& counted);

/// Stage 2: the start appearance from the plan and the reduced run starts.
/// stepRatio[axis]: that axis's spacing over the opacity unit distance (the
/// smallest spacing), so chords are counted in unit distances.
StartAppearance materialStart(const MaterialStartPlan& plan, const std::vector<Cell>& cells, int nx,
  const std::vector<std::uint64_t>& runStarts, const std::array<double, 3>& stepRatio);

} // namespace gve
