// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramShading.h"

#include <algorithm>
#include <cmath>

namespace gve
{
namespace
{
/// Colours lighter than this are drawn more saturated (see shade()).
constexpr double LightLuminance = 0.6;
constexpr double Saturate = 1.8;
} // namespace

HistogramShading HistogramShading::forCounts(const std::vector<std::uint64_t>& counts)
{
  HistogramShading s;
  for (const auto c : counts)
  {
    s.maxLogCount = std::max(s.maxLogCount, std::log1p(static_cast<double>(c)));
  }
  return s;
}

HistogramShading HistogramShading::forCounts(const std::vector<double>& counts)
{
  HistogramShading s;
  for (const double c : counts)
  {
    s.maxLogCount = std::max(s.maxLogCount, std::log1p(std::max(0.0, c)));
  }
  return s;
}

double HistogramShading::deletedGrey(const Color& color)
{
  const double luma = 0.299 * color[0] + 0.587 * color[1] + 0.114 * color[2];
  return 0.45 + 0.25 * luma;
}

std::array<std::uint8_t, 3> HistogramShading::shade(
  double count, const Color& color, bool visible, bool dimmed) const
{
  if (!(count > 0.0))
  {
    return { { 255, 255, 255 } };
  }
  const double density = maxLogCount > 0.0 ? std::log1p(count) / maxLogCount : 1.0;
  // At least 40 % of the colour, so even a sparse cell reads as its region.
  double f = 0.4 + 0.6 * density;
  if (dimmed)
  {
    f *= 0.55;
  }
  Color c = color;
  if (!visible)
  {
    const double g = deletedGrey(color);
    c = { { g, g, g } };
  }
  // The palette is light, so a translucent region stands out against a
  // render view's dark background; on the histogram's white a light colour
  // would wash out. The histogram therefore draws it more saturated, moved
  // away from white along the line from white through it (the same hue, its
  // brightest channel kept), fading back to white as bins get sparse.
  const double luminance = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  if (visible && luminance > LightLuminance)
  {
    for (double& channel : c)
    {
      channel = 1.0 - (1.0 - channel) * Saturate;
    }
  }
  std::array<std::uint8_t, 3> rgb{};
  for (int k = 0; k < 3; ++k)
  {
    const double v = 255.0 * ((1.0 - f) + std::clamp(c[k], 0.0, 1.0) * f);
    rgb[k] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
  }
  return rgb;
}

std::int32_t HistogramShading::stripedRegion(int i, int j, const std::vector<std::int32_t>& regions)
{
  if (regions.empty())
  {
    return -1;
  }
  const int stripe = ((i + j) / 2) % static_cast<int>(regions.size());
  return regions[static_cast<std::size_t>(stripe < 0 ? -stripe : stripe)];
}

} // namespace gve
