// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "Histogram.h"
#include "Volume.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gve
{

/// Sums over the voxels of one histogram cell: regions are unions of
/// cells, so a region's statistics merge its cells' without another pass
/// over the voxels, and MPI ranks merge theirs the same way (sums add,
/// minima and maxima reduce).
struct CellMoments
{
  double count = 0.0;
  double sum = 0.0;        ///< of (value - shift)
  double sumSquares = 0.0; ///< of (value - shift)^2
  double min = INFINITY;
  double max = -INFINITY;
  std::array<double, 3> indexLow{ { INFINITY, INFINITY, INFINITY } };
  std::array<double, 3> indexHigh{ { -INFINITY, -INFINITY, -INFINITY } };
  std::array<double, 3> indexSum{ { 0.0, 0.0, 0.0 } };

  void merge(const CellMoments& o);
};

/// The moments of every cell (labels[v] < 0: no cell) over the counted
/// voxels (ghost copies another piece owns are left out). indexOrigin is
/// the piece's first voxel in the whole image; shift (any value near the
/// data, e.g. the middle of the range) keeps the sums of squares precise.
/// box, when given, limits them to the voxels [lo, hi) along x, y and z of
/// the grid (an MPI piece's counted voxels, with no per-voxel mask).
/// wanted, when given (one flag per label), limits them to the labels
/// flagged: the others' moments stay empty and their voxels are only
/// skipped.
template<typename T, typename Label>
std::vector<CellMoments> cellMoments(const Grid& g, const T* values, const Label* labels,
  std::size_t cellCount, const std::array<int, 3>& indexOrigin, double shift,
  const std::array<int, 6>* box = nullptr, const std::vector<std::uint8_t>* wanted = nullptr);

/// What a user reads about one region, 3D Slicer's Segment Statistics and
/// more: voxel count, value min / max / mean / standard deviation
/// (population, as numpy's std) / median, and index bounds and centroid.
struct RegionStatistics
{
  std::uint64_t voxels = 0;
  double min = 0.0, max = 0.0, mean = 0.0, standardDeviation = 0.0, median = 0.0;
  std::array<int, 6> indexBounds{ { 0, -1, 0, -1, 0, -1 } };
  std::array<double, 3> centroidIndex{ { 0.0, 0.0, 0.0 } };
};

/// The statistics of the region made of the cells with inRegion[c] set.
/// The median comes from the histogram's value axis (the region's bins'
/// counts summed over gradient): the value where half the voxels lie below,
/// interpolated within its value bin, exact when a bin holds one integer
/// value (e.g. uint8 data at 256 bins).
RegionStatistics regionStatistics(const std::vector<CellMoments>& moments,
  const std::vector<std::uint8_t>& inRegion, double shift, const Histogram2D& h,
  const std::vector<std::int32_t>& cellOfBin);

/// The voxels of the cells flagged in inRegion per value (x) bin: the
/// histogram summed over the second axis.
std::vector<double> valueBinsOfCells(const Histogram2D& h,
  const std::vector<std::int32_t>& cellOfBin, const std::vector<std::uint8_t>& inRegion);

/// The statistics of one set of voxels from its merged moments and its
/// voxels per value bin (for the median): what regionStatistics computes
/// for a union of cells, and the filter for a region made of voxels.
RegionStatistics statisticsOf(
  const CellMoments& m, double shift, const std::vector<double>& perValueBin, const AxisBinning& x);

} // namespace gve
