// SPDX-License-Identifier: BSD-3-Clause
#include "Exploration.h"

#include "Parallel.h"

#include <algorithm>
#include <iterator>

namespace gve
{

std::string OperationError::describe() const
{
  return "line " + std::to_string(line) + " ('" + text + "'): " + reason;
}

Exploration::Exploration(const Hierarchy& hierarchy, std::int32_t k, const StartAppearance& start)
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
  std::string open;
  for (const std::int32_t j : start.openJoins)
  {
    if (j >= 0 && j < CutJoins && s.Applied[j])
    {
      s.Applied[j] = 0;
      open += " " + std::to_string(j);
    }
  }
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
  // The cut decides which cells form which region: part of every key.
  s.Key = s.MembershipKey =
    "k " + std::to_string(K) + "\n" + (open.empty() ? "" : "open" + open + "\n");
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
  if (s.HasColor[cell])
  {
    return; // a region that comes back (split after join) keeps its colour
  }
  // The next palette colour that no current region shows (split children
  // and pieces took colours in use once the palette had gone round); when
  // every colour is in use, the next one.
  std::vector<std::uint8_t> used(paletteSize(), 0);
  const auto mark = [&](std::size_t r)
  {
    if (r != static_cast<std::size_t>(cell) && s.HasColor[r])
    {
      for (std::size_t i = 0; i < paletteSize(); ++i)
      {
        used[i] = used[i] || s.Colors[r] == paletteColor(i);
      }
    }
  };
  for (std::size_t c = 0; c < s.RegionOfCell.size(); ++c)
  {
    if (s.RegionOfCell[c] == static_cast<std::int32_t>(c))
    {
      mark(c);
    }
  }
  for (std::size_t v = s.RegionOfCell.size(); v < s.Colors.size(); ++v)
  {
    mark(v);
  }
  std::size_t pick = s.NextColor;
  for (std::size_t i = 0; i < paletteSize(); ++i)
  {
    if (!used[(s.NextColor + i) % paletteSize()])
    {
      pick = s.NextColor + i;
      break;
    }
  }
  s.Colors[cell] = paletteColor(pick);
  s.HasColor[cell] = 1;
  s.NextColor = pick + 1;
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
  for (std::size_t i = 0; i < Current.VoxelRegions.size(); ++i)
  {
    r.push_back(cellCount() + static_cast<std::int32_t>(i));
  }
  return r;
}

bool Exploration::isRegion(std::int32_t r) const
{
  return (r >= 0 && r < static_cast<std::int32_t>(Current.RegionOfCell.size()) &&
           Current.RegionOfCell[r] == r) ||
         isVoxelRegion(r);
}

std::vector<std::uint64_t> Exploration::takenFromCells() const
{
  std::vector<std::uint64_t> taken(AbsorbedAt.size(), 0);
  for (const VoxelRegion& v : Current.VoxelRegions)
  {
    for (const auto& [cell, count] : v.cellVoxels)
    {
      if (cell >= 0 && static_cast<std::size_t>(cell) < taken.size())
      {
        taken[static_cast<std::size_t>(cell)] += count;
      }
    }
  }
  return taken;
}

bool Exploration::canSplit(std::int32_t r) const
{
  if (!isRegion(r) || isVoxelRegion(r))
  {
    return false;
  }
  const auto& steps = KeptAt[r];
  return std::any_of(
    steps.begin(), steps.end(), [&](std::int32_t step) { return Current.Applied[step] != 0; });
}

bool Exploration::canJoin(std::int32_t r) const
{
  if (!isRegion(r) || isVoxelRegion(r))
  {
    return false;
  }
  const auto& steps = KeptAt[r];
  return std::any_of(steps.begin(), steps.end(),
    [&](std::int32_t step) { return step < CutJoins && Current.Applied[step] == 0; });
}

std::optional<std::string> Exploration::applyTo(State& s, const Operation& op) const
{
  auto error = applyOperation(s, op);
  if (!error && op.kind != Operation::Kind::None)
  {
    s.Key += op.toString() + "\n";
  }
  return error;
}

std::optional<std::string> Exploration::applyOperation(State& s, const Operation& op) const
{
  using Kind = Operation::Kind;
  if (op.kind == Kind::None)
  {
    return std::nullopt;
  }
  const std::int32_t r = op.region;
  const bool isCellRegion =
    r >= 0 && r < static_cast<std::int32_t>(s.RegionOfCell.size()) && s.RegionOfCell[r] == r;
  const bool isVoxel =
    r >= cellCount() && r - cellCount() < static_cast<std::int32_t>(s.VoxelRegions.size());
  if (!isCellRegion && !isVoxel)
  {
    return "region " + std::to_string(r) + " is not a current region";
  }
  if (isVoxel && (op.kind == Kind::Split || op.kind == Kind::Join))
  {
    const VoxelRegion& v = s.VoxelRegions[static_cast<std::size_t>(r - cellCount())];
    return "region " + std::to_string(r) + " came from '" +
           (v.origin == Kind::Refine ? "refine " : "components ") + std::to_string(v.parent) +
           "' and is not part of the histogram's hierarchy: use components or refine on it, or "
           "undo that operation";
  }
  if (op.readsVoxels())
  {
    if (auto error = applyVoxelOperation(s, op))
    {
      return error;
    }
    s.MembershipKey += op.toString() + "\n";
    return std::nullopt;
  }
  if (op.kind == Kind::Split || op.kind == Kind::Join)
  {
    // Appended before the split or join changes s: an error below returns
    // before s is kept (apply works on a copy).
    s.MembershipKey += op.toString() + "\n";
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
      // What splits off is shown, also from a deleted region: splitting the
      // hidden background is how a material inside it comes to light, and a
      // hidden child changed nothing on screen (issue 24).
      s.Deleted[static_cast<std::size_t>(Tree->joins[*it].absorbed)] = 0;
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
    case Kind::Components:
    case Kind::Refine:
      break;
  }
  return std::nullopt;
}

std::vector<VoxelRun> Exploration::voxelsOfRegion(const State& s, std::int32_t r) const
{
  const int nx = Voxels->dims[0];
  if (r >= cellCount())
  {
    return runsOfVoxels(*s.VoxelRegions[static_cast<std::size_t>(r - cellCount())].voxels, nx);
  }
  std::vector<std::uint8_t> inCell(AbsorbedAt.size(), 0);
  for (std::size_t c = 0; c < inCell.size(); ++c)
  {
    inCell[c] = s.RegionOfCell[c] == r;
  }
  // The voxels other voxel regions took are no longer r's.
  LargeVector<std::uint64_t> taken;
  if (!s.VoxelRegions.empty())
  {
    taken.assign((Voxels->voxelCount() + 63) / 64, 0);
    for (const VoxelRegion& v : s.VoxelRegions)
    {
      for (const std::uint32_t i : *v.voxels)
      {
        taken[i >> 6] |= std::uint64_t(1) << (i & 63);
      }
    }
  }
  return cellRuns(*Voxels, inCell, taken);
}

namespace
{

/// The N largest pieces of a region's runs, or why there are none. With
/// pieces, of every rank's counted runs (collective): each rank lists the
/// voxels of its grid that lie in them.
std::optional<std::string> largestPieces(const std::vector<VoxelRun>& localRuns,
  const VoxelAccess& access, const Operation& op, std::vector<VoxelList>& lists)
{
  const std::string region = "region " + std::to_string(op.region);
  const VoxelPieces* distributed = access.pieces ? &*access.pieces : nullptr;
  const std::vector<VoxelRun> gathered =
    distributed ? gatherCountedRuns(*distributed, localRuns, access.dims) : std::vector<VoxelRun>();
  const std::vector<VoxelRun>& runs = distributed ? gathered : localRuns;
  if (runs.empty())
  {
    return region + " holds no voxels";
  }
  const std::array<int, 3>& dims = distributed ? distributed->wholeDims : access.dims;
  const Components parts = connectedComponents(runs, dims, op.connectivity);
  const std::size_t pieces = parts.voxels.size();
  if (pieces < 2)
  {
    return region + " is one connected piece (" + std::to_string(op.connectivity) +
           "-neighbours): nothing to separate";
  }
  if (static_cast<std::size_t>(op.count) >= pieces)
  {
    return region + " has " + std::to_string(pieces) + " connected pieces: components can move " +
           "at most " + std::to_string(pieces - 1) + " of them (the rest stays region " +
           std::to_string(op.region) + ")";
  }
  std::vector<VoxelIndices> out(static_cast<std::size_t>(op.count));
  for (std::size_t c = 0; c < out.size() && !distributed; ++c)
  {
    out[c].reserve(parts.voxels[c]);
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
  {
    const std::uint32_t c = parts.componentOfRun[i];
    if (c < out.size())
    {
      distributed ? appendHeldVoxels(*distributed, runs[i], access.dims, out[c])
                  : appendVoxelsOfRun(runs[i], dims[0], out[c]);
    }
  }
  for (auto& v : out)
  {
    lists.push_back(std::make_shared<const VoxelIndices>(std::move(v)));
  }
  return std::nullopt;
}

/// The groups of a region's own histogram cut, but the largest (which
/// stays the region), or why there are none.
std::optional<std::string> refinedGroups(const std::vector<VoxelRun>& runs,
  const VoxelAccess& access, const Operation& op, std::vector<VoxelList>& lists)
{
  if (access.pieces ? countedVoxelCount(*access.pieces, runs, access.dims) == 0 : runs.empty())
  {
    return "region " + std::to_string(op.region) + " holds no voxels";
  }
  if (!access.sample)
  {
    return "refine needs the voxels' values, which this exploration has not got";
  }
  // Where each run's voxels start in the list, then the list in parallel.
  std::vector<std::size_t> start(runs.size() + 1, 0);
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    start[r + 1] = start[r] + (runs[r].x1 - runs[r].x0);
  }
  VoxelIndices voxels(start.back());
  parallelFor(0, runs.size(),
    [&](std::size_t rb, std::size_t re, unsigned)
    {
      for (std::size_t r = rb; r < re; ++r)
      {
        const VoxelRun& run = runs[r];
        const std::uint32_t base = run.row * static_cast<std::uint32_t>(access.dims[0]);
        std::uint32_t* out = voxels.data() + start[r];
        for (std::uint32_t x = run.x0; x < run.x1; ++x)
        {
          *out++ = base + x;
        }
      }
    });
  VoxelSamples x, y;
  access.sample(voxels, x, y);
  const VoxelPieces* pieces = access.pieces ? &*access.pieces : nullptr;
  auto groups = refineVoxels(voxels, x, y, access.refine, op.count, pieces, access.dims);
  if (groups.empty())
  {
    return "region " + std::to_string(op.region) +
           "'s own histogram has a single peak: nothing to refine";
  }
  for (auto& g : groups)
  {
    lists.push_back(std::make_shared<const VoxelIndices>(std::move(g)));
  }
  return std::nullopt;
}

} // namespace

std::optional<std::string> Exploration::computeVoxelOperation(
  const State& s, const Operation& op, std::vector<VoxelList>& lists) const
{
  // (A rank of a volume in pieces may hold no voxels: it still takes part.)
  if (!Voxels->cells16 && !Voxels->cells32 && !Voxels->pieces)
  {
    return std::string(op.kind == Operation::Kind::Components ? "components" : "refine") +
           " needs the voxels, which this exploration has not got";
  }
  // The result depends only on the state the operation runs in: the lines
  // before it (and k).
  const std::string key = s.Key + op.toString();
  if (const auto* cached = Voxels->cache ? Voxels->cache->find(key) : nullptr)
  {
    lists = *cached;
    return std::nullopt;
  }
  const std::vector<VoxelRun> runs = voxelsOfRegion(s, op.region);
  if (auto error = op.kind == Operation::Kind::Components ? largestPieces(runs, *Voxels, op, lists)
                                                          : refinedGroups(runs, *Voxels, op, lists))
  {
    lists.clear();
    return error;
  }
  if (Voxels->cache)
  {
    Voxels->cache->store(key, lists);
  }
  return std::nullopt;
}

std::optional<std::string> Exploration::applyVoxelOperation(State& s, const Operation& op) const
{
  const bool components = op.kind == Operation::Kind::Components;
  const std::string what = components ? "components" : "refine";
  if (!Voxels || !Voxels->unavailable.empty())
  {
    return what + " needs the voxels, " +
           (Voxels ? Voxels->unavailable : std::string("which this exploration has not got"));
  }
  std::vector<VoxelList> lists;
  std::optional<std::string> error;
  if (Voxels->holdsVoxels)
  {
    error = computeVoxelOperation(s, op, lists);
  }
  if (Voxels->agree)
  {
    // Every rank applies what the holder found: the others add as many
    // regions, without voxels, so region ids stay the same everywhere.
    std::size_t regions = lists.size();
    Voxels->agree(error, regions);
    if (!Voxels->holdsVoxels)
    {
      lists.assign(regions, std::make_shared<const VoxelIndices>());
    }
  }
  if (error)
  {
    return error;
  }
  if (s.VoxelRegions.size() + lists.size() > static_cast<std::size_t>(MaxVoxelRegions))
  {
    return what + " would make " + std::to_string(s.VoxelRegions.size() + lists.size()) +
           " regions from voxels; at most " + std::to_string(MaxVoxelRegions) +
           " can be shown (each needs a band of the transfer function): undo some or ask for fewer";
  }
  addVoxelRegions(s, op, lists);
  return std::nullopt;
}

void Exploration::addVoxelRegions(
  State& s, const Operation& op, const std::vector<VoxelList>& lists) const
{
  const std::int32_t r = op.region;
  if (r >= cellCount())
  {
    // A voxel region's voxels move out of it; the rest stays.
    VoxelRegion& parent = s.VoxelRegions[static_cast<std::size_t>(r - cellCount())];
    VoxelIndices moved;
    for (const VoxelList& l : lists)
    {
      VoxelIndices merged;
      std::merge(moved.begin(), moved.end(), l->begin(), l->end(), std::back_inserter(merged));
      moved.swap(merged);
    }
    VoxelIndices rest;
    std::set_difference(parent.voxels->begin(), parent.voxels->end(), moved.begin(), moved.end(),
      std::back_inserter(rest));
    parent.voxels = std::make_shared<const VoxelIndices>(std::move(rest));
    parent.cellVoxels = cellsOfVoxels(*Voxels, *parent.voxels, cellCount());
  }
  for (std::size_t i = 0; i < lists.size(); ++i)
  {
    const VoxelList& l = lists[i];
    VoxelRegion v;
    v.parent = r;
    v.origin = op.kind;
    v.asked = op.count;
    v.rank = static_cast<std::int32_t>(i);
    v.voxels = l;
    v.cellVoxels = cellsOfVoxels(*Voxels, *l, cellCount());
    s.VoxelRegions.push_back(std::move(v));
    // A new piece is shown (as a split child), with its parent's opacity,
    // in a colour of its own.
    s.Deleted.push_back(0);
    s.Opacity.push_back(s.Opacity[static_cast<std::size_t>(r)]);
    s.Colors.push_back(Color{ { 0.5, 0.5, 0.5 } });
    s.HasColor.push_back(0);
    giveColor(s, static_cast<std::int32_t>(s.Colors.size() - 1));
  }
}

void Exploration::forgetVoxelResults(const VoxelPieces* pieces)
{
  // A rank may have stored the operation's result before another rank ran
  // out: a result one rank finds in its cache and another computes again
  // would put them in different collectives.
  if (pieces && Voxels && Voxels->cache)
  {
    Voxels->cache->clear();
  }
}

std::optional<std::string> Exploration::apply(const Operation& op)
{
  // Out of memory (components and refine hold lists of voxels) is an
  // operation refused, not an exception through ParaView that ends the
  // session; the exploration stays as it was. With the volume in pieces,
  // every rank leaves the operation's collectives together when one runs
  // out (collectively(), VoxelPieces.h).
  const VoxelPieces* pieces = Voxels && Voxels->pieces ? &*Voxels->pieces : nullptr;
  try
  {
    std::optional<State> next;
    auto error = collectively(pieces,
      [&]() -> std::optional<std::string>
      {
        State candidate = Current;
        if (auto refused = applyTo(candidate, op))
        {
          return refused;
        }
        next = std::move(candidate);
        return std::nullopt;
      });
    // Committed once every rank got through (the section's last agreement).
    return error ? error : commit(op, std::move(*next));
  }
  catch (const std::bad_alloc&)
  {
    forgetVoxelResults(pieces);
    return "not enough memory for '" + op.toString() + "'";
  }
  catch (const CollectiveAbandoned& abandoned)
  {
    forgetVoxelResults(pieces);
    return "not enough memory for '" + op.toString() + "'" +
           (abandoned.here ? "" : " on another MPI rank");
  }
}

std::optional<std::string> Exploration::commit(const Operation& op, State&& next)
{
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
  // Regions of voxels are numbered in the order they are made. Once a line
  // that would make some did not apply (k changed, another volume, other
  // bins), the ids from there on are not the ones later lines were written
  // for: those lines are refused, naming the line, rather than acting on
  // another region ("delete 1920" deleted another piece).
  std::int32_t unmadeFrom = -1;
  std::size_t unmadeLine = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    std::string reason;
    const auto op = parseOperation(lines[i], reason);
    const std::int32_t next = cellCount() + static_cast<std::int32_t>(Current.VoxelRegions.size());
    if (op && unmadeFrom >= 0 && op->kind != Operation::Kind::None && op->region >= unmadeFrom)
    {
      reason = "region " + std::to_string(op->region) + " is numbered after the regions line " +
               std::to_string(unmadeLine) + " was to make, and that line did not apply";
    }
    else if (op)
    {
      if (auto error = apply(*op))
      {
        reason = *error;
      }
    }
    const bool makesRegions = op ? op->readsVoxels()
                                 : (lines[i].find("components") != std::string::npos ||
                                     lines[i].find("refine") != std::string::npos);
    if (!reason.empty() && makesRegions && unmadeFrom < 0)
    {
      unmadeFrom = next;
      unmadeLine = i + 1;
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
  std::vector<std::uint64_t> voxels(cells.size() + e.voxelRegions().size(), 0);
  const auto taken = e.takenFromCells();
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    voxels[e.regionOfCell()[c]] += cells[c].voxelCount - std::min(cells[c].voxelCount, taken[c]);
  }
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    voxels[cells.size() + i] = e.voxelRegions()[i].totalVoxelCount();
  }
  return voxels;
}

std::vector<std::vector<std::int32_t>> regionsOfCells(
  const std::vector<Cell>& cells, const Exploration& e)
{
  std::vector<std::vector<std::int32_t>> out(cells.size());
  const auto taken = e.takenFromCells();
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    // A cell with no voxels at all (another rank's) still draws its region.
    if (taken[c] == 0 || taken[c] < cells[c].voxelCount)
    {
      out[c].push_back(e.regionOfCell()[c]);
    }
  }
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    for (const auto& [cell, count] : e.voxelRegions()[i].cellVoxels)
    {
      if (cell >= 0 && static_cast<std::size_t>(cell) < out.size() && count > 0)
      {
        out[static_cast<std::size_t>(cell)].push_back(e.cellCount() + static_cast<std::int32_t>(i));
      }
    }
  }
  return out;
}

std::vector<std::int32_t> regionsOfVoxels(const Exploration& e, const VoxelAccess& access)
{
  const std::size_t n = access.voxelCount();
  std::vector<std::int32_t> out(n, -1);
  if (!access.cells16 && !access.cells32)
  {
    return out;
  }
  const auto& table = e.regionOfCell();
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::int32_t c = access.cellOf(static_cast<std::uint32_t>(v));
    out[v] = c >= 0 && static_cast<std::size_t>(c) < table.size()
               ? table[static_cast<std::size_t>(c)]
               : -1;
  }
  for (std::size_t i = 0; i < e.voxelRegions().size(); ++i)
  {
    for (const std::uint32_t v : *e.voxelRegions()[i].voxels)
    {
      out[v] = e.cellCount() + static_cast<std::int32_t>(i);
    }
  }
  return out;
}

} // namespace gve
