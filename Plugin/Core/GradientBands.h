// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Connectivity.h"
#include "Exploration.h"
#include "LargeBuffer.h"
#include "VoxelRegions.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gve
{

/// Whether voxel region i (of e.voxelRegions()) needs its band: unless it
/// is hidden and so is every histogram region its voxels' cells are in,
/// the real transfer function cannot draw it as it is shown. A hidden
/// piece of hidden cells is drawn as the real function draws its voxels,
/// transparent, and its band would do harm: its edge (every voxel beside
/// it) sits at the top of the gradient axis, and a ray sample from there
/// to the next voxel sweeps the rows of every gradient between their two
/// levels (the Cranium's air cut in two, both pieces hidden, while the
/// steepest gradients lay at the top: the skin beside it drawn in the
/// colours of bone's boundary cells).
bool needsBand(const Exploration& e, std::size_t i);
/// What the bands written for e depend on: its membership
/// (Exploration::membershipKey) and which voxel regions need a band.
std::string bandKey(const Exploration& e);

/// The rendering bands (gve::bandValue, gve::bandShellValue) written into
/// the quantised gradient (the GradientMagnitude array the shaded rendering
/// reads as its y axis) for the voxels of voxel regions and the voxels
/// around them, with the values they replaced, so the next update (or the
/// sampler) sees the true gradients again.
class GradientBands
{
public:
  /// Puts the saved gradients back into q, the array apply() wrote
  /// (keeping the buffers for the next apply; q null: only forgets what
  /// was written). Returns whether it wrote into q.
  bool restore(std::uint16_t* q);
  /// Writes the band of every voxel region that needs one (needsBand)
  /// into its voxels and their 26-neighbours that are in no voxel region
  /// (the first region to reach a neighbour takes it), after putting the
  /// previous bands back. q holds
  /// `count` voxels of a grid of `dims`; nothing is written when they
  /// differ or there is no voxel region. Returns whether it wrote into q.
  /// Out of memory half way puts q back as it was and rethrows.
  bool apply(
    std::uint16_t* q, std::size_t count, const Exploration& e, const std::array<int, 3>& dims);
  /// Forgets the bands and frees the buffers (the gradient is not touched).
  void forget();
  /// Whether the bands of this key (bandKey) are in the array: then an
  /// update that only changed colours, or the opacity of a shown region,
  /// leaves them.
  bool holds(const std::string& key) const { return Applied && Key == key; }
  bool applied() const { return Applied; }
  /// Per band (voxel region, in the order of Exploration::voxelRegions),
  /// the sum of its shell's true quantised gradients and their number
  /// (2 values a band; zeros when no band is written): summed over the
  /// ranks, the shell's mean gradient, the row of the real transfer
  /// function its voxels take (TransferBand::shellGradient).
  std::vector<double> shellGradientSums(std::size_t bands) const;

private:
  /// Each region's band into its voxels (their old values saved, the
  /// voxels claimed); returns each region's runs.
  std::vector<std::vector<VoxelRun>> writeRegionBands(
    std::uint16_t* q, const Exploration& e, const std::array<int, 3>& dims);
  /// One region's edge: its 26-neighbours nothing has claimed yet.
  void writeEdge(std::uint16_t* q, const std::vector<VoxelRun>& runs, std::uint16_t shell,
    const std::array<int, 3>& dims);

  bool Applied = false;
  std::string Key;
  /// The regions' own voxels are their lists' (kept alive here): only the
  /// values they replaced are saved, in list order, 2 bytes a voxel.
  std::vector<VoxelList> Lists;
  LargeVector<std::uint16_t> ListSaved;
  /// The shell voxels, with the values they replaced.
  LargeVector<std::uint32_t> ShellVoxels;
  LargeVector<std::uint16_t> ShellSaved;
  /// Where each region's shell starts in ShellVoxels.
  std::vector<std::size_t> ShellStarts;
  /// Voxels that are some region's or some region's shell, a bit each, and
  /// one region's runs widened by a voxel (bit masks whose rows start on a
  /// word; kept, with their memory, for the next apply).
  LargeVector<std::uint64_t> Claimed;
  LargeVector<std::uint64_t> Widened;
};

} // namespace gve
