// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelRegions.h"

#include "Analysis.h"
#include "Binning.h"
#include "Exploration.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <map>

namespace gve
{

const std::vector<VoxelList>* VoxelOperationCache::find(const std::string& key)
{
  for (auto it = Entries.begin(); it != Entries.end(); ++it)
  {
    if (it->first == key)
    {
      Entries.splice(Entries.begin(), Entries, it);
      return &Entries.front().second;
    }
  }
  return nullptr;
}

void VoxelOperationCache::store(const std::string& key, std::vector<VoxelList> result)
{
  Entries.emplace_front(key, std::move(result));
  while (Entries.size() > Capacity)
  {
    Entries.pop_back();
  }
}

namespace
{

template<typename Label>
void rowRuns(const Label* cells, std::size_t rowBegin, std::size_t rowEnd, int nx,
  const std::vector<std::uint8_t>& inCell, const LargeVector<std::uint64_t>& taken,
  std::vector<VoxelRun>& out)
{
  const std::size_t cellCount = inCell.size();
  const bool anyTaken = !taken.empty();
  for (std::size_t row = rowBegin; row < rowEnd; ++row)
  {
    const std::size_t base = row * static_cast<std::size_t>(nx);
    const Label* line = cells + base;
    int x = 0;
    while (x < nx)
    {
      auto member = [&](int i)
      {
        const auto c = static_cast<std::int64_t>(line[i]);
        if (c < 0 || static_cast<std::size_t>(c) >= cellCount ||
            !inCell[static_cast<std::size_t>(c)])
        {
          return false;
        }
        const std::size_t v = base + static_cast<std::size_t>(i);
        return !anyTaken || !((taken[v >> 6] >> (v & 63)) & 1u);
      };
      while (x < nx && !member(x))
      {
        ++x;
      }
      if (x == nx)
      {
        break;
      }
      const int x0 = x;
      while (x < nx && member(x))
      {
        ++x;
      }
      out.push_back(VoxelRun{ static_cast<std::uint32_t>(row), static_cast<std::uint32_t>(x0),
        static_cast<std::uint32_t>(x) });
    }
  }
}

} // namespace

std::vector<VoxelRun> cellRuns(const VoxelAccess& access, const std::vector<std::uint8_t>& inCell,
  const LargeVector<std::uint64_t>& taken)
{
  const int nx = access.dims[0];
  const std::size_t rows =
    static_cast<std::size_t>(access.dims[1]) * static_cast<std::size_t>(access.dims[2]);
  // Contiguous row chunks per worker, concatenated in order: scan order.
  const unsigned workers = workerCount();
  std::vector<std::vector<VoxelRun>> parts(std::max(1u, workers));
  parallelFor(
    0, rows,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      if (access.cells16)
      {
        rowRuns(access.cells16, b, e, nx, inCell, taken, parts[w]);
      }
      else if (access.cells32)
      {
        rowRuns(access.cells32, b, e, nx, inCell, taken, parts[w]);
      }
    },
    workers);
  std::vector<VoxelRun> runs;
  std::size_t total = 0;
  for (const auto& p : parts)
  {
    total += p.size();
  }
  runs.reserve(total);
  for (const auto& p : parts)
  {
    runs.insert(runs.end(), p.begin(), p.end());
  }
  return runs;
}

std::vector<std::pair<std::int32_t, std::uint64_t>> cellsOfVoxels(
  const VoxelAccess& access, const VoxelIndices& voxels, std::int32_t cellCount)
{
  // Dense counts (a std::map per voxel cost 100 ms for 3 M voxels); the
  // last entry holds the voxels without a cell.
  const std::size_t cells = static_cast<std::size_t>(std::max(0, cellCount));
  std::vector<std::uint64_t> counts(cells + 1, 0);
  const auto add = [&](std::uint32_t v)
  {
    const std::int32_t c = access.cellOf(v);
    ++counts[c >= 0 && static_cast<std::size_t>(c) < cells ? static_cast<std::size_t>(c) : cells];
  };
  if (access.pieces)
  {
    CountedVoxels counted(*access.pieces, access.dims);
    for (const std::uint32_t v : voxels)
    {
      if (counted(v))
      {
        add(v);
      }
    }
    access.pieces->sum(counts);
  }
  else
  {
    for (const std::uint32_t v : voxels)
    {
      add(v);
    }
  }
  std::vector<std::pair<std::int32_t, std::uint64_t>> out;
  if (counts[cells] > 0)
  {
    out.emplace_back(-1, counts[cells]);
  }
  for (std::size_t c = 0; c < cells; ++c)
  {
    if (counts[c] > 0)
    {
      out.emplace_back(static_cast<std::int32_t>(c), counts[c]);
    }
  }
  return out;
}

namespace
{

struct SampleRange
{
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
};

/// The x and y ranges of the n sample pairs whose values are both finite.
SampleRange rangeOfSamples(const float* x, const float* y, std::size_t n)
{
  float xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  std::size_t i = 0;
#if defined(__SSE2__)
  // Four pairs at a time (the pass reads 8 bytes a voxel of millions):
  // a pair with a NaN or infinite value is replaced by the neutral bounds.
  const __m128 infinity = _mm_set1_ps(INFINITY), minusInfinity = _mm_set1_ps(-INFINITY);
  const __m128 magnitude = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
  __m128 xl = infinity, xh = minusInfinity, yl = infinity, yh = minusInfinity;
  const auto choose = [](__m128 mask, __m128 a, __m128 b)
  { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); };
  for (; i + 4 <= n; i += 4)
  {
    const __m128 a = _mm_loadu_ps(x + i), b = _mm_loadu_ps(y + i);
    const __m128 finite = _mm_and_ps(_mm_cmplt_ps(_mm_and_ps(a, magnitude), infinity),
      _mm_cmplt_ps(_mm_and_ps(b, magnitude), infinity));
    xl = _mm_min_ps(xl, choose(finite, a, infinity));
    xh = _mm_max_ps(xh, choose(finite, a, minusInfinity));
    yl = _mm_min_ps(yl, choose(finite, b, infinity));
    yh = _mm_max_ps(yh, choose(finite, b, minusInfinity));
  }
  alignas(16) float lanes[4][4];
  _mm_store_ps(lanes[0], xl);
  _mm_store_ps(lanes[1], xh);
  _mm_store_ps(lanes[2], yl);
  _mm_store_ps(lanes[3], yh);
  for (int l = 0; l < 4; ++l)
  {
    xlo = std::min(xlo, lanes[0][l]);
    xhi = std::max(xhi, lanes[1][l]);
    ylo = std::min(ylo, lanes[2][l]);
    yhi = std::max(yhi, lanes[3][l]);
  }
#endif
  for (; i < n; ++i)
  {
    if (std::isfinite(x[i]) && std::isfinite(y[i]))
    {
      xlo = std::min(xlo, x[i]);
      xhi = std::max(xhi, x[i]);
      ylo = std::min(ylo, y[i]);
      yhi = std::max(yhi, y[i]);
    }
  }
  return SampleRange{ xlo, xhi, ylo, yhi };
}

/// Stage 1 of refine: the samples' ranges, with pieces those of every
/// rank's counted samples (counted: one flag a sample, else nullptr).
SampleRange refineRange(const VoxelSamples& x, const VoxelSamples& y, std::size_t n,
  const std::uint8_t* counted, const VoxelPieces* pieces, unsigned workers)
{
  std::vector<SampleRange> ranges(workers);
  parallelFor(
    0, n,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      if (!counted)
      {
        ranges[w] = rangeOfSamples(x.data() + b, y.data() + b, e - b);
        return;
      }
      for (std::size_t i = b; i < e; ++i)
      {
        if (counted[i])
        {
          const SampleRange one = rangeOfSamples(x.data() + i, y.data() + i, 1);
          ranges[w].xmin = std::min(ranges[w].xmin, one.xmin);
          ranges[w].xmax = std::max(ranges[w].xmax, one.xmax);
          ranges[w].ymin = std::min(ranges[w].ymin, one.ymin);
          ranges[w].ymax = std::max(ranges[w].ymax, one.ymax);
        }
      }
    },
    workers);
  SampleRange all;
  for (const SampleRange& r : ranges)
  {
    all.xmin = std::min(all.xmin, r.xmin);
    all.xmax = std::max(all.xmax, r.xmax);
    all.ymin = std::min(all.ymin, r.ymin);
    all.ymax = std::max(all.ymax, r.ymax);
  }
  if (pieces)
  {
    std::vector<double> m{ all.xmin, -all.xmax, all.ymin, -all.ymax };
    pieces->minimum(m);
    all = SampleRange{ m[0], -m[1], m[2], -m[3] };
  }
  return all;
}

/// Stage 2 of refine: per worker chunk, the voxels in each bin (what the
/// fill pass writes), and the region's histogram (with pieces: of the
/// counted voxels, summed over the ranks).
template<typename BinOf>
void countBins(const BinOf& binOf, std::size_t n, std::size_t bins, const std::uint8_t* counted,
  const VoxelPieces* pieces, unsigned workers, std::vector<std::vector<std::uint64_t>>& counts,
  std::vector<std::pair<std::size_t, std::size_t>>& chunks, std::vector<std::uint64_t>& histogram)
{
  counts.assign(workers, {});
  chunks.assign(workers, { 0, 0 });
  std::vector<std::vector<std::uint64_t>> countedCounts(counted ? workers : 0);
  parallelFor(
    0, n,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      chunks[w] = { b, e };
      counts[w].assign(bins, 0);
      std::uint64_t* c = counts[w].data();
      if (counted)
      {
        countedCounts[w].assign(bins, 0);
        for (std::size_t i = b; i < e; ++i)
        {
          const std::int32_t bin = binOf(i);
          if (bin >= 0)
          {
            ++c[static_cast<std::size_t>(bin)];
            countedCounts[w][static_cast<std::size_t>(bin)] += counted[i];
          }
        }
        return;
      }
      // Neighbouring voxels often share a bin: runs keep the increments
      // off one slot's store-to-load chain.
      std::int32_t runBin = -1;
      std::uint64_t runLength = 0;
      for (std::size_t i = b; i < e; ++i)
      {
        const std::int32_t bin = binOf(i);
        if (bin != runBin)
        {
          if (runBin >= 0)
          {
            c[static_cast<std::size_t>(runBin)] += runLength;
          }
          runBin = bin;
          runLength = 0;
        }
        ++runLength;
      }
      if (runBin >= 0)
      {
        c[static_cast<std::size_t>(runBin)] += runLength;
      }
    },
    workers);
  histogram.assign(bins, 0);
  for (const auto& c : counted ? countedCounts : counts)
  {
    for (std::size_t b = 0; b < c.size(); ++b)
    {
      histogram[b] += c[b];
    }
  }
  if (pieces)
  {
    pieces->sum(histogram);
  }
}

/// Stage 3 of refine: the group (region of the k-cut of the region's own
/// hierarchy) of every bin, -1 for none; empty when there is one cell.
std::vector<std::int32_t> groupsOfBins(
  const Histogram2D& h, const RefineSettings& settings, int k, std::size_t& groupCount)
{
  WeightOptions rules = settings.weights;
  rules.noiseFraction = std::max(rules.noiseFraction, settings.noiseFraction);
  const Analysis a = analyzeHistogram(h, settings.heights, rules);
  if (a.hierarchy.cellCount < 2)
  {
    return {};
  }
  const Exploration cut(a.hierarchy, std::max(2, k));
  const auto regions = cut.regions();
  groupCount = regions.size();
  std::vector<std::int32_t> groupOfRegion(static_cast<std::size_t>(a.hierarchy.cellCount), -1);
  for (std::size_t g = 0; g < regions.size(); ++g)
  {
    groupOfRegion[static_cast<std::size_t>(regions[g])] = static_cast<std::int32_t>(g);
  }
  std::vector<std::int32_t> groupOfBin(h.counts.size(), -1);
  for (std::size_t b = 0; b < groupOfBin.size(); ++b)
  {
    const std::int32_t cell = a.segmentation.cellOfBin[b];
    if (cell >= 0)
    {
      groupOfBin[b] =
        groupOfRegion[static_cast<std::size_t>(cut.regionOfCell()[static_cast<std::size_t>(cell)])];
    }
  }
  return groupOfBin;
}

/// Stage 4 of refine: every group but the largest (order[0]) gets its
/// voxels, each worker writing its chunk's from its offsets.
template<typename BinOf>
void fillGroups(const BinOf& binOf, const std::vector<std::int32_t>& groupOfBin,
  const VoxelIndices& voxels, const std::vector<std::pair<std::size_t, std::size_t>>& chunks,
  const std::vector<std::vector<std::size_t>>& offsets, const std::vector<std::size_t>& order,
  std::vector<VoxelIndices>& filled)
{
  const unsigned workers = static_cast<unsigned>(chunks.size());
  const auto largest = static_cast<std::int32_t>(order[0]);
  parallelFor(
    0, workers,
    [&](std::size_t wb, std::size_t we, unsigned)
    {
      for (std::size_t w = wb; w < we; ++w)
      {
        // Each group's write position in a local pointer, and the largest
        // group's voxels skipped (most of the region's, not listed).
        std::vector<std::uint32_t*> at(filled.size(), nullptr);
        for (std::size_t g = 0; g < filled.size(); ++g)
        {
          at[g] = filled[g].empty() ? nullptr : filled[g].data() + offsets[w][g];
        }
        const std::int32_t* groupOf = groupOfBin.data();
        const std::uint32_t* voxel = voxels.data();
        const std::size_t end = chunks[w].second;
        if (order.size() == 2)
        {
          // One group to list (k = 2, the default): its pointer in a register.
          const auto target = static_cast<std::int32_t>(order[1]);
          std::uint32_t* out = at[order[1]];
          for (std::size_t i = chunks[w].first; i < end; ++i)
          {
            const std::int32_t bin = binOf(i);
            if (bin >= 0 && groupOf[bin] == target)
            {
              *out++ = voxel[i];
            }
          }
          continue;
        }
        for (std::size_t i = chunks[w].first; i < end; ++i)
        {
          const std::int32_t bin = binOf(i);
          const std::int32_t g = bin >= 0 ? groupOf[bin] : -1;
          // (A group no rank counts a voxel of is not listed: with pieces,
          // voxels a rank holds but does not count may still fall in it.)
          if (g >= 0 && g != largest && at[static_cast<std::size_t>(g)])
          {
            *at[static_cast<std::size_t>(g)]++ = voxel[i];
          }
        }
      }
    },
    workers);
}

} // namespace

std::vector<VoxelIndices> refineVoxels(const VoxelIndices& voxels, const VoxelSamples& x,
  const VoxelSamples& y, const RefineSettings& settings, int k, const VoxelPieces* pieces,
  const std::array<int, 3>& dims)
{
  std::vector<VoxelIndices> groups;
  // With pieces every rank goes through every collective, voxels or not.
  const std::size_t n = x.size() == voxels.size() && y.size() == voxels.size() ? voxels.size() : 0;
  if (n == 0 && !pieces)
  {
    return groups;
  }
  std::vector<std::uint8_t> counted;
  if (pieces)
  {
    counted.resize(n);
    CountedVoxels countedHere(*pieces, dims);
    for (std::size_t i = 0; i < n; ++i)
    {
      counted[i] = countedHere(voxels[i]);
    }
  }
  const std::uint8_t* countedFlags = pieces ? counted.data() : nullptr;
  const unsigned workers = workerCount();
  const SampleRange all = refineRange(x, y, n, countedFlags, pieces, workers);
  if (!(all.xmin <= all.xmax))
  {
    return groups;
  }
  // The region's own ranges, at the analysis's bin counts: finer bins
  // where the region lies, which is what lets a shoulder of the whole
  // histogram become a peak of its own.
  Histogram2D h;
  h.x = AxisBinning::fromRange(all.xmin, all.xmax, settings.binsX, settings.integerX);
  h.y = AxisBinning::fromRange(all.ymin, all.ymax, settings.binsY, false);
  const std::size_t bins = static_cast<std::size_t>(h.nx()) * static_cast<std::size_t>(h.ny());
  // The bin of a sample, computed again in the fill pass rather than
  // stored: writing 4 bytes per voxel costs more than two lookups. (By
  // value: the passes' stores must not make the compiler reload it.)
  const auto binOf = [bx = BinLookup(h.x), by = BinLookup(h.y), nx = h.nx(), xs = x.data(),
                       ys = y.data()](std::size_t i) -> std::int32_t
  {
    const int i0 = bx(xs[i]), j0 = by(ys[i]);
    return i0 >= 0 && j0 >= 0 ? j0 * nx + i0 : -1;
  };
  // Each worker's chunk, so the fill pass goes over the same voxels whose
  // counts (per worker) give every worker its place in each group.
  std::vector<std::vector<std::uint64_t>> counts;
  std::vector<std::pair<std::size_t, std::size_t>> chunks;
  countBins(binOf, n, bins, countedFlags, pieces, workers, counts, chunks, h.counts);
  std::size_t groupCount = 0;
  const std::vector<std::int32_t> groupOfBin = groupsOfBins(h, settings, k, groupCount);
  if (groupOfBin.empty())
  {
    return groups;
  }
  // Each group's size (from the region's histogram: over all ranks), and
  // per worker where it starts writing each group (from its own counts).
  std::vector<std::uint64_t> sizes(groupCount, 0), held(groupCount, 0);
  for (std::size_t b = 0; b < bins; ++b)
  {
    if (groupOfBin[b] >= 0)
    {
      sizes[static_cast<std::size_t>(groupOfBin[b])] += h.counts[b];
    }
  }
  std::vector<std::vector<std::size_t>> offsets(workers, std::vector<std::size_t>(groupCount, 0));
  for (unsigned w = 0; w < workers; ++w)
  {
    for (std::size_t b = 0; b < counts[w].size(); ++b)
    {
      if (groupOfBin[b] >= 0)
      {
        offsets[w][static_cast<std::size_t>(groupOfBin[b])] += counts[w][b];
      }
    }
    for (std::size_t g = 0; g < groupCount; ++g)
    {
      const std::size_t inChunk = offsets[w][g];
      offsets[w][g] = held[g]; // where worker w starts writing group g
      held[g] += inChunk;
    }
  }
  // Largest first (ties in cut order); the largest stays the region, so its
  // voxels (most of the region's) are not written again.
  std::vector<std::size_t> order;
  for (std::size_t g = 0; g < sizes.size(); ++g)
  {
    if (sizes[g] > 0)
    {
      order.push_back(g);
    }
  }
  std::stable_sort(
    order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return sizes[p] > sizes[q]; });
  if (order.size() < 2)
  {
    return groups;
  }
  std::vector<VoxelIndices> filled(groupCount);
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    filled[order[i]].resize(held[order[i]]);
  }
  fillGroups(binOf, groupOfBin, voxels, chunks, offsets, order, filled);
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    groups.push_back(std::move(filled[order[i]]));
  }
  return groups;
}

void sampleVoxels(const VoxelIndices& voxels, const ScalarView& values,
  const std::uint16_t* gradient, double gradientOrigin, double gradientScale, double valueOrigin,
  VoxelSamples& xs, VoxelSamples& ys)
{
  xs.resize(voxels.size());
  ys.resize(voxels.size());
  // Plain reads of two arrays: every worker takes a share of the list.
  parallelFor(0, voxels.size(),
    [&](std::size_t b, std::size_t e, unsigned)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        ys[i] = static_cast<float>(gradientOrigin + gradientScale * gradient[voxels[i]]);
      }
      if (values)
      {
        visitScalars(values,
          [&](const auto* p)
          {
            for (std::size_t i = b; i < e; ++i)
            {
              xs[i] = static_cast<float>(static_cast<double>(p[voxels[i]]) - valueOrigin);
            }
          });
      }
    });
}

} // namespace gve
