// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>

namespace gve
{

/// Which saddle represents two adjacent cells.
enum class SaddleRule : std::uint8_t
{
  Lowest, ///< the paper (Sec. 4): the lowest shared saddle
  Highest ///< topological persistence (Wang et al., TTK): where the two cells meet first
};

/// Everything the join order depends on. Factors: which ones multiply the
/// persistence (paper Sec. 4.1, eq. 5); all off reproduces Wang et al.'s
/// persistence-only criterion. The defaults are the paper's; the filter's
/// defaults are chosen by measurement (docs/exploration-quality.md).
struct WeightOptions
{
  bool useHeight = true;   ///< w1
  bool useArea = true;     ///< w2
  bool useDistance = true; ///< w3
  SaddleRule saddle = SaddleRule::Lowest;
  /// Noise tier: a cell holding fewer than this fraction of the voxels, or
  /// whose peak bin holds fewer than noisePeakCount voxels, is joined to
  /// its nearest neighbour (closest maximum) before any other join; 0
  /// turns each criterion off.
  double noiseFraction = 0.0;
  int noisePeakCount = 0;

  bool hasNoiseTier() const { return noiseFraction > 0.0 || noisePeakCount > 0; }
};

/// What the weight of a candidate join depends on.
struct JoinCandidate
{
  double maximumHeightA = 0.0;
  double maximumHeightB = 0.0;
  double saddleHeight = 0.0;
  double areaA = 0.0;
  double areaB = 0.0;
  double maximumDistance = 0.0; ///< between the two maxima, in bins
  double diagonal = 0.0;        ///< of the histogram, in bins
};

struct EdgeWeight
{
  double persistence = 0.0;
  double w1 = 1.0;
  double w2 = 1.0;
  double w3 = 1.0;
  double total = 0.0;
};

/// persistence = min(h_max) - h_saddle (eq. 1);
/// w1 = 1 + h_low / h_high (eq. 2: the printed h_i/h_i is a misprint; the
///      text's range [1, 2] and its intent need the ratio of the two maxima);
/// w2 = 1 + A_small / A_large (eq. 3); w3 = 1 + dist / diagonal (eq. 4).
/// A disabled factor is 1.
EdgeWeight computeWeight(const JoinCandidate& c, const WeightOptions& options);

/// 1 + smaller / larger, in [1, 2] (2 when both are 0): w1 and w2.
double balanceFactor(double a, double b);

} // namespace gve
