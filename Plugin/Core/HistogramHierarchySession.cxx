// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchySession.h"

#include "GradientBands.h"

#include "Binning.h"
#include "MaterialStart.h"
#include "Suggestion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gve
{

namespace
{

std::string number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

/// The join rules, each checked against its domain.
WeightOptions checkedWeights(const AnalysisSettings& in, std::vector<std::string>& warnings)
{
  WeightOptions w;
  if (in.paperRules)
  {
    return w; // the core's defaults are the paper's
  }
  w.useHeight = in.useHeight;
  w.useArea = in.useArea;
  w.useDistance = in.useDistance;
  w.saddle = in.representativeSaddle == AnalysisSettings::LowestSaddle ? SaddleRule::Lowest
                                                                       : SaddleRule::Highest;
  if (in.representativeSaddle != AnalysisSettings::LowestSaddle &&
      in.representativeSaddle != AnalysisSettings::HighestSaddle)
  {
    warnings.push_back("Representative Saddle " + std::to_string(in.representativeSaddle) +
                       " is neither 0 (Lowest) nor 1 (Highest); using Highest.");
  }
  w.noiseFraction = in.noiseFraction;
  if (!(w.noiseFraction >= 0.0 && w.noiseFraction <= 0.5))
  {
    w.noiseFraction = w.noiseFraction > 0.5 ? 0.5 : 0.0;
    warnings.push_back("Noise Fraction " + number(in.noiseFraction) +
                       " is outside [0, 0.5]; using " + number(w.noiseFraction) + ".");
  }
  w.noisePeakCount = std::max(0, in.noisePeakCount);
  if (in.noisePeakCount < 0)
  {
    warnings.push_back(
      "Noise Peak Count " + std::to_string(in.noisePeakCount) + " is negative; using 0 (off).");
  }
  return w;
}

double checkedSigma(double sigma, std::vector<std::string>& warnings)
{
  constexpr double top = AnalysisSettings::MaximumSmoothingSigma;
  constexpr double bottom = AnalysisSettings::MinimumSmoothingSigma;
  if (!(sigma >= 0.0 && sigma <= top))
  {
    const double clamped = sigma > top ? top : 0.0;
    warnings.push_back("Smoothing Sigma " + number(sigma) + " is outside [0, " + number(top) +
                       "]; using " + number(clamped) + ".");
    return clamped;
  }
  if (sigma > 0.0 && sigma < bottom)
  {
    // A kernel this narrow is the identity (1e-170 gave the unsmoothed
    // cells); say so rather than pretend to smooth.
    warnings.push_back("Smoothing Sigma " + number(sigma) + " is below " + number(bottom) +
                       " bins and has no effect; using 0 (no smoothing).");
    return 0.0;
  }
  return sigma;
}

std::array<double, 2> emptyRange()
{
  return { { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() } };
}

void widen(std::array<double, 2>& r, double v)
{
  r[0] = std::min(r[0], v);
  r[1] = std::max(r[1], v);
}

} // namespace

CheckedAnalysisSettings checkAnalysisSettings(const AnalysisSettings& settings)
{
  CheckedAnalysisSettings c;
  c.binsX = clampBins(settings.binsX);
  c.binsY = clampBins(settings.binsY);
  if (c.binsX != settings.binsX || c.binsY != settings.binsY)
  {
    c.warnings.push_back("Number Of Bins " + std::to_string(settings.binsX) + " x " +
                         std::to_string(settings.binsY) + " clamped to " + std::to_string(c.binsX) +
                         " x " + std::to_string(c.binsY) + " (1 to " +
                         std::to_string(MaximumBinsPerAxis) + " per axis).");
  }
  c.heights.scale = settings.logHeights ? HeightScale::Log : HeightScale::Linear;
  c.heights.smoothingSigma = checkedSigma(settings.smoothingSigma, c.warnings);
  c.weights = checkedWeights(settings, c.warnings);
  return c;
}

//------------------------------------------------------------------------------
void HistogramHierarchySession::analyse(const CheckedAnalysisSettings& settings)
{
  Heights = settings.heights;
  Weights = settings.weights;
  Explored.reset();
  ShellGradients.clear(); // (of the old regions)
  ShellGradientsKey.clear();
  Result = analyzeHistogram(histogram, Heights, Weights);
  NearestCell = nearestCellOfBins(Result.segmentation.cellOfBin, histogram.nx(), histogram.ny());
  HasAnalysis = true;
  ++AnalysisCount;
  ReportedOperations.reset();
}

std::string ExploreOutcome::errorMessage() const
{
  std::string all = errors.size() > 1 ? "Operations not applied:" : "Operation not applied:";
  for (const auto& e : errors)
  {
    all += "\n  " + e.describe();
  }
  return all;
}

std::string ExploreOutcome::carryOverMessage() const
{
  std::string all = "Carried regions not found in this volume:";
  for (const auto& line : carryOverReport)
  {
    all += "\n  " + line;
  }
  return all;
}

ExploreOutcome HistogramHierarchySession::explore(int k, StartChoice choice,
  const RunStartCounter& countRuns, const std::array<double, 3>& spacing, const VoxelAccess* access,
  std::optional<double> time)
{
  const auto& seg = Result.segmentation;
  const int nx = histogram.nx();
  const std::array<int, 3> key{ { AnalysisCount, k, static_cast<int>(choice) } };
  if (StartKey != key)
  {
    if (choice != StartChoice::Materials)
    {
      Start = suggestStart(Result.hierarchy, seg.cells, nx, k,
        choice == StartChoice::Suggested ? StartMode::Suggested : StartMode::Opaque);
    }
    else
    {
      const auto plan =
        planMaterialStart(Result.hierarchy, seg.cells, histogram.counts, seg.cellOfBin, nx, k);
      // Chords in opacity unit distances: the smallest spacing.
      double smallest = 0.0;
      for (const double s : spacing)
      {
        smallest = (std::abs(s) > 0.0 && (smallest == 0.0 || std::abs(s) < smallest)) ? std::abs(s)
                                                                                      : smallest;
      }
      std::array<double, 3> ratio{ { 1.0, 1.0, 1.0 } };
      for (int a = 0; a < 3 && smallest > 0.0; ++a)
      {
        ratio[a] = std::abs(spacing[a]) > 0.0 ? std::abs(spacing[a]) / smallest : 1.0;
      }
      Start = materialStart(plan, seg.cells, nx, countRuns(plan.regionOfCell), ratio);
    }
    StartKey = key;
  }
  Explored = std::make_unique<Exploration>(Result.hierarchy, k, Start);
  Explored->setVoxelAccess(access);
  FollowResult followed =
    Follower.explore(*Explored, histogram, seg, carriedRegions, operations, time, AnalysisCount);
  ExploreOutcome out;
  out.errors = std::move(followed.errors);
  for (std::size_t b = 0, e = 0; b < followed.map.size(); b = e + 1)
  {
    e = followed.map.find('\n', b);
    e = e == std::string::npos ? followed.map.size() : e;
    out.regionMap.push_back(followed.map.substr(b, e - b));
  }
  out.carryOverReport = std::move(followed.report);
  out.reportCarryOver = !out.carryOverReport.empty() && ReportedCarryOver != out.carryOverReport;
  ReportedCarryOver = out.carryOverReport;
  out.reportErrors =
    !out.errors.empty() && (!ReportedOperations || *ReportedOperations != operations);
  ReportedOperations = operations;
  return out;
}

//------------------------------------------------------------------------------
double HistogramHierarchySession::shownOpacity(int region) const
{
  double alpha = Explored->isVisible(region) ? Explored->opacity(region) : 0.0;
  if (!highlight.empty() && alpha > 0.0)
  {
    const bool lit = std::find(highlight.begin(), highlight.end(), region) != highlight.end();
    alpha = lit ? 1.0 : 0.12 * alpha;
  }
  return alpha;
}

std::array<unsigned char, 4> HistogramHierarchySession::regionRgba(int region) const
{
  const auto& color = Explored->color(region);
  std::array<unsigned char, 4> rgba;
  for (int i = 0; i < 3; ++i)
  {
    rgba[i] = static_cast<unsigned char>(std::lround(255.0 * color[i]));
  }
  rgba[3] = static_cast<unsigned char>(std::lround(255.0 * this->shownOpacity(region)));
  return rgba;
}

std::vector<std::array<unsigned char, 4>> HistogramHierarchySession::cellColors() const
{
  const std::size_t cellCount = static_cast<std::size_t>(Result.hierarchy.cellCount);
  std::vector<std::array<unsigned char, 4>> rgbaOfCell(cellCount + 1, { { 0, 0, 0, 0 } });
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    rgbaOfCell[c] = this->regionRgba(Explored->regionOfCell()[c]);
  }
  return rgbaOfCell;
}

void HistogramHierarchySession::setShellGradients(std::vector<double> gradients, std::string key)
{
  ShellGradients = std::move(gradients);
  ShellGradientsKey = std::move(key);
}

TransferSource HistogramHierarchySession::transferSource(bool reservesBands) const
{
  TransferSource s;
  s.x = histogram.x;
  s.y = histogram.y;
  s.xData = { { scalarRange.min, scalarRange.max } };
  s.yData = { { secondRange.min, secondRange.max } };
  s.reservesBands = reservesBands;
  const Exploration& e = *Explored;
  if (reservesBands)
  {
    // The gradient's 16 bits span the reversed, stretched range (real
    // gradients below RealGradientTop, bands above).
    const auto span = quantizedGradientSpan(secondRange.min, secondRange.max);
    s.yData = { { span[0], span[1] } };
    for (const int r : e.regions())
    {
      if (!e.isVoxelRegion(r))
      {
        continue;
      }
      TransferBand band;
      band.slot = r - e.cellCount();
      const auto& color = e.color(r);
      band.rgba = { { static_cast<float>(color[0]), static_cast<float>(color[1]),
        static_cast<float>(color[2]), static_cast<float>(this->shownOpacity(r)) } };
      const std::size_t slot = static_cast<std::size_t>(band.slot);
      if (ShellGradientsKey == bandKey(e) && slot < ShellGradients.size())
      {
        band.shellGradient = ShellGradients[slot];
      }
      s.bands.push_back(band);
    }
  }
  if (tally.binned == 0)
  {
    return s;
  }
  const std::size_t bins = NearestCell.size();
  s.binRgba.assign(4 * bins, 0.0f);
  for (std::size_t b = 0; b < bins; ++b)
  {
    const std::int32_t c = NearestCell[b];
    if (c < 0)
    {
      continue;
    }
    const std::int32_t r = e.regionOfCell()[c];
    const auto& color = e.color(r);
    for (int k = 0; k < 3; ++k)
    {
      s.binRgba[4 * b + k] = static_cast<float>(color[k]);
    }
    s.binRgba[4 * b + 3] = static_cast<float>(this->shownOpacity(r));
  }
  return s;
}

std::vector<RegionStatistics> HistogramHierarchySession::cellRegionStatistics() const
{
  std::vector<RegionStatistics> out;
  const std::size_t cells = Result.segmentation.cells.size();
  std::vector<std::uint8_t> inRegion(cells, 0);
  for (const std::int32_t r : Explored->regions())
  {
    for (std::size_t c = 0; c < cells; ++c)
    {
      inRegion[c] = Explored->regionOfCell()[c] == r;
    }
    out.push_back(regionStatistics(
      statistics.moments, inRegion, statistics.shift, histogram, Result.segmentation.cellOfBin));
  }
  return out;
}

std::vector<RegionSummaryRow> HistogramHierarchySession::summaryRows(
  const std::vector<RegionStatistics>& stats) const
{
  const Exploration& e = *Explored;
  const auto voxels = regionVoxelCounts(Result.segmentation.cells, e);
  const auto regions = e.regions();
  const ImageGeometry& g = statistics.geometry;
  std::vector<RegionSummaryRow> rows;
  for (std::size_t i = 0; i < regions.size() && i < stats.size(); ++i)
  {
    const std::int32_t r = regions[i];
    const RegionStatistics& st = stats[i];
    RegionSummaryRow row;
    row.id = r;
    row.visible = e.isVisible(r);
    const auto& col = e.color(r);
    row.color = { { col[0], col[1], col[2] } };
    row.opacity = e.opacity(r);
    row.voxelCount = static_cast<double>(voxels[r]);
    row.canSplit = e.canSplit(r);
    row.canJoin = e.canJoin(r);
    row.volume = static_cast<double>(st.voxels) * g.voxelVolume();
    row.minimum = st.min;
    row.maximum = st.max;
    row.mean = st.mean;
    row.standardDeviation = st.standardDeviation;
    row.median = st.median;
    std::copy(st.indexBounds.begin(), st.indexBounds.end(), row.indexBox.begin());
    row.bounds = g.worldBounds(st.indexBounds);
    row.centroid = g.point(st.centroidIndex);
    if (e.isVoxelRegion(r))
    {
      row.parent = e.voxelRegion(r).parent;
      row.origin = e.voxelRegion(r).origin == Operation::Kind::Refine
                     ? RegionSummaryRow::Refine
                     : RegionSummaryRow::Components;
    }
    rows.push_back(row);
  }
  return rows;
}

HistogramAxesSummary HistogramHierarchySession::axesSummary() const
{
  HistogramAxesSummary a;
  a.nx = histogram.nx();
  a.ny = histogram.ny();
  a.xOrigin = histogram.x.origin;
  a.xWidth = histogram.x.width;
  a.yOrigin = histogram.y.origin;
  a.yWidth = histogram.y.width;
  a.countedVoxels = static_cast<double>(tally.binned);
  return a;
}

HistogramHierarchySession::LabelRanges HistogramHierarchySession::labelRanges(
  bool withoutCell, const std::vector<std::array<unsigned char, 4>>& rgbaOfCell) const
{
  const Exploration& e = *Explored;
  const std::size_t cellCount = static_cast<std::size_t>(Result.hierarchy.cellCount);
  LabelRanges out;
  out.cellIds = out.regionIds = out.rgbaNorm = emptyRange();
  out.rgba.fill(emptyRange());
  auto addRgba = [&out](const std::array<unsigned char, 4>& rgba)
  {
    double n2 = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      widen(out.rgba[k], rgba[k]);
      n2 += static_cast<double>(rgba[k]) * rgba[k];
    }
    widen(out.rgbaNorm, std::sqrt(n2));
  };
  for (std::size_t c = 0; c <= cellCount; ++c)
  {
    const bool present = c < cellCount ? Result.segmentation.cells[c].voxelCount > 0 : withoutCell;
    if (!present)
    {
      continue;
    }
    widen(out.cellIds, c < cellCount ? static_cast<double>(c) : -1.0);
    widen(out.regionIds, c < cellCount ? e.regionOfCell()[c] : -1.0);
    addRgba(rgbaOfCell[c]);
  }
  const std::size_t voxelRegions = e.voxelRegions().size();
  if (voxelRegions > 0)
  {
    out.regionIds[1] = static_cast<double>(cellCount + voxelRegions - 1);
  }
  for (std::size_t i = 0; i < voxelRegions; ++i)
  {
    addRgba(this->regionRgba(static_cast<int>(cellCount + i)));
  }
  return out;
}

} // namespace gve
