// SPDX-License-Identifier: BSD-3-Clause
#include "ValueAlignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gve
{

std::vector<double> valueMarginal(const Histogram2D& h)
{
  std::vector<double> m(static_cast<std::size_t>(h.nx()), 0.0);
  for (std::size_t b = 0; b < h.binCount(); ++b)
  {
    m[b % static_cast<std::size_t>(h.nx())] += static_cast<double>(h.counts[b]);
  }
  return m;
}

std::vector<double> gradientMarginal(const Histogram2D& h)
{
  std::vector<double> m(static_cast<std::size_t>(h.ny()), 0.0);
  for (std::size_t b = 0; b < h.binCount(); ++b)
  {
    m[b / static_cast<std::size_t>(h.nx())] += static_cast<double>(h.counts[b]);
  }
  return m;
}

double marginalQuantile(const std::vector<double>& counts, const AxisBinning& axis, double q)
{
  double total = 0.0;
  for (const double c : counts)
  {
    total += c;
  }
  double below = 0.0;
  for (std::size_t i = 0; i < counts.size(); ++i)
  {
    if (below + counts[i] >= q * total && counts[i] > 0.0)
    {
      // Within the bin, as if its voxels were spread evenly.
      return axis.lowerEdge(static_cast<int>(i)) + (q * total - below) / counts[i] * axis.width;
    }
    below += counts[i];
  }
  return 0.0;
}

namespace
{

std::vector<double> smoothedLog(const std::vector<double>& counts)
{
  const int n = static_cast<int>(counts.size());
  const double sigma = std::max(1.0, 0.015 * n);
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> out(counts.size(), 0.0);
  for (int i = 0; i < n; ++i)
  {
    double sum = 0.0, weight = 0.0;
    for (int d = -radius; d <= radius; ++d)
    {
      if (i + d >= 0 && i + d < n)
      {
        const double w = std::exp(-0.5 * d * d / (sigma * sigma));
        sum += w * counts[static_cast<std::size_t>(i + d)];
        weight += w;
      }
    }
    out[static_cast<std::size_t>(i)] = std::log1p(sum / weight);
  }
  return out;
}

} // namespace

std::vector<MarginalPeak> marginalPeaks(const std::vector<double>& counts, const AxisBinning& x)
{
  constexpr double Prominence = 0.5;
  const std::vector<double> f = smoothedLog(counts);
  const int n = static_cast<int>(f.size());
  std::vector<MarginalPeak> peaks;
  for (int i = 0; i < n; ++i)
  {
    const double v = f[static_cast<std::size_t>(i)];
    const bool left = i == 0 || v > f[static_cast<std::size_t>(i - 1)];
    const bool right = i == n - 1 || v >= f[static_cast<std::size_t>(i + 1)];
    if (!left || !right || v <= 0.0)
    {
      continue;
    }
    // The valley on each side: the lowest point before a higher value.
    double lowLeft = v, lowRight = v;
    int j = i - 1;
    for (; j >= 0 && f[static_cast<std::size_t>(j)] <= v; --j)
    {
      lowLeft = std::min(lowLeft, f[static_cast<std::size_t>(j)]);
    }
    const bool boundedLeft = j >= 0;
    j = i + 1;
    for (; j < n && f[static_cast<std::size_t>(j)] <= v; ++j)
    {
      lowRight = std::min(lowRight, f[static_cast<std::size_t>(j)]);
    }
    const bool boundedRight = j < n;
    // Toward a higher peak the valley counts; toward the axis' end the
    // slope down to it does (a peak at the end stands by its other side).
    const double valley = boundedLeft && boundedRight ? std::max(lowLeft, lowRight)
                          : boundedLeft               ? lowLeft
                          : boundedRight              ? lowRight
                                                      : std::min(lowLeft, lowRight);
    if (v - valley >= Prominence)
    {
      peaks.push_back({ x.center(i), v, i == 0 || i == n - 1 });
    }
  }
  return peaks;
}

double ValueWarp::operator()(double v) const
{
  if (knots.empty())
  {
    return v;
  }
  if (v <= knots.front().first)
  {
    return v + (knots.front().second - knots.front().first);
  }
  if (v >= knots.back().first)
  {
    return v + (knots.back().second - knots.back().first);
  }
  const auto hi = std::upper_bound(knots.begin(), knots.end(), v,
    [](double value, const std::pair<double, double>& k) { return value < k.first; });
  const auto lo = hi - 1;
  const double t = (v - lo->first) / (hi->first - lo->first);
  return lo->second + t * (hi->second - lo->second);
}

namespace
{

/// The edit-distance pairing of alignPeaks with from's values moved by
/// offset; its cost in *total, the number of pairs in *pairs.
ValueWarp pairPeaks(const std::vector<MarginalPeak>& from, const std::vector<MarginalPeak>& to,
  double maxShift, double offset, double* total, std::size_t* pairs = nullptr)
{
  ValueWarp warp;
  if (pairs)
  {
    *pairs = 0;
  }
  const std::size_t n = from.size(), m = to.size();
  if (n == 0 || m == 0 || !(maxShift > 0.0))
  {
    if (total)
    {
      *total = static_cast<double>(n + m); // every peak unpaired
    }
    return warp;
  }
  constexpr double Skip = 1.0;
  constexpr double Infinite = std::numeric_limits<double>::infinity();
  // cost[i][j]: the best alignment of from[0, i) with to[0, j).
  std::vector<std::vector<double>> cost(n + 1, std::vector<double>(m + 1, Infinite));
  std::vector<std::vector<char>> step(n + 1, std::vector<char>(m + 1, 0));
  cost[0][0] = 0.0;
  for (std::size_t i = 0; i <= n; ++i)
  {
    for (std::size_t j = 0; j <= m; ++j)
    {
      const double c = cost[i][j];
      if (c == Infinite)
      {
        continue;
      }
      if (i < n && c + Skip < cost[i + 1][j])
      {
        cost[i + 1][j] = c + Skip, step[i + 1][j] = 'f';
      }
      if (j < m && c + Skip < cost[i][j + 1])
      {
        cost[i][j + 1] = c + Skip, step[i][j + 1] = 't';
      }
      if (i < n && j < m)
      {
        const double shift = std::abs(to[j].value - from[i].value - offset);
        const double height = from[i].logHeight - to[j].logHeight;
        const double pair =
          shift <= maxShift ? std::pow(shift / maxShift, 2) + 0.1 * height * height : Infinite;
        if (c + pair < cost[i + 1][j + 1])
        {
          cost[i + 1][j + 1] = c + pair, step[i + 1][j + 1] = 'p';
        }
      }
    }
  }
  for (std::size_t i = n, j = m; i > 0 || j > 0;)
  {
    const char s = step[i][j];
    if (s == 'p')
    {
      if (pairs)
      {
        ++*pairs;
      }
      // A peak in an axis' end bin holds the values clipped there: paired
      // with one that is not (a noisy scan's air piled up at 0 against a
      // cleaner scan's air at 20), it says the two are the same material,
      // not where that material's values moved to.
      if (from[i - 1].atEnd == to[j - 1].atEnd)
      {
        warp.knots.emplace_back(from[i - 1].value, to[j - 1].value);
      }
      --i, --j;
    }
    else if (s == 'f')
    {
      --i;
    }
    else
    {
      --j;
    }
  }
  std::reverse(warp.knots.begin(), warp.knots.end());
  if (total)
  {
    *total = cost[n][m];
  }
  return warp;
}

} // namespace

ValueWarp alignPeaks(
  const std::vector<MarginalPeak>& from, const std::vector<MarginalPeak>& to, double maxShift)
{
  return pairPeaks(from, to, maxShift, 0.0, nullptr);
}

ValueWarp alignPeaksWithOffset(
  const std::vector<MarginalPeak>& from, const std::vector<MarginalPeak>& to, double maxShift)
{
  double cost = 0.0;
  std::size_t samePairs = 0, bestPairs = 0, pairs = 0;
  ValueWarp same = pairPeaks(from, to, maxShift, 0.0, &cost, &samePairs);
  ValueWarp best;
  double bestCost = 0.0, bestOffset = 0.0;
  for (const MarginalPeak& f : from)
  {
    for (const MarginalPeak& t : to)
    {
      const double o = t.value - f.value;
      ValueWarp w = pairPeaks(from, to, maxShift, o, &cost, &pairs);
      if (pairs > bestPairs ||
          (pairs == bestPairs &&
            (cost < bestCost || (cost == bestCost && std::abs(o) < std::abs(bestOffset)))))
      {
        best = std::move(w), bestCost = cost, bestOffset = o, bestPairs = pairs;
      }
    }
  }
  if (best.knots.empty() && bestPairs > 0)
  {
    best.knots.emplace_back(0.0, bestOffset); // (every pair without a knot: the offset alone)
  }
  // Another calibration only when it explains clearly more: two peaks
  // more, or the volumes' own scale pairs fewer than two (noise alone
  // moves a peak or two, and an offset would then pair them wrongly).
  return bestPairs >= samePairs + 2 || (samePairs < 2 && bestPairs >= 2) ? best : same;
}

} // namespace gve
