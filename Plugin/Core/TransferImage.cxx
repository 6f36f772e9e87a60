// SPDX-License-Identifier: BSD-3-Clause
#include "TransferImage.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace gve
{

std::vector<std::int32_t> nearestCellOfBins(
  const std::vector<std::int32_t>& cellOfBin, int nx, int ny)
{
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::vector<std::int32_t> nearest(n, -1);
  if (cellOfBin.size() != n)
  {
    return nearest;
  }
  // Breadth-first from every non-empty bin at once (8-neighbourhood, a
  // chessboard distance); within one ring the lower cell id wins.
  std::vector<std::int32_t> ring, next;
  for (std::size_t b = 0; b < n; ++b)
  {
    nearest[b] = cellOfBin[b];
    if (cellOfBin[b] >= 0)
    {
      ring.push_back(static_cast<std::int32_t>(b));
    }
  }
  std::vector<std::int32_t> candidate(n, -1);
  while (!ring.empty())
  {
    next.clear();
    for (const std::int32_t b : ring)
    {
      const int i = b % nx, j = b / nx;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const int ni = i + di, nj = j + dj;
          if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nx || nj >= ny)
          {
            continue;
          }
          const std::int32_t nb = nj * nx + ni;
          if (nearest[nb] >= 0)
          {
            continue;
          }
          if (candidate[nb] < 0)
          {
            next.push_back(nb);
            candidate[nb] = nearest[b];
          }
          else
          {
            candidate[nb] = std::min(candidate[nb], nearest[b]);
          }
        }
      }
    }
    for (const std::int32_t b : next)
    {
      nearest[b] = candidate[b];
    }
    ring.swap(next);
  }
  return nearest;
}

int bandOfValue(double q, int bands, double* position)
{
  const double offset = q - (RealGradientTop + 1 + BandGap);
  if (!(offset >= 0.0))
  {
    return -1;
  }
  const int slot = static_cast<int>(offset / BandWidth);
  if (position)
  {
    *position = offset / BandWidth - slot;
  }
  return slot < bands ? slot : -1;
}

namespace
{

/// Separable Gaussian blur of premultiplied RGBA bins, in place.
void blurPremultiplied(std::vector<float>& rgba, int nx, int ny, double sigma)
{
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> kernel(2 * radius + 1);
  double sum = 0.0;
  for (int d = -radius; d <= radius; ++d)
  {
    sum += kernel[d + radius] = std::exp(-0.5 * d * d / (sigma * sigma));
  }
  for (double& k : kernel)
  {
    k /= sum;
  }
  std::vector<float> tmp(rgba.size());
  auto pass = [&](const std::vector<float>& in, std::vector<float>& out, bool alongX)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        double acc[4] = { 0, 0, 0, 0 };
        for (int d = -radius; d <= radius; ++d)
        {
          // Clamp at the histogram's edges: its outermost bins continue.
          const int si = alongX ? std::clamp(i + d, 0, nx - 1) : i;
          const int sj = alongX ? j : std::clamp(j + d, 0, ny - 1);
          const float* p = &in[4 * (static_cast<std::size_t>(sj) * nx + si)];
          for (int c = 0; c < 4; ++c)
          {
            acc[c] += kernel[d + radius] * p[c];
          }
        }
        float* q = &out[4 * (static_cast<std::size_t>(j) * nx + i)];
        for (int c = 0; c < 4; ++c)
        {
          q[c] = static_cast<float>(acc[c]);
        }
      }
    }
  };
  pass(rgba, tmp, true);
  pass(tmp, rgba, false);
}

} // namespace

namespace
{
/// The bands' rows (see RealGradientTop), written once the real rows are:
/// the region's colour and opacity in the upper half of a band; in the
/// lower half the real row at the shell's mean gradient (its transparent
/// pixels in the region's colour, so the ramp only fades it), or the
/// region's colour, transparent, when that gradient is unknown. The
/// texture's linear filtering makes the ramp between the two.
void writeBandRows(
  std::vector<float>& image, int w, int h, const TransferSource& source, double ratio)
{
  const int realTop = static_cast<int>(RealGradientTop / 65535.0 * h) - 1;
  for (int j = 0; source.reservesBands && j < h; ++j)
  {
    const double q = (j + 0.5) / h * 65535.0;
    if (q <= RealGradientTop)
    {
      continue;
    }
    double position = 0.0;
    const int slot = bandOfValue(q, BandCount, &position);
    const TransferBand* band = nullptr;
    for (const auto& b : source.bands)
    {
      band = slot >= 0 && b.slot == slot ? &b : band;
    }
    const bool top = band && position >= 0.5;
    const bool shell = band && !top && band->shellGradient >= 0.0;
    const int from =
      shell ? std::clamp(static_cast<int>(band->shellGradient / 65535.0 * h), 0, realTop) : 0;
    const float alpha =
      top ? static_cast<float>(
              1.0 - std::pow(1.0 - std::clamp<double>(band->rgba[3], 0.0, 1.0), ratio))
          : 0.0f;
    for (int i = 0; i < w; ++i)
    {
      float* out = &image[4 * (static_cast<std::size_t>(j) * w + i)];
      const float* real = &image[4 * (static_cast<std::size_t>(from) * w + i)];
      const bool copied = shell && real[3] > 0.0f;
      for (int c = 0; c < 3; ++c)
      {
        out[c] = copied ? real[c] : (band ? band->rgba[c] : 0.0f);
      }
      out[3] = shell ? real[3] : alpha;
    }
  }
}
} // namespace

std::vector<float> buildTransferImage(
  const TransferSource& source, const TransferImageOptions& options)
{
  const int w = std::max(1, options.width), h = std::max(1, options.height);
  std::vector<float> image(static_cast<std::size_t>(w) * h * 4, 0.0f);
  const int nx = source.x.bins, ny = source.y.bins;
  if (!source.valid() || source.binRgba.size() != static_cast<std::size_t>(nx) * ny * 4)
  {
    return image;
  }
  // Premultiplied, so smoothing next to a transparent (deleted) region
  // fades the alpha without dragging its hidden colour in.
  std::vector<float> bins(source.binRgba);
  for (std::size_t b = 0; b < bins.size(); b += 4)
  {
    for (int c = 0; c < 3; ++c)
    {
      bins[b + c] *= bins[b + 3];
    }
  }
  const bool smooth = options.borderSmoothing > 0.0;
  if (smooth)
  {
    blurPremultiplied(bins, nx, ny, options.borderSmoothing);
  }
  const double ratio = std::max(0.0, options.sampleToUnitRatio);
  auto binCoordinate =
    [](const AxisBinning& axis, const std::array<double, 2>& data, int pixel, int pixels)
  {
    const double v = data[0] + (pixel + 0.5) / pixels * (data[1] - data[0]);
    // In bins, with bin centres at integers.
    return (v - axis.origin) / axis.width - 0.5;
  };
  for (int j = 0; j < h; ++j)
  {
    if (source.reservesBands && (j + 0.5) / h * 65535.0 > RealGradientTop)
    {
      continue;
    }
    const double by = std::clamp(binCoordinate(source.y, source.yData, j, h), 0.0, ny - 1.0);
    for (int i = 0; i < w; ++i)
    {
      const double bx = std::clamp(binCoordinate(source.x, source.xData, i, w), 0.0, nx - 1.0);
      double rgba[4] = { 0, 0, 0, 0 };
      if (smooth)
      {
        const int x0 = std::min(static_cast<int>(bx), nx - 1),
                  y0 = std::min(static_cast<int>(by), ny - 1);
        const int x1 = std::min(x0 + 1, nx - 1), y1 = std::min(y0 + 1, ny - 1);
        const double fx = bx - x0, fy = by - y0;
        const double weights[4] = { (1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy };
        const int corners[4] = { y0 * nx + x0, y0 * nx + x1, y1 * nx + x0, y1 * nx + x1 };
        for (int q = 0; q < 4; ++q)
        {
          for (int c = 0; c < 4; ++c)
          {
            rgba[c] += weights[q] * bins[4 * static_cast<std::size_t>(corners[q]) + c];
          }
        }
      }
      else
      {
        const std::size_t b = static_cast<std::size_t>(std::lround(by)) * nx +
                              static_cast<std::size_t>(std::lround(bx));
        for (int c = 0; c < 4; ++c)
        {
          rgba[c] = bins[4 * b + c];
        }
      }
      float* out = &image[4 * (static_cast<std::size_t>(j) * w + i)];
      const double a = std::clamp(rgba[3], 0.0, 1.0);
      for (int c = 0; c < 3; ++c)
      {
        // Back to straight colour, which is what the mapper composites.
        out[c] = a > 1e-9 ? static_cast<float>(std::clamp(rgba[c] / a, 0.0, 1.0)) : 0.0f;
      }
      out[3] = static_cast<float>(1.0 - std::pow(1.0 - a, ratio));
    }
  }
  writeBandRows(image, w, h, source, ratio);
  return image;
}

} // namespace gve
