// SPDX-License-Identifier: BSD-3-Clause
// Phantom volumes with ground truth, for measuring how few operations
// isolate each structure (issue: exploration quality).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gve::testing
{

struct Phantom
{
  int n = 0;                        ///< n^3 voxels
  std::vector<std::uint8_t> values; ///< CT-like uint8 intensities
  std::vector<std::uint8_t> truth;  ///< 0 air, 1..7 the structures below
  std::vector<std::uint8_t> scored; ///< 1 away from material borders
  static constexpr int StructureCount = 7;
  static const char* structureName(int s);
};

/// Air (noisy), a soft shell around a softer interior, a small dense core
/// hidden inside, a thin plate, a separate object beside the body and its
/// twin (the same material elsewhere: only 3D connectivity separates them),
/// and a blob in the interior a little denser than it (a shoulder of the
/// interior's peak rather than a peak of its own, for noisy phantoms);
/// partial-volume blur (Gaussian, sigma 0.8 voxels), Gaussian noise of
/// `noise` grey levels (twice that in the air). Deterministic for a seed.
Phantom makePhantom(int n, double noise, unsigned seed);

} // namespace gve::testing
