// SPDX-License-Identifier: BSD-3-Clause
#include "Palette.h"

namespace gve
{
namespace
{

// Light and distinct: every colour's luminance (Rec. 709) is 0.65-0.87, at
// least 0.3 above ParaView's default grey-blue background (0.34), so a
// translucent, shaded region still reads against it; hues alternate warm and
// cool so neighbours in the order (the first k regions) differ most. The
// histogram deepens the dense bins of these light colours (HistogramShading).
// Measured with Testing/Benchmarks/benchmark_first_picture.py (picture
// contrast against ParaView's default rendering of the same view): the
// landed Tableau 10 (a blue of luminance 0.42, a grey of 0.50) 0.26x on the
// Cranium; a saturated palette of luminance 0.50-0.76 0.54x; this one 0.90x.
constexpr Color Colors[] = {
  { 1.000, 0.720, 0.350 }, // orange
  { 0.520, 0.800, 1.000 }, // sky blue
  { 0.600, 0.900, 0.450 }, // green
  { 1.000, 0.560, 0.560 }, // coral
  { 1.000, 0.880, 0.350 }, // gold
  { 0.800, 0.660, 1.000 }, // violet
  { 0.400, 0.900, 0.820 }, // teal
  { 1.000, 0.620, 0.880 }, // pink
  { 0.820, 0.900, 0.400 }, // lime
  { 0.900, 0.740, 0.560 }, // tan
};

} // namespace

std::size_t paletteSize()
{
  return sizeof(Colors) / sizeof(Colors[0]);
}

Color paletteColor(std::size_t n)
{
  return Colors[n % paletteSize()];
}

} // namespace gve
