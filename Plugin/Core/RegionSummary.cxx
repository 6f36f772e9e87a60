// SPDX-License-Identifier: BSD-3-Clause
#include "RegionSummary.h"

#include <algorithm>

namespace gve
{

std::vector<double> encodeRegionSummary(const std::vector<RegionSummaryRow>& rows)
{
  std::vector<double> out;
  out.reserve(rows.size() * RegionSummaryRow::Width);
  for (const RegionSummaryRow& r : rows)
  {
    const std::size_t begin = out.size();
    out.insert(out.end(),
      { static_cast<double>(r.id), r.visible ? 1.0 : 0.0, r.color[0], r.color[1], r.color[2],
        r.opacity, r.voxelCount, r.canSplit ? 1.0 : 0.0, r.canJoin ? 1.0 : 0.0, r.volume, r.minimum,
        r.maximum, r.mean, r.standardDeviation, r.median });
    out.insert(out.end(), r.indexBox.begin(), r.indexBox.end());
    out.insert(out.end(), r.bounds.begin(), r.bounds.end());
    out.insert(out.end(), r.centroid.begin(), r.centroid.end());
    out.push_back(static_cast<double>(r.parent));
    out.push_back(static_cast<double>(r.origin));
    // (A change of the fields above must change Width: checked here and by
    // core.RegionSummary.)
    out.resize(begin + RegionSummaryRow::Width);
  }
  return out;
}

std::vector<RegionSummaryRow> decodeRegionSummary(const double* values, std::size_t count)
{
  std::vector<RegionSummaryRow> rows;
  constexpr std::size_t width = RegionSummaryRow::Width;
  for (std::size_t i = 0; values && i + width <= count; i += width)
  {
    const double* v = values + i;
    RegionSummaryRow r;
    r.id = static_cast<int>(v[0]);
    r.visible = v[1] != 0.0;
    r.color = { { v[2], v[3], v[4] } };
    r.opacity = v[5];
    r.voxelCount = v[6];
    r.canSplit = v[7] != 0.0;
    r.canJoin = v[8] != 0.0;
    r.volume = v[9];
    r.minimum = v[10];
    r.maximum = v[11];
    r.mean = v[12];
    r.standardDeviation = v[13];
    r.median = v[14];
    std::copy(v + 15, v + 21, r.indexBox.begin());
    std::copy(v + 21, v + 27, r.bounds.begin());
    std::copy(v + 27, v + 30, r.centroid.begin());
    r.parent = static_cast<int>(v[30]);
    r.origin = static_cast<int>(v[31]);
    rows.push_back(r);
  }
  return rows;
}

std::array<double, HistogramAxesSummary::Width> HistogramAxesSummary::encode() const
{
  return { { static_cast<double>(nx), static_cast<double>(ny), xOrigin, xWidth, yOrigin, yWidth,
    countedVoxels } };
}

HistogramAxesSummary HistogramAxesSummary::decode(const double* values, std::size_t count)
{
  HistogramAxesSummary a;
  if (!values || count < Width)
  {
    return a;
  }
  a.nx = static_cast<int>(values[0]);
  a.ny = static_cast<int>(values[1]);
  a.xOrigin = values[2];
  a.xWidth = values[3];
  a.yOrigin = values[4];
  a.yWidth = values[5];
  a.countedVoxels = values[6];
  return a;
}

} // namespace gve
