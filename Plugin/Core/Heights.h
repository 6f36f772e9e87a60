// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <vector>

namespace gve
{

enum class HeightScale
{
  Linear, ///< raw counts
  Log     ///< log(1 + count): keeps sparse materials from vanishing beside air
};

struct HeightOptions
{
  HeightScale scale = HeightScale::Log;
  double smoothingSigma = 0.0; ///< Gaussian sigma in bins; 0 disables smoothing
};

/// Height of each bin; empty bins (count 0) get height 0 and stay empty:
/// smoothing never turns background into part of a cell.
std::vector<double> computeHeights(
  const std::vector<std::uint64_t>& counts, int nx, int ny, const HeightOptions& options);

} // namespace gve
