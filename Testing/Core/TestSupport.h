// SPDX-License-Identifier: BSD-3-Clause
// Synthetic inputs shared by the core tests and the benchmark.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace gve::testing
{

struct Bump
{
  double x, y;   ///< centre, in bins
  double height; ///< peak height
  double sigma;  ///< in bins
};

/// Heights of a sum of Gaussians on an nx*ny grid (no ties in practice).
std::vector<double> sumOfGaussians(int nx, int ny, const std::vector<Bump>& bumps);

/// Every bin non-empty.
std::vector<std::uint64_t> allFilled(int nx, int ny);

/// A CT-like phantom: noisy air, a shell, a dense core, on a uint8 grid of
/// n^3 voxels, deterministic for a seed.
std::vector<std::uint8_t> phantomVolume(int n, unsigned seed);

/// Random heights in [0, 1), with a given fraction of empty bins.
void randomHistogram(int nx, int ny, double emptyFraction, std::mt19937& rng,
  std::vector<std::uint64_t>& counts, std::vector<double>& heights);

} // namespace gve::testing
