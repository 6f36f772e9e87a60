// SPDX-License-Identifier: BSD-3-Clause
#include "ParallelReductions.h"

#include <algorithm>
#include <limits>

namespace gve
{

ValueRange reduceRange(Communicator& ranks, const ValueRange& local)
{
  if (!ranks.distributed())
  {
    return local;
  }
  const double low = local.valid ? local.min : std::numeric_limits<double>::infinity();
  const double high = local.valid ? local.max : -std::numeric_limits<double>::infinity();
  double globalLow = low, globalHigh = high;
  ranks.allReduce(&low, &globalLow, 1, ReduceOp::Min);
  ranks.allReduce(&high, &globalHigh, 1, ReduceOp::Max);
  ValueRange r;
  if (globalLow <= globalHigh)
  {
    r.include(globalLow);
    r.include(globalHigh);
  }
  return r;
}

void reduceCounts(Communicator& ranks, std::vector<std::uint64_t>& counts, VoxelTally& tally)
{
  const std::vector<std::uint64_t> local(counts);
  ranks.allReduce(local.data(), counts.data(), counts.size(), ReduceOp::Sum);
  const std::uint64_t t[4] = { tally.binned, tally.nonFinite, tally.excluded, tally.outOfRange };
  std::uint64_t all[4];
  ranks.allReduce(t, all, 4, ReduceOp::Sum);
  tally.binned = all[0];
  tally.nonFinite = all[1];
  tally.excluded = all[2];
  tally.outOfRange = all[3];
}

void reduceMoments(
  Communicator& ranks, std::vector<CellMoments>& moments, const VoxelPieces* section)
{
  const std::size_t n = moments.size();
  std::vector<double> sums(6 * n), lows(4 * n), highs(4 * n);
  for (std::size_t c = 0; c < n; ++c)
  {
    const CellMoments& m = moments[c];
    const double s[6] = { m.count, m.sum, m.sumSquares, m.indexSum[0], m.indexSum[1],
      m.indexSum[2] };
    const double lo[4] = { m.min, m.indexLow[0], m.indexLow[1], m.indexLow[2] };
    const double hi[4] = { m.max, m.indexHigh[0], m.indexHigh[1], m.indexHigh[2] };
    std::copy(s, s + 6, sums.begin() + 6 * c);
    std::copy(lo, lo + 4, lows.begin() + 4 * c);
    std::copy(hi, hi + 4, highs.begin() + 4 * c);
  }
  std::vector<double> sumsAll(sums.size()), lowsAll(lows.size()), highsAll(highs.size());
  // Inside a section, every buffer is there before the ranks agree to go on.
  if (section && section->agree && !section->agree(true))
  {
    throw CollectiveAbandoned();
  }
  ranks.allReduce(sums.data(), sumsAll.data(), sums.size(), ReduceOp::Sum);
  ranks.allReduce(lows.data(), lowsAll.data(), lows.size(), ReduceOp::Min);
  ranks.allReduce(highs.data(), highsAll.data(), highs.size(), ReduceOp::Max);
  for (std::size_t c = 0; c < n; ++c)
  {
    CellMoments& m = moments[c];
    m.count = sumsAll[6 * c];
    m.sum = sumsAll[6 * c + 1];
    m.sumSquares = sumsAll[6 * c + 2];
    m.min = lowsAll[4 * c];
    m.max = highsAll[4 * c];
    for (int a = 0; a < 3; ++a)
    {
      m.indexSum[a] = sumsAll[6 * c + 3 + a];
      m.indexLow[a] = lowsAll[4 * c + 1 + a];
      m.indexHigh[a] = highsAll[4 * c + 1 + a];
    }
  }
}

VoxelPieces voxelPieces(Communicator& ranks, const int gridExtent[6], const int wholeExtent[6],
  const std::array<int, 6>& counted)
{
  VoxelPieces p;
  for (int a = 0; a < 3; ++a)
  {
    p.offset[a] = gridExtent[2 * a] - wholeExtent[2 * a];
    p.wholeDims[a] = wholeExtent[2 * a + 1] - wholeExtent[2 * a] + 1;
  }
  p.counted = counted;
  Communicator* c = &ranks;
  // Each collective first asks whether every rank can go on (after its own
  // allocations): a rank that ran out of memory answers no there, once,
  // from collectively()'s handler, and no rank waits for it.
  p.agree = [c](bool ok) { return c->all(ok); };
  p.sum = [c](std::vector<std::uint64_t>& v)
  {
    const std::vector<std::uint64_t> local(v);
    c->goOnTogether(true);
    c->allReduce(local.data(), v.data(), v.size(), ReduceOp::Sum);
  };
  p.minimum = [c](std::vector<double>& v)
  {
    const std::vector<double> local(v);
    c->goOnTogether(true);
    c->allReduce(local.data(), v.data(), v.size(), ReduceOp::Min);
  };
  p.gather = [c](std::vector<std::uint32_t>& v) { v = c->allGather(v); }; // (agrees itself)
  return p;
}

void agreeRunStarts(Communicator& ranks, std::vector<std::uint64_t>& starts, bool inPieces)
{
  if (!ranks.distributed() || starts.empty())
  {
    return;
  }
  if (inPieces)
  {
    const std::vector<std::uint64_t> mine(starts);
    ranks.allReduce(mine.data(), starts.data(), starts.size(), ReduceOp::Sum);
  }
  else
  {
    ranks.broadcast(starts.data(), starts.size() * sizeof(std::uint64_t), 0);
  }
}

} // namespace gve
