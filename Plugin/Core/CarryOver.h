// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Exploration.h"
#include "Histogram.h"
#include "PieceCentres.h"
#include "Segmentation.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gve
{

/// A region described by what it is rather than by its id, so that it can
/// be found again in the histogram of another time step or another scan.
/// Values and gradients are in data units.
struct RegionSignature
{
  std::int32_t id = -1; ///< in the exploration it was described in
  bool visible = true;
  Color color{ { 0.0, 0.0, 0.0 } };
  double opacity = 1.0;
  double share = 0.0; ///< of the binned voxels
  /// Of the binned voxels, those in its bins, with those components and
  /// refine took from it (a voxel region: its share).
  double footprint = 0.0;
  double valuePeak = 0.0;    ///< centre of its fullest bin
  double gradientPeak = 0.0; ///< (the y axis: gradient magnitude or the second array)
  double valueLow = 0.0, valueHigh = 0.0;
  double gradientLow = 0.0, gradientHigh = 0.0;
  /// How it was made: Kind::None for a region of the histogram's
  /// hierarchy; Components or Refine for a voxel region, with the region it
  /// was taken from, the operation's N or K, and its rank among the regions
  /// that operation made (0: the largest).
  Operation::Kind origin = Operation::Kind::None;
  std::int32_t parent = -1;
  std::int32_t count = 0;
  std::int32_t rank = 0;
  /// Where it lies (PieceCentre::at, shares of the grid), when the
  /// exploration it was described in could read its voxels: a voxel
  /// region, or a histogram region nothing was taken from (its cells'
  /// voxels are its own), which the carry-over then may find by place too
  /// when value x gradient does not find it.
  bool hasCentre = false;
  std::array<double, 3> centre{ { 0.0, 0.0, 0.0 } };
  /// With a centre, how far its voxels lie from it (PieceCentre::spread);
  /// a histogram region's line carries it (a voxel region's does not).
  double spread = 0.0;

  /// "region 4 (values 120-180, 12.5 % of the voxels)"
  std::string describe() const;
};

/// An exploration as a classification of value x gradient: the regions'
/// signatures and, per bin of the histogram they were made on, which
/// region holds it (an index into regions; -1 for empty bins). Voxel
/// regions (components, refine) hold no bins of their own.
struct RegionMap
{
  AxisBinning x, y;
  std::int32_t k = 0;
  std::vector<std::int32_t> labelOfBin;
  std::vector<RegionSignature> regions;
  /// Voxels per value bin of the histogram it was made on: its materials'
  /// peaks, to follow them when they drift (empty: not known, no drift).
  std::vector<double> marginal;
  /// Voxels per gradient (y) bin: how the gradients scale between volumes
  /// (noise, blur), to follow materials whose spread changed.
  std::vector<double> gradientMarginal;
};

/// The regions of exploration e over the histogram h it was made on.
/// Collective under MPI (where the regions lie, voxelRegionCentres and
/// cellPlaces).
RegionMap describeRegions(const Histogram2D& h, const Segmentation& s, const Exploration& e);
/// The same with the places of e's voxel regions (in id order) and of its
/// cells already known: voxelRegionCentres(e, voxelRegionIds(e)), which
/// reads every voxel of them, kept by the caller while the regions' voxels
/// stay the same, and cellPlaces(e), kept while the analysis does.
RegionMap describeRegions(const Histogram2D& h, const Segmentation& s, const Exploration& e,
  const std::optional<std::vector<PieceCentre>>& centres,
  const std::optional<CellPlaces>& places = std::nullopt);

/// The map as text (one line per region, one per histogram row, run-length
/// coded): what the exploration file and the filter's properties carry.
std::string formatRegionMap(const RegionMap& map);
/// Reads formatRegionMap's text; checks every number and count (the text
/// comes from files and scripts), and on failure returns nothing and says
/// why in error.
std::optional<RegionMap> parseRegionMap(const std::string& text, std::string& error);

/// What a carry-over did.
struct CarryOverResult
{
  /// The operation lines it applied to the exploration, in order.
  std::vector<std::string> lines;
  /// (id in the saved exploration, region of this one): every region the
  /// saved region's appearance went to.
  std::vector<std::pair<std::int32_t, std::int32_t>> matches;
  /// Saved regions found nowhere here, each with the reason.
  std::vector<std::string> unmatched;
  /// Regions here with no counterpart in the saved exploration (they keep
  /// their start appearance).
  std::vector<std::int32_t> unclaimed;
};

/// Purity below which a region of the new hierarchy is split further: a
/// region whose histogram voxels lie at least this much in one saved
/// look's part of value x gradient takes that look. Re-chosen in session
/// 19 with the rules below (CarryOverCrowdRatio, CarryOverLeastClaim) on
/// the phantom family (0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.98: 560, 552,
/// 543, 539, 527, 506, 472 of 688 structures carried; below 0.8 a family
/// test loses the thin plate), checked on Cranium <-> headsq (0.85 against
/// 0.95: bone 0.859 -> 0.789 and 0.766 -> 0.800, soft tissue 0.925 ->
/// 0.912 and 0.939 -> 0.945: a trade between the directions, the worse
/// bone better); docs/carry-over.md.
constexpr double CarryOverPurity = 0.85;

/// The bins of a cell that vote for the saved region they map to: those
/// holding at least this share of the cell's peak bin. Noise spreads a
/// cell's tails differently in two scans (a noisier one's run into the
/// neighbouring materials' parts of the saved map), its dense part stays
/// where its material is. Chosen on the phantom family (0, 0.35, 0.5, 0.65:
/// 283, 292, 296, 293 of 688 structures carried), checked on Cranium <->
/// headsq, where 0.5 loses nothing and 0.65 lowers headsq -> Cranium bone
/// (docs/carry-over.md).
constexpr double CarryOverVotingShare = 0.5;

/// How much larger or smaller than the saved one (share of the voxels) a
/// piece that components or refine makes again may be and still take its
/// look.
constexpr double CarryOverSizeRatio = 4.0;

/// A visible saved region whose part of value x gradient holds here more
/// than this many times the share of the voxels it held is not here
/// either: its part is another material's here (a small region on a noisy
/// scan's boundary arc reaching down to the air's values, which a cleaner
/// scan's air fills; a `components` parent's remainder, whose pieces are
/// then sought where it lay). Chosen on the phantom family with the
/// by-product pieces as candidates, before CarryOverLeastClaim (10, 15,
/// 20, 30, 40: 472, 487, 489, 491, 490 of 688 structures carried; none:
/// 433), checked on Cranium <-> headsq (unchanged); docs/carry-over.md.
constexpr double CarryOverCrowdRatio = 20.0;

/// A region here takes the look of the saved class holding most of its
/// voxels only when that class holds at least this share of them counted
/// with those lying where saved regions not here lay; otherwise it keeps
/// its start look (unclaimed): when a crowded saved region's votes go, the
/// region they filled would otherwise take whatever small look is left (a
/// 40,826-voxel region dressed as a 0.09 % region of the dense core).
/// Chosen on the phantom family (0.1, 0.15-0.4, 0.5: 505, 506, 503 of 688;
/// none: 489), checked on Cranium <-> headsq (unchanged); docs/carry-over.md.
constexpr double CarryOverLeastClaim = 0.25;

/// In the second pass, a saved parent's pieces are sought, beyond the
/// largest regions holding its part of value x gradient, in every region
/// lying mostly there: this share of its voxels (counted with those where
/// saved regions not here lay) in the parent's part. A noisy scan's
/// `components` parent spreads over the boundary arcs, and is not here as
/// a whole; a clean scan may hold the side object and its twin in a small
/// region of their own that holds little of that part. Chosen on the
/// phantom family (0.2, 0.3-0.5, 0.6, 0.7: 547, 548, 547, 545 of 688
/// structures carried; none: 539), checked on Cranium <-> headsq
/// (docs/carry-over.md).
constexpr double CarryOverMostlyWithin = 0.5;

/// A region left unclaimed that lies mostly (CarryOverMostlyWithin) where a
/// saved `components` parent not here lay takes the look of that parent's
/// largest piece when the piece held at least this share of the parent's
/// voxels (its footprint) and was found here: the rest of that material
/// lies there (a clean scan's shell in several regions, one of which gave
/// the piece).
/// Chosen on the phantom family (0.5, 0.6, 0.75, 0.9: 567, 568, 568, 568 of
/// 688 structures carried; none: 565); the CT pair has no pieces
/// (docs/carry-over.md).
constexpr double CarryOverDominantPiece = 0.75;

/// How far (a share of the grid along each axis, PieceCentre) a piece that
/// components makes again may lie from where the saved piece lay and still
/// take its look; the nearest of a similar size (CarryOverSizeRatio) does.
/// Re-chosen in session 20 (0.25 before): a clean scan's plate piece whose
/// counterpart here lies in a region of another look took the dense core
/// 0.15-0.25 of the grid away. On the phantom family 0.03 to 0.15: 565 of
/// 688 structures carried, 0.2 and 0.25: 560, 0.3: 558; the largest of the
/// flat range, since the family's structures lie at one place in every
/// member and cannot say how far a structure may move between two scans
/// (the time series' pieces stay within it: docs/carry-over.md).
constexpr double CarryOverPieceShift = 0.15;
/// A found piece's other parts: the untaken pieces of the other regions
/// searched that lie within this share of the grid of it, in regions that
/// took its parent's look or none (or smaller than their region's largest
/// piece, which took the region's look) and that no other saved piece
/// could take (within CarryOverPieceShift and CarryOverSizeRatio), take its
/// look too. A clean scan's histogram cuts an object's outer voxels
/// (blurred towards the air) or the tail of its noise into a region of its
/// own, at the same place as the object's body (the side object's outer
/// layer, a quarter of its voxels, in 72^3 noise 3). Chosen on the phantom
/// family with the gradients scaled by their medians (0.003, 0.006-0.02,
/// 0.05-0.1, 0.15: 575, 576, 575, 568 of 688 structures carried, without
/// the smaller pieces of regions of another look, which then gave 578;
/// none: 568; at 0.02, also pieces another saved piece could take: 535,
/// the interior then goes to the shell around it; also in regions of
/// another look: 553; both: 509); with CarryOverGradientQuantile: none
/// 576, without the smaller pieces 584, both 586; at 591: 0.006 / 0.05:
/// 591 / 589. Checked on the time series and the CT pair
/// (docs/carry-over.md). Since session 22 also a region's largest piece
/// when it lies farther than CarryOverPieceShift from where the histogram
/// region whose look its region took lay (the map gives that place): 600 ->
/// 602 (the twin from 80^3 noise 6 to 64^3 and 96^3 noise 4; 0.05 to 0.3
/// alike).
constexpr double CarryOverSamePlace = 0.02;
/// An object's outer layer (since session 25): after a saved piece is
/// found (its body, at most CarryOverLayerPiece of the voxels), each
/// histogram region holding CarryOverLayerWrap of the voxels beside the
/// body (a face neighbour in it), with the parent's look or none, is cut
/// into 26-connected pieces (`components t N 26`, N at most
/// CarryOverLayerRanks: each is a region made, with a band of the 30 the
/// rendering has), and those with CarryOverLayerTouch of their voxels
/// beside the body take its look. A noisier scan's cut puts an object's
/// partial-volume voxels in a boundary region of their own, with its
/// twin's; face-connected, a one-voxel layer on a slant breaks into dozens
/// of pieces of 10 to 30 voxels around the body (the side object from
/// 64^3 noise 10 to 72^3 noise 3: a quarter of its voxels, F1 0.84). On the
/// phantom family (602 of 688 structures carried without the rule): ranks
/// 1 / 2 / 3 / 5 / 8: 622 / 622 / 620 / 621 / 620; the share of the voxels
/// beside the body 0.05 / 0.1 / 0.2 / 0.3: 622 / 622 / 622 / 619; touch
/// 0.3 / 0.5 / 0.7: 622 each; the body at most 0.3 % / 1 % / 3 % / 10 % /
/// any share of the voxels: 621 / 622 / 622 / 608 / 576 (a shell or the air
/// touches most of every small piece beside it). Also tried (session 25):
/// the same with the face-connected pieces the search already had (614;
/// 616 with the wrapping regions), and 26-connected pieces for every
/// `components` the carry runs (576: the saved pieces were cut by faces).
constexpr double CarryOverLayerWrap = 0.1;
constexpr double CarryOverLayerTouch = 0.5;
constexpr double CarryOverLayerPiece = 0.01;
constexpr std::int32_t CarryOverLayerRanks = 2;
/// How much more or less spread (PieceCentre::spread) than a saved
/// histogram region a piece may be and still take its look when the
/// region is sought by place (its part of value x gradient found nothing
/// here): a region scattered over several objects' boundaries has its
/// centre between them, where another object's piece may lie (the time
/// series' step 1: a boundary region of step 0, spread 0.31, took a piece
/// of the side object's, spread 0.15; AnExplorationFollowsATimeSeries). On
/// the phantom family 1.2, 1.5, 2, 3, none: 598, 600, 602, 602, 602 of 688
/// structures carried; from 2 on the time series fails (at step 10: a
/// ratio of 1.98 taken).
constexpr double CarryOverSpreadRatio = 1.5;
/// Among how many of the regions a saved piece's parent went to (the
/// largest), and among how many of each one's largest pieces, it is sought.
constexpr std::size_t CarryOverPieceParents = 4;
constexpr std::int32_t CarryOverTrialPieces = 8;

/// Gradients are mapped onto the saved ones by the ratio of this quantile
/// of the two gradient marginals: their upper tail, the boundaries between
/// materials that the saved map's arcs are made of. The median (0.5, until
/// session 21) is the background's noise (the air is 79 % of a phantom's
/// voxels, with twice the materials' noise), and scaled a noisier scan's
/// gradients as if its boundaries were as much steeper as its air is
/// noisier (from 64^3 noise 4 the side object, its twin and the thin plate
/// of 128^3 noise 5 fell in one region of the plate's look). Chosen on the
/// phantom family (0.5, 0.7, 0.8, 0.9, 0.95, 0.98: 578, 580, 578, 583,
/// 586, 587 of 688 structures carried; no scale: 579; at 591, with the
/// carved-region rule: 0.9 / 0.98: 587 / 590); checked on the CT pair
/// (Cranium <-> headsq bone 0.789 / 0.800 -> 0.838 / 0.853, soft tissue
/// 0.912 / 0.945 -> 0.922 / 0.939; docs/carry-over.md).
constexpr double CarryOverGradientQuantile = 0.95;

/// How far (a share of the saved value range) a material's peak may have
/// drifted and still be paired with its saved peak (alignPeaks).
constexpr double CarryOverMaxDrift = 0.15;

/// Carries a saved exploration to another volume's histogram: every bin of
/// h is looked up, by its centre in data units moved by the drift of the
/// materials' peaks (the saved and the new value marginal's peaks paired
/// in order after a common calibration offset, alignPeaksWithOffset; the
/// gradients scaled by the ratio of the two gradient marginals' upper
/// tails, CarryOverGradientQuantile), in the saved map (empty
/// saved bins take the nearest saved region within a few bins, so a peak
/// that moved a little is still found); each region of e is split while it
/// holds a mix of saved regions (below CarryOverPurity) and can still be
/// split; each region then takes the colour, opacity and visibility of the
/// saved region that holds most of it (unless it lies mostly where saved
/// regions not here lay, CarryOverLeastClaim). A saved components piece
/// whose map says where it lay takes the nearest piece of a similar size among the
/// largest pieces of the regions its parent went to, or among the pieces
/// earlier runs made on the way (carryPiecesByPlace), and, when not found
/// so, among the pieces of the regions holding or lying mostly in its
/// parent's part of value x gradient (CarryOverMostlyWithin; the regions
/// left unclaimed there then take the parent's dominant piece's look,
/// CarryOverDominantPiece); a saved region whose
/// part here holds far fewer (CarryOverSizeRatio) or, visible, far more
/// (CarryOverCrowdRatio) voxels than it held is not here;
/// other voxel regions' operations are re-run, with their N or K, on the
/// region matched to their saved parent (the largest if several), their
/// pieces taken by rank. Collective under MPI (every rank carries, and
/// decides from what every rank knows alike). e must be fresh (no
/// operations); the result's lines
/// are applied to it. Saved regions left without a region are named in
/// unmatched: nothing is re-targeted silently.
CarryOverResult carryOver(
  const RegionMap& saved, const Histogram2D& h, const Segmentation& s, Exploration& e);

} // namespace gve
