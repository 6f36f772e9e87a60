// SPDX-License-Identifier: BSD-3-Clause
#include "Hierarchy.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <tuple>

namespace gve
{

std::int32_t Hierarchy::joinsForRegions(std::int32_t k) const
{
  const std::int32_t n = cellCount - std::max<std::int32_t>(k, 1);
  return std::clamp<std::int32_t>(n, 0, static_cast<std::int32_t>(joins.size()));
}

namespace
{

struct QueueEntry
{
  double weight;
  std::int32_t a;
  std::int32_t b;
  std::uint32_t version;

  bool operator>(const QueueEntry& o) const
  {
    return std::tie(weight, a, b) > std::tie(o.weight, o.a, o.b);
  }
};

struct Neighbour
{
  std::int32_t saddleBin;
  EdgeOrigin origin;
  std::uint32_t version;
  /// The factors that stay fixed while both cells stay representatives
  /// (persistence, w1, w3); only w2 moves as areas grow.
  EdgeWeight fixed;
};

class Kruskal
{
public:
  Kruskal(const Segmentation& s, const WeightOptions& options)
    : Seg(s)
    , Options(options)
    , Adjacency(s.cells.size())
    , Area(s.cells.size())
  {
    const double w = std::max(0, s.mesh.nx - 1), h = std::max(0, s.mesh.ny - 1);
    Diagonal = std::sqrt(w * w + h * h);
    for (std::size_t c = 0; c < s.cells.size(); ++c)
    {
      Area[c] = static_cast<double>(s.cells[c].area);
    }
  }

  Hierarchy run(const std::vector<CellEdge>& edges)
  {
    for (const CellEdge& e : edges)
    {
      const Neighbour n{ e.saddleBin, e.origin, 0, weightOf(e.a, e.b, e.saddleBin) };
      Adjacency[e.a][e.b] = n;
      Adjacency[e.b][e.a] = n;
      push(e.a, e.b, n);
    }
    Hierarchy result;
    result.cellCount = static_cast<std::int32_t>(Seg.cells.size());
    while (!Queue.empty())
    {
      const QueueEntry top = Queue.top();
      Queue.pop();
      const auto it = Adjacency[top.a].find(top.b);
      if (it == Adjacency[top.a].end() || it->second.version != top.version)
      {
        continue;
      }
      result.joins.push_back(join(top.a, top.b));
    }
    return result;
  }

private:
  EdgeWeight weightOf(std::int32_t a, std::int32_t b, std::int32_t saddleBin) const
  {
    const Cell& ca = Seg.cells[a];
    const Cell& cb = Seg.cells[b];
    const int nx = Seg.mesh.nx;
    const double dx = ca.maximumBin % nx - cb.maximumBin % nx;
    const double dy = ca.maximumBin / nx - cb.maximumBin / nx;
    JoinCandidate c;
    c.maximumHeightA = ca.maximumHeight;
    c.maximumHeightB = cb.maximumHeight;
    c.saddleHeight = Seg.heights[saddleBin];
    c.areaA = Area[a];
    c.areaB = Area[b];
    c.maximumDistance = std::sqrt(dx * dx + dy * dy);
    c.diagonal = Diagonal;
    return computeWeight(c, Options);
  }

  /// The queue key: computeWeight's product, in the same order so that
  /// keys and recorded join weights agree to the bit.
  void push(std::int32_t a, std::int32_t b, const Neighbour& n)
  {
    if (a > b)
    {
      std::swap(a, b);
    }
    const double w2 = Options.useArea ? balanceFactor(Area[a], Area[b]) : 1.0;
    const double key = n.fixed.persistence * n.fixed.w1 * w2 * n.fixed.w3;
    Queue.push(QueueEntry{ key, a, b, n.version });
  }

  void setNeighbour(std::int32_t a, std::int32_t b, const Neighbour& n)
  {
    Adjacency[a][b] = n;
    Adjacency[b][a] = n;
  }

  Join join(std::int32_t a, std::int32_t b)
  {
    // Cell ids are ordered by decreasing maximum: the smaller id is higher.
    const std::int32_t kept = std::min(a, b);
    const std::int32_t absorbed = std::max(a, b);
    Join j;
    j.kept = kept;
    j.absorbed = absorbed;
    j.saddleBin = Adjacency[kept].at(absorbed).saddleBin;
    j.weight = weightOf(kept, absorbed, j.saddleBin);

    Adjacency[kept].erase(absorbed);
    for (const auto& [other, n] : Adjacency[absorbed])
    {
      if (other == kept)
      {
        continue;
      }
      Adjacency[other].erase(absorbed);
      const auto existing = Adjacency[kept].find(other);
      // Two routes to the same neighbour: keep the better representative.
      if (existing == Adjacency[kept].end() ||
          isBetterRepresentative(Seg.heights, n.saddleBin, n.origin, existing->second.saddleBin,
            existing->second.origin))
      {
        setNeighbour(
          kept, other, Neighbour{ n.saddleBin, n.origin, 0, weightOf(kept, other, n.saddleBin) });
      }
    }
    Adjacency[absorbed].clear();
    Area[kept] += Area[absorbed];
    // The kept cell's area changed, so every one of its edges is re-keyed.
    // Only the (smaller id, larger id) side's version is checked on pop.
    for (auto& [other, n] : Adjacency[kept])
    {
      n.version = ++VersionCounter;
      if (other < kept)
      {
        Adjacency[other].at(kept).version = n.version;
      }
      push(kept, other, n);
    }
    return j;
  }

  const Segmentation& Seg;
  WeightOptions Options;
  std::vector<std::map<std::int32_t, Neighbour>> Adjacency;
  std::vector<double> Area;
  double Diagonal = 0.0;
  std::uint32_t VersionCounter = 0;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>> Queue;
};

} // namespace

Hierarchy buildHierarchy(
  const Segmentation& s, const std::vector<CellEdge>& edges, const WeightOptions& options)
{
  return Kruskal(s, options).run(edges);
}

} // namespace gve
