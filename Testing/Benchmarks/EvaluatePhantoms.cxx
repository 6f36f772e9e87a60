// SPDX-License-Identifier: BSD-3-Clause
// Prints, as Markdown tables, how many splits (and deletes) each phantom
// structure needs under each configuration, and the hierarchy's shape on
// real volumes:
//   gve-evaluate [VOLUME ...]
//   gve-evaluate --labels VOLUME LABELS   # any volume with a label map
//                                         # (uint8, 0 = background, 1..N)
//   gve-evaluate --carry-over [--no-alignment]
//                                         # each family member's exploration
//                                         # carried to the other eleven
#include "Analysis.h"
#include "CarryOver.h"
#include "EvaluationSupport.h"
#include "Labeling.h"
#include "VolumeFile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include <cstdio>

using namespace gve::testing;

namespace
{

/// A Markdown table header: the leading columns (a format taking the
/// structure total), then one column per phantom structure.
void printStructureTableHeader(const char* leading, int leadingColumns, int total)
{
  std::printf(leading, total);
  for (int s = 1; s <= Phantom::StructureCount; ++s)
  {
    std::printf(" %s |", Phantom::structureName(s));
  }
  std::printf("\n|");
  for (int c = 0; c < leadingColumns + Phantom::StructureCount; ++c)
  {
    std::printf("---|");
  }
  std::printf("\n");
}

int evaluateLabelled(const std::string& volumePath, const std::string& labelPath)
{
  const auto f = readVolumeFile(volumePath);
  const auto l = readVolumeFile(labelPath);
  if (l.type != "uint8" || l.dims != f.dims || f.type != "uint8")
  {
    std::fprintf(stderr, "need a uint8 volume and a uint8 label map of the same size\n");
    return 1;
  }
  Phantom p;
  p.n = f.dims[0];
  if (f.dims[1] != p.n || f.dims[2] != p.n)
  {
    std::fprintf(stderr, "the evaluator takes cubic volumes\n");
    return 1;
  }
  p.values.assign(f.bytes.begin(), f.bytes.end());
  p.truth.assign(l.bytes.begin(), l.bytes.end());
  p.scored.assign(p.values.size(), 1);
  int structures = 0;
  for (auto t : p.truth)
  {
    structures = std::max<int>(structures, t);
  }
  std::printf("| configuration |");
  for (int s = 1; s <= structures; ++s)
  {
    std::printf(" label %d splits / deletes |", s);
  }
  std::printf("\n|---|");
  for (int s = 1; s <= structures; ++s)
  {
    std::printf("---|");
  }
  std::printf("\n");
  for (const auto& config : standardConfigurations())
  {
    gve::Grid g;
    g.dims = f.dims;
    std::vector<std::int32_t> cells(p.values.size());
    gve::VoxelTally tally;
    const auto h = gve::buildHistogram<std::uint8_t>(
      g, p.values.data(), nullptr, gve::HistogramOptions{}, cells.data(), tally);
    const auto a = gve::analyzeHistogram(h, config.heights, config.weights);
    gve::relabelInPlace(cells.data(), cells.size(), a.segmentation.cellOfBin);
    const auto scores = gve::scoreHierarchy(
      a.hierarchy, 6, cells.data(), p.truth.data(), nullptr, cells.size(), structures);
    std::printf("| %s |", config.name.c_str());
    for (const auto& sc : scores)
    {
      std::printf(" %d / %d |", sc.splits, sc.deletes);
    }
    std::printf("\n");
  }
  return 0;
}

} // namespace

namespace
{

/// Per family member, an exploration isolating every structure (splits
/// and components as isolateStructures makes them), carried to each other
/// member; a structure counts where both the source's and the target's own
/// explorations isolate it (F1 >= 0.9), and passes where the carried
/// regions reach F1 >= 0.9 too.
int evaluateCarryOver(bool align)
{
  const std::vector<int> structures = { 1, 2, 3, 4, 5, 6, 7 };
  // A copy: front() of the temporary vector would dangle (it did, and the
  // carry-over numbers before session 16 used whatever its memory held).
  const Configuration config = standardConfigurations().front();
  struct Member
  {
    Phantom phantom;
    std::unique_ptr<AnalysedPhantom> analysed;
    std::unique_ptr<gve::Exploration> exploration;
    std::vector<std::vector<std::int32_t>> kept;
    std::vector<double> f1;
  };
  std::vector<Member> family;
  for (const auto& c : phantomFamily())
  {
    Member m;
    m.phantom = makePhantom(c.n, c.noise, c.seed);
    family.push_back(std::move(m));
  }
  for (Member& m : family)
  {
    m.analysed = analysePhantom(m.phantom, config);
    m.exploration = std::make_unique<gve::Exploration>(m.analysed->analysis.hierarchy, 6);
    m.exploration->setVoxelAccess(&m.analysed->access);
    m.kept = isolateStructures(*m.exploration, *m.analysed, structures);
    const auto regions = gve::regionsOfVoxels(*m.exploration, m.analysed->access);
    for (std::size_t i = 0; i < structures.size(); ++i)
    {
      m.f1.push_back(regionsF1(regions, m.kept[i], m.phantom, structures[i]));
    }
  }
  std::printf("| source | carried F1 >= 0.9 / counted |");
  for (const int s : structures)
  {
    std::printf(" %s |", Phantom::structureName(s));
  }
  std::printf("\n|---|---|");
  for (std::size_t i = 0; i < structures.size(); ++i)
  {
    std::printf("---|");
  }
  std::printf("\n");
  int allGood = 0, allCounted = 0;
  std::vector<double> carryMs; ///< each carryOver call
  const auto cases = phantomFamily();
  for (std::size_t a = 0; a < family.size(); ++a)
  {
    const Member& source = family[a];
    const auto map = gve::describeRegions(
      source.analysed->histogram, source.analysed->analysis.segmentation, *source.exploration);
    std::vector<int> good(structures.size(), 0), counted(structures.size(), 0);
    for (std::size_t b = 0; b < family.size(); ++b)
    {
      if (a == b)
      {
        continue;
      }
      const Member& target = family[b];
      gve::Exploration e(target.analysed->analysis.hierarchy, map.k);
      e.setVoxelAccess(&target.analysed->access);
      const auto started = std::chrono::steady_clock::now();
      const auto result =
        gve::carryOver(map, target.analysed->histogram, target.analysed->analysis.segmentation, e);
      carryMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
          .count());
      const auto regions = gve::regionsOfVoxels(e, target.analysed->access);
      for (std::size_t i = 0; i < structures.size(); ++i)
      {
        if (source.f1[i] < 0.9 || target.f1[i] < 0.9)
        {
          continue;
        }
        std::vector<std::int32_t> mine;
        for (const auto& [from, to] : result.matches)
        {
          if (std::find(source.kept[i].begin(), source.kept[i].end(), from) != source.kept[i].end())
          {
            mine.push_back(to);
          }
        }
        ++counted[i];
        const double f1 = regionsF1(regions, mine, target.phantom, structures[i]);
        good[i] += f1 >= 0.9;
      }
    }
    int g = 0, c = 0;
    for (std::size_t i = 0; i < structures.size(); ++i)
    {
      g += good[i], c += counted[i];
    }
    allGood += g, allCounted += c;
    std::printf(
      "| %d^3, noise %g, seed %u | %d / %d |", cases[a].n, cases[a].noise, cases[a].seed, g, c);
    for (std::size_t i = 0; i < structures.size(); ++i)
    {
      std::printf(" %d / %d |", good[i], counted[i]);
    }
    std::printf("\n");
  }
  std::printf("\nAll sources: %d of %d carried structures with F1 >= 0.9 (%.0f %%).\n", allGood,
    allCounted, allCounted ? 100.0 * allGood / allCounted : 0.0);
  // What a carry costs (the votes, the splits and the re-run components it
  // applies), per target.
  std::sort(carryMs.begin(), carryMs.end());
  if (!carryMs.empty())
  {
    std::printf("A carry-over: median %.1f ms over %zu targets (%.1f to %.1f ms).\n",
      carryMs[carryMs.size() / 2], carryMs.size(), carryMs.front(), carryMs.back());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc >= 2 && std::string(argv[1]) == "--carry-over")
  {
    return evaluateCarryOver(!(argc == 3 && std::string(argv[2]) == "--no-alignment"));
  }
  if (argc == 4 && std::string(argv[1]) == "--labels")
  {
    return evaluateLabelled(argv[2], argv[3]);
  }
  std::vector<Phantom> phantoms;
  for (const auto& c : phantomFamily())
  {
    phantoms.push_back(makePhantom(c.n, c.noise, c.seed));
  }
  // What any union of cells can reach does not depend on the join order,
  // only on the segmentation (the same for every configuration here).
  int reachable = 0;
  for (const auto& p : phantoms)
  {
    std::vector<double> best;
    evaluatePhantom(p, standardConfigurations().front(), 6, &best);
    for (const double f : best)
    {
      reachable += f >= 0.9;
    }
  }
  std::printf("%d of %d phantom structures are reachable by some union of histogram cells "
              "(F1 >= 0.9 away from borders).\n\n",
    reachable, static_cast<int>(phantoms.size()) * Phantom::StructureCount);
  printStructureTableHeader(
    "| configuration | found (of %d) | within one split | total splits | total deletes |", 5,
    static_cast<int>(phantoms.size()) * Phantom::StructureCount);
  for (const auto& config : standardConfigurations())
  {
    int found = 0, splits = 0, deletes = 0, withinOne = 0;
    std::vector<std::string> perStructure(Phantom::StructureCount);
    for (const auto& p : phantoms)
    {
      const auto scores = evaluatePhantom(p, config);
      for (int s = 0; s < Phantom::StructureCount; ++s)
      {
        const auto& sc = scores[s];
        if (sc.splits >= 0)
        {
          ++found;
          withinOne += sc.splits <= 1;
          splits += sc.splits;
          deletes += sc.deletes;
        }
        char cell[32];
        std::snprintf(cell, sizeof(cell), "%s%s", perStructure[s].empty() ? "" : " ",
          sc.splits >= 0 ? std::to_string(sc.splits).c_str() : "-");
        perStructure[s] += cell;
      }
    }
    std::printf(
      "| %s | %d | %d | %d | %d |", config.name.c_str(), found, withinOne, splits, deletes);
    for (const auto& s : perStructure)
    {
      std::printf(" %s |", s.c_str());
    }
    std::printf("\n");
  }
  // Operations of any kind (split, components, refine): what a user can
  // reach with the whole grammar, not only the hierarchy.
  std::printf(
    "\nWith every operation (split, components R 1-2, refine R 2-3; beam search, at most 3):\n\n");
  printStructureTableHeader(
    "| configuration | found (of %d) | within one operation | total operations |", 4,
    static_cast<int>(phantoms.size()) * Phantom::StructureCount);
  const auto configs = standardConfigurations();
  for (const auto* config : { &configs[0], &configs[1] })
  {
    int found = 0, withinOne = 0, operations = 0;
    std::vector<std::string> perStructure(Phantom::StructureCount);
    for (const auto& p : phantoms)
    {
      const auto scores = evaluatePhantomOperations(p, *config);
      for (int s = 0; s < Phantom::StructureCount; ++s)
      {
        const auto& sc = scores[s];
        found += sc.operations >= 0;
        withinOne += sc.operations >= 0 && sc.operations <= 1;
        operations += std::max(0, sc.operations);
        perStructure[s] += (perStructure[s].empty() ? "" : " ") +
                           (sc.operations >= 0 ? std::to_string(sc.operations) : std::string("-"));
      }
    }
    std::printf("| %s | %d | %d | %d |", config->name.c_str(), found, withinOne, operations);
    for (const auto& s : perStructure)
    {
      std::printf(" %s |", s.c_str());
    }
    std::printf("\n");
  }
  if (argc > 1)
  {
    std::printf(
      "\n| volume | configuration | cells | tree height (splits) | mean splits to a cell | "
      "log2(cells) |\n|---|---|---|---|---|---|\n");
  }
  for (int i = 1; i < argc; ++i)
  {
    const auto f = readVolumeFile(argv[i]);
    gve::Grid g;
    g.dims = f.dims;
    g.spacing = f.spacing;
    std::vector<std::int32_t> bins(g.voxelCount());
    gve::VoxelTally tally;
    gve::Histogram2D h;
    if (f.type == "uint8")
      h =
        gve::buildHistogram<std::uint8_t>(g, reinterpret_cast<const std::uint8_t*>(f.bytes.data()),
          nullptr, gve::HistogramOptions{}, bins.data(), tally);
    else if (f.type == "int16")
      h =
        gve::buildHistogram<std::int16_t>(g, reinterpret_cast<const std::int16_t*>(f.bytes.data()),
          nullptr, gve::HistogramOptions{}, bins.data(), tally);
    else if (f.type == "uint16")
      h = gve::buildHistogram<std::uint16_t>(g,
        reinterpret_cast<const std::uint16_t*>(f.bytes.data()), nullptr, gve::HistogramOptions{},
        bins.data(), tally);
    else
      h = gve::buildHistogram<float>(g, reinterpret_cast<const float*>(f.bytes.data()), nullptr,
        gve::HistogramOptions{}, bins.data(), tally);
    const std::string path = argv[i];
    // The filter's default and the paper's configuration, at the filter's
    // heights (log, sigma 1).
    for (const auto* config : { &configs[0], &configs[1] })
    {
      const auto a = gve::analyzeHistogram(h, config->heights, config->weights);
      const auto shape = gve::hierarchyShape(a.hierarchy);
      std::printf("| %s | %s | %d | %d | %.1f | %.1f |\n",
        path.substr(path.find_last_of('/') + 1).c_str(),
        config == &configs[0] ? "default" : "paper", a.hierarchy.cellCount, shape.height,
        shape.meanLeafDepth, std::log2(std::max(1, a.hierarchy.cellCount)));
    }
  }
  std::printf("\nPer structure: splits for each phantom (");
  for (const auto& c : phantomFamily())
  {
    std::printf(
      "%d^3 noise %g seed %u%s", c.n, c.noise, c.seed, &c == &phantomFamily().back() ? "" : ", ");
  }
  std::printf("; '-': no region reaches F1 0.9).\n");
  return 0;
}
