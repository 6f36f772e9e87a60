// SPDX-License-Identifier: BSD-3-Clause
#include "Palette.h"

namespace gve
{
namespace
{

// Bright, saturated and distinct: every colour's luminance (Rec. 709) is
// 0.50-0.76, at least 0.15 above ParaView's default grey-blue background
// (0.34) and far enough below the histogram's white for a sparse bin to
// keep its hue; hues alternate warm and cool so neighbours in the order
// (the first k regions) differ most. The landed Tableau 10 had a blue of
// luminance 0.42 and a grey of 0.50: translucent regions in them vanished
// into ParaView's background (measured: picture contrast 0.10-0.27x
// ParaView's default rendering; Testing/Benchmarks/benchmark_first_picture.py).
constexpr Color Colors[] = {
  { 0.980, 0.600, 0.150 }, // orange
  { 0.300, 0.700, 1.000 }, // sky blue
  { 0.450, 0.800, 0.250 }, // green
  { 0.950, 0.380, 0.380 }, // coral red
  { 0.920, 0.780, 0.100 }, // gold
  { 0.700, 0.500, 0.950 }, // violet
  { 0.150, 0.780, 0.700 }, // teal
  { 0.950, 0.450, 0.780 }, // pink
  { 0.720, 0.800, 0.200 }, // lime
  { 0.800, 0.580, 0.380 }, // tan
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
