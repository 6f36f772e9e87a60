// SPDX-License-Identifier: BSD-3-Clause
#include "Phantom.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace gve::testing
{

const char* Phantom::structureName(int s)
{
  static const char* names[] = { "air", "shell", "interior", "dense core", "thin plate",
    "side object", "twin object", "shoulder" };
  return s >= 0 && s <= StructureCount ? names[s] : "?";
}

namespace
{

void blurAxis(std::vector<double>& v, int n, int axis, const std::vector<double>& kernel)
{
  const int r = static_cast<int>(kernel.size() / 2);
  const std::size_t stride = axis == 0 ? 1 : (axis == 1 ? n : static_cast<std::size_t>(n) * n);
  std::vector<double> out(v.size());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const int c = axis == 0 ? i : (axis == 1 ? j : k);
        const std::size_t at = (static_cast<std::size_t>(k) * n + j) * n + i;
        double sum = 0.0, weight = 0.0;
        for (int d = -r; d <= r; ++d)
        {
          if (c + d >= 0 && c + d < n)
          {
            sum += kernel[d + r] * v[at + d * static_cast<std::ptrdiff_t>(stride)];
            weight += kernel[d + r];
          }
        }
        out[at] = sum / weight;
      }
  v.swap(out);
}

} // namespace

Phantom makePhantom(int n, double noise, unsigned seed)
{
  return makePhantom(n, noise, seed, PhantomChange{});
}

PhantomChange phantomStep(int t, int steps)
{
  const double f = steps > 1 ? static_cast<double>(t) / (steps - 1) : 0.0;
  PhantomChange c;
  c.coreShift = -0.12 * f;
  c.coreRadius = 0.07 + 0.015 * f;
  c.coreLevel = 215.0 - 25.0 * f;
  c.sideRadius = 0.09 + 0.03 * f;
  c.sideLevel = 125.0 + 15.0 * f;
  c.interiorLevel = 55.0 + 7.0 * f;
  return c;
}

Phantom makePhantom(int n, double noise, unsigned seed, const PhantomChange& change)
{
  Phantom p;
  p.n = n;
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  p.truth.assign(count, 0);
  std::vector<double> ideal(count, 20.0);
  const double levels[] = { 20.0, 95.0, change.interiorLevel, change.coreLevel, 160.0,
    change.sideLevel, change.sideLevel, 72.0 + (change.interiorLevel - 55.0) };
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = (i - c) / n, y = (j - c) / n, z = (k - c) / n;
        const double r = std::sqrt(x * x + y * y + z * z);
        std::uint8_t label = 0;
        if (r < 0.36)
          label = 1;
        if (r < 0.28)
          label = 2;
        const double cx = x - 0.08 - change.coreShift, cy = y + 0.05, cz = z;
        if (std::sqrt(cx * cx + cy * cy + cz * cz) < change.coreRadius)
          label = 3;
        if (r < 0.24 && std::abs(z - 0.12) < 1.6 / n && std::abs(x) < 0.16)
          label = 4;
        const double sx = x + 0.36, sy = y + 0.36, sz = z - 0.3;
        if (std::sqrt(sx * sx + sy * sy + sz * sz) < change.sideRadius)
          label = 5;
        // The side object's twin: the same material elsewhere, apart from
        // it (only connectivity tells the two apart).
        const double tx = x - 0.36, ty = y + 0.36, tz = z - 0.3;
        if (std::sqrt(tx * tx + ty * ty + tz * tz) < change.sideRadius - 0.02)
          label = 6;
        // A blob a little denser than the interior it sits in: with noise
        // its values are a shoulder on the interior's peak, not a peak.
        const double bx = x + 0.1, by = y - 0.08, bz = z + 0.1;
        if (std::sqrt(bx * bx + by * by + bz * bz) < 0.08)
          label = 7;
        const std::size_t at = (static_cast<std::size_t>(k) * n + j) * n + i;
        p.truth[at] = label;
        ideal[at] = levels[label];
      }
  const std::vector<double> kernel = { 0.07, 0.24, 0.38, 0.24, 0.07 }; // ~Gaussian, sigma 0.8
  for (int axis = 0; axis < 3; ++axis)
  {
    blurAxis(ideal, n, axis, kernel);
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  p.values.resize(count);
  p.scored.assign(count, 0);
  for (std::size_t v = 0; v < count; ++v)
  {
    const double sigma = p.truth[v] == 0 ? 2.0 * noise : noise;
    p.values[v] = static_cast<std::uint8_t>(std::clamp(ideal[v] + sigma * gauss(rng), 0.0, 255.0));
  }
  // Scored: every neighbour within one voxel has the same truth.
  for (int k = 1; k < n - 1; ++k)
    for (int j = 1; j < n - 1; ++j)
      for (int i = 1; i < n - 1; ++i)
      {
        const std::size_t at = (static_cast<std::size_t>(k) * n + j) * n + i;
        bool same = true;
        for (int dk = -1; dk <= 1 && same; ++dk)
          for (int dj = -1; dj <= 1 && same; ++dj)
            for (int di = -1; di <= 1 && same; ++di)
              same =
                p.truth[at + (static_cast<std::ptrdiff_t>(dk) * n + dj) * n + di] == p.truth[at];
        p.scored[at] = same;
      }
  return p;
}

} // namespace gve::testing
