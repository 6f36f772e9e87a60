// SPDX-License-Identifier: BSD-3-Clause
#include "Hierarchy.h"

#include <algorithm>
#include <cmath>
#include <map>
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

/// A candidate join; a < b. Ordered by (tier, key, a, b), so the noise tier
/// goes first and ties are deterministic.
struct Edge
{
  double key;
  std::int32_t a;
  std::int32_t b;
  int tier = 1; ///< 0: it joins a noise cell (WeightOptions noise tier)

  bool operator<(const Edge& o) const
  {
    return std::tie(tier, key, a, b) < std::tie(o.tier, o.key, o.a, o.b);
  }
};

/// Binary min-heap of edge ids whose keys can move either way in place.
/// Re-keying an edge after a join sifts it a few levels (w2 changes little)
/// instead of queueing a stale copy, so the heap stays as small as the live
/// edges and keeps in cache.
class EdgeHeap
{
public:
  explicit EdgeHeap(const std::vector<Edge>& edges)
    : Edges(edges)
  {
  }

  bool empty() const { return Heap.empty(); }
  std::int32_t top() const { return Heap.front(); }

  void insert(std::int32_t id)
  {
    if (static_cast<std::size_t>(id) >= Position.size())
    {
      Position.resize(static_cast<std::size_t>(id) + 1, -1);
    }
    Position[id] = static_cast<std::int32_t>(Heap.size());
    Heap.push_back(id);
    siftUp(Position[id]);
  }

  void erase(std::int32_t id)
  {
    const std::int32_t at = Position[id];
    const std::int32_t last = Heap.back();
    Heap.pop_back();
    Position[id] = -1;
    if (last != id)
    {
      Heap[at] = last;
      Position[last] = at;
      update(last);
    }
  }

  /// Restores the order after the key or ends of edge id changed.
  void update(std::int32_t id)
  {
    const std::int32_t at = Position[id];
    if (siftUp(at) == at)
    {
      siftDown(at);
    }
  }

private:
  bool less(std::int32_t i, std::int32_t j) const { return Edges[Heap[i]] < Edges[Heap[j]]; }

  void swapAt(std::int32_t i, std::int32_t j)
  {
    std::swap(Heap[i], Heap[j]);
    Position[Heap[i]] = i;
    Position[Heap[j]] = j;
  }

  std::int32_t siftUp(std::int32_t i)
  {
    while (i > 0 && less(i, (i - 1) / 2))
    {
      swapAt(i, (i - 1) / 2);
      i = (i - 1) / 2;
    }
    return i;
  }

  void siftDown(std::int32_t i)
  {
    const std::int32_t n = static_cast<std::int32_t>(Heap.size());
    for (;;)
    {
      std::int32_t smallest = i;
      for (const std::int32_t c : { 2 * i + 1, 2 * i + 2 })
      {
        if (c < n && less(c, smallest))
        {
          smallest = c;
        }
      }
      if (smallest == i)
      {
        return;
      }
      swapAt(i, smallest);
      i = smallest;
    }
  }

  const std::vector<Edge>& Edges;
  std::vector<std::int32_t> Heap;
  std::vector<std::int32_t> Position;
};

struct Neighbour
{
  std::int32_t saddleBin;
  EdgeOrigin origin;
  std::int32_t edge; ///< id in the edge store, the same on both sides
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
    , Queue(Edges)
  {
    const double w = std::max(0, s.mesh.nx - 1), h = std::max(0, s.mesh.ny - 1);
    Diagonal = std::sqrt(w * w + h * h);
    Voxels.resize(s.cells.size());
    for (std::size_t c = 0; c < s.cells.size(); ++c)
    {
      Area[c] = static_cast<double>(s.cells[c].area);
      Voxels[c] = s.cells[c].voxelCount;
      TotalVoxels += s.cells[c].voxelCount;
    }
  }

  Hierarchy run(const std::vector<CellEdge>& edges)
  {
    Edges.reserve(edges.size());
    for (const CellEdge& e : edges)
    {
      const auto id = static_cast<std::int32_t>(Edges.size());
      const Neighbour n{ e.saddleBin, e.origin, id, weightOf(e.a, e.b, e.saddleBin) };
      Adjacency[e.a][e.b] = n;
      Adjacency[e.b][e.a] = n;
      Edges.push_back(edgeOf(e.a, e.b, n));
      Queue.insert(id);
    }
    Hierarchy result;
    result.cellCount = static_cast<std::int32_t>(Seg.cells.size());
    while (!Queue.empty())
    {
      const std::int32_t id = Queue.top();
      Queue.erase(id);
      result.joins.push_back(join(Edges[id].a, Edges[id].b));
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
  double keyOf(std::int32_t a, std::int32_t b, const Neighbour& n) const
  {
    const double w2 = Options.useArea ? balanceFactor(Area[a], Area[b]) : 1.0;
    return n.fixed.persistence * n.fixed.w1 * w2 * n.fixed.w3;
  }

  /// A cell is noise while it holds fewer voxels than the noise fraction of
  /// all, or its peak bin fewer than the noise peak count.
  bool isNoise(std::int32_t c) const
  {
    const bool few = Options.noiseFraction > 0.0 &&
                     static_cast<double>(Voxels[c]) < Options.noiseFraction * TotalVoxels;
    const bool flat = Options.noisePeakCount > 0 &&
                      Seg.cells[c].peakCount < static_cast<std::uint64_t>(Options.noisePeakCount);
    return few || flat;
  }

  /// Noise edges are keyed by the distance between the maxima (the nearest
  /// neighbour wins), the others by the weight.
  Edge edgeOf(std::int32_t a, std::int32_t b, const Neighbour& n) const
  {
    Edge e{ keyOf(a, b, n), std::min(a, b), std::max(a, b) };
    if (Options.hasNoiseTier() && (isNoise(a) || isNoise(b)))
    {
      const int nx = Seg.mesh.nx;
      const double dx = Seg.cells[a].maximumBin % nx - Seg.cells[b].maximumBin % nx;
      const double dy = Seg.cells[a].maximumBin / nx - Seg.cells[b].maximumBin / nx;
      e.tier = 0;
      e.key = std::sqrt(dx * dx + dy * dy);
    }
    return e;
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
      if (existing == Adjacency[kept].end())
      {
        // The absorbed cell's edge becomes the kept cell's (same id).
        setNeighbour(kept, other,
          Neighbour{ n.saddleBin, n.origin, n.edge, weightOf(kept, other, n.saddleBin) });
        continue;
      }
      // Two routes to the same neighbour: keep the better representative.
      const std::int32_t keptEdge = existing->second.edge;
      if (isBetterRepresentative(Seg.heights, n.saddleBin, n.origin, existing->second.saddleBin,
            existing->second.origin, Options.saddle))
      {
        setNeighbour(kept, other,
          Neighbour{ n.saddleBin, n.origin, keptEdge, weightOf(kept, other, n.saddleBin) });
      }
      Queue.erase(n.edge);
    }
    Adjacency[absorbed].clear();
    Area[kept] += Area[absorbed];
    Voxels[kept] += Voxels[absorbed];
    // The kept cell's area changed, so every one of its edges is re-keyed
    // (and edges taken over from the absorbed cell get their new ends).
    for (const auto& [other, n] : Adjacency[kept])
    {
      Edges[n.edge] = edgeOf(kept, other, n);
      Queue.update(n.edge);
    }
    return j;
  }

  const Segmentation& Seg;
  WeightOptions Options;
  std::vector<std::map<std::int32_t, Neighbour>> Adjacency;
  std::vector<double> Area;
  std::vector<std::uint64_t> Voxels; ///< per representative cell, for the noise tier
  std::uint64_t TotalVoxels = 0;
  double Diagonal = 0.0;
  std::vector<Edge> Edges;
  EdgeHeap Queue;
};

} // namespace

Hierarchy buildHierarchy(
  const Segmentation& s, const std::vector<CellEdge>& edges, const WeightOptions& options)
{
  return Kruskal(s, options).run(edges);
}

} // namespace gve
