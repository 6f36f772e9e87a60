// SPDX-License-Identifier: BSD-3-Clause
// Per-stage timing of the core pipeline (median of several runs).
//   gve-benchmark [--runs N] [--sizes 64,128,...] [volume.mha|volume.nhdr ...]
#include "Analysis.h"
#include "Exploration.h"
#include "Labeling.h"
#include "PieceCentres.h"
#include "RegionStatistics.h"
#include "TestSupport.h"
#include "TransferImage.h"
#include "VolumeFile.h"
#include "VoxelRegions.h"

#include <cmath>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace gve;
using Clock = std::chrono::steady_clock;

namespace
{

double millisecondsSince(Clock::time_point t)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const char* const Stages[] = { "ranges", "histogram", "segmentation", "graph", "hierarchy",
  "voxel cells", "cell statistics", "voxel regions", "TOTAL", "relabel after split",
  "components (largest)", "refine (largest)", "cell places" };

template<typename T>
void benchmark(const std::string& name, const Grid& g, const T* values, int runs)
{
  std::map<std::string, std::vector<double>> times;
  std::vector<std::int32_t> cells(g.voxelCount()), regions(g.voxelCount());
  // The filter's 16-bit labels (every histogram here has few enough cells).
  std::vector<std::int16_t> regions16(g.voxelCount());
  const auto* cells16 = reinterpret_cast<const std::int16_t*>(cells.data());
  std::vector<std::uint16_t> gradient(g.voxelCount());
  std::size_t cellCount = 0;
  std::uint64_t largestVoxels = 0;
  for (int run = 0; run < runs; ++run)
  {
    auto t = Clock::now();
    const auto total = Clock::now();
    Histogram2D h;
    // The filter's one-pass gradient histogram: the stencil runs in the
    // ranges pass, the histogram pass reads its stored magnitudes.
    const auto ranges = measureGradient(g, values, cells.data());
    const auto& xr = ranges.x;
    const auto& yr = ranges.y;
    times["ranges"].push_back(millisecondsSince(t));

    t = Clock::now();
    h.x = AxisBinning::fromRange(xr.min, xr.max, 256, std::is_integral_v<T>);
    h.y = AxisBinning::fromRange(yr.min, yr.max, 256, false);
    // The filter stores the 16-bit GradientMagnitude array in this pass.
    const auto span = quantizedGradientSpan(yr.min, yr.max);
    binWithGradient(g, values, h.x, h.y, cells.data(), h.counts,
      QuantizedGradient{ gradient.data(), span[0], span[1] });
    times["histogram"].push_back(millisecondsSince(t));

    t = Clock::now();
    Analysis a;
    // The filter's defaults: log heights, sigma 1, the measured join rules.
    const auto heights =
      computeHeights(h.counts, h.nx(), h.ny(), HeightOptions{ HeightScale::Log, 1.0 });
    a.segmentation = segmentHistogram(h.counts, heights, h.nx(), h.ny());
    times["segmentation"].push_back(millisecondsSince(t));
    t = Clock::now();
    const WeightOptions rules{ false, false, true, SaddleRule::Highest, 0.0005, 0 };
    a.edges = buildCellGraph(a.segmentation, rules.saddle);
    times["graph"].push_back(millisecondsSince(t));
    t = Clock::now();
    a.hierarchy = buildHierarchy(a.segmentation, a.edges, rules);
    times["hierarchy"].push_back(millisecondsSince(t));

    // As the filter: the cell ids shrink to 16 bits in the relabelling
    // pass when they fit, and the later passes read and write 16 bits.
    const bool compact = a.segmentation.cells.size() <= MaximumCompactLabel + 1u;
    const auto relabelRegions = [&](const Exploration& x)
    {
      compact ? relabel(cells16, cells.size(), x.regionOfCell(), regions16.data())
              : relabel(cells.data(), cells.size(), x.regionOfCell(), regions.data());
    };
    t = Clock::now();
    compact ? relabelCompact(cells.data(), cells.size(), a.segmentation.cellOfBin)
            : relabelInPlace(cells.data(), cells.size(), a.segmentation.cellOfBin);
    times["voxel cells"].push_back(millisecondsSince(t));

    // The filter's Regions table statistics: one pass over values and cells.
    t = Clock::now();
    const std::array<int, 3> origin{ { 0, 0, 0 } };
    const double shift = 0.5 * (xr.min + xr.max);
    const auto moments =
      compact ? cellMoments(g, values, cells16, a.segmentation.cells.size(), origin, shift)
              : cellMoments(g, values, cells.data(), a.segmentation.cells.size(), origin, shift);
    times["cell statistics"].push_back(millisecondsSince(t));

    t = Clock::now();
    Exploration e(a.hierarchy, 6);
    relabelRegions(e);
    times["voxel regions"].push_back(millisecondsSince(t));
    times["TOTAL"].push_back(millisecondsSince(total));

    const auto r = e.regions();
    Operation split;
    split.kind = Operation::Kind::Split;
    split.region = r.front();
    t = Clock::now();
    e.apply(split);
    relabelRegions(e);
    times["relabel after split"].push_back(millisecondsSince(t));
    cellCount = a.segmentation.cells.size();
    largestVoxels = 0;

    // Beyond the histogram, on the k-cut's largest region, uncached: the
    // voxels as the filter hands them over (cell ids, a sampler).
    VoxelAccess access;
    access.dims = g.dims;
    if (compact)
    {
      access.cells16 = cells16;
    }
    else
    {
      access.cells32 = cells.data();
    }
    // The filter keeps every voxel's gradient magnitude (its 16-bit
    // GradientMagnitude array): the sampler only looks values up.
    const detail::GradientStencil<T> stencil(g, values);
    std::vector<float> magnitude(g.voxelCount());
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i)
        {
          const std::size_t v =
            i + static_cast<std::size_t>(g.dims[0]) * (j + static_cast<std::size_t>(g.dims[1]) * k);
          const int ijk[3] = { i, j, k };
          magnitude[v] = static_cast<float>(std::sqrt(stencil.magnitudeSquared(v, ijk)));
        }
    access.sample = [&](const VoxelIndices& list, VoxelSamples& x, VoxelSamples& y)
    {
      // On every worker, as the filter's sampler.
      x.resize(list.size());
      y.resize(list.size());
      parallelFor(0, list.size(),
        [&](std::size_t b, std::size_t e, unsigned)
        {
          for (std::size_t i = b; i < e; ++i)
          {
            x[i] = static_cast<float>(values[list[i]]);
            y[i] = magnitude[list[i]];
          }
        });
    };
    access.refine.integerX = std::is_integral_v<T>;
    access.refine.heights = HeightOptions{ HeightScale::Log, 1.0 };
    access.refine.weights = rules;
    // Where each cell's voxels lie (the region map's histogram regions'
    // places): one pass over the voxels, once per analysis.
    {
      Exploration placed(a.hierarchy, 6);
      placed.setVoxelAccess(&access);
      t = Clock::now();
      const auto places = cellPlaces(placed);
      times["cell places"].push_back(places ? millisecondsSince(t) : -1.0);
    }
    Exploration cut(a.hierarchy, 6);
    const auto counts = regionVoxelCounts(a.segmentation.cells, cut);
    const auto largest =
      static_cast<std::int32_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
    largestVoxels = counts[static_cast<std::size_t>(largest)];
    for (const auto kind : { Operation::Kind::Components, Operation::Kind::Refine })
    {
      Exploration e2(a.hierarchy, 6);
      e2.setVoxelAccess(&access);
      Operation op;
      op.kind = kind;
      op.region = largest;
      op.count = kind == Operation::Kind::Components ? 1 : 2;
      t = Clock::now();
      const auto error = e2.apply(op);
      times[kind == Operation::Kind::Components ? "components (largest)" : "refine (largest)"]
        .push_back(error ? -1.0 : millisecondsSince(t));
    }
  }
  std::printf(
    "%-28s %4dx%4dx%4d  %zu cells\n", name.c_str(), g.dims[0], g.dims[1], g.dims[2], cellCount);
  for (const char* stage : Stages)
  {
    std::printf("    %-22s %9.2f ms\n", stage, median(times[stage]));
  }
  std::printf("    (components and refine: the k-cut's largest region, %llu voxels)\n",
    static_cast<unsigned long long>(largestVoxels));
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  int runs = 5;
  std::vector<int> sizes = { 64, 128, 256, 512 };
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
    {
      runs = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc)
    {
      sizes.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');)
      {
        sizes.push_back(std::atoi(item.c_str()));
      }
    }
    else
    {
      files.push_back(argv[i]);
    }
  }
  std::printf("median of %d runs, %u worker threads\n", runs, workerCount());
  for (const int n : sizes)
  {
    const auto v = testing::phantomVolume(n, 1);
    Grid g;
    g.dims = { n, n, n };
    benchmark("synthetic uint8", g, v.data(), runs);
  }
  for (const auto& path : files)
  {
    const auto f = testing::readVolumeFile(path);
    Grid g;
    g.dims = f.dims;
    g.spacing = f.spacing;
    const std::string name = path.substr(path.find_last_of('/') + 1) + " " + f.type;
    if (f.type == "uint8")
      benchmark(name, g, reinterpret_cast<const std::uint8_t*>(f.bytes.data()), runs);
    else if (f.type == "int16")
      benchmark(name, g, reinterpret_cast<const std::int16_t*>(f.bytes.data()), runs);
    else if (f.type == "uint16")
      benchmark(name, g, reinterpret_cast<const std::uint16_t*>(f.bytes.data()), runs);
    else
      benchmark(name, g, reinterpret_cast<const float*>(f.bytes.data()), runs);
  }
  return 0;
}
