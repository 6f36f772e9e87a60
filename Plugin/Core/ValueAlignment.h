// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Binning.h"
#include "Histogram.h"

#include <utility>
#include <vector>

namespace gve
{

/// A material's peak in a value histogram.
struct MarginalPeak
{
  double value = 0.0;     ///< data units
  double logHeight = 0.0; ///< log(1 + count) of the smoothed marginal there
  /// In the axis' first or last bin: the values clipped there (a type's
  /// or a detector's limit) pile up into a peak that is not where the
  /// material's values lie.
  bool atEnd = false;
};

/// The histogram's voxels per value bin (summed over the y axis).
std::vector<double> valueMarginal(const Histogram2D& h);

/// The histogram's voxels per y bin (summed over the values).
std::vector<double> gradientMarginal(const Histogram2D& h);

/// The value below which the share q (0 to 1) of a marginal's voxels lie,
/// in data units (0 for an empty one): 0.5 its median.
double marginalQuantile(const std::vector<double>& counts, const AxisBinning& axis, double q);

/// The peaks of a value marginal: maxima of log(1 + counts) smoothed over
/// 1.5 % of the bins that stand at least 0.5 above the deeper of the two
/// valleys beside them (a factor of 1.65 in counts), so noise wiggles on a
/// material's slope are no peaks.
std::vector<MarginalPeak> marginalPeaks(const std::vector<double>& counts, const AxisBinning& x);

/// A monotone piecewise-linear map of values through knots (from, to),
/// shifted by the nearest knot's offset outside them; the identity without
/// knots.
struct ValueWarp
{
  std::vector<std::pair<double, double>> knots; ///< ascending in both

  double operator()(double v) const;
};

/// Pairs the peaks of two marginals in value order (an edit distance:
/// a pair costs its shift over maxShift squared plus a tenth of its log
/// height difference squared, a peak left unpaired costs 1, no pair
/// shifts by more than maxShift) and returns the map from `from`'s values
/// to `to`'s through the pairs: the drift of each material between two
/// time steps or two scans, however the materials' proportions changed.
/// A pair with one peak at its axis' end and the other not pairs the
/// material but gives no knot: a noisy scan's air clipped at 0 against a
/// cleaner scan's air at 20 would otherwise shift every value below the
/// next pair by 20 (the phantom family: 548 -> 560 of 688 structures
/// carried when such pairs stopped giving knots; docs/carry-over.md). Two
/// peaks both at the end (the air at the bottom of two CTs' ranges) do.
ValueWarp alignPeaks(
  const std::vector<MarginalPeak>& from, const std::vector<MarginalPeak>& to, double maxShift);

/// alignPeaks, or alignPeaks after a calibration offset when that pairs
/// clearly more peaks (two more, or two where no offset pairs fewer than
/// two): every difference between a peak of `from` and one of `to` is
/// tried, the pairing that pairs the most peaks (then the cheapest, then
/// the smallest offset) wins. Two scans whose values differ by a constant
/// (CT in Hounsfield units against raw units = HU + 1024) are then paired
/// material by material. An offset whose pairs give no knot is kept as a
/// shift of every value.
ValueWarp alignPeaksWithOffset(
  const std::vector<MarginalPeak>& from, const std::vector<MarginalPeak>& to, double maxShift);

} // namespace gve
