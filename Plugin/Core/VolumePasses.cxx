// SPDX-License-Identifier: BSD-3-Clause
#include "VolumePasses.h"

namespace gve
{

ValueRange fieldRange(const Grid& g, const ScalarView& values)
{
  return visitScalars(values, [&](const auto* v) { return fieldRange(g, v); });
}

GradientRanges measureGradient(const Grid& g, const ScalarView& values, std::int32_t* bins)
{
  return visitScalars(values, [&](const auto* v) { return measureGradient(g, v, bins); });
}

VoxelTally binWithGradient(const Grid& g, const ScalarView& values, const AxisBinning& xBinning,
  const AxisBinning& yBinning, std::int32_t* bins, std::vector<std::uint64_t>& counts,
  QuantizedGradient quantized)
{
  return visitScalars(values, [&](const auto* v)
    { return binWithGradient(g, v, xBinning, yBinning, bins, counts, quantized); });
}

VoxelTally binWithAttribute(const Grid& g, const ScalarView& values, const ScalarView& second,
  const AxisBinning& xBinning, const AxisBinning& yBinning, std::int32_t* bins,
  std::vector<std::uint64_t>& counts)
{
  VoxelTally tally =
    visitScalars(values, [&](const auto* v) { return assignScalarBins(g, v, xBinning, bins); });
  tally += visitScalars(second,
    [&](const auto* v) { return addAttributeAxis(g, v, yBinning, xBinning.bins, bins, counts); });
  return tally;
}

std::vector<CellMoments> cellMoments(const Grid& g, const ScalarView& values,
  const LabelView& cells, std::size_t cellCount, const std::array<int, 3>& indexOrigin,
  double shift)
{
  return visitScalars(values,
    [&](const auto* v)
    {
      return cells.visit([&](const auto* labels)
        { return cellMoments(g, v, labels, cellCount, indexOrigin, shift); });
    });
}

} // namespace gve
