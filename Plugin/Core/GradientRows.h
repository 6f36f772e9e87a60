// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Binning.h"
#include "Volume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gve
{
namespace detail
{

/// The row kernels of the one-pass gradient histogram for its common case:
/// a whole volume of 8- or 16-bit integers (no mask, no ghost voxels). They
/// are written so the compiler vectorises them (no branch in the per-voxel
/// loops); every voxel they cannot decide is handed back to the general
/// per-voxel rule, so the result stays the documented binning, bit for bit.
template<typename T>
constexpr bool hasFastGradientRows()
{
  return std::is_integral_v<T> && sizeof(T) <= 2;
}

/// Pass 1 of a row: x range, squared-magnitude range and each voxel's
/// magnitude as a float. Returns false when some magnitude is too small or
/// too large for a float (the caller then stores the row the slow way).
template<typename T>
bool measureRow(const T* values, const double* m2, int n, float* magnitudes, ValueRange& x,
  double& m2Low, double& m2High)
{
  if (n <= 0)
  {
    return true;
  }
  T lo = values[0], hi = values[0];
  for (int i = 0; i < n; ++i)
  {
    lo = values[i] < lo ? values[i] : lo;
    hi = values[i] > hi ? values[i] : hi;
  }
  x.include(static_cast<double>(lo));
  x.include(static_cast<double>(hi));
  // The stored magnitude is a single-precision square root of the float
  // m^2: within 1.5 * 2^-24 of the exact magnitude, inside the rounding
  // interval pass 2 allows (2^-22), as long as m^2 is a normal float.
  // Rows with a square outside [1e-36, 1e36] (and not 0) take the double
  // path instead (storedMagnitude's test, widened accordingly).
  constexpr double small = 1e-36, large = 1e36;
  int k = 0;
  bool unrepresentable = false;
#if defined(__SSE2__)
  // Four voxels at a time: min/max exactly as the scalar code (minpd(a, b)
  // is a < b ? a : b, std::min(lo, a) is a < lo ? a : lo), then one sqrtps.
  __m128d lo2 = _mm_set1_pd(m2Low), hi2 = _mm_set1_pd(m2High);
  __m128d flagged = _mm_setzero_pd();
  const __m128d zero = _mm_setzero_pd(), smallest = _mm_set1_pd(small),
                largest = _mm_set1_pd(large);
  const auto flag = [&](__m128d m)
  {
    return _mm_and_pd(
      _mm_cmpneq_pd(m, zero), _mm_or_pd(_mm_cmplt_pd(m, smallest), _mm_cmpgt_pd(m, largest)));
  };
  for (; k + 3 < n; k += 4)
  {
    const __m128d a = _mm_loadu_pd(m2 + k), b = _mm_loadu_pd(m2 + k + 2);
    lo2 = _mm_min_pd(a, _mm_min_pd(b, lo2));
    hi2 = _mm_max_pd(a, _mm_max_pd(b, hi2));
    flagged = _mm_or_pd(flagged, _mm_or_pd(flag(a), flag(b)));
    const __m128 squares = _mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b));
    _mm_storeu_ps(magnitudes + k, _mm_sqrt_ps(squares));
  }
  alignas(16) double lanes[2];
  _mm_store_pd(lanes, lo2);
  m2Low = std::min(lanes[0], lanes[1]);
  _mm_store_pd(lanes, hi2);
  m2High = std::max(lanes[0], lanes[1]);
  unrepresentable = _mm_movemask_pd(flagged) != 0;
#endif
  for (; k < n; ++k)
  {
    m2Low = std::min(m2Low, m2[k]);
    m2High = std::max(m2High, m2[k]);
    magnitudes[k] = std::sqrt(static_cast<float>(m2[k]));
    unrepresentable |= m2[k] != 0.0 && (m2[k] < small || m2[k] > large);
  }
  return !unrepresentable;
}

/// The x bin of every value of an 8- or 16-bit type, -1 outside the range:
/// one table lookup per voxel instead of a multiply, compare and convert.
template<typename T>
class ValueBinTable
{
public:
  explicit ValueBinTable(const BinLookup& xBin)
  {
    constexpr long long lowest = std::numeric_limits<T>::lowest();
    constexpr long long highest = std::numeric_limits<T>::max();
    Bins.resize(static_cast<std::size_t>(highest - lowest + 1));
    for (long long v = lowest; v <= highest; ++v)
    {
      Bins[static_cast<std::size_t>(v - lowest)] = xBin(static_cast<double>(v));
    }
  }

  std::int32_t operator()(T v) const
  {
    return Bins[static_cast<std::size_t>(
      static_cast<long long>(v) - static_cast<long long>(std::numeric_limits<T>::lowest()))];
  }

private:
  std::vector<std::int32_t> Bins;
};

/// Pass 2's decision for one stored float magnitude f: the y bin when both
/// ends of f's rounding interval [f(1-e), f(1+e)] fall in the same bin
/// (computed exactly as BinLookup does), else -1 (the caller resolves it).
class FastMagnitudeBins
{
public:
  FastMagnitudeBins(const AxisBinning& b, double e)
    : Origin(b.origin)
    , Inverse(1.0 / b.width)
    , Bins(b.bins)
    , Low(1.0 - e)
    , High(1.0 + e)
    , Usable(std::isfinite(1.0 / b.width) && std::isfinite(b.width * b.bins))
  {
  }

  /// False when BinLookup divides or pre-scales (denormal or huge widths).
  bool usable() const { return Usable; }

  int operator()(double f) const
  {
    const double tLow = (f * Low - Origin) * Inverse;
    const double tHigh = (f * High - Origin) * Inverse;
    if (!(tLow >= 0.0) || !(tHigh < Bins))
    {
      return -1;
    }
    const int bLow = static_cast<int>(tLow);
    return bLow == static_cast<int>(tHigh) ? bLow : -1;
  }

private:
  double Origin;
  double Inverse;
  int Bins;
  double Low;
  double High;
  bool Usable;
};

} // namespace detail
} // namespace gve
