// SPDX-License-Identifier: BSD-3-Clause
#include "Evaluation.h"

#include "Exploration.h"

#include <algorithm>

namespace gve
{
namespace
{

/// A region reachable by splits: cell c with the first `joins` joins it kept.
struct Node
{
  std::int32_t cell;
  std::int32_t joins;
  int depth;
};

} // namespace

std::vector<StructureScore> scoreHierarchy(const Hierarchy& hierarchy, std::int32_t k,
  const std::int32_t* cellOfVoxel, const std::uint8_t* truth, const std::uint8_t* scored,
  std::size_t voxelCount, int structureCount, double threshold)
{
  const std::size_t cells = static_cast<std::size_t>(hierarchy.cellCount);
  const std::size_t width = static_cast<std::size_t>(structureCount) + 1;
  // Scored voxels of each structure (column 0: the rest) in each cell.
  std::vector<std::uint64_t> perCell(cells * width, 0);
  std::vector<std::uint64_t> structureSize(width, 0);
  for (std::size_t v = 0; v < voxelCount; ++v)
  {
    if ((scored && !scored[v]) || cellOfVoxel[v] < 0 || truth[v] > structureCount)
    {
      continue;
    }
    ++perCell[static_cast<std::size_t>(cellOfVoxel[v]) * width + truth[v]];
    ++structureSize[truth[v]];
  }
  std::vector<std::vector<std::int32_t>> keptAt(cells);
  for (std::size_t s = 0; s < hierarchy.joins.size(); ++s)
  {
    keptAt[hierarchy.joins[s].kept].push_back(static_cast<std::int32_t>(s));
  }
  // Counts of a whole subtree (a cell with all the joins it ever kept),
  // accumulated from the last join backwards: absorbed cells have higher
  // ids than the cells keeping them, so descending ids see children first.
  std::vector<std::uint64_t> subtree(perCell);
  for (std::size_t c = cells; c-- > 0;)
  {
    for (const std::int32_t s : keptAt[c])
    {
      const std::size_t a = static_cast<std::size_t>(hierarchy.joins[s].absorbed);
      for (std::size_t i = 0; i < width; ++i)
      {
        subtree[c * width + i] += subtree[a * width + i];
      }
    }
  }

  std::vector<StructureScore> scores(static_cast<std::size_t>(structureCount));
  const std::int32_t cut = hierarchy.joinsForRegions(k);
  std::vector<Node> stack;
  std::int32_t initialRegions = 0;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const auto& kept = keptAt[c];
    const bool absorbedInCut = std::any_of(hierarchy.joins.begin(), hierarchy.joins.begin() + cut,
      [&](const Join& j) { return j.absorbed == static_cast<std::int32_t>(c); });
    if (absorbedInCut)
    {
      continue;
    }
    ++initialRegions;
    const auto joins = static_cast<std::int32_t>(
      std::count_if(kept.begin(), kept.end(), [&](std::int32_t s) { return s < cut; }));
    stack.push_back(Node{ static_cast<std::int32_t>(c), joins, 0 });
  }
  std::vector<std::uint64_t> counts(width);
  while (!stack.empty())
  {
    const Node n = stack.back();
    stack.pop_back();
    // Counts of the node: the cell's subtree minus the joins not yet made.
    const std::size_t c = static_cast<std::size_t>(n.cell);
    for (std::size_t i = 0; i < width; ++i)
    {
      counts[i] = subtree[c * width + i];
    }
    const auto& kept = keptAt[c];
    for (std::size_t j = static_cast<std::size_t>(n.joins); j < kept.size(); ++j)
    {
      const std::size_t a = static_cast<std::size_t>(hierarchy.joins[kept[j]].absorbed);
      for (std::size_t i = 0; i < width; ++i)
      {
        counts[i] -= subtree[a * width + i];
      }
    }
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < width; ++i)
    {
      total += counts[i];
    }
    bool anyOpen = false;
    for (int s = 1; s <= structureCount; ++s)
    {
      auto& score = scores[s - 1];
      const double f1 = total + structureSize[s] > 0
                          ? 2.0 * counts[s] / static_cast<double>(total + structureSize[s])
                          : 0.0;
      if (f1 >= threshold && (score.splits < 0 || n.depth < score.splits))
      {
        score.splits = n.depth;
        score.deletes = initialRegions + n.depth - 1;
        score.f1 = f1;
      }
      if (score.splits < 0 && f1 > score.f1)
      {
        score.f1 = f1;
      }
      anyOpen = anyOpen || score.splits < 0 || n.depth + 1 < score.splits;
    }
    if (anyOpen && n.joins > 0)
    {
      const std::int32_t latest = kept[static_cast<std::size_t>(n.joins) - 1];
      const std::int32_t a = hierarchy.joins[latest].absorbed;
      stack.push_back(Node{ n.cell, n.joins - 1, n.depth + 1 });
      stack.push_back(Node{ a, static_cast<std::int32_t>(keptAt[a].size()), n.depth + 1 });
    }
  }
  return scores;
}

} // namespace gve

namespace gve
{

HierarchyShape hierarchyShape(const Hierarchy& hierarchy)
{
  struct Subtree
  {
    int height = 0;
    double depthSum = 0.0;
    int leaves = 1;
  };
  const std::size_t cells = static_cast<std::size_t>(hierarchy.cellCount);
  std::vector<std::vector<std::int32_t>> keptAt(cells);
  std::vector<std::uint8_t> absorbed(cells, 0);
  for (std::size_t s = 0; s < hierarchy.joins.size(); ++s)
  {
    keptAt[hierarchy.joins[s].kept].push_back(static_cast<std::int32_t>(s));
    absorbed[hierarchy.joins[s].absorbed] = 1;
  }
  // A split of (c, j) gives (c, j - 1) and the absorbed cell's whole subtree;
  // absorbed cells have higher ids, so descending ids see them first.
  std::vector<Subtree> full(cells);
  for (std::size_t c = cells; c-- > 0;)
  {
    Subtree node;
    for (const std::int32_t s : keptAt[c])
    {
      const Subtree& other = full[static_cast<std::size_t>(hierarchy.joins[s].absorbed)];
      Subtree merged;
      merged.height = 1 + std::max(node.height, other.height);
      merged.leaves = node.leaves + other.leaves;
      merged.depthSum = node.depthSum + other.depthSum + merged.leaves;
      node = merged;
    }
    full[c] = node;
  }
  HierarchyShape shape;
  double depthSum = 0.0;
  for (std::size_t c = 0; c < cells; ++c)
  {
    if (!absorbed[c])
    {
      ++shape.roots;
      shape.height = std::max(shape.height, full[c].height);
      shape.leaves += full[c].leaves;
      depthSum += full[c].depthSum;
    }
  }
  shape.meanLeafDepth = shape.leaves > 0 ? depthSum / shape.leaves : 0.0;
  return shape;
}

std::vector<double> reachableF1(std::int32_t cellCount, const std::int32_t* cellOfVoxel,
  const std::uint8_t* truth, const std::uint8_t* scored, std::size_t voxelCount,
  int structureCount)
{
  const std::size_t cells = static_cast<std::size_t>(std::max(0, cellCount));
  const std::size_t width = static_cast<std::size_t>(structureCount) + 1;
  std::vector<std::uint64_t> perCell(cells * width, 0), size(width, 0);
  std::vector<std::uint64_t> cellTotal(cells, 0);
  for (std::size_t v = 0; v < voxelCount; ++v)
  {
    if ((scored && !scored[v]) || cellOfVoxel[v] < 0 || truth[v] > structureCount)
    {
      continue;
    }
    const std::size_t c = static_cast<std::size_t>(cellOfVoxel[v]);
    ++perCell[c * width + truth[v]];
    ++cellTotal[c];
    ++size[truth[v]];
  }
  std::vector<double> best(static_cast<std::size_t>(structureCount), 0.0);
  std::vector<std::size_t> order(cells);
  for (int s = 1; s <= structureCount; ++s)
  {
    for (std::size_t c = 0; c < cells; ++c)
    {
      order[c] = c;
    }
    auto share = [&](std::size_t c)
    { return cellTotal[c] ? double(perCell[c * width + s]) / double(cellTotal[c]) : 0.0; };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b)
      { return share(a) != share(b) ? share(a) > share(b) : a < b; });
    std::uint64_t tp = 0, taken = 0;
    for (const std::size_t c : order)
    {
      if (perCell[c * width + s] == 0)
      {
        break;
      }
      tp += perCell[c * width + s];
      taken += cellTotal[c];
      const double f1 = 2.0 * double(tp) / double(taken + size[s]);
      best[static_cast<std::size_t>(s - 1)] = std::max(best[static_cast<std::size_t>(s - 1)], f1);
    }
  }
  return best;
}

RegionMatch matchStructure(const std::vector<std::int32_t>& regionOfVoxel,
  const std::uint8_t* truth, const std::uint8_t* scored, int structure)
{
  std::int32_t top = -1;
  for (const std::int32_t r : regionOfVoxel)
  {
    top = std::max(top, r);
  }
  RegionMatch m;
  if (top < 0)
  {
    return m;
  }
  std::vector<std::uint64_t> size(static_cast<std::size_t>(top) + 1, 0), hit(size.size(), 0);
  std::uint64_t truthCount = 0;
  for (std::size_t v = 0; v < regionOfVoxel.size(); ++v)
  {
    const std::int32_t r = regionOfVoxel[v];
    if (r < 0 || (scored && !scored[v]))
    {
      continue;
    }
    const bool in = truth[v] == structure;
    ++size[static_cast<std::size_t>(r)];
    hit[static_cast<std::size_t>(r)] += in;
    truthCount += in;
  }
  std::uint64_t most = 0;
  for (std::size_t r = 0; r < size.size(); ++r)
  {
    const double f1 = size[r] + truthCount > 0 ? 2.0 * hit[r] / static_cast<double>(size[r] + truthCount) : 0.0;
    if (f1 > m.f1)
    {
      m.f1 = f1;
      m.region = static_cast<std::int32_t>(r);
    }
    if (hit[r] > most)
    {
      most = hit[r];
      m.holder = static_cast<std::int32_t>(r);
    }
  }
  return m;
}

OperationScore scoreOperations(const Hierarchy& hierarchy, std::int32_t k, const VoxelAccess& access,
  const std::uint8_t* truth, const std::uint8_t* scored, int structure, int maxOperations,
  double threshold)
{
  struct Candidate
  {
    std::vector<std::string> lines;
    RegionMatch match;
  };
  auto evaluate = [&](const std::vector<std::string>& lines, bool& valid)
  {
    Exploration e(hierarchy, k);
    e.setVoxelAccess(&access);
    valid = e.applyLines(lines).empty();
    return matchStructure(regionsOfVoxels(e, access), truth, scored, structure);
  };
  bool valid = true;
  std::vector<Candidate> beam{ Candidate{ {}, evaluate({}, valid) } };
  OperationScore best;
  best.f1 = beam[0].match.f1;
  if (beam[0].match.f1 >= threshold)
  {
    best.operations = 0;
    return best;
  }
  constexpr std::size_t Width = 4;
  for (int depth = 1; depth <= maxOperations; ++depth)
  {
    std::vector<Candidate> next;
    for (const Candidate& c : beam)
    {
      std::vector<std::int32_t> targets{ c.match.holder };
      if (c.match.region != c.match.holder)
      {
        targets.push_back(c.match.region);
      }
      for (const std::int32_t r : targets)
      {
        if (r < 0)
        {
          continue;
        }
        const std::string id = std::to_string(r);
        for (const std::string& op : { "split " + id, "components " + id + " 1",
               "components " + id + " 2", "refine " + id + " 2", "refine " + id + " 3" })
        {
          Candidate n{ c.lines, {} };
          n.lines.push_back(op);
          n.match = evaluate(n.lines, valid);
          if (!valid)
          {
            continue; // the operation does not apply here
          }
          if (n.match.f1 > best.f1)
          {
            best.f1 = n.match.f1;
            best.lines = n.lines;
          }
          if (n.match.f1 >= threshold)
          {
            best.operations = depth;
            best.f1 = n.match.f1;
            best.lines = n.lines;
            return best;
          }
          next.push_back(std::move(n));
        }
      }
    }
    std::stable_sort(next.begin(), next.end(),
      [](const Candidate& a, const Candidate& b) { return a.match.f1 > b.match.f1; });
    if (next.size() > Width)
    {
      next.resize(Width);
    }
    beam.swap(next);
    if (beam.empty())
    {
      break;
    }
  }
  return best;
}

} // namespace gve
