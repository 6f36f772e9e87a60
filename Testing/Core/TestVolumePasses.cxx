// SPDX-License-Identifier: BSD-3-Clause
// The passes over a ScalarView give what the typed passes give, for every
// numeric type a volume comes in (the VTK layer hands views, not types).
#include "VolumePasses.h"
#include "VoxelRegions.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

using namespace gve;

namespace
{

Grid smallGrid()
{
  Grid g;
  g.dims = { 5, 4, 3 };
  g.spacing = { 1.0, 0.5, 2.0 };
  return g;
}

/// A field whose values fit every type: 0..59 folded, so gradients vary.
template<typename T>
std::vector<T> field(const Grid& g)
{
  std::vector<T> v(g.voxelCount());
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    v[i] = static_cast<T>((i * 7) % 23 + (i % 5 == 0 ? 40 : 0));
  }
  return v;
}

template<typename T>
ScalarView viewOf(const std::vector<T>& v, ScalarKind kind)
{
  ScalarView view;
  view.data = v.data();
  view.kind = kind;
  view.count = v.size();
  return view;
}

/// Every pass through the view against the typed pass on the same values.
template<typename T>
void expectSameAsTyped(ScalarKind kind)
{
  SCOPED_TRACE(static_cast<int>(kind));
  const Grid g = smallGrid();
  const std::vector<T> v = field<T>(g);
  const ScalarView view = viewOf(v, kind);

  const ValueRange typedRange = fieldRange(g, v.data());
  const ValueRange viewRange = fieldRange(g, view);
  EXPECT_EQ(viewRange.min, typedRange.min);
  EXPECT_EQ(viewRange.max, typedRange.max);

  std::vector<std::int32_t> typedBins(g.voxelCount()), viewBins(g.voxelCount());
  const GradientRanges typedGradient = measureGradient(g, v.data(), typedBins.data());
  const GradientRanges viewGradient = measureGradient(g, view, viewBins.data());
  EXPECT_EQ(viewGradient.y.max, typedGradient.y.max);
  EXPECT_EQ(viewBins, typedBins);

  Histogram2D typed, viewed;
  typed.x = viewed.x = AxisBinning::fromRange(typedRange.min, typedRange.max, 8, true);
  typed.y = viewed.y = AxisBinning::fromRange(typedGradient.y.min, typedGradient.y.max, 6, false);
  std::vector<std::uint16_t> typedQ(g.voxelCount()), viewQ(g.voxelCount());
  const VoxelTally typedTally = binWithGradient(g, v.data(), typed.x, typed.y, typedBins.data(),
    typed.counts, { typedQ.data(), typedGradient.y.min, typedGradient.y.max });
  const VoxelTally viewTally = binWithGradient(g, view, viewed.x, viewed.y, viewBins.data(),
    viewed.counts, { viewQ.data(), typedGradient.y.min, typedGradient.y.max });
  EXPECT_EQ(viewTally.binned, typedTally.binned);
  EXPECT_EQ(viewed.counts, typed.counts);
  EXPECT_EQ(viewBins, typedBins);
  EXPECT_EQ(viewQ, typedQ);

  // The value against a second array (here the values themselves).
  std::vector<std::int32_t> attributeBins(g.voxelCount());
  Histogram2D attribute;
  attribute.x = attribute.y = typed.x;
  const VoxelTally attributeTally = binWithAttribute(
    g, view, view, attribute.x, attribute.y, attributeBins.data(), attribute.counts);
  EXPECT_EQ(attributeTally.binned, g.voxelCount());
  for (std::size_t i = 0; i < g.voxelCount(); ++i)
  {
    // Same value on both axes: the bin lies on the diagonal.
    EXPECT_EQ(attributeBins[i] % attribute.nx(), attributeBins[i] / attribute.nx());
  }

  // Cell moments over 16-bit ids: the typed pass's sums.
  std::vector<std::int16_t> cells(g.voxelCount());
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    cells[i] = static_cast<std::int16_t>(i % 3);
  }
  LabelView labels;
  labels.shorts = cells.data();
  labels.count = cells.size();
  const auto typedMoments = cellMoments(g, v.data(), cells.data(), 3, { { 0, 0, 0 } }, 10.0);
  const auto viewMoments = cellMoments(g, view, labels, 3, { { 0, 0, 0 } }, 10.0);
  ASSERT_EQ(viewMoments.size(), 3u);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_EQ(viewMoments[c].count, typedMoments[c].count);
    EXPECT_EQ(viewMoments[c].sum, typedMoments[c].sum);
    EXPECT_EQ(viewMoments[c].max, typedMoments[c].max);
  }

  // Samples for components and refine: the values less the origin, the
  // gradient back in data units.
  const VoxelIndices voxels = { 0, 7, 59, 3 };
  std::vector<std::uint16_t> q(g.voxelCount());
  std::iota(q.begin(), q.end(), std::uint16_t{ 0 });
  VoxelSamples xs, ys;
  sampleVoxels(voxels, view, q.data(), 1.0, 0.5, 2.0, xs, ys);
  ASSERT_EQ(xs.size(), voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i)
  {
    EXPECT_EQ(xs[i], static_cast<float>(static_cast<double>(v[voxels[i]]) - 2.0));
    EXPECT_EQ(ys[i], static_cast<float>(1.0 + 0.5 * voxels[i]));
  }
}

} // namespace

TEST(VolumePasses, EveryScalarKindGivesTheTypedPassesResults)
{
  expectSameAsTyped<std::int8_t>(ScalarKind::Int8);
  expectSameAsTyped<std::uint8_t>(ScalarKind::UInt8);
  expectSameAsTyped<std::int16_t>(ScalarKind::Int16);
  expectSameAsTyped<std::uint16_t>(ScalarKind::UInt16);
  expectSameAsTyped<std::int32_t>(ScalarKind::Int32);
  expectSameAsTyped<std::uint32_t>(ScalarKind::UInt32);
  expectSameAsTyped<std::int64_t>(ScalarKind::Int64);
  expectSameAsTyped<std::uint64_t>(ScalarKind::UInt64);
  expectSameAsTyped<float>(ScalarKind::Float32);
  expectSameAsTyped<double>(ScalarKind::Float64);
}

TEST(VolumePasses, AWrongKindIsReadAsThatKind)
{
  // The view's kind, not the caller's intent, decides how the bytes are
  // read: 16-bit values read as 8-bit ones give other values. (The VTK
  // layer maps each array type to its kind; this guards the dispatch.)
  const Grid g = smallGrid();
  const std::vector<std::uint16_t> v(g.voxelCount(), 300);
  const ValueRange asUInt16 = fieldRange(g, viewOf(v, ScalarKind::UInt16));
  const ValueRange asUInt8 = fieldRange(g, viewOf(v, ScalarKind::UInt8));
  EXPECT_EQ(asUInt16.max, 300.0);
  EXPECT_LT(asUInt8.max, 256.0);
}

TEST(VolumePasses, AnEmptyPieceReadsNothingAndStillSizesTheCounts)
{
  // An MPI rank without voxels: no data, a grid of none; the counts still
  // get the histogram's shape, so the ranks' reductions agree.
  Grid g;
  g.dims = { 0, 1, 1 };
  const ScalarView none;
  std::vector<std::int32_t> bins;
  Histogram2D h;
  h.x = AxisBinning::fromRange(0, 10, 4, false);
  h.y = AxisBinning::fromRange(0, 1, 3, false);
  EXPECT_FALSE(fieldRange(g, none).valid);
  const VoxelTally tally = binWithGradient(g, none, h.x, h.y, bins.data(), h.counts, {});
  EXPECT_EQ(tally.binned, 0u);
  EXPECT_EQ(h.counts.size(), 12u);
  Histogram2D a;
  a.x = h.x;
  a.y = h.y;
  binWithAttribute(g, none, none, a.x, a.y, bins.data(), a.counts);
  EXPECT_EQ(a.counts.size(), 12u);
}
