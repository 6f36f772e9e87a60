// SPDX-License-Identifier: BSD-3-Clause
#include "CellGraph.h"

#include <algorithm>
#include <unordered_map>

namespace gve
{
namespace
{

std::uint64_t pairKey(std::int32_t a, std::int32_t b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

struct Candidate
{
  std::int32_t lowestSaddle = -1; ///< the representative saddle (lowest or highest, by rule)
  std::int32_t highestBoundary = -1;
};

} // namespace

std::vector<CellEdge> buildCellGraph(const Segmentation& s, SaddleRule rule)
{
  const auto& h = s.heights;
  const auto& cellOf = s.cellOfBin;
  const std::int32_t binTotal = static_cast<std::int32_t>(cellOf.size());
  std::unordered_map<std::uint64_t, Candidate> pairs;

  for (std::int32_t b = 0; b < binTotal; ++b)
  {
    if (cellOf[b] < 0)
    {
      continue;
    }
    // Each mesh edge once: the three "forward" neighbours.
    for (int n = 0; n < 3; ++n)
    {
      const std::int32_t q = s.mesh.neighbour(b, n);
      if (q < 0 || cellOf[q] < 0 || cellOf[q] == cellOf[b])
      {
        continue;
      }
      const std::int32_t lowerEnd = isAbove(h, q, b) ? b : q;
      Candidate& c = pairs[pairKey(cellOf[b], cellOf[q])];
      if (c.highestBoundary < 0 || isAbove(h, lowerEnd, c.highestBoundary))
      {
        c.highestBoundary = lowerEnd;
      }
    }
    if (s.pointType[b] != PointType::Saddle)
    {
      continue;
    }
    // Walk the cyclic link once, from just after an absent or lower slot,
    // collecting the highest bin of each upper piece.
    std::int32_t slot[6];
    bool up[6];
    for (int n = 0; n < 6; ++n)
    {
      slot[n] = s.mesh.neighbour(b, n);
      up[n] = slot[n] >= 0 && cellOf[slot[n]] >= 0 && isAbove(h, slot[n], b);
    }
    int start = 0;
    while (start < 6 && up[start])
    {
      ++start;
    }
    std::int32_t pieceTop = -1;
    for (int t = 1; t <= 6; ++t)
    {
      const int n = (start + t) % 6;
      if (up[n])
      {
        if (pieceTop < 0 || isAbove(h, slot[n], pieceTop))
        {
          pieceTop = slot[n];
        }
      }
      if ((!up[n] || t == 6) && pieceTop >= 0)
      {
        const std::int32_t other = cellOf[pieceTop];
        if (other != cellOf[b])
        {
          Candidate& c = pairs[pairKey(cellOf[b], other)];
          if (c.lowestSaddle < 0 ||
              (rule == SaddleRule::Lowest ? isAbove(h, c.lowestSaddle, b)
                                          : isAbove(h, b, c.lowestSaddle)))
          {
            c.lowestSaddle = b;
          }
        }
        pieceTop = -1;
      }
    }
  }

  // Territories: every empty bin goes to the nearest cell, breadth first.
  std::vector<std::int32_t> territory(cellOf.begin(), cellOf.end());
  std::vector<std::int32_t> frontier;
  for (std::int32_t b = 0; b < binTotal; ++b)
  {
    if (territory[b] >= 0)
    {
      frontier.push_back(b);
    }
  }
  for (std::size_t head = 0; head < frontier.size(); ++head)
  {
    const std::int32_t b = frontier[head];
    for (int n = 0; n < 6; ++n)
    {
      const std::int32_t q = s.mesh.neighbour(b, n);
      if (q >= 0 && territory[q] < 0)
      {
        territory[q] = territory[b];
        frontier.push_back(q);
      }
    }
  }
  std::unordered_map<std::uint64_t, std::int32_t> acrossEmpty;
  for (std::int32_t b = 0; b < binTotal; ++b)
  {
    for (int n = 0; n < 3; ++n)
    {
      const std::int32_t q = s.mesh.neighbour(b, n);
      if (q < 0 || territory[q] == territory[b] || territory[q] < 0 ||
          (cellOf[b] >= 0 && cellOf[q] >= 0))
      {
        continue;
      }
      const std::uint64_t key = pairKey(territory[b], territory[q]);
      if (pairs.count(key))
      {
        continue;
      }
      const std::int32_t emptyEnd = cellOf[b] < 0 ? b : q;
      auto it = acrossEmpty.find(key);
      if (it == acrossEmpty.end() || emptyEnd < it->second)
      {
        acrossEmpty[key] = emptyEnd;
      }
    }
  }

  std::vector<CellEdge> edges;
  edges.reserve(pairs.size() + acrossEmpty.size());
  for (const auto& [key, emptyBin] : acrossEmpty)
  {
    CellEdge e;
    e.a = static_cast<std::int32_t>(key >> 32);
    e.b = static_cast<std::int32_t>(key & 0xffffffffu);
    e.saddleBin = emptyBin;
    e.origin = EdgeOrigin::Background;
    edges.push_back(e);
  }
  for (const auto& [key, c] : pairs)
  {
    CellEdge e;
    e.a = static_cast<std::int32_t>(key >> 32);
    e.b = static_cast<std::int32_t>(key & 0xffffffffu);
    if (c.lowestSaddle >= 0)
    {
      e.saddleBin = c.lowestSaddle;
      e.origin = EdgeOrigin::Saddle;
    }
    else
    {
      e.saddleBin = c.highestBoundary;
      e.origin = EdgeOrigin::Boundary;
    }
    edges.push_back(e);
  }
  std::sort(edges.begin(), edges.end(),
    [](const CellEdge& x, const CellEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return edges;
}

} // namespace gve
