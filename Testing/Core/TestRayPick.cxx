// SPDX-License-Identifier: BSD-3-Clause
// Picking a region in the 3D view: the ray through a pixel, the labels
// along it, the compositing the rendering does.
#include "RayPick.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace gve;

namespace
{

/// A 20^3 image, unit spacing, origin 0: region 1 a shell (the outer two
/// voxels), region 2 a core (5..14), region 3 the rest (between them).
std::vector<std::int32_t> nestedLabels(int n = 20)
{
  std::vector<std::int32_t> labels(static_cast<std::size_t>(n) * n * n);
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x)
      {
        const int edge = std::min({ x, y, z, n - 1 - x, n - 1 - y, n - 1 - z });
        labels[(static_cast<std::size_t>(z) * n + y) * n + x] = edge < 2 ? 1 : edge >= 5 ? 2 : 3;
      }
    }
  }
  return labels;
}

Camera lookingDownZ()
{
  Camera c;
  c.position = { { 9.5, 9.5, 60.0 } };
  c.focalPoint = { { 9.5, 9.5, 9.5 } };
  c.viewUp = { { 0, 1, 0 } };
  return c;
}

} // namespace

TEST(RayPick, TheCentrePixelLooksAlongTheViewAndCornersSpreadByTheViewAngle)
{
  const Camera c = lookingDownZ();
  const Ray centre = cameraRay(c, 400, 300, 199.5, 149.5);
  EXPECT_NEAR(centre.direction[0], 0.0, 1e-12);
  EXPECT_NEAR(centre.direction[1], 0.0, 1e-12);
  EXPECT_NEAR(centre.direction[2], -1.0, 1e-12);
  // The top edge's centre is half the view angle above the axis.
  const Ray top = cameraRay(c, 400, 300, 199.5, 299.5);
  EXPECT_NEAR(std::atan2(top.direction[1], -top.direction[2]) * 180.0 / M_PI, 15.0, 0.1);
  // x grows to the right of the view: +x here.
  EXPECT_GT(cameraRay(c, 400, 300, 399, 149.5).direction[0], 0.0);
  Camera p = c;
  p.parallel = true;
  p.parallelScale = 10.0;
  const Ray edge = cameraRay(p, 400, 400, 399.5, 199.5);
  EXPECT_NEAR(edge.origin[0], 9.5 + 10.0 * (399.5 + 0.5 - 200.0) / 200.0, 1e-9);
  EXPECT_NEAR(edge.direction[2], -1.0, 1e-12);
}

TEST(RayPick, TheRegionThatBringsTheRayToHalfItsOpacityIsPicked)
{
  const auto labels = nestedLabels();
  const ImageGeometry g;
  const Ray ray = cameraRay(lookingDownZ(), 400, 400, 199.5, 199.5);
  const auto samples = sampleRay(ray, 0.5, g, { { 0, 0, 0 } }, { { 20, 20, 20 } }, labels.data());
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.front().region, 1);
  std::map<int, double> opacity{ { 1, 0.02 }, { 2, 0.9 }, { 3, 0.0 } };
  auto of = [&opacity](std::int32_t r) { return opacity[r]; };
  // A faint shell in front of an opaque core: the core is what shows.
  RayPick pick = compositePick(samples, 0.5, 1.0, of);
  EXPECT_EQ(pick.region, 2);
  EXPECT_NEAR(pick.t, 60.0 - 14.5, 1.0); // the core's front face (z = 14)
  EXPECT_GT(pick.share, 0.5);
  // An opaque shell hides it.
  opacity[1] = 0.9;
  EXPECT_EQ(compositePick(samples, 0.5, 1.0, of).region, 1);
  // A translucent shell that takes about half the pixel, a faint layer
  // after it and an opaque core: the core, with the largest share, not the
  // faint layer where the ray crosses half its opacity.
  opacity = { { 1, 0.25 }, { 3, 0.05 }, { 2, 0.9 } };
  const RayPick mixed = compositePick(samples, 0.5, 1.0, of);
  EXPECT_EQ(mixed.region, 2);
  EXPECT_LT(mixed.share, 0.6);
  // Nothing visible: nothing picked.
  opacity = { { 1, 0.0 }, { 2, 0.0 }, { 3, 0.0 } };
  EXPECT_EQ(compositePick(samples, 0.5, 1.0, of).region, -1);
  // A ray that misses the image.
  const Ray miss = cameraRay(lookingDownZ(), 400, 400, 5, 5);
  EXPECT_TRUE(sampleRay(miss, 0.5, g, { { 0, 0, 0 } }, { { 20, 20, 20 } }, labels.data()).empty());
}

TEST(RayPick, PiecesOfTheImageGiveTheWholeImagesPick)
{
  const auto labels = nestedLabels();
  ImageGeometry g;
  g.origin = { { -3, 1, 2 } };
  g.spacing = { { 0.5, 0.5, 0.8 } };
  Camera c;
  c.position = { { 30, 25, 40 } };
  c.focalPoint = { { 1.75, 5.75, 9.6 } };
  c.viewUp = { { 0, 0, 1 } };
  const Ray ray = cameraRay(c, 300, 300, 160, 150);
  std::map<int, double> opacity{ { 1, 0.05 }, { 2, 0.6 }, { 3, 0.01 } };
  auto of = [&opacity](std::int32_t r) { return opacity[r]; };
  const auto whole = sampleRay(ray, 0.25, g, { { 0, 0, 0 } }, { { 20, 20, 20 } }, labels.data());
  const RayPick all = compositePick(whole, 0.25, 0.5, of);
  ASSERT_NE(all.region, -1);
  // Two pieces along z sharing the plane z = 9, as MPI ranks hold them.
  std::vector<RaySample> pieces;
  for (const auto& range : { std::array<int, 2>{ { 0, 9 } }, std::array<int, 2>{ { 9, 19 } } })
  {
    std::vector<std::int32_t> part(
      labels.begin() + range[0] * 400, labels.begin() + (range[1] + 1) * 400);
    const auto s = sampleRay(
      ray, 0.25, g, { { 0, 0, range[0] } }, { { 20, 20, range[1] - range[0] + 1 } }, part.data());
    pieces.insert(pieces.end(), s.begin(), s.end());
  }
  const RayPick split = compositePick(pieces, 0.25, 0.5, of);
  EXPECT_EQ(split.region, all.region);
  EXPECT_DOUBLE_EQ(split.t, all.t);
  EXPECT_DOUBLE_EQ(split.accumulated, all.accumulated);
}

TEST(RayPick, SamplesTravelBetweenRanksAsWords)
{
  const std::vector<RaySample> samples{ { 0, -1 }, { 5, 3 }, { (std::int64_t(1) << 40) + 7, 31000 },
    { -2, 0 } };
  const auto back = unpackSamples(packSamples(samples));
  ASSERT_EQ(back.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
  {
    EXPECT_EQ(back[i].index, samples[i].index);
    EXPECT_EQ(back[i].region, samples[i].region);
  }
  // 16-bit labels sample like 32-bit ones.
  const auto labels = nestedLabels();
  const std::vector<std::int16_t> compact(labels.begin(), labels.end());
  const Ray ray = cameraRay(lookingDownZ(), 100, 100, 40, 61);
  const auto wide =
    sampleRay(ray, 0.5, ImageGeometry(), { { 0, 0, 0 } }, { { 20, 20, 20 } }, labels.data());
  const auto narrow =
    sampleRay(ray, 0.5, ImageGeometry(), { { 0, 0, 0 } }, { { 20, 20, 20 } }, compact.data());
  ASSERT_EQ(wide.size(), narrow.size());
  for (std::size_t i = 0; i < wide.size(); ++i)
  {
    EXPECT_EQ(wide[i].region, narrow[i].region);
  }
}
