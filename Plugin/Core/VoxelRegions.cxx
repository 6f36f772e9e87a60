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
  const VoxelAccess& access, const VoxelIndices& voxels)
{
  // Dense counts (a std::map per voxel cost 100 ms for 3 M voxels).
  std::vector<std::uint64_t> counts;
  std::uint64_t none = 0;
  for (const std::uint32_t v : voxels)
  {
    const std::int32_t c = access.cellOf(v);
    if (c < 0)
    {
      ++none;
      continue;
    }
    if (static_cast<std::size_t>(c) >= counts.size())
    {
      counts.resize(static_cast<std::size_t>(c) + 1, 0);
    }
    ++counts[static_cast<std::size_t>(c)];
  }
  std::vector<std::pair<std::int32_t, std::uint64_t>> out;
  if (none > 0)
  {
    out.emplace_back(-1, none);
  }
  for (std::size_t c = 0; c < counts.size(); ++c)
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

} // namespace

std::vector<VoxelIndices> refineVoxels(const VoxelIndices& voxels, const VoxelSamples& x,
  const VoxelSamples& y, const RefineSettings& settings, int k)
{
  std::vector<VoxelIndices> groups;
  const std::size_t n = voxels.size();
  if (n == 0 || x.size() != n || y.size() != n)
  {
    return groups;
  }
  // Passes over the samples run on every worker, merged in order.
  const unsigned workers = workerCount();
  std::vector<SampleRange> ranges(workers);
  parallelFor(
    0, n,
    [&](std::size_t b, std::size_t e, unsigned w)
    { ranges[w] = rangeOfSamples(x.data() + b, y.data() + b, e - b); },
    workers);
  SampleRange all;
  for (const SampleRange& r : ranges)
  {
    all.xmin = std::min(all.xmin, r.xmin);
    all.xmax = std::max(all.xmax, r.xmax);
    all.ymin = std::min(all.ymin, r.ymin);
    all.ymax = std::max(all.ymax, r.ymax);
  }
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
  std::vector<std::vector<std::uint64_t>> counts(workers);
  // Each worker's chunk, so the fill pass goes over the same voxels whose
  // counts (per worker) give every worker its place in each group.
  std::vector<std::pair<std::size_t, std::size_t>> chunks(workers, { 0, 0 });
  parallelFor(
    0, n,
    [&](std::size_t b, std::size_t e, unsigned w)
    {
      chunks[w] = { b, e };
      auto& counted = counts[w];
      counted.assign(bins, 0);
      std::uint64_t* c = counted.data();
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
  h.counts.assign(bins, 0);
  for (const auto& c : counts)
  {
    for (std::size_t b = 0; b < c.size(); ++b)
    {
      h.counts[b] += c[b];
    }
  }
  WeightOptions rules = settings.weights;
  rules.noiseFraction = std::max(rules.noiseFraction, settings.noiseFraction);
  const Analysis a = analyzeHistogram(h, settings.heights, rules);
  if (a.hierarchy.cellCount < 2)
  {
    return groups;
  }
  const Exploration cut(a.hierarchy, std::max(2, k));
  const auto regions = cut.regions();
  std::vector<std::int32_t> groupOfRegion(static_cast<std::size_t>(a.hierarchy.cellCount), -1);
  for (std::size_t g = 0; g < regions.size(); ++g)
  {
    groupOfRegion[static_cast<std::size_t>(regions[g])] = static_cast<std::int32_t>(g);
  }
  // The group of every bin, and each group's size per worker from the
  // counts: one parallel pass over the voxels fills the groups, each
  // allocated once, in ascending voxel order.
  std::vector<std::int32_t> groupOfBin(bins, -1);
  for (std::size_t b = 0; b < bins; ++b)
  {
    const std::int32_t cell = a.segmentation.cellOfBin[b];
    if (cell >= 0)
    {
      groupOfBin[b] =
        groupOfRegion[static_cast<std::size_t>(cut.regionOfCell()[static_cast<std::size_t>(cell)])];
    }
  }
  std::vector<std::vector<std::size_t>> offsets(
    workers, std::vector<std::size_t>(regions.size(), 0));
  std::vector<std::size_t> sizes(regions.size(), 0);
  for (unsigned w = 0; w < workers; ++w)
  {
    for (std::size_t b = 0; b < counts[w].size(); ++b)
    {
      if (groupOfBin[b] >= 0)
      {
        offsets[w][static_cast<std::size_t>(groupOfBin[b])] += counts[w][b];
      }
    }
    for (std::size_t g = 0; g < sizes.size(); ++g)
    {
      const std::size_t inChunk = offsets[w][g];
      offsets[w][g] = sizes[g]; // where worker w starts writing group g
      sizes[g] += inChunk;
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
  std::vector<VoxelIndices> filled(regions.size());
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    filled[order[i]].resize(sizes[order[i]]);
  }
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
          if (g >= 0 && g != largest)
          {
            *at[static_cast<std::size_t>(g)]++ = voxel[i];
          }
        }
      }
    },
    workers);
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    groups.push_back(std::move(filled[order[i]]));
  }
  return groups;
}

} // namespace gve
