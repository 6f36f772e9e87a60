// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ImageGeometry.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace gve
{

/// A view's camera, as ParaView's render view properties give it.
struct Camera
{
  std::array<double, 3> position{ { 0, 0, 1 } };
  std::array<double, 3> focalPoint{ { 0, 0, 0 } };
  std::array<double, 3> viewUp{ { 0, 1, 0 } };
  double viewAngle = 30.0; ///< degrees, vertical (VTK's default)
  bool parallel = false;
  double parallelScale = 1.0; ///< half the view's height in world units
};

struct Ray
{
  std::array<double, 3> origin{ { 0, 0, 0 } };
  std::array<double, 3> direction{ { 0, 0, -1 } }; ///< unit length
};

/// The ray through the centre of pixel (x, y) of a width x height view,
/// in display coordinates as ParaView's selections take them: x from the
/// left, y from the bottom. Perspective: from the camera's position;
/// parallel: from the pixel on the plane through the camera's position.
Ray cameraRay(const Camera& camera, int width, int height, double x, double y);

/// One sample along a ray: t = step * index from the ray's origin, and the
/// region of the voxel nearest to it (-1: none).
struct RaySample
{
  std::int64_t index = 0;
  std::int32_t region = -1;
};

/// The samples of one piece of an image (dims voxels from structured index
/// first, placed by geometry) along the ray, every step world units, with
/// the labels (region ids, x fastest) of its voxels: the samples whose
/// nearest voxel lies in the piece. Pieces of one image give the same
/// sample where they overlap.
/// (Labels: std::int16_t or std::int32_t, as the filter's RegionId.)
template<typename Label>
std::vector<RaySample> sampleRay(const Ray& ray, double step, const ImageGeometry& geometry,
  const std::array<int, 3>& first, const std::array<int, 3>& dims, const Label* labels);

/// Samples as 32-bit words (three a sample) for an all-gather over ranks,
/// and back.
std::vector<std::uint32_t> packSamples(const std::vector<RaySample>& samples);
std::vector<RaySample> unpackSamples(const std::vector<std::uint32_t>& words);

struct RayPick
{
  std::int32_t region = -1; ///< -1: the ray gathers no visible opacity
  double t = 0.0;           ///< where the region shows most (world units from the ray's origin)
  double accumulated = 0.0; ///< the ray's opacity after the whole volume
  double share = 0.0;       ///< the region's share of it
};

/// Front-to-back compositing of the samples (of every piece, in any order,
/// duplicates allowed) with each region's opacity per unitDistance, as the
/// volume rendering does. The region picked is the one with the largest
/// share of the pixel's accumulated opacity: the one holding half of it
/// when one does, else the one that shows most. (Taking the region of the
/// sample where the ray crosses half its final opacity picked the Cranium's
/// skin, 5 % of the pixel, over the skull behind it, 49 %: a faint layer
/// right after a translucent one takes the crossing.) A ray that gathers
/// less than minimumOpacity picks nothing.
RayPick compositePick(std::vector<RaySample> samples, double step, double unitDistance,
  const std::function<double(std::int32_t)>& opacityOfRegion, double minimumOpacity = 0.02);

} // namespace gve
