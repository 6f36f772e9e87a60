// SPDX-License-Identifier: BSD-3-Clause
#include "Segmentation.h"

#include <algorithm>
#include <numeric>

namespace gve
{

constexpr int HistogramMesh::Offsets[6][2];

namespace
{

/// Pieces of the link that are above (wantUpper) or below the centre.
/// Absent neighbours (outside, or empty bins) cut the cyclic link open.
int linkPieces(const int state[6], int wanted)
{
  int pieces = 0;
  bool all = true;
  for (int n = 0; n < 6; ++n)
  {
    const int prev = (n + 5) % 6;
    if (state[n] == wanted && state[prev] != wanted)
    {
      ++pieces;
    }
    all = all && state[n] == wanted;
  }
  return all ? 1 : pieces;
}

} // namespace

Segmentation segmentHistogram(
  const std::vector<std::uint64_t>& counts, const std::vector<double>& heights, int nx, int ny)
{
  Segmentation s;
  s.mesh.nx = nx;
  s.mesh.ny = ny;
  s.heights = heights;
  const std::int32_t binTotal = nx * ny;
  s.cellOfBin.assign(binTotal, -1);
  s.pointType.assign(binTotal, PointType::Empty);
  s.upperPieces.assign(binTotal, 0);

  std::vector<std::int32_t> order;
  order.reserve(binTotal);
  for (std::int32_t b = 0; b < binTotal; ++b)
  {
    if (counts[b] > 0)
    {
      order.push_back(b);
    }
  }
  std::sort(order.begin(), order.end(),
    [&](std::int32_t a, std::int32_t b) { return isAbove(heights, a, b); });

  enum
  {
    Absent = 0,
    Lower = 1,
    Upper = 2
  };
  for (const std::int32_t b : order)
  {
    int state[6];
    std::int32_t highest = -1;
    for (int n = 0; n < 6; ++n)
    {
      const std::int32_t q = s.mesh.neighbour(b, n);
      if (q < 0 || counts[q] == 0)
      {
        state[n] = Absent;
        continue;
      }
      const bool up = isAbove(heights, q, b);
      state[n] = up ? Upper : Lower;
      if (up && (highest < 0 || isAbove(heights, q, highest)))
      {
        highest = q;
      }
    }
    const int upper = linkPieces(state, Upper);
    const int lower = linkPieces(state, Lower);
    s.upperPieces[b] = static_cast<std::uint8_t>(upper);
    if (highest < 0)
    {
      s.pointType[b] = PointType::Maximum;
      Cell c;
      c.maximumBin = b;
      c.maximumHeight = heights[b];
      c.peakCount = counts[b];
      s.cellOfBin[b] = static_cast<std::int32_t>(s.cells.size());
      s.cells.push_back(c);
    }
    else
    {
      // Bins are visited from the top, so the higher neighbour has its cell.
      s.cellOfBin[b] = s.cellOfBin[highest];
      s.pointType[b] =
        upper >= 2 ? PointType::Saddle : (lower == 0 ? PointType::Minimum : PointType::Regular);
    }
    Cell& c = s.cells[s.cellOfBin[b]];
    ++c.area;
    c.voxelCount += counts[b];
  }
  return s;
}

} // namespace gve
