#pragma once
// The scene of the CPU ray caster tests (TestRayCaster*.cpp): the 40^3 head phantom, a vessel and
// bone classification, an orthographic view of a box and frames over black. Plain C++ over core/.

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace shapetf::test {

/// The 40^3 head phantom, built once per test executable.
inline const std::shared_ptr<const Volume>& rayCastPhantom() {
  static const auto v = std::make_shared<const Volume>(makeHeadPhantom(40));
  return v;
}

/// Vessels red (150-500 HU, opacity vesselAlpha), bone a white ramp from 900 HU whose opacity
/// rises by 1 per boneRampHu up to boneAlpha, the rest transparent (12-bit CT, entry i = HU
/// -1024 + i).
inline Classification vesselBoneTable(float vesselAlpha, float boneAlpha, float boneRampHu) {
  std::vector<Rgb> colors(4096);
  std::vector<float> alpha(4096, 0.0f);
  for (int i = 0; i < 4096; ++i) {
    const float hu = -1024.0f + static_cast<float>(i);
    if (hu >= 150.0f && hu <= 500.0f) {
      colors[static_cast<std::size_t>(i)] = {1.0f, 0.2f + (hu - 150.0f) / 700.0f, 0.1f};
      alpha[static_cast<std::size_t>(i)] = vesselAlpha;
    } else if (hu > 900.0f) {
      colors[static_cast<std::size_t>(i)] = {0.9f, 0.9f, 0.8f};
      alpha[static_cast<std::size_t>(i)] = std::min(boneAlpha, (hu - 900.0f) / boneRampHu);
    }
  }
  return makeClassification(colors, alpha, -1024.0f, 3072.0f);
}

/// An orthographic w x h view of `box` along `dir` (row-vector layout, as Coin's inverse MVP),
/// z up unless `dir` is nearly along z.
inline RayCastView orthoView(const Box& box, Vec3 dir, int w, int h) {
  dir = normalize(dir);
  Vec3 up{0, 0, 1};
  if (std::fabs(dir.z) > 0.99f) up = {0, 1, 0};
  const Vec3 right = normalize(cross(dir, up));
  const Vec3 trueUp = cross(right, dir);
  const float half = 0.5f * length(box.size());
  const Vec3 c = box.center();
  RayCastView v;
  v.width = w;
  v.height = h;
  const float aspect = static_cast<float>(w) / static_cast<float>(h);
  const Vec3 rows[3] = {right * (half * aspect), trueUp * half, dir * (2.0f * half)};
  for (std::size_t r = 0; r < 3; ++r) v.ndcToObject[r] = {{rows[r].x, rows[r].y, rows[r].z, 0.0f}};
  v.ndcToObject[3] = {{c.x, c.y, c.z, 1.0f}};
  return v;
}

/// A perspective w x h view from `eye` along `dir` (z up unless `dir` is nearly along z), focal
/// factor f, near and far planes at distances n and far.
inline RayCastView perspectiveFrom(Vec3 eye, Vec3 dir, float f, float n, float far, int w, int h) {
  dir = normalize(dir);
  const Vec3 right = normalize(cross(dir, std::fabs(dir.z) > 0.99f ? Vec3{0, 1, 0} : Vec3{0, 0, 1}));
  const Vec3 up = cross(right, dir);
  const float a = (far + n) / (far - n), b = -2.0f * far * n / (far - n);
  // Row vectors: ndc (x, y, z, w) = (f x_c, f y_c, a z_c + b, z_c), camera coordinates from the eye.
  Matrix4 m{};
  for (std::size_t i = 0; i < 3; ++i) {
    const int k = static_cast<int>(i);
    m[i] = {{right[k] * f, up[k] * f, dir[k] * a, dir[k]}};
  }
  m[3] = {{-dot(eye, right) * f, -dot(eye, up) * f, -dot(eye, dir) * a + b, -dot(eye, dir)}};
  RayCastView v;
  v.width = w;
  v.height = h;
  if (!invertMatrix(m, v.ndcToObject)) throw std::logic_error("perspectiveFrom: singular projection");
  return v;
}

/// A perspective view of `box` along `dir` from twice its diagonal, the box filling the image.
inline RayCastView perspectiveView(const Box& box, Vec3 dir, int w, int h) {
  const float diagonal = length(box.size()), distance = 2.0f * diagonal;
  return perspectiveFrom(box.center() - normalize(dir) * distance, dir, distance / (0.55f * diagonal), distance - diagonal,
                         distance + diagonal, w, h);
}

/// The pixels of an RGB image that are not black.
inline int lit(const std::vector<std::uint8_t>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) n += (rgb[i] | rgb[i + 1] | rgb[i + 2]) ? 1 : 0;
  return n;
}

/// The caster's frame of `view`, composited over black (RGB).
inline std::vector<std::uint8_t> frame(RayCaster& caster, const RayCastView& view, const RayCastParameters& p) {
  std::vector<std::uint8_t> rgba;
  caster.render(view, p, rgba);
  return overBackground(rgba, {0, 0, 0});
}

} // namespace shapetf::test
