// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace gve
{

/// Which factors multiply the persistence (paper Sec. 4.1, eq. 5).
/// All off reproduces Wang et al.'s persistence-only criterion.
struct WeightOptions
{
  bool useHeight = true;   ///< w1
  bool useArea = true;     ///< w2
  bool useDistance = true; ///< w3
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
