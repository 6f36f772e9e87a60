// SPDX-License-Identifier: BSD-3-Clause
#include "TestSupport.h"

#include <algorithm>
#include <cmath>

namespace gve::testing
{

std::vector<double> sumOfGaussians(int nx, int ny, const std::vector<Bump>& bumps)
{
  std::vector<double> h(static_cast<std::size_t>(nx) * ny, 0.0);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      double v = 0.0;
      for (const Bump& b : bumps)
      {
        const double dx = i - b.x, dy = j - b.y;
        v += b.height * std::exp(-(dx * dx + dy * dy) / (2.0 * b.sigma * b.sigma));
      }
      h[static_cast<std::size_t>(j) * nx + i] = v;
    }
  }
  return h;
}

std::vector<std::uint64_t> allFilled(int nx, int ny)
{
  return std::vector<std::uint64_t>(static_cast<std::size_t>(nx) * ny, 1);
}

std::vector<std::uint8_t> phantomVolume(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  std::vector<std::uint8_t> v(static_cast<std::size_t>(n) * n * n);
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c)) / n;
        double value = 20.0; // air
        if (r < 0.42)
        {
          value = 90.0; // soft shell
        }
        if (r < 0.30)
        {
          value = 60.0; // softer inside
        }
        if (r < 0.12)
        {
          value = 200.0; // dense core
        }
        value += noise(rng);
        v[(static_cast<std::size_t>(k) * n + j) * n + i] =
          static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0));
      }
    }
  }
  return v;
}

void randomHistogram(int nx, int ny, double emptyFraction, std::mt19937& rng,
  std::vector<std::uint64_t>& counts, std::vector<double>& heights)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  counts.assign(n, 0);
  heights.assign(n, 0.0);
  for (std::size_t b = 0; b < n; ++b)
  {
    if (u(rng) >= emptyFraction)
    {
      counts[b] = 1 + static_cast<std::uint64_t>(u(rng) * 100);
      heights[b] = static_cast<double>(counts[b]);
    }
  }
}

} // namespace gve::testing
