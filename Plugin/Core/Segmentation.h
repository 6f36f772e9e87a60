// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <vector>

namespace gve
{

/// Critical point types on the 6-connected histogram mesh.
enum class PointType : std::uint8_t
{
  Empty, ///< count 0: background, not part of the mesh
  Regular,
  Maximum,
  Minimum,
  Saddle ///< two or more upper-link pieces (a k-fold saddle counts k-1 times)
};

/// A histogram cell: the ascending region of one maximum.
struct Cell
{
  std::int32_t maximumBin = -1;
  double maximumHeight = 0.0;
  std::int64_t area = 0; ///< number of bins
  std::uint64_t voxelCount = 0;
  std::uint64_t peakCount = 0; ///< voxels in the maximum's bin
};

/// The mesh over an nx*ny bin grid. Each quad is split along its
/// (i+1,j)-(i,j+1) diagonal, as TTK's implicit triangulation does, so bin
/// (i,j) has neighbours (+1,0) (0,+1) (-1,+1) (-1,0) (0,-1) (+1,-1), listed
/// here in counter-clockwise order; consecutive ones span a triangle.
struct HistogramMesh
{
  int nx = 0;
  int ny = 0;
  static constexpr int NeighbourCount = 6;
  static constexpr int Offsets[6][2] = { { 1, 0 }, { 0, 1 }, { -1, 1 }, { -1, 0 }, { 0, -1 },
    { 1, -1 } };

  /// Neighbour n of bin b, or -1 outside the grid.
  std::int32_t neighbour(std::int32_t b, int n) const
  {
    const int i = b % nx + Offsets[n][0];
    const int j = b / nx + Offsets[n][1];
    return (i < 0 || j < 0 || i >= nx || j >= ny) ? -1 : j * nx + i;
  }
};

/// Total order on bins: by height, ties by bin index (TTK's
/// OrderDisambiguation), so plateaus have exactly one maximum.
inline bool isAbove(const std::vector<double>& h, std::int32_t a, std::int32_t b)
{
  return h[a] > h[b] || (h[a] == h[b] && a > b);
}

struct Segmentation
{
  HistogramMesh mesh;
  std::vector<double> heights;           ///< per bin
  std::vector<std::int32_t> cellOfBin;   ///< -1 for empty bins
  std::vector<PointType> pointType;      ///< per bin
  std::vector<std::uint8_t> upperPieces; ///< per bin: pieces of the upper link
  std::vector<Cell> cells;               ///< ids ordered by decreasing maximum (height, bin)
};

/// Cells by steepest ascent: every non-empty bin follows its highest
/// neighbour to a maximum. This assigns each non-empty bin to exactly one
/// cell and leaves no stray points (the paper's Fig. 4 artefact of tracing
/// boundaries down from saddles), and every cell is connected.
/// counts: histogram counts (emptiness); heights: as computeHeights gives.
Segmentation segmentHistogram(
  const std::vector<std::uint64_t>& counts, const std::vector<double>& heights, int nx, int ny);

} // namespace gve
