// SPDX-License-Identifier: BSD-3-Clause
// Prints, as a Markdown table, how many splits (and deletes) each phantom
// structure needs under each configuration.   gve-evaluate [--markdown]
#include "Analysis.h"
#include "EvaluationSupport.h"
#include "VolumeFile.h"

#include <cmath>

#include <cstdio>

using namespace gve::testing;

int main(int argc, char** argv)
{
  struct Case
  {
    int n;
    double noise;
  };
  const Case cases[] = { { 64, 4.0 }, { 64, 10.0 }, { 96, 4.0 }, { 96, 10.0 } };
  std::vector<Phantom> phantoms;
  for (const auto& c : cases)
  {
    phantoms.push_back(makePhantom(c.n, c.noise, 7));
  }
  std::printf("| configuration | found (of %d) | total splits | total deletes |",
    static_cast<int>(phantoms.size()) * Phantom::StructureCount);
  for (int s = 1; s <= Phantom::StructureCount; ++s)
  {
    std::printf(" %s |", Phantom::structureName(s));
  }
  std::printf("\n|---|---|---|---|");
  for (int s = 1; s <= Phantom::StructureCount; ++s)
  {
    std::printf("---|");
  }
  std::printf("\n");
  for (const auto& config : standardConfigurations())
  {
    int found = 0, splits = 0, deletes = 0;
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
          splits += sc.splits;
          deletes += sc.deletes;
        }
        char cell[32];
        std::snprintf(cell, sizeof(cell), "%s%s", perStructure[s].empty() ? "" : " ",
          sc.splits >= 0 ? std::to_string(sc.splits).c_str() : "-");
        perStructure[s] += cell;
      }
    }
    std::printf("| %s | %d | %d | %d |", config.name.c_str(), found, splits, deletes);
    for (const auto& s : perStructure)
    {
      std::printf(" %s |", s.c_str());
    }
    std::printf("\n");
  }
  if (argc > 1)
  {
    std::printf("\n| volume | cells | tree height (splits) | mean splits to a cell | log2(cells) "
                "|\n|---|---|---|---|---|\n");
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
    const auto a = gve::analyzeHistogram(h, gve::HeightOptions{}, gve::WeightOptions{});
    const auto shape = gve::hierarchyShape(a.hierarchy);
    const std::string path = argv[i];
    std::printf("| %s | %d | %d | %.1f | %.1f |\n", path.substr(path.find_last_of('/') + 1).c_str(),
      a.hierarchy.cellCount, shape.height, shape.meanLeafDepth,
      std::log2(std::max(1, a.hierarchy.cellCount)));
  }
  std::printf("\nPer structure: splits for the phantoms 64^3 noise 4, 64^3 noise 10, 96^3 noise 4,"
              " 96^3 noise 10 ('-': no region reaches F1 0.9).\n");
  return 0;
}
