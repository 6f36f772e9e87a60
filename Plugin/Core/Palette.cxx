// SPDX-License-Identifier: BSD-3-Clause
#include "Palette.h"

namespace gve
{
namespace
{

// Tableau 10, reordered so the first six (the default k) are the most distinct.
constexpr Color Colors[] = {
  { 0.122, 0.467, 0.706 }, // blue
  { 1.000, 0.498, 0.055 }, // orange
  { 0.173, 0.627, 0.173 }, // green
  { 0.839, 0.153, 0.157 }, // red
  { 0.580, 0.404, 0.741 }, // purple
  { 0.090, 0.745, 0.812 }, // cyan
  { 0.549, 0.337, 0.294 }, // brown
  { 0.890, 0.467, 0.761 }, // pink
  { 0.737, 0.741, 0.133 }, // olive
  { 0.498, 0.498, 0.498 }, // grey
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
