// SPDX-License-Identifier: BSD-3-Clause
#include "CarryOver.h"
#include "PieceCentres.h"
#include "PieceNeighbours.h"

#include "ValueAlignment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

namespace gve
{

namespace
{

constexpr const char* MapHeader = "graph-volume-explorer-regions 1";
/// Histogram sides formatRegionMap and parseRegionMap accept (the filter's
/// NumberOfBins domain).
constexpr int MaxBins = 1024;
/// Regions a map may hold: the carry-over keeps a vote per new cell and
/// saved region, so a map from a script cannot ask for gigabytes.
constexpr std::size_t MaxMapRegions = 4096;

std::string number(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

const char* originName(Operation::Kind k)
{
  return k == Operation::Kind::Components ? "components"
                                          : (k == Operation::Kind::Refine ? "refine" : "histogram");
}

/// Fills the bins' ranges and peak of each histogram region.
void describeBins(const Histogram2D& h, const std::vector<std::int32_t>& labelOfBin,
  std::vector<RegionSignature>& regions)
{
  std::vector<std::uint64_t> peak(regions.size(), 0);
  std::vector<std::uint8_t> seen(regions.size(), 0);
  for (int j = 0; j < h.ny(); ++j)
  {
    for (int i = 0; i < h.nx(); ++i)
    {
      const std::size_t b = static_cast<std::size_t>(j) * h.nx() + i;
      const std::int32_t l = labelOfBin[b];
      if (l < 0 || h.counts[b] == 0)
      {
        continue;
      }
      RegionSignature& r = regions[static_cast<std::size_t>(l)];
      const double v0 = h.x.lowerEdge(i), v1 = h.x.upperEdge(i);
      const double g0 = h.y.lowerEdge(j), g1 = h.y.upperEdge(j);
      if (!seen[l])
      {
        r.valueLow = v0, r.valueHigh = v1, r.gradientLow = g0, r.gradientHigh = g1;
        seen[l] = 1;
      }
      r.valueLow = std::min(r.valueLow, v0), r.valueHigh = std::max(r.valueHigh, v1);
      r.gradientLow = std::min(r.gradientLow, g0), r.gradientHigh = std::max(r.gradientHigh, g1);
      if (h.counts[b] > peak[l])
      {
        peak[l] = h.counts[b];
        r.valuePeak = h.x.center(i);
        r.gradientPeak = h.y.center(j);
      }
    }
  }
}

/// Empty bins between two bins of the same region in a row take that
/// region: the carry-over reaches them from it anyway (reachingLabels), and
/// the map's text, which an exploration file and, after a carry-over, a
/// state file hold, shrinks to a third on a CT (speckled rows of sparse
/// high-gradient bins).
void fillGapsInRows(RegionMap& map)
{
  for (int j = 0; j < map.y.bins; ++j)
  {
    std::int32_t* row = map.labelOfBin.data() + static_cast<std::size_t>(j) * map.x.bins;
    int last = -1; // the latest labelled bin
    for (int i = 0; i < map.x.bins; ++i)
    {
      if (row[i] < 0)
      {
        continue;
      }
      if (last >= 0 && last < i - 1 && row[last] == row[i])
      {
        std::fill(row + last + 1, row + i, row[i]);
      }
      last = i;
    }
  }
}

/// Whether components or refine took voxels from region r.
bool takenFrom(const Exploration& e, std::int32_t r)
{
  const auto& v = e.voxelRegions();
  return std::any_of(v.begin(), v.end(), [r](const VoxelRegion& x) { return x.parent == r; });
}

} // namespace

std::string RegionSignature::describe() const
{
  char text[160];
  std::snprintf(text, sizeof text, "region %d (values %.6g to %.6g, %.3g %% of the voxels%s)", id,
    valueLow, valueHigh, 100.0 * share,
    origin == Operation::Kind::None
      ? ""
      : (origin == Operation::Kind::Refine ? ", from refine" : ", from components"));
  return text;
}

RegionMap describeRegions(const Histogram2D& h, const Segmentation& s, const Exploration& e)
{
  const auto centres = voxelRegionCentres(e, voxelRegionIds(e));
  return describeRegions(h, s, e, centres, cellPlaces(e));
}

RegionMap describeRegions(const Histogram2D& h, const Segmentation& s, const Exploration& e,
  const std::optional<std::vector<PieceCentre>>& centres, const std::optional<CellPlaces>& places)
{
  RegionMap map;
  map.x = h.x;
  map.y = h.y;
  map.k = e.k();
  const auto ids = e.regions();
  const auto voxels = regionVoxelCounts(s.cells, e);
  std::uint64_t total = 0;
  for (const std::uint64_t c : h.counts)
  {
    total += c;
  }
  std::map<std::int32_t, std::int32_t> indexOf;
  const std::vector<PieceCentre> regionPlaces =
    places ? histogramRegionCentres(e, *places) : std::vector<PieceCentre>();
  for (const std::int32_t r : ids)
  {
    RegionSignature sig;
    sig.id = r;
    sig.visible = e.isVisible(r);
    sig.color = e.color(r);
    sig.opacity = e.opacity(r);
    sig.share = total ? static_cast<double>(voxels[static_cast<std::size_t>(r)]) / total : 0.0;
    sig.footprint = sig.share;
    if (e.isVoxelRegion(r))
    {
      const VoxelRegion& v = e.voxelRegion(r);
      sig.origin = v.origin;
      sig.parent = v.parent;
      sig.count = v.asked;
      sig.rank = v.rank;
      const std::size_t at = static_cast<std::size_t>(r - e.cellCount());
      if (centres && at < centres->size())
      {
        const PieceCentre& c = (*centres)[at];
        sig.hasCentre = c.voxels > 0;
        sig.centre = c.at;
        sig.spread = c.spread;
        // Its size as every MPI rank knows it (a rank that follows the one
        // holding the volume lists none of its voxels): the carry decides
        // from it which components to run, and every rank must run the same.
        sig.share = total ? static_cast<double>(c.voxels) / static_cast<double>(total) : 0.0;
        sig.footprint = sig.share;
      }
      // A voxel region's values: those of the cells its voxels lie in.
      bool first = true;
      for (const auto& cellAndCount : v.cellVoxels)
      {
        const int bin = s.cells[static_cast<std::size_t>(cellAndCount.first)].maximumBin;
        const double lo = h.x.lowerEdge(bin % h.nx()), hi = h.x.upperEdge(bin % h.nx());
        sig.valueLow = first ? lo : std::min(sig.valueLow, lo);
        sig.valueHigh = first ? hi : std::max(sig.valueHigh, hi);
        first = false;
      }
    }
    else if (static_cast<std::size_t>(r) < regionPlaces.size() && !takenFrom(e, r))
    {
      const PieceCentre& c = regionPlaces[static_cast<std::size_t>(r)];
      sig.hasCentre = c.voxels > 0;
      sig.centre = c.at;
      sig.spread = c.spread;
    }
    indexOf[r] = static_cast<std::int32_t>(map.regions.size());
    map.regions.push_back(sig);
  }
  if (total > 0)
  {
    std::vector<double> inBins(static_cast<std::size_t>(e.cellCount()), 0.0);
    for (std::size_t c = 0; c < s.cells.size(); ++c)
    {
      inBins[static_cast<std::size_t>(e.regionOfCell()[c])] +=
        static_cast<double>(s.cells[c].voxelCount);
    }
    for (RegionSignature& sig : map.regions)
    {
      if (!e.isVoxelRegion(sig.id))
      {
        sig.footprint = inBins[static_cast<std::size_t>(sig.id)] / static_cast<double>(total);
      }
    }
  }
  map.marginal = valueMarginal(h);
  map.gradientMarginal = gradientMarginal(h);
  map.labelOfBin.assign(h.binCount(), -1);
  for (std::size_t b = 0; b < h.binCount(); ++b)
  {
    const std::int32_t cell = s.cellOfBin[b];
    if (cell >= 0 && h.counts[b] > 0)
    {
      map.labelOfBin[b] = indexOf.at(e.regionOfCell()[static_cast<std::size_t>(cell)]);
    }
  }
  describeBins(h, map.labelOfBin, map.regions);
  fillGapsInRows(map);
  return map;
}

std::string formatRegionMap(const RegionMap& map)
{
  std::string out = std::string(MapHeader) + "\n";
  out += "k " + std::to_string(map.k) + "\n";
  out += "x " + std::to_string(map.x.bins) + " " + number(map.x.origin) + " " +
         number(map.x.width) + "\n";
  out += "y " + std::to_string(map.y.bins) + " " + number(map.y.origin) + " " +
         number(map.y.width) + "\n";
  for (const auto& [name, counts] : { std::make_pair("marginal", &map.marginal),
         std::make_pair("gradient-marginal", &map.gradientMarginal) })
  {
    if (!counts->empty())
    {
      out += name;
      for (const double c : *counts)
      {
        out += " " + number(c);
      }
      out += "\n";
    }
  }
  for (const RegionSignature& r : map.regions)
  {
    out += "region " + std::to_string(r.id) + " " + (r.visible ? "1" : "0");
    for (const double v : { r.color[0], r.color[1], r.color[2], r.opacity, r.share, r.footprint,
           r.valuePeak, r.gradientPeak, r.valueLow, r.valueHigh, r.gradientLow, r.gradientHigh })
    {
      out += " " + number(v);
    }
    out += std::string(" ") + originName(r.origin);
    if (r.origin != Operation::Kind::None)
    {
      out += " " + std::to_string(r.parent) + " " + std::to_string(r.count) + " " +
             std::to_string(r.rank);
    }
    if (r.hasCentre)
    {
      out += " at " + number(r.centre[0]) + " " + number(r.centre[1]) + " " + number(r.centre[2]);
      if (r.origin == Operation::Kind::None)
      {
        out += " spread " + number(r.spread);
      }
    }
    out += "\n";
  }
  // One line per row of bins: runs of "label length".
  for (int j = 0; j < map.y.bins; ++j)
  {
    out += "row " + std::to_string(j);
    const std::size_t first = static_cast<std::size_t>(j) * map.x.bins;
    for (int i = 0; i < map.x.bins;)
    {
      const std::int32_t l = map.labelOfBin[first + i];
      int n = 1;
      while (i + n < map.x.bins && map.labelOfBin[first + i + n] == l)
      {
        ++n;
      }
      out += " " + std::to_string(l) + " " + std::to_string(n);
      i += n;
    }
    out += "\n";
  }
  return out;
}

namespace
{

bool readAxis(std::istringstream& line, AxisBinning& axis)
{
  return static_cast<bool>(line >> axis.bins >> axis.origin >> axis.width) && axis.bins >= 1 &&
         axis.bins <= MaxBins && std::isfinite(axis.origin) && std::isfinite(axis.width) &&
         axis.width > 0.0;
}

/// A marginal's counts: one finite count >= 0 per bin of its axis.
bool readMarginal(
  std::istringstream& line, const AxisBinning& axis, bool axesRead, std::vector<double>& counts)
{
  counts.clear();
  double c = 0.0;
  while (line >> c)
  {
    counts.push_back(c);
  }
  return axesRead && line.eof() && counts.size() == static_cast<std::size_t>(axis.bins) &&
         std::all_of(
           counts.begin(), counts.end(), [](double v) { return std::isfinite(v) && v >= 0.0; });
}

std::optional<RegionSignature> readRegion(std::istringstream& line, std::string& error)
{
  RegionSignature r;
  int visible = 0;
  std::string origin;
  double* values[] = { &r.color[0], &r.color[1], &r.color[2], &r.opacity, &r.share, &r.footprint,
    &r.valuePeak, &r.gradientPeak, &r.valueLow, &r.valueHigh, &r.gradientLow, &r.gradientHigh };
  if (!(line >> r.id >> visible) || r.id < 0 || (visible != 0 && visible != 1))
  {
    error = "a region line needs an id and a visibility 0 or 1";
    return std::nullopt;
  }
  r.visible = visible != 0;
  for (double* v : values)
  {
    if (!(line >> *v) || !std::isfinite(*v))
    {
      error = "region " + std::to_string(r.id) + ": a number is missing or not finite";
      return std::nullopt;
    }
  }
  for (const double c : { r.color[0], r.color[1], r.color[2], r.opacity, r.share, r.footprint })
  {
    if (c < 0.0 || c > 1.0)
    {
      error = "region " + std::to_string(r.id) + ": colour, opacity and shares must lie in [0, 1]";
      return std::nullopt;
    }
  }
  if (!(line >> origin))
  {
    error = "region " + std::to_string(r.id) + ": no origin (histogram, components or refine)";
    return std::nullopt;
  }
  if (origin != "histogram")
  {
    r.origin = origin == "components"
                 ? Operation::Kind::Components
                 : (origin == "refine" ? Operation::Kind::Refine : Operation::Kind::None);
    if (r.origin == Operation::Kind::None || !(line >> r.parent >> r.count >> r.rank) ||
        r.parent < 0 || r.count < 1 || r.count > MaxOperationCount || r.rank < 0 ||
        r.rank >= MaxOperationCount)
    {
      error = "region " + std::to_string(r.id) + ": origin '" + origin +
              "' needs a parent, an N or K in 1.." + std::to_string(MaxOperationCount) +
              " and a rank";
      return std::nullopt;
    }
  }
  // Where it lies: optional (maps written before it, or by an exploration
  // that could not read the voxels, have none; before session 22 a
  // histogram region had none, and what followed its origin was passed by).
  // A histogram region's place ends with how spread it is.
  const bool histogram = r.origin == Operation::Kind::None;
  std::string at, spread;
  if (line >> at)
  {
    auto& c = r.centre;
    const auto share = [](double v) { return v >= 0.0 && v <= 1.0; };
    if (at != "at" || !(line >> c[0] >> c[1] >> c[2]) || !std::all_of(c.begin(), c.end(), share) ||
        (histogram && (!(line >> spread >> r.spread) || spread != "spread" || !share(r.spread))) ||
        (line >> at))
    {
      error = "region " + std::to_string(r.id) + ": after its " +
              (histogram ? "origin, only 'at', three shares of the grid and 'spread' and a share,"
                         : "rank, only 'at' and three shares of the grid,") +
              " each in [0, 1]";
      return std::nullopt;
    }
    r.hasCentre = true;
  }
  return r;
}

bool readRow(
  std::istringstream& line, RegionMap& map, std::vector<std::uint8_t>& rowSeen, std::string& error)
{
  int j = -1;
  if (!(line >> j) || j < 0 || j >= map.y.bins || rowSeen[static_cast<std::size_t>(j)])
  {
    error = "a row line names a row outside the y axis, or one given twice";
    return false;
  }
  rowSeen[static_cast<std::size_t>(j)] = 1;
  std::int64_t label = 0, length = 0;
  int i = 0;
  while (line >> label >> length)
  {
    if (label < -1 || label >= static_cast<std::int64_t>(map.regions.size()) || length < 1 ||
        length > map.x.bins - i)
    {
      error = "row " + std::to_string(j) + ": a run names no region or leaves the row";
      return false;
    }
    std::fill_n(map.labelOfBin.begin() + static_cast<std::ptrdiff_t>(j) * map.x.bins + i, length,
      static_cast<std::int32_t>(label));
    i += static_cast<int>(length);
  }
  if (i != map.x.bins || !line.eof())
  {
    error = "row " + std::to_string(j) + ": its runs do not cover the " +
            std::to_string(map.x.bins) + " bins";
    return false;
  }
  return true;
}

} // namespace

std::optional<RegionMap> parseRegionMap(const std::string& text, std::string& error)
{
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != MapHeader)
  {
    error = std::string("not a region map (the first line is not '") + MapHeader + "')";
    return std::nullopt;
  }
  RegionMap map;
  bool hasK = false, hasX = false, hasY = false;
  std::vector<std::uint8_t> rowSeen;
  std::size_t rows = 0;
  int number = 1;
  while (std::getline(in, line))
  {
    ++number;
    std::istringstream fields(line);
    std::string word;
    if (!(fields >> word))
    {
      continue;
    }
    const std::string at = "line " + std::to_string(number) + ": ";
    if (word == "k")
    {
      hasK = static_cast<bool>(fields >> map.k) && map.k >= 1;
      if (!hasK)
      {
        error = at + "k must be a whole number >= 1";
        return std::nullopt;
      }
    }
    else if (word == "x" || word == "y")
    {
      if (rows > 0 || !readAxis(fields, word == "x" ? map.x : map.y))
      {
        error = at + "an axis needs bins in 1.." + std::to_string(MaxBins) +
                ", a finite origin and a width > 0, before the rows";
        return std::nullopt;
      }
      (word == "x" ? hasX : hasY) = true;
    }
    else if (word == "marginal" || word == "gradient-marginal")
    {
      const bool values = word == "marginal";
      if (!readMarginal(fields, values ? map.x : map.y, hasX && hasY,
            values ? map.marginal : map.gradientMarginal))
      {
        error =
          at + "a " + word + " needs one finite count >= 0 per bin of its axis, after the axes";
        return std::nullopt;
      }
    }
    else if (word == "region")
    {
      if (rows > 0)
      {
        error = at + "the regions come before the rows";
        return std::nullopt;
      }
      if (map.regions.size() >= MaxMapRegions)
      {
        error = at + "more than " + std::to_string(MaxMapRegions) + " regions";
        return std::nullopt;
      }
      auto r = readRegion(fields, error);
      if (!r)
      {
        error = at + error;
        return std::nullopt;
      }
      map.regions.push_back(*r);
    }
    else if (word == "row")
    {
      if (!hasX || !hasY)
      {
        error = at + "a row before both axes";
        return std::nullopt;
      }
      if (rows == 0)
      {
        map.labelOfBin.assign(static_cast<std::size_t>(map.x.bins) * map.y.bins, -1);
        rowSeen.assign(static_cast<std::size_t>(map.y.bins), 0);
      }
      if (!readRow(fields, map, rowSeen, error))
      {
        error = at + error;
        return std::nullopt;
      }
      ++rows;
    }
    else
    {
      error = at + "unknown entry '" + word + "'";
      return std::nullopt;
    }
  }
  if (!hasK || !hasX || !hasY || rows != static_cast<std::size_t>(map.y.bins))
  {
    error = "incomplete region map: it needs k, both axes and one row per bin of the y axis";
    return std::nullopt;
  }
  std::set<std::int32_t> ids;
  for (const RegionSignature& r : map.regions)
  {
    if (!ids.insert(r.id).second)
    {
      error = "region " + std::to_string(r.id) + " is given twice";
      return std::nullopt;
    }
  }
  for (const std::int32_t l : map.labelOfBin)
  {
    if (l >= 0 && map.regions[static_cast<std::size_t>(l)].origin != Operation::Kind::None)
    {
      error = "a bin names region " + std::to_string(map.regions[static_cast<std::size_t>(l)].id) +
              ", which components or refine made: only histogram regions hold bins";
      return std::nullopt;
    }
  }
  for (const RegionSignature& r : map.regions)
  {
    if (r.origin != Operation::Kind::None && (!ids.count(r.parent) || r.parent >= r.id))
    {
      error = "region " + std::to_string(r.id) + " names a parent " + std::to_string(r.parent) +
              " that is not an earlier region of the map";
      return std::nullopt;
    }
  }
  return map;
}

namespace
{

/// The saved labels with each empty bin given the nearest labelled bin
/// within reach bins (4-neighbour steps): a peak that moved by a few bins
/// between two volumes still lands in its region.
std::vector<std::int32_t> reachingLabels(const RegionMap& map, int reach)
{
  const int nx = map.x.bins, ny = map.y.bins;
  std::vector<std::int32_t> label = map.labelOfBin;
  std::vector<int> distance(label.size(), std::numeric_limits<int>::max());
  std::deque<std::size_t> queue;
  for (std::size_t b = 0; b < label.size(); ++b)
  {
    if (label[b] >= 0)
    {
      distance[b] = 0;
      queue.push_back(b);
    }
  }
  while (!queue.empty())
  {
    const std::size_t b = queue.front();
    queue.pop_front();
    if (distance[b] >= reach)
    {
      continue;
    }
    const int i = static_cast<int>(b % nx), j = static_cast<int>(b / nx);
    const int steps[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
    for (const auto& d : steps)
    {
      const int a = i + d[0], c = j + d[1];
      if (a < 0 || a >= nx || c < 0 || c >= ny)
      {
        continue;
      }
      const std::size_t n = static_cast<std::size_t>(c) * nx + a;
      if (distance[n] > distance[b] + 1)
      {
        distance[n] = distance[b] + 1;
        label[n] = label[b];
        queue.push_back(n);
      }
    }
  }
  return label;
}

/// Per cell of the new histogram, its voxels in each saved region's part
/// of value x gradient (bins looked up by their centres in data units),
/// counting the bins that hold at least minShare of the cell's peak bin;
/// `present` gets, per saved region, the voxels of every bin in its part.
std::vector<std::vector<double>> cellVotes(const RegionMap& saved, const Histogram2D& h,
  const Segmentation& s, const ValueWarp& drift, double gradientScale, double minShare,
  std::vector<double>& present)
{
  present.assign(saved.regions.size(), 0.0);
  const int reach =
    std::max(2, static_cast<int>(std::lround(0.1 * std::max(saved.x.bins, saved.y.bins))));
  const auto label = reachingLabels(saved, reach);
  std::vector<std::vector<double>> votes(
    s.cells.size(), std::vector<double>(saved.regions.size(), 0.0));
  std::vector<int> savedColumn(static_cast<std::size_t>(h.nx()));
  for (int i = 0; i < h.nx(); ++i)
  {
    savedColumn[static_cast<std::size_t>(i)] = saved.x.binOf(drift(h.x.center(i)));
  }
  for (int j = 0; j < h.ny(); ++j)
  {
    const int sj = saved.y.binOf(h.y.center(j) * gradientScale);
    for (int i = 0; i < h.nx(); ++i)
    {
      const std::size_t b = static_cast<std::size_t>(j) * h.nx() + i;
      const std::int32_t cell = s.cellOfBin[b];
      const int si = savedColumn[static_cast<std::size_t>(i)];
      if (cell < 0 || h.counts[b] == 0 || si < 0 || sj < 0)
      {
        continue;
      }
      const std::int32_t l = label[static_cast<std::size_t>(sj) * saved.x.bins + si];
      if (l < 0)
      {
        continue;
      }
      const double count = static_cast<double>(h.counts[b]);
      present[static_cast<std::size_t>(l)] += count;
      // (A tail bin votes for nothing: see CarryOverVotingShare.)
      if (count >=
          minShare * static_cast<double>(s.cells[static_cast<std::size_t>(cell)].peakCount))
      {
        votes[static_cast<std::size_t>(cell)][static_cast<std::size_t>(l)] += count;
      }
    }
  }
  return votes;
}

/// The histogram regions of e now (no voxel regions).
std::vector<std::int32_t> histogramRegions(const Exploration& e)
{
  std::vector<std::int32_t> out;
  for (const std::int32_t r : e.regions())
  {
    if (!e.isVoxelRegion(r))
    {
      out.push_back(r);
    }
  }
  return out;
}

struct Carry
{
  const RegionMap& saved;
  Exploration& e;
  CarryOverResult& result;
  double voxels; ///< binned voxels of the new volume
  /// The new regions each saved region (by index) went to.
  std::vector<std::vector<std::int32_t>> placed;
  /// Per cell here, its dense part's voxels in each saved region's part of
  /// value x gradient (cellVotes), the saved regions not here included.
  std::vector<std::vector<double>> votes;
  /// Saved regions (by index) found not here: their votes give no look.
  std::vector<std::uint8_t> absent;
  /// Pieces made here only because components moves the largest first
  /// (before a chosen one), with where they lie: a later saved piece may
  /// take one.
  std::vector<std::pair<std::int32_t, PieceCentre>> byProducts;
  /// Regions components ran on to make a piece sought by place
  /// (makeChosenPieces): their voxels that lay where the piece's parent lay
  /// went to the piece (dressWhereParentsLay passes them by).
  std::vector<std::int32_t> carved;
  /// Saved histogram regions (by index) not found by value x gradient (not
  /// here, or too little of their part given their look), each with where
  /// its report lies in result.unmatched: sought by place at last
  /// (carryRegionsByPlace).
  std::vector<std::pair<std::size_t, std::size_t>> lost;

  /// Region r is no longer a by-product as it was made (taken, or split).
  void forgetByProduct(std::int32_t r)
  {
    byProducts.erase(std::remove_if(byProducts.begin(), byProducts.end(),
                       [r](const auto& m) { return m.first == r; }),
      byProducts.end());
  }

  /// The saved region (index) whose look region r took, or `otherwise`.
  std::size_t lookOf(std::int32_t r, std::size_t otherwise) const
  {
    for (std::size_t i = 0; i < placed.size(); ++i)
    {
      if (std::find(placed[i].begin(), placed[i].end(), r) != placed[i].end())
      {
        return i;
      }
    }
    return otherwise;
  }

  void apply(const std::string& line)
  {
    std::string error;
    const auto op = parseOperation(line, error);
    if (op && !e.apply(*op))
    {
      result.lines.push_back(line);
    }
  }

  /// Gives region r the saved region's appearance (taking back any it
  /// was given before).
  void dress(std::int32_t r, std::size_t savedIndex)
  {
    for (auto& regions : placed)
    {
      regions.erase(std::remove(regions.begin(), regions.end(), r), regions.end());
    }
    auto& m = result.matches;
    m.erase(
      std::remove_if(m.begin(), m.end(), [r](const auto& fromTo) { return fromTo.second == r; }),
      m.end());
    const RegionSignature& sig = saved.regions[savedIndex];
    const Color& c = sig.color;
    apply(
      "color " + std::to_string(r) + " " + number(c[0]) + " " + number(c[1]) + " " + number(c[2]));
    apply("opacity " + std::to_string(r) + " " + number(sig.opacity));
    if (sig.visible != e.isVisible(r))
    {
      apply(std::string(sig.visible ? "restore " : "delete ") + std::to_string(r));
    }
    placed[savedIndex].push_back(r);
    result.matches.emplace_back(sig.id, r);
  }
};

/// Saved regions that look alike (deleted ones all alike; visible ones by
/// colour and opacity) form one class: a new region mixing them needs no
/// split, since it looks the same whichever it takes.
std::vector<std::size_t> appearanceClasses(const RegionMap& saved)
{
  std::vector<std::size_t> cls(saved.regions.size());
  for (std::size_t i = 0; i < saved.regions.size(); ++i)
  {
    cls[i] = i;
    for (std::size_t j = 0; j < i; ++j)
    {
      const RegionSignature& a = saved.regions[i];
      const RegionSignature& b = saved.regions[j];
      if (a.visible == b.visible && (!a.visible || (a.color == b.color && a.opacity == b.opacity)))
      {
        cls[i] = cls[j];
        break;
      }
    }
  }
  return cls;
}

/// Region r's cells' votes summed (Carry::votes: the saved regions not here
/// included).
std::vector<double> votesOfRegion(const Carry& carry, std::int32_t r)
{
  std::vector<double> sum(carry.saved.regions.size(), 0.0);
  for (std::size_t c = 0; c < carry.votes.size(); ++c)
  {
    if (carry.e.regionOfCell()[c] == r)
    {
      for (std::size_t l = 0; l < sum.size(); ++l)
      {
        sum[l] += carry.votes[c][l];
      }
    }
  }
  return sum;
}

/// Splits the regions of e until each is (nearly) one saved class's, and
/// returns the saved region (index) each went to, -1 for none; `mass`
/// gets, per saved region, its votes in the new regions of its class.
std::map<std::int32_t, std::int32_t> splitToSaved(Carry& carry, std::vector<double>& mass)
{
  Exploration& e = carry.e;
  std::map<std::int32_t, std::int32_t> owner;
  std::deque<std::int32_t> queue;
  for (const std::int32_t r : histogramRegions(e))
  {
    queue.push_back(r);
  }
  const std::size_t savedCount = carry.saved.regions.size();
  const auto cls = appearanceClasses(carry.saved);
  mass.assign(savedCount, 0.0);
  while (!queue.empty())
  {
    const std::int32_t r = queue.front();
    queue.pop_front();
    std::vector<double> sum = votesOfRegion(carry, r), byClass(savedCount, 0.0);
    double all = 0.0, withGone = 0.0; // (withGone: with the saved regions not here)
    for (std::size_t l = 0; l < savedCount; ++l)
    {
      withGone += sum[l];
      if (carry.absent[l])
      {
        sum[l] = 0.0;
      }
      byClass[cls[l]] += sum[l];
      all += sum[l];
    }
    const auto bestClass = std::max_element(byClass.begin(), byClass.end());
    if (all > 0.0 && *bestClass < CarryOverPurity * all && e.canSplit(r))
    {
      const auto before = histogramRegions(e);
      carry.apply("split " + std::to_string(r));
      for (const std::int32_t n : histogramRegions(e))
      {
        if (!std::binary_search(before.begin(), before.end(), n))
        {
          queue.push_back(n);
        }
      }
      queue.push_back(r);
      continue;
    }
    // Mostly where saved regions lay that are not here (another material
    // lies there): no look is this region's.
    if (all <= 0.0 || *bestClass < CarryOverLeastClaim * withGone)
    {
      owner[r] = -1;
      continue;
    }
    // Within the best class, the saved region holding most of it.
    const std::size_t c = static_cast<std::size_t>(bestClass - byClass.begin());
    std::size_t best = savedCount;
    for (std::size_t l = 0; l < savedCount; ++l)
    {
      if (cls[l] == c)
      {
        mass[l] += sum[l];
        best = best == savedCount || sum[l] > sum[best] ? l : best;
      }
    }
    owner[r] = static_cast<std::int32_t>(best);
  }
  return owner;
}

/// `components region count [connectivity]`, as the carry runs it.
Operation componentsRun(std::int32_t region, std::int32_t count, std::int32_t connectivity = 6)
{
  Operation op;
  op.kind = Operation::Kind::Components;
  op.region = region;
  op.count = count;
  op.connectivity = connectivity;
  return op;
}

/// Cuts a region into pieces for the carry and records it (the line, the
/// region no longer a by-product where it was, carved); the exploration's
/// refusal otherwise, with nothing recorded.
std::optional<std::string> cut(Carry& carry, const Operation& op)
{
  if (auto error = carry.e.apply(op))
  {
    return error;
  }
  carry.result.lines.push_back(op.toString());
  carry.forgetByProduct(op.region);
  carry.carved.push_back(op.region);
  return std::nullopt;
}

/// A connected piece a trial components run made: where it lies, and its
/// voxels (this rank's grid's) for what touches it.
struct TrialPiece
{
  PieceCentre centre;
  VoxelList voxels;
};

/// The largest connected pieces of region r here (at most
/// CarryOverTrialPieces) and where they lie, found on a copy of e (which
/// does not change). Empty: r is one piece, or its pieces cannot be made.
std::vector<TrialPiece> piecesHere(
  const Exploration& e, std::int32_t r, std::int32_t connectivity = 6)
{
  for (const std::int32_t n : { CarryOverTrialPieces, 3, 1 })
  {
    Exploration trial = e;
    const std::size_t made = trial.voxelRegions().size();
    if (trial.apply(componentsRun(r, n, connectivity)))
    {
      continue; // fewer pieces than n (or none): ask for fewer
    }
    std::vector<std::int32_t> ids;
    for (std::size_t i = made; i < trial.voxelRegions().size(); ++i)
    {
      ids.push_back(trial.cellCount() + static_cast<std::int32_t>(i));
    }
    const auto centres = voxelRegionCentres(trial, ids);
    std::vector<TrialPiece> out;
    for (std::size_t i = 0; centres && i < ids.size(); ++i)
    {
      out.push_back(TrialPiece{ (*centres)[i], trial.voxelRegions()[made + i].voxels });
    }
    return out;
  }
  return {};
}

/// Regions of e, the largest first, by sizes every MPI rank knows alike (a
/// rank that follows the one holding the volume lists no voxels of its
/// own): a histogram region's cells, a voxel region's shared count; at most
/// CarryOverPieceParents.
std::vector<std::int32_t> largestFirst(
  const Exploration& e, const Segmentation& s, std::vector<std::int32_t> regions)
{
  std::vector<std::int32_t> voxelRegions;
  std::copy_if(regions.begin(), regions.end(), std::back_inserter(voxelRegions),
    [&](std::int32_t r) { return e.isVoxelRegion(r); });
  const auto centres = voxelRegionCentres(e, voxelRegions);
  std::map<std::int32_t, double> size;
  for (std::size_t c = 0; c < s.cells.size(); ++c)
  {
    size[e.regionOfCell()[c]] += static_cast<double>(s.cells[c].voxelCount);
  }
  for (std::size_t i = 0; i < voxelRegions.size() && centres; ++i)
  {
    size[voxelRegions[i]] = static_cast<double>((*centres)[i].voxels);
  }
  std::stable_sort(regions.begin(), regions.end(),
    [&](std::int32_t a, std::int32_t b) { return size[a] > size[b]; });
  regions.resize(std::min<std::size_t>(regions.size(), CarryOverPieceParents));
  return regions;
}

/// A connected piece of a region here that a saved piece may take.
struct PieceCandidate
{
  std::int32_t region;
  std::int32_t rank;
  PieceCentre centre;
  VoxelList voxels;
  bool taken = false;
};

/// For each saved piece, in rank order, the nearest untaken candidate of a
/// similar size within CarryOverPieceShift (-1: none).
void choosePieces(const Carry& carry, const std::vector<std::size_t>& pieces,
  std::vector<PieceCandidate>& found, std::vector<int>& chosen)
{
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    const RegionSignature& sig = carry.saved.regions[pieces[p]];
    // (A histogram region's place is its cells' voxels', its footprint:
    // what every MPI rank knows alike.)
    const double size = sig.origin == Operation::Kind::None ? sig.footprint : sig.share;
    double nearest = CarryOverPieceShift;
    for (std::size_t c = 0; c < found.size(); ++c)
    {
      const double share =
        carry.voxels > 0.0 ? static_cast<double>(found[c].centre.voxels) / carry.voxels : 0.0;
      const double d = centreDistance(found[c].centre.at, sig.centre);
      // A histogram region sought by place: as compact as it was (one
      // scattered over several objects' boundaries has its centre between
      // them, where some other piece may lie).
      const double spread = found[c].centre.spread;
      const bool alike =
        sig.origin != Operation::Kind::None || (spread * CarryOverSpreadRatio >= sig.spread &&
                                                 spread <= sig.spread * CarryOverSpreadRatio);
      if (!found[c].taken && share * CarryOverSizeRatio >= size &&
          share <= size * CarryOverSizeRatio && d <= nearest && alike)
      {
        nearest = d;
        chosen[p] = static_cast<int>(c);
      }
    }
    if (chosen[p] >= 0)
    {
      found[static_cast<std::size_t>(chosen[p])].taken = true;
    }
  }
}

/// Whether some saved piece other than `piece` could take candidate f
/// (within CarryOverPieceShift and CarryOverSizeRatio of it): the interior
/// lies at the place of the shell around it, and is not the shell's part.
bool anotherPieceFits(const Carry& carry, std::size_t piece, const PieceCandidate& f)
{
  const double share =
    carry.voxels > 0.0 ? static_cast<double>(f.centre.voxels) / carry.voxels : 0.0;
  for (std::size_t q = 0; q < carry.saved.regions.size(); ++q)
  {
    const RegionSignature& o = carry.saved.regions[q];
    if (q != piece && o.origin == Operation::Kind::Components && o.hasCentre &&
        share * CarryOverSizeRatio >= o.share && share <= o.share * CarryOverSizeRatio &&
        centreDistance(f.centre.at, o.centre) <= CarryOverPieceShift)
    {
      return true;
    }
  }
  return false;
}

/// Whether candidate f lies farther than CarryOverPieceShift from where
/// the saved histogram region whose look its region took lay (the map
/// gives its place): then it is not what gave its region that look, even
/// as the region's largest piece (a twin's outer layer in a region of the
/// shell's look, far from the shell's centre).
bool farFromWhereItsLookLay(const Carry& carry, const PieceCandidate& f, std::size_t look)
{
  if (look >= carry.saved.regions.size())
  {
    return false;
  }
  const RegionSignature& l = carry.saved.regions[look];
  return l.origin == Operation::Kind::None && l.hasCentre &&
         centreDistance(f.centre.at, l.centre) > CarryOverPieceShift;
}

/// The other parts of each chosen piece (CarryOverSamePlace): untaken
/// candidates of other regions at its place, in regions that took the
/// parent's look or none (or not their region's largest piece, or far
/// from where the region of their region's look lay), that no other saved
/// piece could take. Appended to pieces and chosen (the saved piece
/// repeated).
void chooseOtherParts(const Carry& carry, std::size_t parent, std::vector<std::size_t>& pieces,
  std::vector<PieceCandidate>& found, std::vector<int>& chosen)
{
  const std::size_t none = carry.saved.regions.size();
  const std::size_t sought = pieces.size();
  for (std::size_t p = 0; p < sought; ++p)
  {
    if (chosen[p] < 0)
    {
      continue;
    }
    const PieceCandidate& c = found[static_cast<std::size_t>(chosen[p])];
    for (std::size_t f = 0; f < found.size(); ++f)
    {
      // A region's largest piece is what took its look; a smaller one at
      // this place is a part of this object (its outer layer in the
      // shell's region).
      const std::size_t look = carry.lookOf(found[f].region, none);
      const bool free = look == parent || look == none || found[f].rank > 0 ||
                        farFromWhereItsLookLay(carry, found[f], look);
      if (!found[f].taken && found[f].region != c.region && free &&
          centreDistance(found[f].centre.at, c.centre.at) <= CarryOverSamePlace &&
          !anotherPieceFits(carry, pieces[p], found[f]))
      {
        found[f].taken = true;
        pieces.push_back(pieces[p]);
        chosen.push_back(static_cast<int>(f));
      }
    }
  }
}

/// Runs components on each region holding a chosen piece, up to the
/// largest chosen rank there; the chosen pieces take their saved looks,
/// the larger ones before them the parent's (with ownLooks, the look the
/// region they come from took). A run refused here (the regions made
/// before it can reach the most that can be shown) names its pieces with
/// the reason: the first `sought` of pieces (the rest are their other
/// parts, chooseOtherParts).
void makeChosenPieces(Carry& carry, const std::vector<std::size_t>& pieces, std::size_t sought,
  std::size_t parent, const std::vector<std::int32_t>& regions,
  const std::vector<PieceCandidate>& found, const std::vector<int>& chosen, bool ownLooks)
{
  Exploration& e = carry.e;
  for (const std::int32_t t : regions)
  {
    std::int32_t count = 0;
    for (const int c : chosen)
    {
      if (c >= 0 && found[static_cast<std::size_t>(c)].region == t)
      {
        count = std::max(count, found[static_cast<std::size_t>(c)].rank + 1);
      }
    }
    if (count == 0)
    {
      continue;
    }
    const std::size_t made = e.voxelRegions().size();
    const Operation op = componentsRun(t, count);
    if (const auto error = cut(carry, op))
    {
      for (std::size_t p = 0; p < sought; ++p)
      {
        if (chosen[p] >= 0 && found[static_cast<std::size_t>(chosen[p])].region == t)
        {
          carry.result.unmatched.push_back(carry.saved.regions[pieces[p]].describe() + ": '" +
                                           op.toString() + "' does not apply here: " + *error);
        }
      }
      continue;
    }
    const std::size_t larger = ownLooks ? carry.lookOf(t, parent) : parent;
    for (std::int32_t j = 0; j < count; ++j)
    {
      std::size_t look = larger;
      bool sought = false;
      for (std::size_t p = 0; p < pieces.size(); ++p)
      {
        const int c = chosen[p];
        if (c >= 0 && found[static_cast<std::size_t>(c)].region == t &&
            found[static_cast<std::size_t>(c)].rank == j)
        {
          look = pieces[p];
          sought = true;
        }
      }
      const std::int32_t r = e.cellCount() + static_cast<std::int32_t>(made) + j;
      if (!sought)
      {
        for (const PieceCandidate& f : found)
        {
          if (f.region == t && f.rank == j)
          {
            carry.byProducts.emplace_back(r, f.centre);
          }
        }
      }
      carry.dress(r, look);
    }
  }
}

/// Names a saved piece no region here holds a piece like.
void nameMissingPiece(Carry& carry, std::size_t piece)
{
  const RegionSignature& sig = carry.saved.regions[piece];
  char text[160];
  std::snprintf(text, sizeof text,
    "no piece here within %.2g of the grid of where it lay (%.2f, %.2f, %.2f) and within %gx "
    "of its size",
    CarryOverPieceShift, sig.centre[0], sig.centre[1], sig.centre[2], CarryOverSizeRatio);
  carry.result.unmatched.push_back(sig.describe() + ": " + text);
}

/// Where the pieces of a saved parent are sought: among the largest of the
/// regions `largest` (CarryOverPieceParents) and in every region `within`.
struct ParentPlaces
{
  std::vector<std::int32_t> largest;
  std::vector<std::int32_t> within;
};

/// How saved pieces are sought by place (carryPiecesByPlace).
struct PlaceSearch
{
  /// The larger pieces made before a chosen one keep the look of the
  /// region they come from (else the parent's).
  bool ownLooks = false;
  /// A piece found nowhere is named.
  bool nameMissing = false;
  /// Pieces earlier runs made (Carry::byProducts) are candidates too.
  bool byProducts = true;
};

/// After the runs, a small found piece's outer layer as 26-connected
/// pieces: in each histogram region with the parent's look or none holding
/// CarryOverLayerWrap of the voxels beside the body, the pieces (among its
/// first CarryOverLayerRanks) with CarryOverLayerTouch of their voxels
/// beside it are cut out with `components t N 26` and take its look; the
/// larger ones before them keep their region's. Faces alone break a
/// one-voxel layer on a slant into dozens of pieces, more than the
/// rendering's bands could hold.
void carryLayer(Carry& carry, std::size_t look, std::size_t parent, const PieceCandidate& body)
{
  const std::size_t none = carry.saved.regions.size();
  if (static_cast<double>(body.centre.voxels) > CarryOverLayerPiece * carry.voxels)
  {
    return;
  }
  static const VoxelIndices noVoxels; // (a rank that follows the holder lists none)
  const VoxelIndices& voxels = body.voxels ? *body.voxels : noVoxels;
  const auto around = voxelsAround(carry.e, voxels);
  if (!around)
  {
    return;
  }
  const double all =
    static_cast<double>(std::accumulate(around->begin(), around->end(), std::uint64_t(0)));
  for (std::int32_t t = 0; t < carry.e.cellCount() && all > 0.0; ++t)
  {
    if (static_cast<double>((*around)[static_cast<std::size_t>(t)]) < CarryOverLayerWrap * all)
    {
      continue;
    }
    const std::size_t own = carry.lookOf(t, none);
    if (own != none && own != parent)
    {
      continue; // (another material's region: its voxels beside the body are its own)
    }
    const auto here = piecesHere(carry.e, t, 26);
    std::vector<const VoxelIndices*> lists; // (the first CarryOverLayerRanks: the others stay)
    for (std::size_t j = 0; j < here.size() && j < static_cast<std::size_t>(CarryOverLayerRanks);
         ++j)
    {
      lists.push_back(here[j].voxels.get());
    }
    const auto touching = touchingVoxels(carry.e, voxels, lists);
    std::vector<std::uint8_t> layer(here.size(), 0);
    std::int32_t count = 0;
    for (std::size_t j = 0; touching && j < lists.size(); ++j)
    {
      if (here[j].centre.voxels > 0 &&
          static_cast<double>((*touching)[j]) >=
            CarryOverLayerTouch * static_cast<double>(here[j].centre.voxels))
      {
        layer[j] = 1;
        count = static_cast<std::int32_t>(j) + 1;
      }
    }
    if (count == 0)
    {
      continue;
    }
    const std::size_t made = carry.e.voxelRegions().size();
    if (cut(carry, componentsRun(t, count, 26)))
    {
      continue; // (refused, as when the bands are spent: the layer stays where it is)
    }
    for (std::int32_t j = 0; j < count; ++j)
    {
      const std::int32_t r = carry.e.cellCount() + static_cast<std::int32_t>(made) + j;
      if (layer[static_cast<std::size_t>(j)])
      {
        carry.dress(r, look);
      }
      else if (own != none)
      {
        carry.dress(r, own);
      }
    }
  }
}

/// The pieces one saved components operation made, found by where they
/// lie and how large they are: among the largest pieces of the regions
/// `where` (those their saved parent went to, or in the second pass those
/// holding the parent's part of value x gradient), the nearest one of a
/// similar size within CarryOverPieceShift of the grid. Ranks follow the sizes, and
/// another scan's noise or a neighbour of the same material changes them;
/// the place holds. The pieces before a chosen one are made too
/// (components moves the largest first) and keep the parent's look (with
/// how.ownLooks, their region's) until a later saved piece takes one of
/// them (Carry::byProducts).
void carryPiecesByPlace(Carry& carry, const Segmentation& s, const std::vector<std::size_t>& pieces,
  std::size_t parent, const ParentPlaces& where, const PlaceSearch& how)
{
  std::vector<std::int32_t> regions = largestFirst(carry.e, s, where.largest);
  for (const std::int32_t r : where.within)
  {
    if (std::find(regions.begin(), regions.end(), r) == regions.end())
    {
      regions.push_back(r);
    }
  }
  std::vector<PieceCandidate> found;
  for (const std::int32_t t : regions)
  {
    const auto here = piecesHere(carry.e, t);
    for (std::size_t j = 0; j < here.size(); ++j)
    {
      found.push_back(
        PieceCandidate{ t, static_cast<std::int32_t>(j), here[j].centre, here[j].voxels });
    }
  }
  // Pieces an earlier run made only because they were larger than the one
  // it sought are candidates as they are (rank -1: nothing to run): the
  // material's piece a saved one seeks may be among them, under another
  // look (the side object carved from the region searched for its twin).
  if (how.byProducts)
  {
    for (const auto& [r, centre] : carry.byProducts)
    {
      found.push_back(PieceCandidate{ r, -1, centre, carry.e.voxelRegion(r).voxels });
    }
  }
  std::vector<int> chosen(pieces.size(), -1);
  choosePieces(carry, pieces, found, chosen);
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    if (chosen[p] < 0 && how.nameMissing)
    {
      nameMissingPiece(carry, pieces[p]);
    }
  }
  std::vector<std::size_t> looks = pieces;
  chooseOtherParts(carry, parent, looks, found, chosen);
  for (std::size_t p = 0; p < looks.size(); ++p)
  {
    if (chosen[p] >= 0 && found[static_cast<std::size_t>(chosen[p])].rank < 0)
    {
      const std::int32_t r = found[static_cast<std::size_t>(chosen[p])].region;
      carry.forgetByProduct(r);
      carry.dress(r, looks[p]);
    }
  }
  makeChosenPieces(carry, looks, pieces.size(), parent, regions, found, chosen, how.ownLooks);
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    if (chosen[p] >= 0)
    {
      carryLayer(carry, pieces[p], parent, found[static_cast<std::size_t>(chosen[p])]);
    }
  }
}

/// The pieces one saved operation made, taken by rank from the same
/// operation re-run on the region the saved parent went to (the largest,
/// chosen at the parent's first operation: its next components take the
/// next largest piece, as they did where it was made). Returns, per saved
/// piece, whether it was named with a reason of its own; why says what
/// happened to the operation.
std::vector<std::uint8_t> carryPiecesByRank(Carry& carry, const Segmentation& s,
  const std::vector<std::size_t>& pieces, std::size_t parentIndex,
  std::map<std::int32_t, std::int32_t>& parentHere, std::string& why)
{
  const RegionMap& saved = carry.saved;
  Exploration& e = carry.e;
  const RegionSignature& first = saved.regions[pieces.front()];
  std::vector<std::uint8_t> named(pieces.size(), 0);
  const auto& targets = carry.placed[parentIndex];
  if (targets.empty())
  {
    return named;
  }
  auto chosen = parentHere.find(first.parent);
  if (chosen == parentHere.end())
  {
    const auto voxels = regionVoxelCounts(s.cells, e);
    chosen = parentHere
               .emplace(first.parent,
                 *std::max_element(targets.begin(), targets.end(),
                   [&](std::int32_t a, std::int32_t b) { return voxels[a] < voxels[b]; }))
               .first;
  }
  const std::int32_t parent = chosen->second;
  const std::size_t made = e.voxelRegions().size();
  Operation op;
  op.kind = first.origin;
  op.region = parent;
  op.count = first.count;
  if (const auto error = e.apply(op))
  {
    why = "'" + op.toString() + "' does not apply here: " + *error;
  }
  else
  {
    carry.result.lines.push_back(op.toString());
    why = "'" + op.toString() + "' made fewer pieces here";
  }
  const std::size_t now = e.voxelRegions().size();
  const auto after = regionVoxelCounts(s.cells, e);
  for (std::size_t p = 0; p < pieces.size() && made + p < now; ++p)
  {
    // A piece far from the saved one's size is another structure (the
    // parent's material without it holds only small pieces): named, not
    // dressed.
    const std::int32_t r = e.cellCount() + static_cast<std::int32_t>(made + p);
    const double share = carry.voxels > 0.0
                           ? static_cast<double>(after[static_cast<std::size_t>(r)]) / carry.voxels
                           : 0.0;
    const double was = saved.regions[pieces[p]].share;
    if (share < was / CarryOverSizeRatio || share > was * CarryOverSizeRatio)
    {
      char text[96];
      std::snprintf(text, sizeof text,
        "its piece here holds %.3g %% of the voxels, against %.3g %%", 100.0 * share, 100.0 * was);
      carry.result.unmatched.push_back(saved.regions[pieces[p]].describe() + ": " + text);
      named[p] = 1;
      continue;
    }
    carry.dress(r, pieces[p]);
  }
  return named;
}

/// Saved pieces left for the second pass (carryVoxelRegions): sought in
/// the regions holding their parent's part of value x gradient, leaving out
/// those already searched.
struct LaterPieces
{
  std::vector<std::size_t> pieces;
  std::size_t parent;
};

/// Per histogram region here, its cells' votes summed (Carry::votes: the
/// saved regions not here included).
std::map<std::int32_t, std::vector<double>> votesByRegion(const Carry& carry)
{
  std::map<std::int32_t, std::vector<double>> sums;
  for (std::size_t c = 0; c < carry.votes.size(); ++c)
  {
    auto& sum = sums[carry.e.regionOfCell()[c]];
    sum.resize(carry.votes[c].size(), 0.0);
    for (std::size_t l = 0; l < sum.size(); ++l)
    {
      sum[l] += carry.votes[c][l];
    }
  }
  return sums;
}

/// The histogram regions here whose cells' dense parts lie where saved
/// region `parent` lay in value x gradient, but those its look went to:
/// in `largest`, those holding at least a tenth of those voxels, the most
/// first; in `within`, those lying mostly there (CarryOverMostlyWithin of
/// their own voxels, counted with those where saved regions not here lay),
/// however small a part of the parent's they hold (a clean scan's region
/// of the side object and its twin alone, where a noisy scan's parent
/// spread wide over the boundary arcs).
ParentPlaces whereTheParentLay(const Carry& carry, std::size_t parent)
{
  const auto sums = votesByRegion(carry);
  double all = 0.0;
  for (const auto& [r, sum] : sums)
  {
    all += sum[parent];
  }
  const auto& placed = carry.placed[parent];
  std::vector<std::pair<double, std::int32_t>> order;
  ParentPlaces where;
  for (const auto& [r, sum] : sums)
  {
    const double v = sum[parent];
    if (!(v > 0.0) || std::find(placed.begin(), placed.end(), r) != placed.end())
    {
      continue;
    }
    if (v >= 0.1 * all)
    {
      order.emplace_back(-v, r);
    }
    else if (v >= CarryOverMostlyWithin * std::accumulate(sum.begin(), sum.end(), 0.0))
    {
      where.within.push_back(r);
    }
  }
  std::sort(order.begin(), order.end());
  for (const auto& [v, r] : order)
  {
    where.largest.push_back(r);
  }
  return where;
}

/// The pieces one saved operation made (its first at index i), re-made on
/// the regions its parent went to. Components pieces are found by place:
/// those found nowhere there, and all of an operation whose parent's look
/// went nowhere here, are put on `later`.
void carryOperationPieces(Carry& carry, const Segmentation& s,
  const std::map<std::int32_t, std::size_t>& indexOf, bool readable,
  std::map<std::int32_t, std::int32_t>& parentHere, std::size_t i, std::vector<LaterPieces>& later)
{
  const RegionMap& saved = carry.saved;
  const RegionSignature& first = saved.regions[i];
  // The pieces one operation made: consecutive, ranks 0, 1, ...
  std::vector<std::size_t> pieces{ i };
  while (pieces.back() + 1 < saved.regions.size() &&
         saved.regions[pieces.back() + 1].rank == static_cast<std::int32_t>(pieces.size()) &&
         saved.regions[pieces.back() + 1].parent == first.parent &&
         saved.regions[pieces.back() + 1].origin == first.origin)
  {
    pieces.push_back(pieces.back() + 1);
  }
  const std::size_t parent = indexOf.at(first.parent);
  std::string why = "its parent region " + std::to_string(first.parent) + " was not found";
  const bool byPlace = readable && first.origin == Operation::Kind::Components &&
                       std::all_of(pieces.begin(), pieces.end(),
                         [&](std::size_t p) { return saved.regions[p].hasCentre; });
  if (byPlace)
  {
    if (!carry.placed[parent].empty())
    {
      carryPiecesByPlace(carry, s, pieces, parent, { carry.placed[parent], {} }, PlaceSearch{});
    }
    LaterPieces left{ {}, parent };
    std::copy_if(pieces.begin(), pieces.end(), std::back_inserter(left.pieces),
      [&](std::size_t p) { return carry.placed[p].empty(); });
    if (!left.pieces.empty())
    {
      later.push_back(left);
    }
    return;
  }
  std::vector<std::uint8_t> named = carryPiecesByRank(carry, s, pieces, parent, parentHere, why);
  named.resize(pieces.size(), 0);
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    if (carry.placed[pieces[p]].empty() && !named[p])
    {
      carry.result.unmatched.push_back(saved.regions[pieces[p]].describe() + ": " + why);
    }
  }
}

/// The second pass over the pieces not found where their parent went: the
/// parent's look went nowhere here or its regions hold no piece like them
/// (its part of value x gradient went to a region that took another look:
/// a noisier scan's air holding the object the parent held apart). They
/// are sought where they lay among the pieces of the regions holding that
/// part, the larger pieces there keeping those regions' own looks. After
/// every other piece: their components runs split regions where other
/// pieces would no longer be found.
void carryLaterPieces(Carry& carry, const Segmentation& s, const std::vector<LaterPieces>& later)
{
  for (const LaterPieces& left : later)
  {
    const bool parentFound = !carry.placed[left.parent].empty();
    const auto where = whereTheParentLay(carry, left.parent);
    if (!where.largest.empty() || !where.within.empty())
    {
      PlaceSearch how;
      how.ownLooks = how.nameMissing = true;
      carryPiecesByPlace(carry, s, left.pieces, left.parent, where, how);
      continue;
    }
    for (const std::size_t p : left.pieces)
    {
      if (parentFound)
      {
        nameMissingPiece(carry, p);
      }
      else
      {
        carry.result.unmatched.push_back(
          carry.saved.regions[p].describe() + ": its parent region " +
          std::to_string(carry.saved.regions[left.parent].id) + " was not found");
      }
    }
  }
}

/// The saved region (index) of the piece holding at least
/// CarryOverDominantPiece of saved region l's footprint, or none (the
/// count of saved regions).
std::size_t dominantPiece(const RegionMap& saved, std::size_t l)
{
  const std::size_t none = saved.regions.size();
  std::size_t piece = none;
  for (std::size_t i = 0; i < saved.regions.size(); ++i)
  {
    const RegionSignature& sig = saved.regions[i];
    if (sig.origin != Operation::Kind::None && sig.parent == saved.regions[l].id &&
        (piece == none || sig.share > saved.regions[piece].share))
    {
      piece = i;
    }
  }
  return piece != none &&
             saved.regions[piece].share >= CarryOverDominantPiece * saved.regions[l].footprint
           ? piece
           : none;
}

/// Regions left unclaimed that lie mostly (CarryOverMostlyWithin of their
/// votes) where a saved parent not here lay take the look of the piece that
/// held most of that parent's voxels, when that piece was found here: the
/// rest of the material a piece was taken from (a clean scan's shell in
/// several regions, one of which gave the piece) lies where the parent lay.
/// Not a region a sought piece was carved from: its voxels that lay there
/// went to the piece, and its votes, its cells', still count them (what
/// is left of a noisy scan's region that gave the plate's piece is the
/// scattered noise of the side object beside it).
void dressWhereParentsLay(Carry& carry)
{
  const std::size_t n = carry.saved.regions.size();
  // Read once: dressing changes looks, not which cells a region holds.
  const auto sums = votesByRegion(carry);
  for (const std::int32_t r : carry.result.unclaimed)
  {
    const auto votes = sums.find(r);
    if (votes == sums.end() || !carry.e.isRegion(r) || carry.lookOf(r, n) != n ||
        std::find(carry.carved.begin(), carry.carved.end(), r) != carry.carved.end())
    {
      continue;
    }
    const std::vector<double>& sum = votes->second;
    const double own = std::accumulate(sum.begin(), sum.end(), 0.0);
    const std::size_t l =
      static_cast<std::size_t>(std::max_element(sum.begin(), sum.end()) - sum.begin());
    if (!(own > 0.0) || !carry.absent[l] || sum[l] < CarryOverMostlyWithin * own)
    {
      continue;
    }
    const std::size_t piece = dominantPiece(carry.saved, l);
    if (piece != n && !carry.placed[piece].empty())
    {
      carry.dress(r, piece);
    }
  }
  auto& unclaimed = carry.result.unclaimed;
  unclaimed.erase(std::remove_if(unclaimed.begin(), unclaimed.end(),
                    [&](std::int32_t r) { return carry.lookOf(r, n) != n; }),
    unclaimed.end());
}

/// Saved histogram regions not found by value x gradient (Carry::lost)
/// whose place the map holds, sought as a piece would be: of a similar
/// size, within CarryOverPieceShift of where they lay, among the pieces of
/// the regions holding their part of value x gradient, the larger pieces
/// keeping their regions' looks. A clean scan's thin plate is a region of
/// its own, which a noisier scan's histogram holds in one region with the
/// interior and the objects: only connectivity tells it apart there. Also
/// one given its look here in part (under half its part: a dense core's
/// region, +1). Not among the pieces earlier runs made for other saved
/// pieces (the shell's by-product took a region of the interior, at the
/// same place: 589 of 688 structures carried, against 600 without them,
/// both before the spread rule, and 591 with no region sought by place;
/// within 0.03 to 0.15 of the grid alike). The report of one found (given
/// its look here only so) is taken back.
void carryRegionsByPlace(Carry& carry, const Segmentation& s)
{
  std::vector<std::size_t> found; // (reports to take back)
  for (const auto& [l, report] : carry.lost)
  {
    if (!carry.saved.regions[l].hasCentre)
    {
      continue;
    }
    auto where = whereTheParentLay(carry, l);
    if (!carry.saved.regions[l].visible)
    {
      // Hidden, it is sought only where it would hide something: a piece
      // cut from a region hidden here changes nothing shown and only takes
      // an operation and one of the MaxVoxelRegions (headsq's air found
      // inside the Cranium's hidden air; its band then drew bone's ivory on
      // the skin, which gve::needsBand now spares any hidden piece).
      for (auto* regions : { &where.largest, &where.within })
      {
        regions->erase(std::remove_if(regions->begin(), regions->end(),
                         [&](std::int32_t r) { return !carry.e.isVisible(r); }),
          regions->end());
      }
    }
    if (where.largest.empty() && where.within.empty())
    {
      continue;
    }
    PlaceSearch how;
    how.ownLooks = true;
    how.byProducts = false;
    const std::size_t before = carry.placed[l].size();
    carryPiecesByPlace(carry, s, { l }, l, where, how);
    if (before == 0 && !carry.placed[l].empty())
    {
      found.push_back(report);
    }
  }
  std::sort(found.rbegin(), found.rend());
  for (const std::size_t report : found)
  {
    carry.result.unmatched.erase(
      carry.result.unmatched.begin() + static_cast<std::ptrdiff_t>(report));
  }
}

/// Re-runs the saved components and refine operations on the regions
/// their saved parents went to; their pieces take the saved pieces' looks
/// (components pieces by where they lie when the map says, else by rank).
void carryVoxelRegions(Carry& carry, const Segmentation& s)
{
  const RegionMap& saved = carry.saved;
  std::map<std::int32_t, std::size_t> indexOf;
  for (std::size_t i = 0; i < saved.regions.size(); ++i)
  {
    indexOf[saved.regions[i].id] = i;
  }
  // Every rank takes the same path: whether the voxels can be read is
  // agreed by the ranks (VoxelAccess::unavailable).
  const VoxelAccess* access = carry.e.voxelAccess();
  const bool readable = access && access->unavailable.empty();
  std::map<std::int32_t, std::int32_t> parentHere; ///< saved parent -> the region here
  std::vector<LaterPieces> later;
  for (std::size_t i = 0; i < saved.regions.size(); ++i)
  {
    if (saved.regions[i].origin != Operation::Kind::None && saved.regions[i].rank == 0)
    {
      carryOperationPieces(carry, s, indexOf, readable, parentHere, i, later);
    }
  }
  carryLaterPieces(carry, s, later);
  if (readable)
  {
    carryRegionsByPlace(carry, s);
  }
  dressWhereParentsLay(carry);
}

} // namespace

CarryOverResult carryOver(
  const RegionMap& saved, const Histogram2D& h, const Segmentation& s, Exploration& e)
{
  CarryOverResult result;
  double voxels = 0.0;
  for (const Cell& c : s.cells)
  {
    voxels += static_cast<double>(c.voxelCount);
  }
  // The materials' drift: this volume's value peaks paired with the saved.
  const ValueWarp drift =
    saved.marginal.empty()
      ? ValueWarp{}
      : alignPeaksWithOffset(marginalPeaks(valueMarginal(h), h.x),
          marginalPeaks(saved.marginal, saved.x), CarryOverMaxDrift * saved.x.bins * saved.x.width);
  Carry carry{ saved, e, result, voxels,
    std::vector<std::vector<std::int32_t>>(saved.regions.size()) };
  // Gradients scale with noise, blur and voxel size: the ratio of the two
  // gradient marginals' upper tails (CarryOverGradientQuantile) maps this
  // volume's gradients onto the saved ones.
  const double newTail = marginalQuantile(gradientMarginal(h), h.y, CarryOverGradientQuantile);
  const double gradientScale =
    saved.gradientMarginal.empty() || !(newTail > 0.0)
      ? 1.0
      : marginalQuantile(saved.gradientMarginal, saved.y, CarryOverGradientQuantile) / newTail;
  const double scale = gradientScale > 0.0 ? gradientScale : 1.0;
  // Regions take their looks by the cells' dense parts; whether a saved
  // region is here at all is judged by every voxel where it lay, as its
  // footprint was measured.
  std::vector<double> present, total(saved.regions.size(), 0.0);
  // The votes of the regions not here stay (Carry::absent): a piece is
  // sought where its parent lay even when the parent, a noisy scan's wide
  // mixed region, is not here as a whole.
  carry.votes = cellVotes(saved, h, s, drift, scale, CarryOverVotingShare, present);
  carry.absent.assign(saved.regions.size(), 0);
  for (const auto& cell : carry.votes)
  {
    for (std::size_t l = 0; l < cell.size(); ++l)
    {
      total[l] += cell[l];
    }
  }
  // A saved region whose part of value x gradient holds far fewer voxels
  // here than it held (CarryOverSizeRatio) is not here: its votes give no
  // region of this volume its look.
  // Nor is a visible one whose part holds far more here than it held
  // (CarryOverCrowdRatio): another material lies there.
  for (std::size_t l = 0; l < saved.regions.size(); ++l)
  {
    const RegionSignature& sig = saved.regions[l];
    const double here = voxels > 0.0 ? present[l] / voxels : 0.0;
    const bool scarce = here * CarryOverSizeRatio < sig.footprint;
    const bool crowded = sig.visible && here > CarryOverCrowdRatio * sig.share;
    if (sig.origin != Operation::Kind::None || !(scarce || crowded))
    {
      continue;
    }
    char text[160];
    if (scarce)
    {
      std::snprintf(text, sizeof text,
        "this volume has %.3g %% of its voxels where it lay in value x gradient, against %.3g %%",
        100.0 * here, 100.0 * sig.footprint);
    }
    else
    {
      std::snprintf(text, sizeof text,
        "this volume has %.3g %% of its voxels where it lay in value x gradient, against the "
        "%.3g %% it held: another material lies there",
        100.0 * here, 100.0 * sig.share);
    }
    carry.lost.emplace_back(l, result.unmatched.size());
    result.unmatched.push_back(sig.describe() + ": " + text);
    carry.absent[l] = 1;
  }
  std::vector<double> mass;
  const auto owner = splitToSaved(carry, mass);
  for (const auto& [r, l] : owner)
  {
    if (l < 0)
    {
      result.unclaimed.push_back(r);
    }
    else
    {
      carry.dress(r, static_cast<std::size_t>(l));
    }
  }
  // A saved region is found when most of its part of value x gradient here
  // went to regions that look as it looked.
  for (std::size_t i = 0; i < saved.regions.size(); ++i)
  {
    if (saved.regions[i].origin != Operation::Kind::None || carry.absent[i])
    {
      continue;
    }
    if (mass[i] < 0.5 * total[i])
    {
      char share[16];
      std::snprintf(share, sizeof share, "%.0f", 100.0 * mass[i] / total[i]);
      carry.lost.emplace_back(i, result.unmatched.size());
      result.unmatched.push_back(saved.regions[i].describe() + ": only " + share +
                                 " % of this volume's voxels where it lay could be given its look");
    }
  }
  carryVoxelRegions(carry, s);
  return result;
}

} // namespace gve
