#include <ShapeTF/core/RayCastView.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shapetf {

Vec3 unprojectNdc(const Matrix4& m, float u, float v, float z) {
  float r[4];
  for (int c = 0; c < 4; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    r[c] = u * m[0][uc] + v * m[1][uc] + z * m[2][uc] + m[3][uc];
  }
  const float w = r[3] != 0.0f ? 1.0f / r[3] : 0.0f;
  return {r[0] * w, r[1] * w, r[2] * w};
}

float jitterOffset(int x, int y) {
  // A 32-bit integer mix (xor-shift-multiply); GLSL 1.30 has the same unsigned arithmetic.
  std::uint32_t h = static_cast<std::uint32_t>(x) * 1973u + static_cast<std::uint32_t>(y) * 9277u + 26699u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

Vec3 viewAxis(const RayCastView& view) {
  return normalize(unprojectNdc(view.ndcToObject, 0.0f, 0.0f, 1.0f) - unprojectNdc(view.ndcToObject, 0.0f, 0.0f, -1.0f));
}

EdgeRefinement edgeRefinementSteps(const RayCastParameters& p, int entries) {
  EdgeRefinement r;
  if (p.mode != CompositingMode::Alpha || std::isnan(p.edgeThreshold) || p.edgeRefinement < 2) return r;
  r.steps = std::min(p.edgeRefinement, kMaxEdgeRefinement);
  r.span = std::max(p.edgeThreshold, 0.0f) * static_cast<float>(std::max(entries, 0));
  return r;
}

RaySegment raySegment(const RayCastView& view, const Box& box, float voxel, const RayCastParameters& p, int x, int y) {
  RaySegment s;
  const float u = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(view.width) - 1.0f;
  const float v = 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(view.height) - 1.0f;
  const Vec3 nearPoint = unprojectNdc(view.ndcToObject, u, v, -1.0f);
  const Vec3 farPoint = unprojectNdc(view.ndcToObject, u, v, 1.0f);
  const Vec3 d = farPoint - nearPoint;
  const float len = length(d);
  s.origin = nearPoint;
  if (!(len > 0.0f) || !std::isfinite(len)) return s;
  s.direction = d * (1.0f / len);
  float t0 = 0.0f, t1 = len;
  for (int a = 0; a < 3; ++a) {
    const float o = nearPoint[a], e = s.direction[a];
    if (e == 0.0f) {
      if (o < box.min[a] || o > box.max[a]) return s;
      continue;
    }
    const float inv = 1.0f / e;
    float ta = (box.min[a] - o) * inv, tb = (box.max[a] - o) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  for (const ClipPlane& c : view.clipPlanes) {
    const float s0 = c.a * nearPoint.x + c.b * nearPoint.y + c.c * nearPoint.z + c.d;
    const float s1 = c.a * s.direction.x + c.b * s.direction.y + c.c * s.direction.z;
    if (s1 == 0.0f) {
      if (s0 < 0.0f) return s;
    } else if (s1 > 0.0f) {
      t0 = std::max(t0, -s0 / s1);
    } else {
      t1 = std::min(t1, -s0 / s1);
    }
  }
  if (!view.depth.empty()) {
    const float z = view.depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) + static_cast<std::size_t>(x)];
    if (z < 1.0f) {
      const Vec3 hit = unprojectNdc(view.ndcToObject, u, v, 2.0f * std::max(z, 0.0f) - 1.0f);
      t1 = std::min(t1, dot(hit - nearPoint, s.direction));
    }
  }
  // Samples lie on planes perpendicular to the view axis n, h apart, half a step inside the
  // box's nearest corner plane along n: where the slicer puts its slices, for orthographic and
  // perspective cameras alike (so both alias alike; samples anchored at each ray's entry would
  // instead draw rings that follow the box faces). Along a ray at angle theta to n the step is
  // h / cos theta, and the opacity is corrected for that real step.
  const float h = p.sampleDistance * voxel;
  const Vec3 axis = viewAxis(view);
  const float cosine = dot(s.direction, axis);
  const Vec3 size = box.size();
  const float extent = std::fabs(axis.x) * size.x + std::fabs(axis.y) * size.y + std::fabs(axis.z) * size.z;
  if (!(h > 0.0f) || !(cosine > 1e-4f) || !(extent > 0.0f) || !(t1 >= t0)) return s;
  s.step = h / cosine;
  s.opacityRatio = s.step / voxel;
  s.aipWeight = h / extent;
  const float j = p.jitter ? jitterOffset(x, y) : 0.0f;
  const float nearest = dot(box.center(), axis) - 0.5f * extent;
  const float planeOfEntry = dot(nearPoint, axis) + t0 * cosine; // distance along n of the entry point
  const float m = std::ceil((planeOfEntry - nearest) / h - 0.5f - j);
  s.first = (nearest + (m + 0.5f + j) * h - dot(nearPoint, axis)) / cosine;
  s.plane = static_cast<int>(std::clamp(m, -1e9f, 1e9f));
  if (s.first < t0) s.first += s.step, ++s.plane; // rounding
  if (s.first > t1) return s;
  const double n = std::floor(static_cast<double>(t1 - s.first) / static_cast<double>(s.step)) + 1.0;
  s.count = static_cast<int>(std::min(n, static_cast<double>(std::numeric_limits<int>::max() / 2)));
  return s;
}

bool invertMatrix(const Matrix4& m, Matrix4& inverse) {
  // Gauss-Jordan with partial pivoting in double.
  double a[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      a[r][c] = m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      a[r][c + 4] = r == c ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    if (!(std::fabs(a[pivot][c]) > 1e-30)) return false;
    for (int k = 0; k < 8; ++k) std::swap(a[c][k], a[pivot][k]);
    const double inv = 1.0 / a[c][c];
    for (int k = 0; k < 8; ++k) a[c][k] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
    }
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) inverse[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = static_cast<float>(a[r][c + 4]);
  return true;
}

Matrix4 multiplyMatrix(const Matrix4& a, const Matrix4& b) {
  Matrix4 r{};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < 4; ++k) s += static_cast<double>(a[i][k]) * b[k][j];
      r[i][j] = static_cast<float>(s);
    }
  return r;
}

} // namespace shapetf
