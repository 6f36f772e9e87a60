// SPDX-License-Identifier: BSD-3-Clause
#include "Exploration.h"

#include <algorithm>

namespace gve
{

std::string OperationError::describe() const
{
  return "line " + std::to_string(line) + " ('" + text + "'): " + reason;
}

Exploration::Exploration(
  const Hierarchy& hierarchy, std::int32_t k, const StartAppearance& start)
  : Tree(&hierarchy)
  , K(std::max<std::int32_t>(1, k))
  , CutJoins(hierarchy.joinsForRegions(K))
{
  const std::size_t n = static_cast<std::size_t>(hierarchy.cellCount);
  AbsorbedAt.assign(n, -1);
  KeptAt.assign(n, {});
  for (std::size_t s = 0; s < hierarchy.joins.size(); ++s)
  {
    AbsorbedAt[hierarchy.joins[s].absorbed] = static_cast<std::int32_t>(s);
    KeptAt[hierarchy.joins[s].kept].push_back(static_cast<std::int32_t>(s));
  }
  State& s = Initial;
  s.Applied.assign(hierarchy.joins.size(), 0);
  std::fill(s.Applied.begin(), s.Applied.begin() + CutJoins, 1);
  s.Deleted.assign(n, 0);
  s.HasColor.assign(n, 0);
  s.Colors.assign(n, Color{ { 0.5, 0.5, 0.5 } });
  s.Opacity.assign(n, DefaultOpacity);
  if (start.opacity.size() == n)
  {
    for (std::size_t c = 0; c < n; ++c)
    {
      s.Opacity[c] = std::clamp(start.opacity[c], 0.0, 1.0);
    }
  }
  if (start.deleted.size() == n)
  {
    s.Deleted = start.deleted;
  }
  updateRegions(s);
  for (std::size_t c = 0; c < n; ++c)
  {
    if (s.RegionOfCell[c] == static_cast<std::int32_t>(c))
    {
      giveColor(s, static_cast<std::int32_t>(c));
    }
  }
  Current = Initial;
}

void Exploration::updateRegions(State& s) const
{
  const std::size_t n = AbsorbedAt.size();
  s.RegionOfCell.resize(n);
  // A cell is only ever absorbed by a lower id, so one ascending pass works.
  for (std::size_t c = 0; c < n; ++c)
  {
    const std::int32_t step = AbsorbedAt[c];
    s.RegionOfCell[c] = (step >= 0 && s.Applied[step]) ? s.RegionOfCell[Tree->joins[step].kept]
                                                       : static_cast<std::int32_t>(c);
  }
}

void Exploration::giveColor(State& s, std::int32_t cell) const
{
  if (!s.HasColor[cell])
  {
    s.Colors[cell] = paletteColor(s.NextColor++);
    s.HasColor[cell] = 1;
  }
}

std::vector<std::int32_t> Exploration::regions() const
{
  std::vector<std::int32_t> r;
  for (std::size_t c = 0; c < Current.RegionOfCell.size(); ++c)
  {
    if (Current.RegionOfCell[c] == static_cast<std::int32_t>(c))
    {
      r.push_back(static_cast<std::int32_t>(c));
    }
  }
  return r;
}

bool Exploration::isRegion(std::int32_t r) const
{
  return r >= 0 && r < static_cast<std::int32_t>(Current.RegionOfCell.size()) &&
         Current.RegionOfCell[r] == r;
}

bool Exploration::canSplit(std::int32_t r) const
{
  if (!isRegion(r))
  {
    return false;
  }
  const auto& steps = KeptAt[r];
  return std::any_of(
    steps.begin(), steps.end(), [&](std::int32_t step) { return Current.Applied[step] != 0; });
}

bool Exploration::canJoin(std::int32_t r) const
{
  if (!isRegion(r))
  {
    return false;
  }
  const auto& steps = KeptAt[r];
  return std::any_of(steps.begin(), steps.end(),
    [&](std::int32_t step) { return step < CutJoins && Current.Applied[step] == 0; });
}

std::optional<std::string> Exploration::applyTo(State& s, const Operation& op) const
{
  using Kind = Operation::Kind;
  if (op.kind == Kind::None)
  {
    return std::nullopt;
  }
  const std::int32_t r = op.region;
  if (r < 0 || r >= static_cast<std::int32_t>(s.RegionOfCell.size()) || s.RegionOfCell[r] != r)
  {
    return "region " + std::to_string(r) + " is not a current region";
  }
  switch (op.kind)
  {
    case Kind::Split:
    {
      // The latest join still in effect that this region kept (paper Fig. 12).
      const auto& steps = KeptAt[r];
      const auto it = std::find_if(
        steps.rbegin(), steps.rend(), [&](std::int32_t step) { return s.Applied[step] != 0; });
      if (it == steps.rend())
      {
        return "region " + std::to_string(r) + " is a single histogram cell: nothing to split";
      }
      s.Applied[*it] = 0;
      updateRegions(s);
      giveColor(s, Tree->joins[*it].absorbed);
      return std::nullopt;
    }
    case Kind::Join:
    {
      // Redo the latest split: splits undo this region's joins from the
      // newest down, so the latest one is the oldest join not in effect.
      const auto& steps = KeptAt[r];
      const auto it = std::find_if(steps.begin(), steps.end(),
        [&](std::int32_t step) { return step < CutJoins && s.Applied[step] == 0; });
      if (it == steps.end())
      {
        return "region " + std::to_string(r) + " has no split to join back";
      }
      s.Applied[*it] = 1;
      updateRegions(s);
      return std::nullopt;
    }
    case Kind::Delete:
      if (s.Deleted[r])
      {
        return "region " + std::to_string(r) + " is already deleted";
      }
      s.Deleted[r] = 1;
      return std::nullopt;
    case Kind::Restore:
      if (!s.Deleted[r])
      {
        return "region " + std::to_string(r) + " is not deleted";
      }
      s.Deleted[r] = 0;
      return std::nullopt;
    case Kind::SetColor:
      s.Colors[r] = op.color;
      s.HasColor[r] = 1;
      return std::nullopt;
    case Kind::SetOpacity:
      s.Opacity[r] = op.opacity;
      return std::nullopt;
    case Kind::None:
      break;
  }
  return std::nullopt;
}

std::optional<std::string> Exploration::apply(const Operation& op)
{
  State next = Current;
  if (auto error = applyTo(next, op))
  {
    return error;
  }
  if (op.kind != Operation::Kind::None)
  {
    Current = std::move(next);
    History.push_back(op);
    RedoStack.clear();
  }
  return std::nullopt;
}

std::vector<OperationError> Exploration::applyLines(const std::vector<std::string>& lines)
{
  std::vector<OperationError> errors;
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    std::string reason;
    const auto op = parseOperation(lines[i], reason);
    if (op)
    {
      if (auto error = apply(*op))
      {
        reason = *error;
      }
    }
    if (!reason.empty())
    {
      errors.push_back(OperationError{ i + 1, lines[i], reason });
    }
  }
  return errors;
}

bool Exploration::undo()
{
  if (History.empty())
  {
    return false;
  }
  RedoStack.push_back(History.back());
  History.pop_back();
  Current = Initial;
  for (const Operation& op : History)
  {
    applyTo(Current, op);
  }
  return true;
}

bool Exploration::redo()
{
  if (RedoStack.empty())
  {
    return false;
  }
  const Operation op = RedoStack.back();
  RedoStack.pop_back();
  applyTo(Current, op);
  History.push_back(op);
  return true;
}

std::vector<std::uint64_t> regionVoxelCounts(const std::vector<Cell>& cells, const Exploration& e)
{
  std::vector<std::uint64_t> voxels(cells.size(), 0);
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    voxels[e.regionOfCell()[c]] += cells[c].voxelCount;
  }
  return voxels;
}

} // namespace gve
