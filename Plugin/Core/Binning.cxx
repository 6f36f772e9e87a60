// SPDX-License-Identifier: BSD-3-Clause
#include "Binning.h"

#include <algorithm>

namespace gve
{

AxisBinning AxisBinning::fromRange(double min, double max, int requestedBins, bool integerValued)
{
  AxisBinning b;
  requestedBins = std::max(1, requestedBins);
  if (!(max > min))
  {
    b.bins = 1;
    b.origin = integerValued ? min - 0.5 : min;
    b.width = 1.0;
    return b;
  }
  if (integerValued)
  {
    const double values = std::floor(max) - std::ceil(min) + 1.0;
    const double perBin = std::max(1.0, std::ceil(values / requestedBins));
    b.width = perBin;
    b.bins = static_cast<int>(std::ceil(values / perBin));
    b.origin = std::ceil(min) - 0.5;
    return b;
  }
  b.bins = requestedBins;
  b.origin = min;
  // Divided first, so a range wider than the largest double (values near
  // +-1.7e308) still gets finite bins.
  b.width = max / requestedBins - min / requestedBins;
  if (!(b.width > 0.0))
  {
    // A range so narrow its bins would underflow to zero: one bin.
    b.bins = 1;
    b.width = max - min > 0.0 ? max - min : 1.0;
  }
  return b;
}

} // namespace gve
