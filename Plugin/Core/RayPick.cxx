// SPDX-License-Identifier: BSD-3-Clause
#include "RayPick.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace gve
{

namespace
{

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}
Vec add(const Vec& a, const Vec& b)
{
  return { { a[0] + b[0], a[1] + b[1], a[2] + b[2] } };
}
Vec scale(const Vec& a, double s)
{
  return { { a[0] * s, a[1] * s, a[2] * s } };
}
double dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec cross(const Vec& a, const Vec& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}
Vec unit(const Vec& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? scale(a, 1.0 / n) : a;
}

} // namespace

Ray cameraRay(const Camera& camera, int width, int height, double x, double y)
{
  const Vec forward = unit(sub(camera.focalPoint, camera.position));
  const Vec right = unit(cross(forward, camera.viewUp));
  const Vec up = cross(right, forward);
  const double w = std::max(1, width), h = std::max(1, height);
  // Pixel centres in [-1, 1] (normalised device coordinates).
  const double nx = 2.0 * (x + 0.5) / w - 1.0;
  const double ny = 2.0 * (y + 0.5) / h - 1.0;
  const double aspect = w / h;
  Ray ray;
  if (camera.parallel)
  {
    const double half = camera.parallelScale;
    ray.origin = add(camera.position, add(scale(right, nx * half * aspect), scale(up, ny * half)));
    ray.direction = forward;
    return ray;
  }
  const double half = std::tan(0.5 * camera.viewAngle * 3.14159265358979323846 / 180.0);
  ray.origin = camera.position;
  ray.direction = unit(add(forward, add(scale(right, nx * half * aspect), scale(up, ny * half))));
  return ray;
}

template<typename Label>
std::vector<RaySample> sampleRay(const Ray& ray, double step, const ImageGeometry& g,
  const std::array<int, 3>& first, const std::array<int, 3>& dims, const Label* labels)
{
  std::vector<RaySample> out;
  if (!(step > 0.0) || !labels || dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
  {
    return out;
  }
  // The ray in continuous structured indices: index(t) = a + t b.
  Vec a, b;
  if (!g.index(ray.origin, a) || !g.index(ray.direction, b, false))
  {
    return out;
  }
  // The part of the ray whose nearest voxel is in the piece: the slabs
  // [first - 0.5, first + dims - 0.5) along each axis.
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    const double lo = first[k] - 0.5, hi = first[k] + dims[k] - 0.5;
    if (std::abs(b[k]) < 1e-300)
    {
      if (a[k] < lo || a[k] >= hi)
      {
        return out;
      }
      continue;
    }
    double ta = (lo - a[k]) / b[k], tb = (hi - a[k]) / b[k];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  t0 = std::max(t0, 0.0); // (in front of the camera only)
  if (!(t0 <= t1))
  {
    return out;
  }
  const auto k0 = static_cast<std::int64_t>(std::ceil(t0 / step));
  const auto k1 = static_cast<std::int64_t>(std::floor(t1 / step));
  for (std::int64_t k = k0; k <= k1; ++k)
  {
    const double t = static_cast<double>(k) * step;
    std::array<long long, 3> v{};
    bool inside = true;
    for (int c = 0; c < 3; ++c)
    {
      v[c] = std::llround(a[c] + t * b[c]) - first[c];
      inside = inside && v[c] >= 0 && v[c] < dims[c];
    }
    if (!inside)
    {
      continue; // (rounding at the slab's edge)
    }
    const std::size_t at = static_cast<std::size_t>(v[0]) +
                           static_cast<std::size_t>(dims[0]) *
                             (static_cast<std::size_t>(v[1]) +
                               static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(v[2]));
    out.push_back({ k, static_cast<std::int32_t>(labels[at]) });
  }
  return out;
}

template std::vector<RaySample> sampleRay<std::int16_t>(const Ray&, double, const ImageGeometry&,
  const std::array<int, 3>&, const std::array<int, 3>&, const std::int16_t*);
template std::vector<RaySample> sampleRay<std::int32_t>(const Ray&, double, const ImageGeometry&,
  const std::array<int, 3>&, const std::array<int, 3>&, const std::int32_t*);

std::vector<std::uint32_t> packSamples(const std::vector<RaySample>& samples)
{
  std::vector<std::uint32_t> words;
  words.reserve(3 * samples.size());
  for (const RaySample& s : samples)
  {
    const auto index = static_cast<std::uint64_t>(s.index);
    words.push_back(static_cast<std::uint32_t>(index & 0xffffffffu));
    words.push_back(static_cast<std::uint32_t>(index >> 32));
    words.push_back(static_cast<std::uint32_t>(s.region));
  }
  return words;
}

std::vector<RaySample> unpackSamples(const std::vector<std::uint32_t>& words)
{
  std::vector<RaySample> samples;
  for (std::size_t i = 0; i + 3 <= words.size(); i += 3)
  {
    RaySample s;
    s.index = static_cast<std::int64_t>(
      static_cast<std::uint64_t>(words[i]) | (static_cast<std::uint64_t>(words[i + 1]) << 32));
    s.region = static_cast<std::int32_t>(words[i + 2]);
    samples.push_back(s);
  }
  return samples;
}

RayPick compositePick(std::vector<RaySample> samples, double step, double unitDistance,
  const std::function<double(std::int32_t)>& opacityOfRegion, double minimumOpacity)
{
  std::sort(samples.begin(), samples.end(),
    [](const RaySample& x, const RaySample& y) { return x.index < y.index; });
  samples.erase(std::unique(samples.begin(), samples.end(),
                  [](const RaySample& x, const RaySample& y) { return x.index == y.index; }),
    samples.end());
  const double exponent = unitDistance > 0.0 ? step / unitDistance : 1.0;
  // Each sample's share of the pixel (front-to-back: what reaches it times
  // what it absorbs), summed per region (Correa and Ma's visibility).
  struct Seen
  {
    double share = 0.0;     ///< of the pixel
    double strongest = 0.0; ///< one sample's largest share
    double t = 0.0;         ///< where that sample is
  };
  std::map<std::int32_t, Seen> seenOf;
  double acc = 0.0;
  for (const RaySample& s : samples)
  {
    const double a = s.region >= 0 ? std::clamp(opacityOfRegion(s.region), 0.0, 1.0) : 0.0;
    const double alpha = a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, exponent);
    const double seen = (1.0 - acc) * alpha;
    acc += seen;
    if (seen > 0.0)
    {
      Seen& r = seenOf[s.region];
      r.share += seen;
      if (seen > r.strongest)
      {
        r.strongest = seen;
        r.t = static_cast<double>(s.index) * step;
      }
    }
  }
  RayPick pick;
  pick.accumulated = acc;
  if (acc < minimumOpacity)
  {
    return pick;
  }
  for (const auto& [region, seen] : seenOf)
  {
    if (seen.share > pick.share)
    {
      pick.share = seen.share;
      pick.region = region;
      pick.t = seen.t;
    }
  }
  pick.share /= acc;
  return pick;
}

} // namespace gve
