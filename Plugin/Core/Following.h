// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "CarryOver.h"
#include "Exploration.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gve
{

/// What one update applied.
struct FollowResult
{
  std::vector<OperationError> errors; ///< of the operation lines, by their number in the list
  std::vector<std::string> report;    ///< the carry-over's: saved regions not found, a bad map
  std::string map;                    ///< formatRegionMap of the regions it made
  bool carried = false;               ///< regions carried from a map (given or followed)
};

/// The exploration at every time step of a series (FollowRegions): the
/// operations apply as written at the step they were made on; at any other
/// step the regions they made are carried over (carryOver) from that step's
/// region map, so the same structures keep their looks while time changes.
/// Operations added at another step apply after the carried regions (their
/// ids are those the user saw there), and that step becomes the one the
/// others follow. Taking operations back (undo) returns to the step where
/// the remaining ones were made.
class RegionFollower
{
public:
  /// Builds the exploration for one update on e (fresh, voxel access set):
  /// the carried map (a saved exploration's region map, formatRegionMap
  /// lines; none: empty), then the operations, at `time` (nullopt: not
  /// following, or a volume without time steps). analysis identifies the
  /// histogram (the filter's analysis count): lines recorded on the same
  /// analysis replay exactly.
  FollowResult explore(Exploration& e, const Histogram2D& h, const Segmentation& s,
    const std::vector<std::string>& carriedMap, const std::vector<std::string>& operations,
    std::optional<double> time, std::int64_t analysis);

  /// Steps recorded (for tests).
  std::size_t depth() const { return Steps.size(); }

private:
  struct Step
  {
    std::vector<std::string> operations; ///< the list when it was taken
    std::vector<std::string> carriedMap;
    std::int32_t k = 0;
    double time = 0.0;
    std::int64_t analysis = -1;
    std::vector<std::string> applied; ///< the lines that made its regions there
    RegionMap map;
  };
  std::vector<Step> Steps;
  /// Where the voxel regions lie, for the analysis and membership in
  /// CentresKey: reading their voxels on every update cost as much as the
  /// update itself (18 ms on a 256^3 cube's piece of 3.3 M voxels).
  std::string CentresKey;
  std::optional<std::vector<PieceCentre>> Centres;
  /// Where the cells' voxels lie (for the histogram regions' places), read
  /// once per analysis: it changes only with the cells.
  std::int64_t PlacesAnalysis = -1;
  std::optional<CellPlaces> Places;
};

} // namespace gve
