// SPDX-License-Identifier: BSD-3-Clause
#include "ExplorationController.h"

#include <algorithm>

namespace gve
{

namespace
{

std::string line(Operation::Kind kind, int region, int count = 1)
{
  Operation o;
  o.kind = kind;
  o.region = region;
  o.count = count;
  return o.toString();
}

} // namespace

void ExplorationController::restart(
  const std::vector<RegionSummaryRow>& regions, const Lines& lines)
{
  Regions = regions;
  Current = lines;
  Selection.clear();
  SelectionBeforeMade.clear();
  RedoSteps.clear();
  Steps.restart(lines);
}

void ExplorationController::show(const std::vector<RegionSummaryRow>& regions, const Lines& lines)
{
  Regions = regions;
  Current = lines;
  Steps.follow(lines);
  auto existing = [this](const std::set<int>& ids)
  {
    std::set<int> kept;
    for (const int id : ids)
    {
      if (this->region(id))
      {
        kept.insert(id);
      }
    }
    return kept;
  };
  std::set<int> kept = existing(Selection);
  if (kept.empty() && !Selection.empty())
  {
    kept = existing(SelectionBeforeMade);
  }
  Selection = kept;
}

const RegionSummaryRow* ExplorationController::region(int id) const
{
  for (const RegionSummaryRow& r : Regions)
  {
    if (r.id == id)
    {
      return &r;
    }
  }
  return nullptr;
}

void ExplorationController::invertSelection()
{
  std::set<int> inverted;
  for (const RegionSummaryRow& r : Regions)
  {
    if (!Selection.count(r.id))
    {
      inverted.insert(r.id);
    }
  }
  Selection = inverted;
}

std::vector<int> ExplorationController::applicable(Operation::Kind kind) const
{
  std::vector<int> out;
  for (const int id : Selection) // (a std::set: ascending)
  {
    const RegionSummaryRow* r = this->region(id);
    if (!r)
    {
      continue;
    }
    bool applies = false;
    switch (kind)
    {
      case Operation::Kind::Split:
        applies = r->canSplit;
        break;
      case Operation::Kind::Join:
        applies = r->canJoin;
        break;
      case Operation::Kind::Delete:
        applies = r->visible;
        break;
      case Operation::Kind::Restore:
        applies = !r->visible;
        break;
      case Operation::Kind::Components:
      case Operation::Kind::Refine:
      case Operation::Kind::SetColor:
      case Operation::Kind::SetOpacity:
        applies = true;
        break;
      case Operation::Kind::None:
        break;
    }
    if (applies)
    {
      out.push_back(id);
    }
  }
  return out;
}

std::optional<ExplorationController::Lines> ExplorationController::append(const Lines& more)
{
  if (more.empty())
  {
    return std::nullopt;
  }
  RedoSteps.clear();
  Lines all = Current;
  all.insert(all.end(), more.begin(), more.end());
  return all;
}

std::optional<ExplorationController::Lines> ExplorationController::act(Operation::Kind kind)
{
  Lines more;
  for (const int r : this->applicable(kind))
  {
    more.push_back(line(kind, r));
  }
  return this->append(more);
}

std::optional<ExplorationController::Lines> ExplorationController::actOnVoxels(
  Operation::Kind kind, int count)
{
  Lines all = Current;
  for (const int r : this->applicable(kind))
  {
    all.push_back(line(kind, r, count));
  }
  return all.size() > Current.size() ? std::optional<Lines>(all) : std::nullopt;
}

std::optional<ExplorationController::Lines> ExplorationController::onlySelected()
{
  Lines more;
  for (const RegionSummaryRow& r : Regions)
  {
    const bool selected = Selection.count(r.id) > 0;
    if (r.visible && !selected)
    {
      more.push_back(line(Operation::Kind::Delete, r.id));
    }
    else if (!r.visible && selected)
    {
      more.push_back(line(Operation::Kind::Restore, r.id));
    }
  }
  return this->append(more);
}

std::optional<ExplorationController::Lines> ExplorationController::setVisible(
  int region, bool visible)
{
  return this->append(
    { line(visible ? Operation::Kind::Restore : Operation::Kind::Delete, region) });
}

std::optional<ExplorationController::Lines> ExplorationController::setColor(
  int region, const Color& color)
{
  Operation o;
  o.kind = Operation::Kind::SetColor;
  o.region = region;
  o.color = color;
  return this->append({ o.toString() });
}

std::optional<ExplorationController::Lines> ExplorationController::setOpacity(
  int region, double opacity)
{
  Operation o;
  o.kind = Operation::Kind::SetOpacity;
  o.region = region;
  o.opacity = opacity;
  return this->append({ o.toString() });
}

std::optional<ExplorationController::Lines> ExplorationController::reset()
{
  RedoSteps.clear();
  return Lines();
}

std::optional<ExplorationController::Lines> ExplorationController::undo()
{
  const std::size_t n = std::min(Steps.lastStepSize(), Current.size());
  if (n == 0)
  {
    return std::nullopt;
  }
  const auto cut = Current.end() - static_cast<std::ptrdiff_t>(n);
  RedoSteps.emplace_back(cut, Current.end());
  return Lines(Current.begin(), cut);
}

std::optional<ExplorationController::Lines> ExplorationController::redo()
{
  if (RedoSteps.empty())
  {
    return std::nullopt;
  }
  Lines all = Current;
  all.insert(all.end(), RedoSteps.back().begin(), RedoSteps.back().end());
  RedoSteps.pop_back();
  return all;
}

void ExplorationController::committing()
{
  RegionsBefore = std::set<int>();
  for (const RegionSummaryRow& r : Regions)
  {
    RegionsBefore->insert(r.id);
  }
  SelectedBefore = Selection;
}

void ExplorationController::committed(
  const std::vector<RegionSummaryRow>& regions, const Lines& lines, bool recut)
{
  if (!RegionsBefore)
  {
    this->committing();
  }
  const std::set<int> before = *RegionsBefore;
  const std::set<int> selected = SelectedBefore;
  RegionsBefore.reset();
  // (The selection show() filters is the one before the update.)
  Selection = selected;
  this->show(regions, lines);
  std::set<int> made;
  for (const RegionSummaryRow& r : Regions)
  {
    if (!before.count(r.id))
    {
      made.insert(r.id);
    }
  }
  if (!made.empty() && !recut)
  {
    SelectionBeforeMade = selected;
    Selection = made;
  }
}

ExplorationController::Enabled ExplorationController::enabled() const
{
  Enabled e;
  e.split = !this->applicable(Operation::Kind::Split).empty();
  e.join = !this->applicable(Operation::Kind::Join).empty();
  e.remove = !this->applicable(Operation::Kind::Delete).empty();
  e.restore = !this->applicable(Operation::Kind::Restore).empty();
  e.components = e.refine = !Selection.empty();
  e.undo = e.reset = !Current.empty();
  e.redo = !RedoSteps.empty();
  e.onlySelected = !Selection.empty() && std::any_of(Regions.begin(), Regions.end(),
                                           [this](const RegionSummaryRow& r)
                                           { return r.visible != (Selection.count(r.id) > 0); });
  e.invertSelection = !Regions.empty();
  e.exportRegions = std::any_of(
    Regions.begin(), Regions.end(), [](const RegionSummaryRow& r) { return r.visible; });
  return e;
}

int ExplorationController::deletedCount() const
{
  return static_cast<int>(std::count_if(
    Regions.begin(), Regions.end(), [](const RegionSummaryRow& r) { return !r.visible; }));
}

std::string ExplorationController::operationCount() const
{
  const std::size_t n = Current.size();
  return std::to_string(n) + (n == 1 ? " operation" : " operations");
}

std::string ExplorationController::selectionText() const
{
  std::string text;
  for (const int id : Selection)
  {
    text += (text.empty() ? "" : " ") + std::to_string(id);
  }
  return text.empty() ? "none" : text;
}

} // namespace gve
