// SPDX-License-Identifier: BSD-3-Clause
#include "Heights.h"

#include <algorithm>
#include <cmath>

namespace gve
{
namespace
{

std::vector<double> gaussianKernel(double sigma)
{
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> k(2 * radius + 1);
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i)
  {
    k[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += k[i + radius];
  }
  for (double& v : k)
  {
    v /= sum;
  }
  return k;
}

// Truncated at the histogram edges and renormalised there, so border bins
// are not pulled down by bins that do not exist.
void smoothAxis(
  std::vector<double>& h, int nx, int ny, const std::vector<double>& kernel, bool alongX)
{
  const int radius = static_cast<int>(kernel.size() / 2);
  const int n = alongX ? nx : ny;
  const int lines = alongX ? ny : nx;
  std::vector<double> line(n), out(n);
  for (int l = 0; l < lines; ++l)
  {
    for (int t = 0; t < n; ++t)
    {
      line[t] =
        alongX ? h[static_cast<std::size_t>(l) * nx + t] : h[static_cast<std::size_t>(t) * nx + l];
    }
    for (int t = 0; t < n; ++t)
    {
      double sum = 0.0, weight = 0.0;
      for (int d = -radius; d <= radius; ++d)
      {
        const int s = t + d;
        if (s >= 0 && s < n)
        {
          sum += kernel[d + radius] * line[s];
          weight += kernel[d + radius];
        }
      }
      out[t] = sum / weight;
    }
    for (int t = 0; t < n; ++t)
    {
      (alongX ? h[static_cast<std::size_t>(l) * nx + t] : h[static_cast<std::size_t>(t) * nx + l]) =
        out[t];
    }
  }
}

} // namespace

std::vector<double> computeHeights(
  const std::vector<std::uint64_t>& counts, int nx, int ny, const HeightOptions& options)
{
  std::vector<double> h(counts.size());
  for (std::size_t b = 0; b < counts.size(); ++b)
  {
    const double c = static_cast<double>(counts[b]);
    h[b] = options.scale == HeightScale::Log ? std::log1p(c) : c;
  }
  if (options.smoothingSigma > 0.0)
  {
    const auto kernel = gaussianKernel(options.smoothingSigma);
    smoothAxis(h, nx, ny, kernel, true);
    smoothAxis(h, nx, ny, kernel, false);
    for (std::size_t b = 0; b < counts.size(); ++b)
    {
      if (counts[b] == 0)
      {
        h[b] = 0.0;
      }
    }
  }
  return h;
}

} // namespace gve
