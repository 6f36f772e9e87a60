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

/// What changes along a time series of the phantom (fractions of the side,
/// grey levels): the dense core moves along x and grows, the side object
/// and its twin grow and change level, the interior brightens.
struct PhantomChange
{
  double coreShift = 0.0;
  double coreRadius = 0.07;
  double coreLevel = 215.0;
  double sideRadius = 0.09;
  double sideLevel = 125.0;
  double interiorLevel = 55.0;
};

Phantom makePhantom(int n, double noise, unsigned seed, const PhantomChange& change);

/// Step t of a series of `steps`: the change grows linearly from none at
/// step 0 (makePhantom's volume) to step steps - 1, where the core has
/// moved by 0.12 of the side, grown to 0.085 and fallen to level 190, the
/// side object has grown to 0.12 and risen to 140, the interior to 62.
PhantomChange phantomStep(int t, int steps);

} // namespace gve::testing
