// SPDX-License-Identifier: BSD-3-Clause
#include "Following.h"

#include <algorithm>

namespace gve
{

namespace
{

std::string joined(const std::vector<std::string>& lines)
{
  std::string text;
  for (const std::string& l : lines)
  {
    text += l + "\n";
  }
  return text;
}

bool startsWith(const std::vector<std::string>& all, const std::vector<std::string>& prefix)
{
  return prefix.size() <= all.size() && std::equal(prefix.begin(), prefix.end(), all.begin());
}

/// The operations from `first` on, earlier ones blanked, so that errors
/// keep the line numbers of the whole list.
std::vector<std::string> from(const std::vector<std::string>& lines, std::size_t first)
{
  std::vector<std::string> out(lines.size());
  std::copy(lines.begin() + static_cast<std::ptrdiff_t>(first), lines.end(),
    out.begin() + static_cast<std::ptrdiff_t>(first));
  return out;
}

} // namespace

FollowResult RegionFollower::explore(Exploration& e, const Histogram2D& h, const Segmentation& s,
  const std::vector<std::string>& carriedMap, const std::vector<std::string>& operations,
  std::optional<double> time, std::int64_t analysis)
{
  FollowResult result;
  // Steps whose operations were taken back, or made with another map or k.
  while (!Steps.empty() && (!time || !startsWith(operations, Steps.back().operations) ||
                             Steps.back().carriedMap != carriedMap || Steps.back().k != e.k()))
  {
    Steps.pop_back();
  }
  std::vector<std::string> applied;
  std::size_t first = 0;
  if (!Steps.empty())
  {
    const Step& base = Steps.back();
    first = base.operations.size();
    result.carried = true;
    if (*time == base.time && analysis == base.analysis)
    {
      e.applyLines(base.applied); // the lines that made these regions here
      applied = base.applied;
    }
    else
    {
      const CarryOverResult c = carryOver(base.map, h, s, e);
      applied = c.lines;
      result.report = c.unmatched;
    }
  }
  else if (!carriedMap.empty())
  {
    std::string error;
    const auto map = parseRegionMap(joined(carriedMap), error);
    if (!map)
    {
      result.report.push_back("the carried region map is not used: " + error);
    }
    else
    {
      const CarryOverResult c = carryOver(*map, h, s, e);
      applied = c.lines;
      result.report = c.unmatched;
      result.carried = true;
    }
  }
  result.errors = e.applyLines(from(operations, first));
  for (std::size_t i = first; i < operations.size(); ++i)
  {
    applied.push_back(operations[i]);
  }
  // The same on every rank (the analysis and the operations are), so every
  // rank reads the voxels, a collective, at the same updates.
  const std::string key = std::to_string(analysis) + "\n" + e.membershipKey();
  if (key != CentresKey)
  {
    Centres = voxelRegionCentres(e, voxelRegionIds(e));
    CentresKey = key;
  }
  if (analysis != PlacesAnalysis || !Places)
  {
    Places = cellPlaces(e);
    PlacesAnalysis = analysis;
  }
  const RegionMap now = describeRegions(h, s, e, Centres, Places);
  result.map = formatRegionMap(now);
  // A step is taken where operations were added (or first given): the
  // regions the other steps follow. Merely visiting a step takes none, so
  // what a step shows does not depend on the steps visited before it.
  const bool edited = Steps.empty() || operations.size() > Steps.back().operations.size();
  if (time && edited && !(operations.empty() && carriedMap.empty()))
  {
    // Edits at one step and analysis replace each other: the lines below
    // them still replay from the step before.
    if (!Steps.empty() && Steps.back().time == *time && Steps.back().analysis == analysis)
    {
      Steps.pop_back();
    }
    Steps.push_back(Step{ operations, carriedMap, e.k(), *time, analysis, applied, now });
  }
  return result;
}

} // namespace gve
