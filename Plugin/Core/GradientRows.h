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

  std::int32_t operator()(T v) const { return Bins[index(v)]; }

  /// The table and its index, for loops that keep the pointer in a register.
  const std::int32_t* table() const { return Bins.data(); }
  static std::size_t index(T v)
  {
    return static_cast<std::size_t>(
      static_cast<long long>(v) - static_cast<long long>(std::numeric_limits<T>::lowest()));
  }

private:
  std::vector<std::int32_t> Bins;
};

/// The 16-bit gradient level of each float of a row, exactly as
/// static_cast<uint16_t>(min(max((f - qMin) * q, 0), 65535) + 0.5) in
/// double, two at a time (the same IEEE operations; only NaN, which the
/// caller rewrites, can come out differently).
inline void levelsOfRow(const float* f, int n, double qMin, double q, std::uint16_t* levels)
{
  int i = 0;
#if defined(__SSE2__)
  const __m128d lo = _mm_set1_pd(qMin), scale = _mm_set1_pd(q), zero = _mm_setzero_pd();
  const __m128d top = _mm_set1_pd(65535.0), half = _mm_set1_pd(0.5);
  for (; i + 2 <= n; i += 2)
  {
    const __m128d y =
      _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(f + i))));
    const __m128d d =
      _mm_add_pd(_mm_min_pd(_mm_max_pd(_mm_mul_pd(_mm_sub_pd(y, lo), scale), zero), top), half);
    const __m128i w = _mm_cvttpd_epi32(d);
    levels[i] = static_cast<std::uint16_t>(_mm_cvtsi128_si32(w));
    levels[i + 1] = static_cast<std::uint16_t>(_mm_cvtsi128_si32(_mm_srli_si128(w, 4)));
  }
#endif
  for (; i < n; ++i)
  {
    float v; // copied: the row is the bins buffer, int32 storage
    std::memcpy(&v, f + i, sizeof v);
    levels[i] = static_cast<std::uint16_t>(
      std::min(std::max((static_cast<double>(v) - qMin) * q, 0.0), 65535.0) + 0.5);
  }
}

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
    if (Usable)
    {
      buildIntervals();
    }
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

  /// The same decision, cheaper: a guess in single precision, checked
  /// against the floats its bin takes for sure (FloatLow..FloatHigh); a
  /// guess that misses (near an edge, NaN) asks operator() instead.
  int decide(float f) const
  {
    const int guess = truncate((f - OriginF) * InverseF);
    if (static_cast<unsigned>(guess) < static_cast<unsigned>(Bins) &&
        f >= FloatLow[static_cast<std::size_t>(guess)] &&
        f <= FloatHigh[static_cast<std::size_t>(guess)])
    {
      return guess;
    }
    return (*this)(static_cast<double>(f));
  }

private:
  /// Truncation toward zero, any input: -2^31 for NaN and out of range
  /// values (what cvttss2si returns; a plain cast would be undefined).
  static int truncate(float t)
  {
#if defined(__SSE2__)
    return _mm_cvttss_si32(_mm_set_ss(t));
#else
    return t >= 0.0f && t < 2147483520.0f ? static_cast<int>(t) : std::numeric_limits<int>::min();
#endif
  }

  static float floatOf(std::uint32_t bits)
  {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }

  /// The smallest non-negative float bit pattern u with pred(float(u)),
  /// pred monotone in u; Top + 1 when none.
  template<typename Pred>
  static std::uint64_t firstTrue(Pred pred)
  {
    constexpr std::uint64_t Top = 0x7f7fffffu; // the largest finite float
    std::uint64_t lo = 0, hi = Top + 1;
    while (lo < hi)
    {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      if (pred(floatOf(static_cast<std::uint32_t>(mid))))
      {
        hi = mid;
      }
      else
      {
        lo = mid + 1;
      }
    }
    return lo;
  }

  /// For each bin b, the floats operator() puts in b: those with
  /// tLow >= b and tHigh < b + 1 (both grow with f, so an interval of
  /// floats; empty when the bin is narrower than the rounding interval).
  void buildIntervals()
  {
    constexpr std::uint64_t None = 0x7f7fffffu + 1;
    FloatLow.assign(static_cast<std::size_t>(Bins), std::numeric_limits<float>::infinity());
    FloatHigh.assign(static_cast<std::size_t>(Bins), -std::numeric_limits<float>::infinity());
    for (int b = 0; b < Bins; ++b)
    {
      const std::uint64_t first =
        firstTrue([&](float f) { return (f * Low - Origin) * Inverse >= b; });
      const std::uint64_t beyond =
        firstTrue([&](float f) { return (f * High - Origin) * Inverse >= b + 1.0; });
      if (first < None && beyond > first)
      {
        FloatLow[static_cast<std::size_t>(b)] = floatOf(static_cast<std::uint32_t>(first));
        FloatHigh[static_cast<std::size_t>(b)] = floatOf(static_cast<std::uint32_t>(beyond - 1));
      }
    }
    OriginF = static_cast<float>(Origin);
    InverseF = static_cast<float>(Inverse);
    // How far from a bin edge a single-precision t = (f - Origin) / width
    // must lie for the rule to agree with floor(t): the rule's interval
    // moves t by at most 2^-22 (Bins + |Origin| / width), the float
    // arithmetic by at most 3 * 2^-24 of the same; twice their sum.
    const double margin = std::ldexp(1.0, -20) * (Bins + std::fabs(Origin) * Inverse + 1.0);
    SureMargin = static_cast<float>(std::min(margin * 1.001, 0.5));
  }

public:
  /// The y bin of every float of a row where floor((f - Origin) / width)
  /// is certainly the rule's (else -1: ask decide()), four at a time.
  void sureBins(const float* f, int n, std::int32_t* bins) const
  {
    int i = 0;
#if defined(__SSE2__)
    const __m128 origin = _mm_set1_ps(OriginF), inverse = _mm_set1_ps(InverseF);
    const __m128 top = _mm_set1_ps(static_cast<float>(Bins)), zero = _mm_setzero_ps();
    const __m128 low = _mm_set1_ps(SureMargin), high = _mm_set1_ps(1.0f - SureMargin);
    const __m128i none = _mm_set1_epi32(-1);
    for (; i + 4 <= n; i += 4)
    {
      const __m128 t = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(f + i), origin), inverse);
      const __m128i whole = _mm_cvttps_epi32(t);
      const __m128 frac = _mm_sub_ps(t, _mm_cvtepi32_ps(whole));
      // NaN fails every comparison, so it is never sure.
      const __m128 sure = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(t, zero), _mm_cmplt_ps(t, top)),
        _mm_and_ps(_mm_cmpgt_ps(frac, low), _mm_cmplt_ps(frac, high)));
      const __m128i mask = _mm_castps_si128(sure);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(bins + i),
        _mm_or_si128(_mm_and_si128(mask, whole), _mm_andnot_si128(mask, none)));
    }
#endif
    for (; i < n; ++i)
    {
      bins[i] = -1; // the tail: decide() for each
    }
  }

private:
  double Origin;
  double Inverse;
  int Bins;
  double Low;
  double High;
  bool Usable;
  float OriginF = 0.0f;
  float InverseF = 0.0f;
  float SureMargin = 0.5f;
  std::vector<float> FloatLow, FloatHigh;
};

} // namespace detail
} // namespace gve
