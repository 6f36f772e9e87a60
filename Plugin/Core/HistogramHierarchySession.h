// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Analysis.h"
#include "Exploration.h"
#include "Following.h"
#include "Histogram.h"
#include "ImageGeometry.h"
#include "RegionStatistics.h"
#include "RegionSummary.h"
#include "TransferImage.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gve
{

/// The analysis properties as a user set them, unchecked (state files and
/// scripts bypass the GUI's ranges).
struct AnalysisSettings
{
  /// The documented domain of smoothingSigma (bins).
  static constexpr double MaximumSmoothingSigma = 10.0;
  static constexpr double MinimumSmoothingSigma = 0.05;
  enum Saddle
  {
    LowestSaddle = 0, ///< the paper
    HighestSaddle = 1 ///< topological persistence
  };

  int binsX = 256;
  int binsY = 256;
  bool logHeights = true;
  double smoothingSigma = 1.0;
  bool paperRules = false; ///< exactly the paper's join rules; the fields below are ignored
  int representativeSaddle = HighestSaddle;
  double noiseFraction = 0.0005;
  int noisePeakCount = 0;
  bool useHeight = false;
  bool useArea = false;
  bool useDistance = true;
};

/// The settings an analysis runs with: each value inside its domain, and a
/// warning naming every value that was not (and what was used instead).
struct CheckedAnalysisSettings
{
  int binsX = 256;
  int binsY = 256;
  HeightOptions heights;
  WeightOptions weights;
  std::vector<std::string> warnings;
};
CheckedAnalysisSettings checkAnalysisSettings(const AnalysisSettings& settings);

/// How the regions look before any operation (the filter's InitialOpacities).
enum class StartChoice
{
  Opaque = 0,    ///< the paper: every region visible at opacity 1
  Suggested = 1, ///< background hidden, depth cbrt(voxels) (suggestStart)
  Materials = 2  ///< materials kept from the background, chords, equal shares (materialStart)
};

/// What the cells' statistics are merged from: the cells' moments (reduced
/// over ranks) and the image's geometry.
struct StatisticsSource
{
  std::vector<CellMoments> moments;
  double shift = 0.0;
  ImageGeometry geometry;
};

/// What one explore() applied, and whether its messages are new (they are
/// reported once per change of the lists, not at every update: a highlight
/// or a render would repeat them).
struct ExploreOutcome
{
  std::vector<OperationError> errors;
  std::vector<std::string> regionMap;       ///< formatRegionMap, one line each
  std::vector<std::string> carryOverReport; ///< saved regions not found
  bool reportErrors = false;
  bool reportCarryOver = false;

  /// The messages a user reads when reportErrors / reportCarryOver: the
  /// operations not applied, and the carried regions not found, one per line.
  std::string errorMessage() const;
  std::string carryOverMessage() const;
};

/// Per region of the start plan, run starts along the axes (countRunStarts),
/// summed over the ranks: the Materials start's only pass over the voxels,
/// supplied by the caller, which knows where they are.
using RunStartCounter =
  std::function<std::vector<std::uint64_t>(const std::vector<std::int32_t>& regionOfCell)>;

/// What vtkHistogramHierarchy keeps from update to update, VTK-free: the
/// analysis of one histogram, the exploration on it, and every rule that
/// turns them into what the outputs show (colours, shown opacities, the
/// transfer function's data, summaries, label ranges). The filter bins the
/// voxels (it knows the arrays and the ranks), then calls analyse(), then
/// explore() at every update, and converts the results to VTK.
class HistogramHierarchySession
{
public:
  // --- The analysis: filled by the filter's binning, then analyse().
  Histogram2D histogram;
  VoxelTally tally;
  ValueRange scalarRange; ///< global, of the x axis
  ValueRange secondRange; ///< global, of the y axis
  StatisticsSource statistics;

  /// Cells, graph and hierarchy of histogram; forgets the exploration.
  void analyse(const CheckedAnalysisSettings& settings);
  /// Until the next analyse(): no analysis (an aborted or failed one).
  void forget() { HasAnalysis = false; }
  bool hasAnalysis() const { return HasAnalysis; }
  /// How many analyses ran (exploration changes must leave it alone).
  int analysisCount() const { return AnalysisCount; }
  const Analysis& analysis() const { return Result; }
  const HeightOptions& heights() const { return Heights; }
  const WeightOptions& weights() const { return Weights; }

  // --- The exploration: its inputs, then explore() at every update.
  std::vector<std::string> operations;
  std::vector<std::string> carriedRegions; ///< a saved region map (CarriedRegions)
  std::vector<int> highlight;              ///< regions shown opaque, the others faint

  /// The k-cut (k >= 1), the start, the carried regions and the operations
  /// (followed over time when `time` is set). The Materials start is
  /// computed once per analysis, k and choice (countRuns is called then
  /// only); spacing: the voxel spacing, for its chords.
  ExploreOutcome explore(int k, StartChoice choice, const RunStartCounter& countRuns,
    const std::array<double, 3>& spacing, const VoxelAccess* access, std::optional<double> time);
  /// The latest explore()'s; requires one.
  const Exploration& exploration() const { return *Explored; }
  bool hasExploration() const { return Explored != nullptr; }
  /// The voxels the exploration read are going: it must not read them again.
  void releaseVoxelAccess()
  {
    if (Explored)
    {
      Explored->setVoxelAccess(nullptr);
    }
  }

  // --- The rules the outputs share.
  /// The opacity a region is drawn with: 0 deleted; with a highlight, the
  /// highlighted regions opaque and the other visible ones at 0.12 of theirs.
  double shownOpacity(int region) const;
  /// Colour and shown opacity as bytes.
  std::array<unsigned char, 4> regionRgba(int region) const;
  /// regionRgba of every cell's region (last entry: excluded voxels, clear).
  std::vector<std::array<unsigned char, 4>> cellColors() const;
  /// Each bin's colour for the region transfer function (an empty bin takes
  /// its nearest cell's region) and, with reservesBands, the bands of the
  /// regions made of voxels.
  TransferSource transferSource(bool reservesBands) const;
  /// Each voxel region's shell's mean true gradient (16-bit axis; < 0:
  /// unknown), over every rank (GradientBands::shellGradientSums), for the
  /// bands of this key (bandKey: the membership and which regions are
  /// banded).
  void setShellGradients(std::vector<double> gradients, std::string key);
  bool holdsShellGradients(const std::string& key) const { return ShellGradientsKey == key; }
  /// The statistics of every current region (e.regions() order) merged from
  /// the cells' moments: valid while every region is a union of cells.
  std::vector<RegionStatistics> cellRegionStatistics() const;
  /// The RegionSummary rows, statistics in e.regions() order.
  std::vector<RegionSummaryRow> summaryRows(const std::vector<RegionStatistics>& statistics) const;
  HistogramAxesSummary axesSummary() const;

  /// The ranges the label arrays are seeded with, over the cells that hold
  /// voxels anywhere (so every rank seeds the same, with no pass over the
  /// voxels); withoutCell: some voxel has no cell (-1).
  struct LabelRanges
  {
    std::array<double, 2> cellIds{ { 0, 0 } };
    std::array<double, 2> regionIds{ { 0, 0 } };
    std::array<std::array<double, 2>, 4>
      rgba{}; ///< per channel, of cellColors and the voxel regions
    std::array<double, 2> rgbaNorm{ { 0, 0 } };
  };
  /// rgbaOfCell: cellColors() (the caller has it for the RGBA array).
  LabelRanges labelRanges(
    bool withoutCell, const std::vector<std::array<unsigned char, 4>>& rgbaOfCell) const;

private:
  bool HasAnalysis = false;
  int AnalysisCount = 0;
  Analysis Result;
  std::vector<std::int32_t> NearestCell; ///< per bin (nearestCellOfBins)
  std::vector<double> ShellGradients;    ///< per voxel region
  std::string ShellGradientsKey;         ///< the bandKey they are of
  HeightOptions Heights;
  WeightOptions Weights;
  std::unique_ptr<Exploration> Explored;
  RegionFollower Follower;
  StartAppearance Start;
  std::array<int, 3> StartKey{ { -1, -1, -1 } };
  std::optional<std::vector<std::string>> ReportedOperations;
  std::optional<std::vector<std::string>> ReportedCarryOver;
};

} // namespace gve
