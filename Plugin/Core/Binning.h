// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>

namespace gve
{

/// Maps values of one histogram axis to bins.
struct AxisBinning
{
  int bins = 1;
  double origin = 0.0; ///< lower edge of bin 0
  double width = 1.0;  ///< width of every bin in data units

  /// Bins covering [min, max] with the maximum inside the last bin.
  /// For integer-valued data each bin holds the same whole number of
  /// values: a narrower range than requested bins then yields fewer bins
  /// instead of empty stripes between populated ones, and a range a little
  /// wider than the bin count does not alternate one- and two-value bins.
  static AxisBinning fromRange(double min, double max, int requestedBins, bool integerValued);

  /// Bin of v, or -1 when v lies outside [origin, origin + bins*width].
  int binOf(double v) const;

  double inverseWidth() const { return 1.0 / width; }
  double lowerEdge(int bin) const { return origin + bin * width; }
  double upperEdge(int bin) const { return origin + (bin + 1) * width; }
  double center(int bin) const { return origin + (bin + 0.5) * width; }
};

/// AxisBinning::binOf with the division hoisted out, for per-voxel loops.
class BinLookup
{
public:
  explicit BinLookup(const AxisBinning& b)
    : Origin(b.origin)
    , Width(b.width)
    , Inverse(1.0 / b.width)
    , Bins(b.bins)
    , Divide(!std::isfinite(1.0 / b.width))
    , Huge(!std::isfinite(b.width * b.bins))
  {
  }

  int operator()(double v) const
  {
    // Denormal bin widths have no finite inverse: divide. Ranges wider than
    // the largest double would overflow v - origin: scale first.
    const double t = Divide ? (v - Origin) / Width
                            : (Huge ? v * Inverse - Origin * Inverse : (v - Origin) * Inverse);
    if (!(t >= 0.0))
    {
      return -1;
    }
    const int b = static_cast<int>(t);
    if (b < Bins)
    {
      return b;
    }
    // The maximum of a float range sits exactly on the upper edge (denormal
    // widths carry only about 38 bits, hence their wider tolerance).
    return t <= Bins * (1.0 + (Divide ? 1e-9 : 1e-12)) ? Bins - 1 : -1;
  }

private:
  double Origin;
  double Width;
  double Inverse;
  int Bins;
  bool Divide;
  bool Huge;
};

inline int AxisBinning::binOf(double v) const
{
  return BinLookup(*this)(v);
}

} // namespace gve
