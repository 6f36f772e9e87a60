// SPDX-License-Identifier: BSD-3-Clause
#include "MaterialStart.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace gve
{
namespace
{

/// The largest share of the background's voxels that may lie above the
/// air's value range, the most joins the plan undoes, and where the air's
/// value marginal ends (a share of its peak).
constexpr double AboveAirTolerance = 0.005;
constexpr int MaximumOpenJoins = 8;
/// A part is split off when it takes at least this share of the region's
/// voxels, net of the air it takes along, and this share of what lies above.
constexpr double MinimumGainShare = 0.005;
constexpr double MinimumGainOfAbove = 0.05;
/// A background candidate with more of its voxels above the air's range
/// than this after the splits is a mix, not background.
constexpr double MixedShare = 0.05;
/// What a ray crossing a visible region's chord absorbs: at least this
/// (equal shares of m regions would leave the outer ones a faint veil when
/// there are many: 1/m), the densest region this (nearly opaque).
constexpr double LeastAbsorbed = 0.55;
constexpr double DensestAbsorbed = 0.995;
constexpr double AirTailLevel = 0.01;
/// A region holding at least this share of the voxels can be background.
constexpr double BackgroundShare = 0.10;

} // namespace

int otsuThreshold(const std::vector<double>& histogram)
{
  const std::size_t n = histogram.size();
  double total = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    total += histogram[i];
    sum += static_cast<double>(i) * histogram[i];
  }
  double w0 = 0.0, m0 = 0.0, best = -1.0;
  int threshold = static_cast<int>(n);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    w0 += histogram[i];
    m0 += static_cast<double>(i) * histogram[i];
    const double w1 = total - w0;
    if (w0 <= 0.0 || w1 <= 0.0)
    {
      continue;
    }
    const double d = m0 / w0 - (sum - m0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best)
    {
      best = between;
      threshold = static_cast<int>(i) + 1;
    }
  }
  return threshold;
}

namespace
{

struct CutRegions
{
  std::vector<std::int32_t> regionOfCell;
  std::vector<std::uint8_t> applied; ///< per join
};

void assignRegions(const Hierarchy& h, CutRegions& cut)
{
  const std::size_t n = static_cast<std::size_t>(h.cellCount);
  std::vector<std::int32_t> absorbedAt(n, -1);
  for (std::size_t s = 0; s < h.joins.size(); ++s)
  {
    absorbedAt[h.joins[s].absorbed] = static_cast<std::int32_t>(s);
  }
  cut.regionOfCell.resize(n);
  // A cell is only ever absorbed by a lower id: one ascending pass.
  for (std::size_t c = 0; c < n; ++c)
  {
    const std::int32_t step = absorbedAt[c];
    cut.regionOfCell[c] = (step >= 0 && cut.applied[step]) ? cut.regionOfCell[h.joins[step].kept]
                                                           : static_cast<std::int32_t>(c);
  }
}

/// The background candidate: of the regions whose peak value lies below
/// Otsu's threshold and that hold >= 10 % of the voxels, the largest (the
/// air of a CT; a scanner's zero padding outside its field of view is lower
/// but smaller); without one, the lowest-value region holding >= 10 %
/// (StartMode::Suggested's rule), else the lowest.
std::int32_t backgroundCandidate(const std::vector<std::int32_t>& regionOfCell,
  const std::vector<Cell>& cells, int nx, int otsuBin)
{
  const std::size_t n = cells.size();
  std::vector<std::uint64_t> voxels(n, 0);
  std::uint64_t total = 0;
  for (std::size_t c = 0; c < n; ++c)
  {
    voxels[regionOfCell[c]] += cells[c].voxelCount;
    total += cells[c].voxelCount;
  }
  std::vector<std::int32_t> byValue;
  for (std::size_t c = 0; c < n; ++c)
  {
    if (regionOfCell[c] == static_cast<std::int32_t>(c))
    {
      byValue.push_back(static_cast<std::int32_t>(c));
    }
  }
  if (byValue.size() < 2)
  {
    return -1;
  }
  std::stable_sort(byValue.begin(), byValue.end(),
    [&](std::int32_t a, std::int32_t b)
    { return cells[a].maximumBin % nx < cells[b].maximumBin % nx; });
  auto large = [&](std::int32_t r)
  {
    return total > 0 &&
           static_cast<double>(voxels[r]) >= BackgroundShare * static_cast<double>(total);
  };
  std::int32_t best = -1;
  for (const std::int32_t r : byValue)
  {
    if (cells[r].maximumBin % nx < otsuBin && large(r) && (best < 0 || voxels[r] > voxels[best]))
    {
      best = r;
    }
  }
  if (best >= 0)
  {
    return best;
  }
  for (const std::int32_t r : byValue)
  {
    if (large(r))
    {
      return r;
    }
  }
  return byValue.front();
}

/// A region's value marginal: its voxels per value bin.
std::vector<double> regionValueMarginal(const std::vector<std::uint64_t>& counts,
  const std::vector<std::int32_t>& cellOfBin, const std::vector<std::int32_t>& regionOfCell,
  std::int32_t region, int nx)
{
  std::vector<double> marginal(static_cast<std::size_t>(nx), 0.0);
  for (std::size_t b = 0; b < counts.size(); ++b)
  {
    const std::int32_t c = cellOfBin[b];
    if (c >= 0 && regionOfCell[c] == region)
    {
      marginal[b % nx] += static_cast<double>(counts[b]);
    }
  }
  return marginal;
}

/// The first value bin above the air's range: where the background's value
/// marginal, past its peak, falls below 1 % of the peak (the noise of one
/// material), but no higher than Otsu's threshold of the whole volume's
/// value histogram (the classic foreground / background split): a material
/// close above the air keeps the marginal from falling that low.
int airTop(const std::vector<std::uint64_t>& counts, const std::vector<std::int32_t>& cellOfBin,
  const std::vector<std::int32_t>& regionOfCell, std::int32_t background, int nx, int otsu)
{
  const std::vector<double> marginal =
    regionValueMarginal(counts, cellOfBin, regionOfCell, background, nx);
  const int peak =
    static_cast<int>(std::max_element(marginal.begin(), marginal.end()) - marginal.begin());
  int top = peak + 1;
  while (top < nx && marginal[top] >= AirTailLevel * marginal[peak])
  {
    ++top;
  }
  return otsu > peak ? std::min(top, otsu) : top;
}

/// Undoes, one at a time, the join inside `region` whose absorbed part
/// holds the most of the region's voxels `outside` its main material's
/// value range net of those `within` it, while more than `tolerance` of the
/// region lies outside and such a part takes at least `leastPart` of the
/// region and 5 % of what lies outside (at most 8 joins); each undone join
/// is appended to `openJoins`.
void openJoinsInside(const Hierarchy& hierarchy, std::int32_t cutJoins, std::int32_t region,
  const std::vector<double>& outside, const std::vector<double>& within, double tolerance,
  double leastPart, CutRegions& cut, std::vector<std::int32_t>& openJoins)
{
  const std::size_t n = outside.size();
  for (int round = 0;; ++round)
  {
    // The parts each join inside the region would take away: a join's
    // absorbed cell and everything joined into it before (parents have
    // lower ids, so one descending pass sums the subtrees).
    std::vector<double> subOutside(outside), subWithin(within);
    std::vector<std::int32_t> joinOf(n, -1);
    for (std::size_t s = 0; s < hierarchy.joins.size(); ++s)
    {
      if (cut.applied[s])
      {
        joinOf[hierarchy.joins[s].absorbed] = static_cast<std::int32_t>(s);
      }
    }
    for (std::size_t c = n; c-- > 0;)
    {
      if (joinOf[c] >= 0)
      {
        const std::int32_t parent = hierarchy.joins[joinOf[c]].kept;
        subOutside[parent] += subOutside[c];
        subWithin[parent] += subWithin[c];
      }
    }
    const double regionOutside = subOutside[region], regionAll = regionOutside + subWithin[region];
    if (regionOutside <= tolerance * regionAll || round == MaximumOpenJoins)
    {
      return;
    }
    std::int32_t best = -1;
    double bestGain = 0.0;
    for (std::int32_t s = 0; s < cutJoins; ++s)
    {
      const auto& j = hierarchy.joins[s];
      if (!cut.applied[s] || cut.regionOfCell[j.kept] != region)
      {
        continue;
      }
      const double gain = subOutside[j.absorbed] - subWithin[j.absorbed];
      if (gain > bestGain)
      {
        bestGain = gain;
        best = s;
      }
    }
    // A part is worth a region of its own when it takes a visible share of
    // the material: small parts would only add regions to click through.
    if (best < 0 || bestGain < std::max(leastPart * regionAll, MinimumGainOfAbove * regionOutside))
    {
      return;
    }
    cut.applied[best] = 0;
    openJoins.push_back(best);
    assignRegions(hierarchy, cut);
  }
}

/// A visible region holding at least this share of the voxels is checked
/// for a second material; its main material's value range reaches this many
/// half widths at half maximum of its value marginal from its peak (3.5
/// standard deviations of a normal peak), and a part split off takes at
/// least this share of the region (with the background's 0.5 % headsq's
/// bone came apart in five regions, 15 in all: regions to click through).
constexpr double MixCandidateShare = 0.05;
constexpr double MixSpread = 3.0;
constexpr double MixPartShare = 0.03;

/// The value range [lo, hi] (bins) of a region's main material: its value
/// marginal's peak, widened on each side by MixSpread half widths at half
/// maximum.
std::pair<double, double> mainMaterialRange(const std::vector<std::uint64_t>& counts,
  const std::vector<std::int32_t>& cellOfBin, const std::vector<std::int32_t>& regionOfCell,
  std::int32_t region, int nx)
{
  const std::vector<double> marginal =
    regionValueMarginal(counts, cellOfBin, regionOfCell, region, nx);
  const int peak =
    static_cast<int>(std::max_element(marginal.begin(), marginal.end()) - marginal.begin());
  int left = peak, right = peak;
  while (left > 0 && marginal[left - 1] >= 0.5 * marginal[peak])
  {
    --left;
  }
  while (right + 1 < nx && marginal[right + 1] >= 0.5 * marginal[peak])
  {
    ++right;
  }
  return { peak - MixSpread * (peak - left + 1), peak + MixSpread * (right - peak + 1) };
}

/// Splits the visible regions that hold a second material: a region with
/// more than 5 % of its voxels outside its main material's value range (a
/// CT's bone, which has no histogram peak of its own, inside the soft
/// tissue's region) gets the joins inside it undone that take those
/// voxels apart, as the background's are (openJoinsInside).
void splitMixes(const Hierarchy& hierarchy, const std::vector<Cell>& cells,
  const std::vector<std::uint64_t>& counts, const std::vector<std::int32_t>& cellOfBin, int nx,
  std::int32_t cutJoins, CutRegions& cut, MaterialStartPlan& plan)
{
  const std::size_t n = cells.size();
  double total = 0.0;
  std::vector<double> voxels(n, 0.0);
  for (std::size_t c = 0; c < n; ++c)
  {
    voxels[cut.regionOfCell[c]] += static_cast<double>(cells[c].voxelCount);
    total += static_cast<double>(cells[c].voxelCount);
  }
  std::vector<std::int32_t> candidates;
  for (std::size_t c = 0; c < n; ++c)
  {
    const auto r = static_cast<std::int32_t>(c);
    if (cut.regionOfCell[c] == r && !plan.hides(r) && voxels[c] >= MixCandidateShare * total)
    {
      candidates.push_back(r);
    }
  }
  for (const std::int32_t region : candidates)
  {
    const auto [lo, hi] = mainMaterialRange(counts, cellOfBin, cut.regionOfCell, region, nx);
    std::vector<double> outside(n, 0.0), within(n, 0.0);
    double out = 0.0, all = 0.0;
    for (std::size_t b = 0; b < counts.size(); ++b)
    {
      const std::int32_t c = cellOfBin[b];
      if (c >= 0)
      {
        const double x = static_cast<double>(b % nx);
        const bool far = x < lo || x > hi;
        (far ? outside : within)[c] += static_cast<double>(counts[b]);
        if (cut.regionOfCell[c] == region)
        {
          out += far ? static_cast<double>(counts[b]) : 0.0;
          all += static_cast<double>(counts[b]);
        }
      }
    }
    if (out > MixedShare * all)
    {
      openJoinsInside(hierarchy, cutJoins, region, outside, within, MixedShare, MixPartShare, cut,
        plan.openJoins);
    }
  }
  std::sort(plan.openJoins.begin(), plan.openJoins.end());
  plan.regionOfCell = cut.regionOfCell;
}

} // namespace

MaterialStartPlan planMaterialStart(const Hierarchy& hierarchy, const std::vector<Cell>& cells,
  const std::vector<std::uint64_t>& counts, const std::vector<std::int32_t>& cellOfBin, int nx,
  std::int32_t k)
{
  MaterialStartPlan plan;
  const std::size_t n = cells.size();
  CutRegions cut;
  const std::int32_t cutJoins = hierarchy.joinsForRegions(std::max<std::int32_t>(1, k));
  cut.applied.assign(hierarchy.joins.size(), 0);
  std::fill(cut.applied.begin(), cut.applied.begin() + cutJoins, 1);
  if (static_cast<std::int32_t>(n) != hierarchy.cellCount || nx <= 0 || counts.empty() ||
      counts.size() != cellOfBin.size() || counts.size() % static_cast<std::size_t>(nx) != 0 ||
      std::any_of(cellOfBin.begin(), cellOfBin.end(),
        [&](std::int32_t c) { return c >= static_cast<std::int32_t>(n); }))
  {
    assignRegions(hierarchy, cut);
    plan.regionOfCell = cut.regionOfCell;
    return plan;
  }
  assignRegions(hierarchy, cut);
  std::vector<double> values(static_cast<std::size_t>(nx), 0.0);
  for (std::size_t b = 0; b < counts.size(); ++b)
  {
    values[b % nx] += static_cast<double>(counts[b]);
  }
  const int otsu = otsuThreshold(values);
  const std::int32_t background = backgroundCandidate(cut.regionOfCell, cells, nx, otsu);
  if (background < 0)
  {
    plan.regionOfCell = cut.regionOfCell;
    return plan;
  }
  const int top = airTop(counts, cellOfBin, cut.regionOfCell, background, nx, otsu);
  plan.airTopBin = top;
  // Per cell, its voxels above and within the air's value range.
  std::vector<double> above(n, 0.0), within(n, 0.0);
  for (std::size_t b = 0; b < counts.size(); ++b)
  {
    const std::int32_t c = cellOfBin[b];
    if (c >= 0)
    {
      (static_cast<int>(b % nx) >= top ? above : within)[c] += static_cast<double>(counts[b]);
    }
  }
  openJoinsInside(hierarchy, cutJoins, background, above, within, AboveAirTolerance,
    MinimumGainShare, cut, plan.openJoins);
  // What no part could take away: a region still this mixed is not
  // background, and nothing is hidden.
  {
    std::vector<double> a(n, 0.0), all(n, 0.0);
    for (std::size_t c = 0; c < n; ++c)
    {
      a[cut.regionOfCell[c]] += above[c];
      all[cut.regionOfCell[c]] += above[c] + within[c];
    }
    if (a[background] > MixedShare * all[background])
    {
      plan.regionOfCell = cut.regionOfCell;
      splitMixes(hierarchy, cells, counts, cellOfBin, nx, cutJoins, cut, plan);
      return plan;
    }
  }
  std::sort(plan.openJoins.begin(), plan.openJoins.end());
  plan.regionOfCell = cut.regionOfCell;
  plan.background = background;
  // Below the air there is only what the scanner did not see (padding
  // outside its field of view), and a region (nearly) all within the air's
  // value range is more air (a pocket inside a container, the k-cut's
  // second air region): hidden with the background.
  std::vector<double> regionAbove(n, 0.0), regionAll(n, 0.0);
  for (std::size_t c = 0; c < n; ++c)
  {
    regionAbove[plan.regionOfCell[c]] += above[c];
    regionAll[plan.regionOfCell[c]] += above[c] + within[c];
  }
  for (std::size_t c = 0; c < n; ++c)
  {
    const auto r = static_cast<std::int32_t>(c);
    if (plan.regionOfCell[c] == r && r != background &&
        (cells[c].maximumBin % nx < cells[background].maximumBin % nx ||
          regionAbove[c] <= AboveAirTolerance * regionAll[c]))
    {
      plan.alsoHidden.push_back(r);
    }
  }
  splitMixes(hierarchy, cells, counts, cellOfBin, nx, cutJoins, cut, plan);
  return plan;
}

std::vector<std::uint64_t> countRunStarts(const VoxelAccess& access,
  const std::vector<std::int32_t>& regionOfCell, const std::array<int, 6>& counted)
{
  const std::size_t regions = regionOfCell.size();
  std::vector<std::uint64_t> starts(3 * regions, 0);
  const auto& d = access.dims;
  if ((!access.cells16 && !access.cells32) || d[0] <= 0 || d[1] <= 0 || d[2] <= 0)
  {
    return starts;
  }
  const std::size_t nx = static_cast<std::size_t>(d[0]),
                    plane = nx * static_cast<std::size_t>(d[1]);
  auto regionOf = [&](std::size_t v) -> std::int32_t
  {
    const std::int32_t c = access.cells16 ? access.cells16[v] : access.cells32[v];
    return (c >= 0 && static_cast<std::size_t>(c) < regions) ? regionOfCell[c] : -1;
  };
  const int x0 = std::max(0, counted[0]), x1 = std::min(d[0], counted[1]);
  const int y0 = std::max(0, counted[2]), y1 = std::min(d[1], counted[3]);
  const int z0 = std::max(0, counted[4]), z1 = std::min(d[2], counted[5]);
  if (x0 >= x1 || y0 >= y1 || z0 >= z1)
  {
    return starts;
  }
  // The regions of the current row and of the rows before it along y and
  // z, so every voxel's region is looked up once per row it takes part in.
  std::vector<std::int32_t> row(nx), below(nx), behind(nx);
  for (int z = z0; z < z1; ++z)
  {
    for (int y = y0; y < y1; ++y)
    {
      const std::size_t base =
        static_cast<std::size_t>(z) * plane + static_cast<std::size_t>(y) * nx;
      const int xs = std::max(0, x0 - 1);
      for (int x = xs; x < x1; ++x)
      {
        row[x] = regionOf(base + x);
        below[x] = y > 0 ? regionOf(base + x - nx) : -2;
        behind[x] = z > 0 ? regionOf(base + x - plane) : -2;
      }
      for (int x = x0; x < x1; ++x)
      {
        const std::int32_t r = row[x];
        if (r < 0)
        {
          continue;
        }
        const std::size_t i = 3 * static_cast<std::size_t>(r);
        starts[i] += (x == 0 || row[x - 1] != r) ? 1 : 0;
        starts[i + 1] += below[x] != r ? 1 : 0;
        starts[i + 2] += behind[x] != r ? 1 : 0;
      }
    }
  }
  return starts;
}

StartAppearance materialStart(const MaterialStartPlan& plan, const std::vector<Cell>& cells, int nx,
  const std::vector<std::uint64_t>& runStarts, const std::array<double, 3>& stepRatio)
{
  StartAppearance start;
  const std::size_t n = cells.size();
  if (n == 0 || nx <= 0 || plan.regionOfCell.size() != n)
  {
    return start;
  }
  std::vector<double> voxels(n, 0.0);
  std::vector<std::int32_t> shown;
  for (std::size_t c = 0; c < n; ++c)
  {
    voxels[plan.regionOfCell[c]] += static_cast<double>(cells[c].voxelCount);
  }
  for (std::size_t c = 0; c < n; ++c)
  {
    if (plan.regionOfCell[c] == static_cast<std::int32_t>(c) &&
        !plan.hides(static_cast<std::int32_t>(c)))
    {
      shown.push_back(static_cast<std::int32_t>(c));
    }
  }
  std::stable_sort(shown.begin(), shown.end(),
    [&](std::int32_t a, std::int32_t b)
    { return cells[a].maximumBin % nx < cells[b].maximumBin % nx; });
  std::vector<double> regionOpacity(n, 1.0);
  const std::size_t m = shown.size();
  for (std::size_t i = 0; i < m; ++i)
  {
    const std::int32_t r = shown[i];
    // Equal shares of a ray that crosses the regions from the lowest value in.
    const double absorbed =
      std::min(DensestAbsorbed, std::max(LeastAbsorbed, 1.0 / static_cast<double>(m - i)));
    // The mean chord over the three axes (harmonic: a plate seen edge-on
    // is long, seen face-on a few voxels; a ray sees the short side more).
    double inverse = 0.0;
    bool known = runStarts.size() == 3 * n && voxels[r] > 0.0;
    for (int a = 0; known && a < 3; ++a)
    {
      const double starts = static_cast<double>(runStarts[3 * static_cast<std::size_t>(r) + a]);
      known = starts > 0.0 && stepRatio[a] > 0.0;
      inverse += known ? starts / (voxels[r] * stepRatio[a]) : 0.0;
    }
    const double chord = known ? 3.0 / inverse : std::cbrt(std::max(1.0, voxels[r]));
    const double alpha = 1.0 - std::pow(1.0 - absorbed, 1.0 / std::max(1.0, chord));
    regionOpacity[r] = std::clamp(alpha, 0.005, 1.0);
  }
  start.opacity.resize(n);
  start.deleted.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c)
  {
    const std::int32_t r = plan.regionOfCell[c];
    start.opacity[c] = regionOpacity[r];
    start.deleted[c] = plan.hides(r) ? 1 : 0;
  }
  start.openJoins = plan.openJoins;
  return start;
}

} // namespace gve
