// SPDX-License-Identifier: BSD-3-Clause
#include "GradientBands.h"

#include "Parallel.h"
#include "TransferImage.h"

#include <algorithm>
#include <cstdint>

namespace gve
{

namespace
{

/// Bit masks of a grid's voxels with every row starting on a 64-bit word.
struct RowBits
{
  std::size_t nx;
  std::size_t count; ///< rows
  std::size_t perRow = (nx + 63) / 64;

  std::size_t words() const { return count * perRow; }
  /// Sets the bits of x in [x0, x1) on a row.
  void set(LargeVector<std::uint64_t>& bits, std::size_t row, std::size_t x0, std::size_t x1) const
  {
    std::uint64_t* w = bits.data() + row * perRow;
    for (std::size_t k = x0 >> 6; x0 < x1 && k <= (x1 - 1) >> 6; ++k)
    {
      const std::size_t lo = std::max(x0, k << 6) - (k << 6);
      const std::size_t hi = std::min(x1, (k + 1) << 6) - (k << 6);
      w[k] |= (hi == 64 ? ~std::uint64_t(0) : ((std::uint64_t(1) << hi) - 1)) &
              ~((std::uint64_t(1) << lo) - 1);
    }
  }
  void clear(LargeVector<std::uint64_t>& bits, std::size_t row) const
  {
    std::fill_n(bits.data() + row * perRow, perRow, 0);
  }
};

} // namespace

bool GradientBands::restore(std::uint16_t* q)
{
  const bool wrote = q && Applied;
  if (wrote)
  {
    std::size_t at = 0;
    for (const VoxelList& list : Lists)
    {
      const std::uint32_t* voxel = list->data();
      const std::uint16_t* saved = ListSaved.data() + at;
      // The lists are disjoint: every worker puts back a share.
      parallelFor(0, list->size(),
        [&](std::size_t b, std::size_t e, unsigned)
        {
          for (std::size_t i = b; i < e; ++i)
          {
            q[voxel[i]] = saved[i];
          }
        });
      at += list->size();
    }
    for (std::size_t i = 0; i < ShellVoxels.size(); ++i)
    {
      q[ShellVoxels[i]] = ShellSaved[i];
    }
  }
  // The buffers' memory stays for the next apply: written again at once,
  // it is not faulted in again.
  Applied = false;
  Key.clear();
  Lists.clear();
  ListSaved.clear();
  ShellVoxels.clear();
  ShellSaved.clear();
  ShellStarts.clear();
  return wrote;
}

std::vector<double> GradientBands::shellGradientSums(std::size_t bands) const
{
  std::vector<double> sums(2 * bands, 0.0);
  for (std::size_t i = 0; Applied && i < ShellStarts.size() && i < bands; ++i)
  {
    const std::size_t end = i + 1 < ShellStarts.size() ? ShellStarts[i + 1] : ShellSaved.size();
    for (std::size_t k = ShellStarts[i]; k < end; ++k)
    {
      sums[2 * i] += ShellSaved[k];
    }
    sums[2 * i + 1] = static_cast<double>(end - ShellStarts[i]);
  }
  return sums;
}

bool GradientBands::apply(
  std::uint16_t* q, std::size_t count, const Exploration& e, const std::array<int, 3>& dims)
{
  static_assert(MaxVoxelRegions <= BandCount, "every voxel region needs a band");
  const std::size_t voxels = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
                             static_cast<std::size_t>(dims[2]);
  const bool restored = restore(q); // the previous bands, if any
  if (!q || e.voxelRegions().empty() || count != voxels)
  {
    return restored;
  }
  // From here restore() puts back whatever was written: out of memory half
  // way leaves the gradient as it was, not half banded for good.
  Applied = true;
  try
  {
    const auto runs = writeRegionBands(q, e, dims);
    // The edges, region by region: the first region to reach a voxel takes it.
    ShellVoxels.clear();
    ShellSaved.clear();
    // (Reserved, not written: a compact region's edge is a fraction of it.)
    ShellVoxels.reserve(ListSaved.size() / 2);
    ShellSaved.reserve(ListSaved.size() / 2);
    ShellStarts.clear();
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      ShellStarts.push_back(ShellVoxels.size());
      writeEdge(q, runs[i], bandShellValue(static_cast<int>(i)), dims);
    }
  }
  catch (const std::bad_alloc&)
  {
    // (A voxel is recorded, then its old value, then it is written.)
    ShellVoxels.resize(std::min(ShellVoxels.size(), ShellSaved.size()));
    restore(q);
    throw;
  }
  Key = bandKey(e);
  return true;
}

bool needsBand(const Exploration& e, std::size_t i)
{
  const std::int32_t r = e.cellCount() + static_cast<std::int32_t>(i);
  if (e.isVisible(r))
  {
    return true;
  }
  const auto& cells = e.voxelRegions()[i].cellVoxels;
  return std::any_of(cells.begin(), cells.end(),
    [&](const auto& cell)
    {
      return cell.first >= 0 && cell.first < e.cellCount() &&
             e.isVisible(e.regionOfCell()[static_cast<std::size_t>(cell.first)]);
    });
}

std::string bandKey(const Exploration& e)
{
  std::string key = e.membershipKey() + "\nbanded ";
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    key += needsBand(e, i) ? '1' : '0';
  }
  return key;
}

std::vector<std::vector<VoxelRun>> GradientBands::writeRegionBands(
  std::uint16_t* q, const Exploration& e, const std::array<int, 3>& dims)
{
  std::size_t inRegions = 0;
  std::vector<char> banded(e.voxelRegions().size());
  for (std::size_t i = 0; i < banded.size(); ++i)
  {
    banded[i] = needsBand(e, i);
    inRegions += banded[i] ? e.voxelRegions()[i].voxels->size() : 0;
  }
  // Bit masks whose rows start on a word: a row's words line up with its
  // neighbour rows', so writeEdge ORs whole words.
  const RowBits rows{ static_cast<std::size_t>(dims[0]),
    static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]) };
  ListSaved.resize(inRegions);
  Claimed.assign(rows.words(), 0);
  std::vector<std::vector<VoxelRun>> runs(e.voxelRegions().size());
  // A list joins Lists (what restore() puts back) once it is written, and
  // that push cannot throw.
  Lists.reserve(e.voxelRegions().size());
  std::size_t at = 0;
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    if (!banded[i])
    {
      continue; // (no runs: no edge either)
    }
    const VoxelList& list = e.voxelRegions()[i].voxels;
    const std::uint16_t band = bandValue(static_cast<int>(i));
    const std::uint32_t* voxel = list->data();
    std::uint16_t* saved = ListSaved.data() + at;
    parallelFor(0, list->size(),
      [&](std::size_t b, std::size_t end, unsigned)
      {
        for (std::size_t j = b; j < end; ++j)
        {
          saved[j] = q[voxel[j]];
          q[voxel[j]] = band;
        }
      });
    Lists.push_back(list);
    at += list->size();
    runs[i] = runsOfVoxels(*list, dims[0]);
    for (const VoxelRun& run : runs[i])
    {
      rows.set(Claimed, run.row, run.x0, run.x1);
    }
  }
  return runs;
}

void GradientBands::writeEdge(std::uint16_t* q, const std::vector<VoxelRun>& runs,
  std::uint16_t shell, const std::array<int, 3>& dims)
{
  const std::size_t nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]),
                    nz = static_cast<std::size_t>(dims[2]);
  const RowBits rows{ nx, ny * nz };
  // (All zero between calls: the rows written are cleared after use.)
  if (Widened.size() != rows.words())
  {
    Widened.assign(rows.words(), 0);
  }
  // Each run widened by one voxel along x on its own row; the rows within
  // one row and one plane of a run's (26-neighbours) are the targets.
  std::vector<std::uint8_t> isTarget(rows.count, 0);
  std::vector<std::uint32_t> targets;
  std::size_t lastRow = SIZE_MAX;
  for (const VoxelRun& run : runs)
  {
    rows.set(Widened, run.row, run.x0 > 0 ? run.x0 - 1 : 0, std::min<std::size_t>(run.x1 + 1, nx));
    if (run.row == lastRow)
    {
      continue; // (the runs are in scan order: a row's nine targets once)
    }
    lastRow = run.row;
    const std::size_t y = run.row % ny, z = run.row / ny;
    for (std::size_t cz = z > 0 ? z - 1 : 0; cz <= std::min(z + 1, nz - 1); ++cz)
    {
      for (std::size_t cy = y > 0 ? y - 1 : 0; cy <= std::min(y + 1, ny - 1); ++cy)
      {
        const std::size_t r = cz * ny + cy;
        if (!isTarget[r])
        {
          isTarget[r] = 1;
          targets.push_back(static_cast<std::uint32_t>(r));
        }
      }
    }
  }
  std::sort(targets.begin(), targets.end());
  // Every target row takes the union of its nine neighbour rows' widened
  // runs, less what is claimed, a word at a time.
  for (const std::uint32_t r : targets)
  {
    const std::size_t y = r % ny, z = r / ny;
    std::uint64_t* claimed = Claimed.data() + r * rows.perRow;
    for (std::size_t k = 0; k < rows.perRow; ++k)
    {
      std::uint64_t near = 0;
      for (std::size_t sz = z > 0 ? z - 1 : 0; sz <= std::min(z + 1, nz - 1); ++sz)
      {
        for (std::size_t sy = y > 0 ? y - 1 : 0; sy <= std::min(y + 1, ny - 1); ++sy)
        {
          near |= Widened[(sz * ny + sy) * rows.perRow + k];
        }
      }
      std::uint64_t fresh = near & ~claimed[k];
      claimed[k] |= fresh;
      while (fresh)
      {
        const std::size_t v = r * nx + k * 64 + static_cast<std::size_t>(__builtin_ctzll(fresh));
        ShellVoxels.push_back(static_cast<std::uint32_t>(v));
        ShellSaved.push_back(q[v]);
        q[v] = shell;
        fresh &= fresh - 1;
      }
    }
  }
  for (const VoxelRun& run : runs)
  {
    rows.clear(Widened, run.row);
  }
}

void GradientBands::forget()
{
  Applied = false;
  Key.clear();
  Lists = {};
  ListSaved = {};
  ShellVoxels = {};
  ShellSaved = {};
  ShellStarts = {};
  Claimed = {};
  Widened = {};
}

} // namespace gve
