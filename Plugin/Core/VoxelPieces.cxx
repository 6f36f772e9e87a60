// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelPieces.h"

#include <algorithm>

namespace gve
{

bool VoxelPieces::counts(std::uint32_t v, const std::array<int, 3>& dims) const
{
  const std::uint32_t nx = static_cast<std::uint32_t>(std::max(1, dims[0]));
  const std::uint32_t ny = static_cast<std::uint32_t>(std::max(1, dims[1]));
  const std::uint32_t row = v / nx;
  return counts(static_cast<int>(v % nx), static_cast<int>(row % ny), static_cast<int>(row / ny));
}

CountedVoxels::CountedVoxels(const VoxelPieces& pieces, const std::array<int, 3>& dims)
  : Pieces(pieces)
  , Nx(static_cast<std::uint32_t>(std::max(1, dims[0])))
  , Ny(static_cast<std::uint32_t>(std::max(1, dims[1])))
  , X0(static_cast<std::uint32_t>(std::max(0, pieces.counted[0])))
  , X1(static_cast<std::uint32_t>(std::max(0, pieces.counted[1])))
{
}

void CountedVoxels::seek(std::uint32_t v)
{
  const std::uint32_t row = v / Nx;
  RowBegin = row * Nx;
  const int y = static_cast<int>(row % Ny), z = static_cast<int>(row / Ny);
  const auto& c = Pieces.counted;
  RowCounted = y >= c[2] && y < c[3] && z >= c[4] && z < c[5];
}

namespace
{

/// The part of a run of the grid that its rank counts: false when none.
struct CountedPart
{
  int y = 0, z = 0, x0 = 0, x1 = 0;
};
bool countedPart(const VoxelPieces& pieces, const VoxelRun& run, std::uint32_t ny, CountedPart& p)
{
  const auto& c = pieces.counted;
  p.y = static_cast<int>(run.row % ny);
  p.z = static_cast<int>(run.row / ny);
  p.x0 = std::max(static_cast<int>(run.x0), c[0]);
  p.x1 = std::min(static_cast<int>(run.x1), c[1]);
  return p.y >= c[2] && p.y < c[3] && p.z >= c[4] && p.z < c[5] && p.x0 < p.x1;
}

} // namespace

std::vector<VoxelRun> gatherCountedRuns(
  const VoxelPieces& pieces, const std::vector<VoxelRun>& local, const std::array<int, 3>& dims)
{
  const std::uint32_t ny = static_cast<std::uint32_t>(std::max(1, dims[1]));
  const std::uint32_t wholeNy = static_cast<std::uint32_t>(std::max(1, pieces.wholeDims[1]));
  // Three words a run: whole-grid row, x0, x1.
  std::vector<std::uint32_t> words;
  words.reserve(3 * local.size());
  CountedPart p;
  for (const VoxelRun& run : local)
  {
    if (countedPart(pieces, run, ny, p))
    {
      words.push_back(static_cast<std::uint32_t>(p.y + pieces.offset[1]) +
                      wholeNy * static_cast<std::uint32_t>(p.z + pieces.offset[2]));
      words.push_back(static_cast<std::uint32_t>(p.x0 + pieces.offset[0]));
      words.push_back(static_cast<std::uint32_t>(p.x1 + pieces.offset[0]));
    }
  }
  pieces.gather(words);
  std::vector<VoxelRun> runs(words.size() / 3);
  for (std::size_t i = 0; i < runs.size(); ++i)
  {
    runs[i] = VoxelRun{ words[3 * i], words[3 * i + 1], words[3 * i + 2] };
  }
  // Each rank's runs come in its own scan order, which is the whole grid's:
  // merge those sorted stretches (a sort of millions of runs cost more).
  const auto before = [](const VoxelRun& a, const VoxelRun& b)
  { return a.row != b.row ? a.row < b.row : a.x0 < b.x0; };
  std::vector<std::size_t> starts{ 0 };
  for (std::size_t i = 1; i < runs.size(); ++i)
  {
    if (before(runs[i], runs[i - 1]))
    {
      starts.push_back(i);
    }
  }
  starts.push_back(runs.size());
  while (starts.size() > 2)
  {
    std::vector<std::size_t> merged{ 0 };
    for (std::size_t k = 0; k + 1 < starts.size(); k += 2)
    {
      const std::size_t end = k + 2 < starts.size() ? starts[k + 2] : starts[k + 1];
      std::inplace_merge(runs.begin() + static_cast<std::ptrdiff_t>(starts[k]),
        runs.begin() + static_cast<std::ptrdiff_t>(starts[k + 1]),
        runs.begin() + static_cast<std::ptrdiff_t>(end), before);
      merged.push_back(end);
    }
    starts.swap(merged);
  }
  // Counted voxels are disjoint: runs only touch, where a piece border cuts
  // a row. connectedComponents expects maximal runs on a row.
  std::vector<VoxelRun> merged;
  merged.reserve(runs.size());
  for (const VoxelRun& r : runs)
  {
    if (!merged.empty() && merged.back().row == r.row && merged.back().x1 == r.x0)
    {
      merged.back().x1 = r.x1;
    }
    else
    {
      merged.push_back(r);
    }
  }
  return merged;
}

void appendHeldVoxels(
  const VoxelPieces& pieces, const VoxelRun& run, const std::array<int, 3>& dims, VoxelIndices& out)
{
  const std::uint32_t wholeNy = static_cast<std::uint32_t>(std::max(1, pieces.wholeDims[1]));
  const auto& o = pieces.offset;
  const int y = static_cast<int>(run.row % wholeNy) - o[1];
  const int z = static_cast<int>(run.row / wholeNy) - o[2];
  const int x0 = std::max(static_cast<int>(run.x0) - o[0], 0);
  const int x1 = std::min(static_cast<int>(run.x1) - o[0], dims[0]);
  if (y < 0 || y >= dims[1] || z < 0 || z >= dims[2] || x0 >= x1)
  {
    return;
  }
  const std::uint32_t base = (static_cast<std::uint32_t>(z) * static_cast<std::uint32_t>(dims[1]) +
                               static_cast<std::uint32_t>(y)) *
                             static_cast<std::uint32_t>(dims[0]);
  for (int x = x0; x < x1; ++x)
  {
    out.push_back(base + static_cast<std::uint32_t>(x));
  }
}

std::uint64_t countedVoxelCount(
  const VoxelPieces& pieces, const std::vector<VoxelRun>& local, const std::array<int, 3>& dims)
{
  const std::uint32_t ny = static_cast<std::uint32_t>(std::max(1, dims[1]));
  std::vector<std::uint64_t> total{ 0 };
  CountedPart p;
  for (const VoxelRun& run : local)
  {
    if (countedPart(pieces, run, ny, p))
    {
      total[0] += static_cast<std::uint64_t>(p.x1 - p.x0);
    }
  }
  pieces.sum(total);
  return total[0];
}

} // namespace gve
