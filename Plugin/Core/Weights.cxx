// SPDX-License-Identifier: BSD-3-Clause
#include "Weights.h"

#include <algorithm>

namespace gve
{
double balanceFactor(double a, double b)
{
  const double lo = std::min(a, b);
  const double hi = std::max(a, b);
  return hi > 0.0 ? 1.0 + lo / hi : 2.0;
}

EdgeWeight computeWeight(const JoinCandidate& c, const WeightOptions& options)
{
  EdgeWeight w;
  w.persistence = std::max(0.0, std::min(c.maximumHeightA, c.maximumHeightB) - c.saddleHeight);
  if (options.useHeight)
  {
    w.w1 = balanceFactor(c.maximumHeightA, c.maximumHeightB);
  }
  if (options.useArea)
  {
    w.w2 = balanceFactor(c.areaA, c.areaB);
  }
  if (options.useDistance && c.diagonal > 0.0)
  {
    w.w3 = 1.0 + c.maximumDistance / c.diagonal;
  }
  w.total = w.persistence * w.w1 * w.w2 * w.w3;
  return w;
}

} // namespace gve
