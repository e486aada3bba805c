// The 2D editing geometry and restrictions (core/TrapezoidEditing2D.h, core/Editor2DLayout.h,
// core/EditHistory2D.h) in plain C++.
#include <ShapeTF/core/EditHistory2D.h>
#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TrapezoidEditing2D.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace shapetf;
using P = TrapezoidPart;
using K = PlaneHandleKind;

namespace {
Trapezoid2D sample() {
  Trapezoid2D t;
  t.value.lowerLeft = 0.1f;
  t.value.upperLeft = 0.2f;
  t.value.upperRight = 0.3f;
  t.value.lowerRight = 0.4f;
  t.value.height = 0.6f;
  t.gradientLowerLeft = 0.1f;
  t.gradientUpperLeft = 0.2f;
  t.gradientUpperRight = 0.5f;
  t.gradientLowerRight = 0.7f;
  return t;
}
} // namespace

TEST_CASE("plane handles: 17, numbered both ways, corners pair lower with lower and upper with upper", "[core][2d]") {
  for (int i = 0; i < kPlaneHandleCount; ++i) CHECK(planeHandleIndex(planeHandle(i)) == i);
  CHECK(planeHandle(-1) == PlaneHandle{});
  CHECK(planeHandle(kPlaneHandleCount - 1).kind == K::Body);
  CHECK(planeHandleIndex({K::Corner, P::LowerLeft, P::UpperLeft}) == -1);
  CHECK(planeHandle(13) == PlaneHandle{K::Corner, P::UpperRight, P::UpperLeft});
  CHECK(planeHandleName(planeHandle(5)) == "gradient edge gradientUpperLeft");
}

TEST_CASE("projectPlaneHandle moves what each handle grabs, heights stay", "[core][2d]") {
  const Trapezoid2D s = sample();
  Trapezoid2D t = projectPlaneHandle(s, {K::GradientEdge, P::Plateau, P::UpperRight}, 0.3f, 0.1f);
  CHECK(t.value == s.value);
  CHECK(t.gradientUpperRight == Approx(0.6f));
  t = projectPlaneHandle(s, {K::ValueEdge, P::UpperLeft, P::Plateau}, 0.05f, 0.4f);
  CHECK(t.value.upperLeft == Approx(0.25f));
  CHECK(t.value.height == s.value.height);
  CHECK(gradientTrapezoid(t) == gradientTrapezoid(s));
  t = projectPlaneHandle(s, {K::Corner, P::UpperRight, P::UpperLeft}, 0.02f, -0.05f);
  CHECK(t.value.upperRight == Approx(0.32f));
  CHECK(t.gradientUpperLeft == Approx(0.15f));
  CHECK(t.value.height == s.value.height);
  t = projectPlaneHandle(s, {}, -0.05f, 0.1f);
  CHECK(t.value.lowerLeft == Approx(0.05f));
  CHECK(t.value.lowerRight == Approx(0.35f));
  CHECK(t.gradientLowerLeft == Approx(0.2f));
  CHECK(t.gradientLowerRight == Approx(0.8f));
}

TEST_CASE("projectPlaneHandle slides along the limits of each axis on its own", "[core][2d]") {
  const Trapezoid2D s = sample();
  // Past the neighbour on the gradient axis: stops there; the value axis still moves.
  Trapezoid2D t = projectPlaneHandle(s, {K::Corner, P::UpperLeft, P::UpperLeft}, 0.05f, 0.9f);
  CHECK(t.gradientUpperLeft == s.gradientUpperRight);
  CHECK(t.value.upperLeft == Approx(0.25f));
  // The body at the top of the range: the band stops at 1, the value moves on.
  t = projectPlaneHandle(s, {}, 0.1f, 5.0f);
  CHECK(t.gradientLowerRight == 1.0f);
  CHECK(t.gradientLowerLeft == Approx(0.4f));
  CHECK(t.value.lowerLeft == Approx(0.2f));
  // A gradient ramp keeps its right points at 1.
  Trapezoid2D r = s;
  r.gradientUpperRight = r.gradientLowerRight = 1.0f;
  r.gradientIsSimple = true;
  CHECK_FALSE(planeHandleMovesGradient(r, {K::GradientEdge, P::Plateau, P::LowerRight}));
  t = projectPlaneHandle(r, {K::GradientEdge, P::Plateau, P::UpperRight}, 0.0f, -0.3f);
  CHECK(t.gradientUpperRight == 1.0f);
  // Non-finite motions are no motion.
  t = projectPlaneHandle(s, {}, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity());
  CHECK(t == s);
}

TEST_CASE("projectPlaneHandle keeps random valid primitives valid on both axes", "[core][2d]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), d(-1.5f, 1.5f);
  for (int k = 0; k < 3000; ++k) {
    Trapezoid2D t;
    float v[4] = {u(rng), u(rng), u(rng), u(rng)}, g[4] = {u(rng), u(rng), u(rng), u(rng)};
    std::sort(v, v + 4);
    std::sort(g, g + 4);
    t.value.lowerLeft = v[0];
    t.value.upperLeft = v[1];
    t.value.upperRight = v[2];
    t.value.lowerRight = v[3];
    t.gradientLowerLeft = g[0];
    t.gradientUpperLeft = g[1];
    t.gradientUpperRight = g[2];
    t.gradientLowerRight = g[3];
    if (k % 5 == 0) t.value = toRamp(t.value);
    if (k % 7 == 0) {
      t.gradientUpperRight = t.gradientLowerRight = 1.0f;
      t.gradientIsSimple = true;
    }
    REQUIRE(isValid(t));
    const PlaneHandle h = planeHandle(static_cast<int>(rng() % kPlaneHandleCount));
    const Trapezoid2D out = projectPlaneHandle(t, h, d(rng), d(rng));
    INFO(planeHandleName(h) << ": " << describeViolations(checkTrapezoid2D(out)));
    REQUIRE(isValid(out));
    CHECK(out.value.height == t.value.height);
  }
}

TEST_CASE("footprint, band centre and the profile at a gradient position", "[core][2d]") {
  const Trapezoid2D s = sample();
  EditorView view;
  view.zoom = 2.0f;
  view.scroll = 0.0f;
  const Footprint f = footprint(s, view);
  CHECK(f.outer.x0 == Approx(0.2f));
  CHECK(f.outer.x1 == Approx(0.8f));
  CHECK(f.inner.x0 == Approx(0.4f));
  CHECK(f.outer.y0 == Approx(layout::planeY(0.1f)));
  CHECK(f.inner.y1 == Approx(layout::planeY(0.5f)));
  CHECK(layout::planeQ(layout::planeY(0.3f)) == Approx(0.3f));
  CHECK(gradientBandCentre(s) == Approx(0.35f));
  TransferFunction2D tf;
  tf.primitives = {s};
  tf.bitsUsed = 8;
  Trapezoid2D other = s;
  other.value.lowerLeft = 0.35f;
  other.value.upperLeft = 0.5f;
  other.value.upperRight = 0.6f;
  other.value.lowerRight = 0.9f;
  other.gradientLowerLeft = 0.0f;
  other.gradientUpperLeft = 0.0f;
  other.gradientUpperRight = 0.3f;
  other.gradientLowerRight = 0.45f;
  tf.primitives.push_back(other);
  for (float q : {0.0f, 0.15f, 0.35f, 0.6f, 1.0f}) {
    const Lut row = sampleLut(profileAtGradient(tf, q)); // 2^8 entries, entry i at p = i / 256
    REQUIRE(row.size() == 256);
    for (int i = 0; i < 256; ++i) {
      const float p = i / 256.0f;
      const float expected = std::max(trapezoid2DAlpha(tf.primitives[0], p, q), trapezoid2DAlpha(tf.primitives[1], p, q));
      REQUIRE(row.alpha[i] == Approx(expected).margin(1e-5));
    }
  }
}

TEST_CASE("jointHistogramGrey: log grey, empty on bad input", "[core][2d]") {
  const std::vector<float> counts = {0.0f, 1.0f, 99.0f, -5.0f, std::numeric_limits<float>::quiet_NaN(), 9999.0f};
  const auto grey = jointHistogramGrey(counts, 3, 2);
  REQUIRE(grey.size() == 6);
  CHECK(grey[0] == 0);
  CHECK(grey[3] == 0);
  CHECK(grey[4] == 0);
  CHECK(grey[5] == 255);
  CHECK(grey[2] == std::lround(255 * std::log1p(99.0) / std::log1p(9999.0)));
  CHECK(grey[1] == std::lround(255 * std::log(2.0) / std::log1p(9999.0)));
  CHECK(jointHistogramGrey(counts, 2, 2).empty());
  CHECK(jointHistogramGrey(counts, 0, 6).empty());
  CHECK(jointHistogramGrey(std::vector<float>(6, 0.0f), 3, 2).empty());
}

TEST_CASE("EditHistory2D restores both axes, sameTransferFunction2D sees a gradient change", "[core][2d]") {
  TransferFunction2D a;
  a.primitives = {sample()};
  TransferFunction2D b = a;
  b.primitives[0].gradientUpperRight = 0.6f;
  CHECK_FALSE(sameTransferFunction2D(a, b));
  CHECK(sameTransferFunction2D(a, a));
  EditHistory2D h(2);
  h.record(a);
  TransferFunction2D current = b;
  REQUIRE(h.undo(current));
  CHECK(sameTransferFunction2D(current, a));
  REQUIRE(h.redo(current));
  CHECK(sameTransferFunction2D(current, b));
  CHECK_FALSE(h.redo(current));
  h.record(a);
  h.record(b);
  h.record(a);
  CHECK(h.undoCount() == 2);
}
