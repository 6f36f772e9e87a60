// SPDX-License-Identifier: BSD-3-Clause
#include "ImageGeometry.h"

#include <algorithm>
#include <cmath>

namespace gve
{

std::array<double, 3> ImageGeometry::point(const std::array<double, 3>& index) const
{
  std::array<double, 3> p = origin;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[r] += direction[3 * r + c] * index[c] * spacing[c];
    }
  }
  return p;
}

bool ImageGeometry::index(
  const std::array<double, 3>& world, std::array<double, 3>& out, bool offset) const
{
  // Solves (direction x diag(spacing)) index = world - origin (Cramer).
  std::array<double, 9> m = direction;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[3 * r + c] *= spacing[c];
    }
  }
  auto det = [](const std::array<double, 9>& a)
  {
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
           a[2] * (a[3] * a[7] - a[4] * a[6]);
  };
  const double d = det(m);
  if (std::abs(d) < 1e-300)
  {
    return false;
  }
  std::array<double, 3> b = world;
  for (int r = 0; r < 3 && offset; ++r)
  {
    b[r] -= origin[r];
  }
  for (int c = 0; c < 3; ++c)
  {
    std::array<double, 9> mc = m;
    for (int r = 0; r < 3; ++r)
    {
      mc[3 * r + c] = b[r];
    }
    out[c] = det(mc) / d;
  }
  return true;
}

std::array<double, 6> ImageGeometry::worldBounds(const std::array<int, 6>& indexBox) const
{
  // The box around the index box's eight corners (the direction matrix may
  // rotate it).
  std::array<double, 6> box{ { INFINITY, -INFINITY, INFINITY, -INFINITY, INFINITY, -INFINITY } };
  for (int corner = 0; corner < 8; ++corner)
  {
    const std::array<double, 3> index{ { static_cast<double>(indexBox[(corner & 1) ? 1 : 0]),
      static_cast<double>(indexBox[(corner & 2) ? 3 : 2]),
      static_cast<double>(indexBox[(corner & 4) ? 5 : 4]) } };
    const auto p = this->point(index);
    for (int d = 0; d < 3; ++d)
    {
      box[2 * d] = std::min(box[2 * d], p[d]);
      box[2 * d + 1] = std::max(box[2 * d + 1], p[d]);
    }
  }
  return box;
}

double ImageGeometry::voxelVolume() const
{
  return std::abs(spacing[0] * spacing[1] * spacing[2]);
}

} // namespace gve
