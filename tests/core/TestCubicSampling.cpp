// The cubic B-spline sampler (core/CubicSampling.h) and the fast caster's cubic path: exactness on
// linear data, partition of unity, no overshoot, C1 continuity across voxel faces, the border
// rule, and the fast caster against the cubic reference.
#include <catch2/catch.hpp>

#include <ShapeTF/core/CubicSampling.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>

using namespace shapetf;

namespace {

Volume makeVolume(std::array<int, 3> dims, const std::function<double(int, int, int)>& f) {
  Volume v;
  v.dims = dims;
  v.voxels.resize(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
        v.voxels[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x] = static_cast<std::uint16_t>(std::lround(f(x, y, z)));
  return v;
}

// Texture coordinate of voxel coordinate u (voxel centres at whole u) on an axis of n voxels.
float tc(float u, int n) { return (u + 0.5f) / static_cast<float>(n); }

Volume randomVolume(std::array<int, 3> dims, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 4000);
  return makeVolume(dims, [&](int, int, int) { return d(rng); });
}

} // namespace

TEST_CASE("cubic B-spline weights are a partition of unity, non-negative, derivatives sum to zero", "[core][cubic]") {
  for (int i = 0; i <= 64; ++i) {
    const float a = static_cast<float>(i) / 64.0f;
    float w[4], d[4];
    cubicBSplineWeights(a, w);
    cubicBSplineDerivativeWeights(a, d);
    CHECK(w[0] + w[1] + w[2] + w[3] == Approx(1.0f).margin(1e-6));
    CHECK(d[0] + d[1] + d[2] + d[3] == Approx(0.0f).margin(1e-6));
    for (float x : w) CHECK(x >= 0.0f);
    // The GLSL two-fetch form needs same-signed pairs.
    CHECK(d[0] <= 0.0f);
    CHECK(d[1] <= 0.0f);
    CHECK(d[2] >= 0.0f);
    CHECK(d[3] >= 0.0f);
    // Derivative weights against central differences of the weights.
    if (i > 0 && i < 64) {
      float wp[4], wm[4];
      cubicBSplineWeights(a + 1e-3f, wp);
      cubicBSplineWeights(a - 1e-3f, wm);
      for (int k = 0; k < 4; ++k) CHECK((wp[k] - wm[k]) / 2e-3f == Approx(d[k]).margin(1e-3));
    }
  }
}

TEST_CASE("cubic sampling reproduces linear data exactly inside and constants everywhere", "[core][cubic]") {
  const std::array<int, 3> dims{{9, 8, 7}};
  const Volume linear = makeVolume(dims, [](int x, int y, int z) { return 1000 + 37 * x - 21 * y + 55 * z; });
  const Volume constant = makeVolume(dims, [](int, int, int) { return 1234; });
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-1.0f, 1.0f);
  for (int i = 0; i < 200; ++i) {
    // Inside: every tap of floor(u) - 1 .. floor(u) + 2 exists, u in [1, n - 2).
    const float u[3] = {1.0f + (any(rng) + 1.0f) * 0.5f * (dims[0] - 3.001f), 1.0f + (any(rng) + 1.0f) * 0.5f * (dims[1] - 3.001f),
                        1.0f + (any(rng) + 1.0f) * 0.5f * (dims[2] - 3.001f)};
    const Vec3 t{tc(u[0], dims[0]), tc(u[1], dims[1]), tc(u[2], dims[2])};
    CHECK(sampleCubic(linear, t) == Approx(1000.0 + 37.0 * u[0] - 21.0 * u[1] + 55.0 * u[2]).margin(0.02));
    const Vec3 g = gradientCubic(linear, t);
    CHECK(g.x == Approx(37.0f).margin(1e-3));
    CHECK(g.y == Approx(-21.0f).margin(1e-3));
    CHECK(g.z == Approx(55.0f).margin(1e-3));
    // Anywhere, also beyond the faces: a constant stays constant, with zero gradient.
    const Vec3 far{any(rng) * 1.5f + 0.5f, any(rng) * 1.5f + 0.5f, any(rng) * 1.5f + 0.5f};
    CHECK(sampleCubic(constant, far) == Approx(1234.0f).margin(1e-2));
    CHECK(length(gradientCubic(constant, far)) == Approx(0.0f).margin(1e-3));
  }
}

TEST_CASE("cubic sampling never overshoots a step edge, which trilinear leaves unsmoothed", "[core][cubic]") {
  const Volume step = makeVolume({{12, 3, 3}}, [](int x, int, int) { return x < 6 ? 40 : 1200; });
  float lo = 1e9f, hi = -1e9f;
  for (int i = 0; i <= 1000; ++i) {
    const float t = static_cast<float>(i) / 1000.0f;
    const float v = sampleCubic(step, {t, 0.5f, 0.5f});
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK(lo >= 40.0f - 1e-3f);
  CHECK(hi <= 1200.0f + 1e-3f);
  // Approximating, not interpolating: at the last low voxel's centre the spline is the
  // (1, 4, 1) / 6 mean of its neighbours.
  CHECK(sampleCubic(step, {tc(5.0f, 12), 0.5f, 0.5f}) == Approx((40.0f + 4 * 40.0f + 1200.0f) / 6.0f).margin(1e-2));
}

TEST_CASE("cubic sampling is C1 across voxel faces and its gradient is the derivative", "[core][cubic]") {
  const std::array<int, 3> dims{{8, 8, 8}};
  const Volume v = randomVolume(dims, 3);
  const float eps = 1e-3f;
  for (int k = 1; k < 7; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      // A voxel face (whole u along `axis`) at a general point of the other axes.
      float u[3] = {3.3f, 4.6f, 2.7f};
      u[axis] = static_cast<float>(k);
      auto at = [&](float du) {
        Vec3 t{tc(u[0], 8), tc(u[1], 8), tc(u[2], 8)};
        t[axis] = tc(u[axis] + du, 8);
        return t;
      };
      const float left = sampleCubic(v, at(-eps)), right = sampleCubic(v, at(eps));
      const Vec3 gl = gradientCubic(v, at(-eps)), gr = gradientCubic(v, at(eps));
      // Values and all gradient components continue (C1): changes of order eps.
      CHECK(std::fabs(right - left) < 50.0f * 2.0f * eps * 4000.0f / 4.0f);
      for (int a = 0; a < 3; ++a) CHECK(std::fabs(gr[a] - gl[a]) < 0.02f * 4000.0f);
      // The gradient is the derivative of the value (central difference around the face).
      CHECK((right - left) / (2.0f * eps) == Approx(0.5f * (gl[axis] + gr[axis])).epsilon(0.02).margin(2.0));
    }
  }
  // Trilinear is not C1 there: its slope jumps at a face of random data.
  const float h = 1e-2f;
  const Vec3 a{tc(4.0f - 2 * h, 8), tc(4.6f, 8), tc(2.7f, 8)}, b{tc(4.0f - h, 8), tc(4.6f, 8), tc(2.7f, 8)};
  const Vec3 c{tc(4.0f + h, 8), tc(4.6f, 8), tc(2.7f, 8)}, d{tc(4.0f + 2 * h, 8), tc(4.6f, 8), tc(2.7f, 8)};
  const float slopeLeft = (sampleTrilinear(v, b) - sampleTrilinear(v, a)) / h, slopeRight = (sampleTrilinear(v, d) - sampleTrilinear(v, c)) / h;
  CHECK(std::fabs(slopeRight - slopeLeft) > 10.0f);
}

TEST_CASE("cubic border: voxels beyond a face repeat the face, as a replicated copy gives", "[core][cubic]") {
  const Volume v = randomVolume({{5, 4, 6}}, 11);
  // v with two replicated voxels on every side, as GL_CLAMP_TO_EDGE and the fast caster see it.
  const Volume padded = makeVolume({{9, 8, 10}}, [&](int x, int y, int z) {
    return v.at(std::clamp(x - 2, 0, 4), std::clamp(y - 2, 0, 3), std::clamp(z - 2, 0, 5));
  });
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(0.0f, 1.0f);
  for (int i = 0; i < 200; ++i) {
    // Voxel coordinates from the near faces (u = -1/2) to the far ones (u = n - 1/2).
    const float u[3] = {pos(rng) * 5.0f - 0.5f, pos(rng) * 4.0f - 0.5f, pos(rng) * 6.0f - 0.5f};
    const Vec3 t{tc(u[0], 5), tc(u[1], 4), tc(u[2], 6)};
    const Vec3 tp{tc(u[0] + 2, 9), tc(u[1] + 2, 8), tc(u[2] + 2, 10)};
    CHECK(sampleCubic(v, t) == Approx(sampleCubic(padded, tp)).epsilon(1e-5).margin(1e-2));
    // The fast caster's padded form at the same point (voxel centres at whole q).
    CHECK(cubicPadded(padded.voxels.data(), 9, 72, u[0] + 2, u[1] + 2, u[2] + 2) ==
          Approx(sampleCubic(v, t)).epsilon(1e-5).margin(1e-2));
    float g[3];
    cubicGradientPadded(padded.voxels.data(), 9, 72, u[0] + 2, u[1] + 2, u[2] + 2, g);
    const Vec3 ref = gradientCubic(v, t);
    for (int a = 0; a < 3; ++a) CHECK(g[a] == Approx(ref[a]).epsilon(1e-4).margin(1e-2));
  }
}

namespace {

Classification vesselTable() {
  std::vector<Rgb> colors(4096, Rgb{1.0f, 0.3f, 0.2f});
  std::vector<float> alpha(4096, 0.0f);
  for (int i = 0; i < 4096; ++i) {
    const float hu = -1024.0f + static_cast<float>(i);
    if (hu >= 100.0f && hu <= 300.0f) alpha[static_cast<std::size_t>(i)] = 0.5f;
    if (hu > 900.0f) {
      colors[static_cast<std::size_t>(i)] = {0.9f, 0.9f, 0.85f};
      alpha[static_cast<std::size_t>(i)] = std::min(0.1f, (hu - 900.0f) / 2000.0f);
    }
  }
  return makeClassification(colors, alpha, -1024.0f, 3072.0f);
}

RayCastView orthoView(const Box& box, Vec3 dir, int size) {
  dir = normalize(dir);
  const Vec3 up = std::fabs(dir.z) > 0.99f ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  const Vec3 right = normalize(cross(dir, up)), trueUp = cross(right, dir);
  const float half = 0.5f * length(box.size());
  const Vec3 c = box.center();
  RayCastView v;
  v.width = v.height = size;
  const Vec3 rows[3] = {right * half, trueUp * half, dir * (2.0f * half)};
  for (std::size_t r = 0; r < 3; ++r) v.ndcToObject[r] = {{rows[r].x, rows[r].y, rows[r].z, 0.0f}};
  v.ndcToObject[3] = {{c.x, c.y, c.z, 1.0f}};
  return v;
}

} // namespace

TEST_CASE("the fast caster's cubic path matches the cubic reference, and leaping changes nothing", "[core][cubic]") {
  const auto volume = std::make_shared<const Volume>(makeHeadPhantom(40));
  const auto table = std::make_shared<const Classification>(vesselTable());
  const RayCastView view = orthoView(volumeBox(*volume), {0.4f, -0.8f, -0.45f}, 72);
  RayCaster caster(2);
  caster.setVolume(volume, 1);
  caster.setTable(table, 1);
  for (auto mode : {CompositingMode::Alpha, CompositingMode::Mip}) {
    for (auto cls : {ClassificationMode::Post, ClassificationMode::PreIntegrated}) {
      for (bool shade : {false, true}) {
        if (mode != CompositingMode::Alpha && (shade || cls == ClassificationMode::PreIntegrated)) continue;
        RayCastParameters p;
        p.mode = mode;
        p.classification = cls;
        p.shading.enabled = shade;
        p.terminationThreshold = 1.0f;
        p.interpolation = Interpolation::Cubic;
        std::vector<std::uint8_t> rgba, noLeap;
        caster.render(view, p, rgba);
        const std::uint64_t leapSamples = caster.statistics().samples;
        p.skipEmptySpace = false;
        caster.render(view, p, noLeap);
        const std::uint64_t allSamples = caster.statistics().samples;
        const auto ref = rayCastReference(*volume, *table, p, view, {0, 0, 0});
        const double toRef = psnr(overBackground(rgba, {0, 0, 0}), ref);
        p.interpolation = Interpolation::Linear;
        const auto linearRef = rayCastReference(*volume, *table, p, view, {0, 0, 0});
        INFO("mode " << static_cast<int>(mode) << " pre " << static_cast<int>(cls) << " shade " << shade << ": " << toRef
                     << " dB to the cubic reference, " << psnr(ref, linearRef) << " dB cubic/linear reference");
        CHECK(toRef >= 40.0);
        CHECK(psnr(rgba, noLeap) >= 50.0);
        CHECK(leapSamples < allSamples);
        // Cubic is a different reconstruction: its image is not the linear one.
        CHECK(psnr(ref, linearRef) < 40.0);
      }
    }
  }
}
