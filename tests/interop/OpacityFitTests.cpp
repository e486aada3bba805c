// The opacity fit (core/OpacityFit.h) and the exact breakpoints and colour polyline of a TF
// (core/TfBreakpoints.h).
#include <catch2/catch.hpp>

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/OpacityFit.h>
#include <ShapeTF/core/TfBreakpoints.h>

#include <cmath>
#include <random>

using shapetf::fitOpacity;
using shapetf::piecewiseLinearAt;

namespace {

// Largest |max of the primitives - f| over the LUT entries of an n-entry table.
double fitError(const std::vector<shapetf::Trapezoid>& primitives, const std::vector<double>& x,
                const std::vector<double>& y, int n) {
  shapetf::TransferFunction tf;
  tf.trapezoids = primitives;
  shapetf::Lut lut;
  shapetf::sampleLut(tf, n, lut);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(lut.alpha[i] - piecewiseLinearAt(x, y, double(i) / n)));
  return worst;
}

// Value of the polyline through `points` at p (clamped ends, later point at a shared position).
double polylineAt(const std::vector<shapetf::OpacityBreakpoint>& points, double p) {
  std::vector<double> x, y;
  for (const auto& b : points) {
    x.push_back(b.p);
    y.push_back(b.alpha);
  }
  return piecewiseLinearAt(x, y, p);
}

} // namespace

TEST_CASE("piecewiseLinearAt clamps at the ends and takes the later point at a step", "[interop][fit]") {
  const std::vector<double> x{0.2, 0.5, 0.5, 0.8}, y{0.0, 0.4, 1.0, 0.6};
  CHECK(piecewiseLinearAt(x, y, 0.0) == 0.0);
  CHECK(piecewiseLinearAt(x, y, 0.35) == Approx(0.2));
  CHECK(piecewiseLinearAt(x, y, 0.5) == 1.0);
  CHECK(piecewiseLinearAt(x, y, 0.65) == Approx(0.8));
  CHECK(piecewiseLinearAt(x, y, 1.0) == 0.6);
}

TEST_CASE("a trapezoid's own points fit exactly by that one trapezoid", "[interop][fit]") {
  const std::vector<double> x{0.0, 0.2, 0.3, 0.5, 0.6, 1.0}, y{0.0, 0.0, 0.8, 0.8, 0.0, 0.0};
  const auto r = fitOpacity(x, y);
  CHECK(r.exact);
  CHECK(r.withinTolerance);
  REQUIRE(r.primitives.size() == 1);
  const auto& t = r.primitives[0];
  CHECK(t.lowerLeft == Approx(0.2));
  CHECK(t.upperLeft == Approx(0.3));
  CHECK(t.upperRight == Approx(0.5));
  CHECK(t.lowerRight == Approx(0.6));
  CHECK(t.height == Approx(0.8));
  CHECK_FALSE(t.isSimple);
  CHECK(fitError(r.primitives, x, y, 4096) < 1e-5);
}

TEST_CASE("a ramp to the right end and a box from the left end fit exactly", "[interop][fit]") {
  const auto ramp = fitOpacity({0.0, 0.4, 0.7, 1.0}, {0.0, 0.0, 1.0, 1.0});
  CHECK(ramp.exact);
  REQUIRE(ramp.primitives.size() == 1);
  CHECK(ramp.primitives[0].isSimple);
  CHECK(ramp.primitives[0].lowerLeft == Approx(0.4));
  // CT-Air's shape: opaque from the left end, falling to zero.
  const auto air = fitOpacity({0.0, 0.3, 0.5, 1.0}, {0.7, 0.7, 0.0, 0.0});
  CHECK(air.exact);
  REQUIRE(air.primitives.size() == 1);
  CHECK(air.primitives[0].lowerLeft == 0.0f);
  CHECK(air.primitives[0].upperLeft == 0.0f);
  CHECK(air.primitives[0].lowerRight == Approx(0.5));
}

TEST_CASE("two points at one position fit as a step, not a slope", "[interop][fit]") {
  const std::vector<double> x{0.0, 0.5, 0.5, 1.0}, y{0.0, 0.0, 0.5, 0.5};
  const auto r = fitOpacity(x, y);
  CHECK(r.exact);
  REQUIRE(r.primitives.size() == 1);
  CHECK(r.primitives[0].lowerLeft == 0.5f);
  CHECK(r.primitives[0].upperLeft == 0.5f);
  CHECK(r.primitives[0].isSimple);
  const auto box = fitOpacity({0.0, 0.2, 0.2, 0.6, 0.6, 1.0}, {0, 0, 0.3, 0.3, 0, 0});
  CHECK(box.exact);
  REQUIRE(box.primitives.size() == 1);
  CHECK(box.primitives[0].lowerRight == 0.6f);
  CHECK(fitError(box.primitives, {0.0, 0.2, 0.2, 0.6, 0.6, 1.0}, {0, 0, 0.3, 0.3, 0, 0}, 4096) < 1e-5);
}

TEST_CASE("a maximum of two overlapping trapezoids is recognised as exact", "[interop][fit]") {
  // max of [0.1, 0.3, 0.3, 0.5] h 0.6 and [0.2, 0.4, 0.6, 0.8] h 1: the second's rising slope
  // crosses the first's plateau at p = 0.32, the falling slope of the first hides under it.
  const std::vector<double> x{0.0, 0.1, 0.3, 0.32, 0.4, 0.6, 0.8, 1.0}, y{0, 0, 0.6, 0.6, 1, 1, 0, 0};
  const auto r = fitOpacity(x, y);
  CHECK(r.exact);
  CHECK(r.primitives.size() == 2);
  CHECK(fitError(r.primitives, x, y, 4096) < 1e-5);
}

TEST_CASE("a concave rise is fitted within tolerance, not exactly", "[interop][fit]") {
  // Steep to 0.6, then gentle to 0.8: no slope from zero can follow the gentle part.
  const std::vector<double> x{0.0, 0.3, 0.35, 0.6, 1.0}, y{0.0, 0.0, 0.6, 0.8, 0.8};
  const auto r = fitOpacity(x, y);
  CHECK_FALSE(r.exact);
  CHECK(r.withinTolerance);
  CHECK(r.primitives.size() > 2);
  CHECK(r.lowerBound >= 2);
  CHECK(r.lowerBound <= int(r.primitives.size()));
  CHECK(fitError(r.primitives, x, y, 4096) <= 1.0 / 255.0);
  // Coarser tolerance, fewer primitives; a limit too low for the tolerance is reported.
  shapetf::OpacityFitOptions coarse;
  coarse.tolerance = 0.02;
  const auto c = fitOpacity(x, y, coarse);
  CHECK(c.withinTolerance);
  CHECK(c.primitives.size() < r.primitives.size());
  shapetf::OpacityFitOptions few;
  few.maxPrimitives = 2;
  const auto f = fitOpacity(x, y, few);
  CHECK_FALSE(f.withinTolerance);
  CHECK(f.primitives.size() <= 2);
}

TEST_CASE("the fit never lies above f + tolerance, also between grid entries", "[interop][fit]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x{0.0}, y{0.0};
    for (int k = 0; k < 5; ++k) {
      // Every fourth point shares its predecessor's position (a step).
      x.push_back(k % 4 == 3 ? x.back() : std::min(1.0, x.back() + 0.2 * u(rng)));
      y.push_back(u(rng));
    }
    const auto r = fitOpacity(x, y);
    REQUIRE(r.withinTolerance);
    for (int i = 0; i <= 20000; ++i) {
      const double p = i / 20000.0;
      double m = 0.0;
      for (const auto& t : r.primitives) m = std::max(m, double(shapetf::trapezoidAlpha(t, float(p))));
      REQUIRE(m <= piecewiseLinearAt(x, y, p) + 1.0 / 255.0 + 1e-4);
    }
    CHECK(fitError(r.primitives, x, y, 4096) <= 1.0 / 255.0);
  }
}

TEST_CASE("bad fit input is refused", "[interop][fit][errors]") {
  CHECK_THROWS_WITH(fitOpacity({}, {}), Catch::Contains("at least one"));
  CHECK_THROWS_WITH(fitOpacity({0.5, 0.2}, {0, 1}), Catch::Contains("left of its predecessor"));
  CHECK_THROWS_WITH(fitOpacity({0.0, 1.0}, {0, 1.5}), Catch::Contains("outside [0, 1]"));
  shapetf::OpacityFitOptions o;
  o.maxPrimitives = 0;
  CHECK_THROWS_WITH(fitOpacity({0.0, 1.0}, {0, 1}, o), Catch::Contains("outside [1, 256]"));
}

TEST_CASE("opacity breakpoints reproduce the LUT at every entry, steps included", "[interop][breakpoints]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int trial = 0; trial < 30; ++trial) {
    shapetf::TransferFunction tf;
    for (int k = 0; k < 4; ++k) {
      float e[4] = {u(rng), u(rng), u(rng), u(rng)};
      std::sort(e, e + 4);
      shapetf::Trapezoid t;
      t.lowerLeft = e[0];
      t.upperLeft = trial % 3 == 0 ? e[0] : e[1]; // every third a step on the left
      t.upperRight = e[2];
      t.lowerRight = trial % 4 == 0 ? e[2] : e[3];
      t.height = u(rng);
      t.isSimple = k == 3 && trial % 2 == 0;
      if (t.isSimple) t.upperRight = t.lowerRight = 1.0f;
      tf.trapezoids.push_back(t);
    }
    const auto points = shapetf::opacityBreakpoints(tf);
    REQUIRE(points.front().p == 0.0);
    REQUIRE(points.back().p == 1.0);
    for (size_t j = 1; j < points.size(); ++j) REQUIRE(points[j].p > points[j - 1].p);
    shapetf::Lut lut;
    shapetf::sampleLut(tf, 4096, lut);
    for (int i = 0; i < 4096; ++i) REQUIRE(polylineAt(points, i / 4096.0) == Approx(lut.alpha[i]).margin(1e-5));
  }
}

TEST_CASE("the colour polyline is within tolerance of every entry and keeps few points", "[interop][breakpoints]") {
  shapetf::TransferFunction tf;
  shapetf::Trapezoid t;
  t.colors = {{{0, 0, 0}, {0.5f, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5f, 0.5f, 0}, {0, 0, 0}}};
  tf.trapezoids.push_back(t);
  tf.globalColors.positions = {0.0f, 1.0f};
  tf.globalColors.colors = {{0, 0, 1}, {0, 1, 1}};
  shapetf::Lut lut;
  shapetf::sampleLut(tf, 4096, lut);
  const double tol = 0.5 / 255.0;
  const auto c = shapetf::colorPolyline(lut, tol);
  CHECK(c.size() < 20);
  CHECK(c.front().p == 0.0);
  CHECK(c.back().p == 4095.0 / 4096.0);
  size_t seg = 0;
  for (int i = 0; i < 4096; ++i) {
    const double p = i / 4096.0;
    while (seg + 2 < c.size() && c[seg + 1].p <= p) ++seg;
    const double w = (p - c[seg].p) / (c[seg + 1].p - c[seg].p);
    const auto& a = c[seg].color;
    const auto& b = c[seg + 1].color;
    REQUIRE(std::fabs(a.r + (b.r - a.r) * w - lut.colors[i].r) <= tol + 1e-6);
    REQUIRE(std::fabs(a.g + (b.g - a.g) * w - lut.colors[i].g) <= tol + 1e-6);
    REQUIRE(std::fabs(a.b + (b.b - a.b) * w - lut.colors[i].b) <= tol + 1e-6);
  }
}
