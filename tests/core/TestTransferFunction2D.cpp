// The 2D model (value x gradient magnitude, issue 16) and its LUT: the full-range primitive is its
// 1D trapezoid bit for bit, gradient bins stand for their middles, the fast sampler equals a naive
// per-entry evaluation, restrictions hold on each axis, parameter vectors round-trip.
#include <catch2/catch.hpp>

#include "support/TrapezoidShapes.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/LutSampler2D.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidEditing.h>

#include <algorithm>
#include <cmath>
#include <random>

using shapetf::Lut;
using shapetf::Lut2D;
using shapetf::Rgb;
using shapetf::TransferFunction;
using shapetf::TransferFunction2D;
using shapetf::Trapezoid;
using shapetf::Trapezoid2D;
using shapetf::test::makeTrapezoid;

namespace {

void setBand(Trapezoid2D& t, float ll, float ul, float ur, float lr) {
  t.gradientLowerLeft = ll;
  t.gradientUpperLeft = ul;
  t.gradientUpperRight = ur;
  t.gradientLowerRight = lr;
}

// Random 1D TFs of the kind the 1D property test uses: steps, ramps, global colours, inactive
// primitives, now and then an invalid one (repaired by both samplers).
TransferFunction random1D(std::mt19937& rng, int round) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  TransferFunction tf;
  const int count = 1 + round % 6;
  for (int k = 0; k < count; ++k) {
    float e[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
    if (round % 4 == 0) e[1] = e[0];
    std::sort(e, e + 4);
    Trapezoid t = makeTrapezoid(e[0], e[1], e[2], e[3], unit(rng));
    if (k % 3 == 1) {
      t.isSimple = true;
      t.upperRight = t.lowerRight = 1.0f;
    }
    if (round % 7 == 3 && k == 0) std::swap(t.upperLeft, t.upperRight); // invalid: repaired
    for (auto& c : t.colors) c = {unit(rng), unit(rng), unit(rng)};
    t.useGlobalColors = k % 4 == 2;
    t.active = k % 5 != 3;
    tf.trapezoids.push_back(t);
  }
  if (round % 2) {
    tf.globalColors.positions = {0.1f, 0.5f, 0.5f, 0.9f};
    tf.globalColors.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  }
  return tf;
}

} // namespace

TEST_CASE("2D: a full-range primitive is its 1D trapezoid, every gradient row bit for bit", "[core][lut2d]") {
  std::mt19937 rng(16);
  for (int round = 0; round < 40; ++round) {
    const TransferFunction tf1 = random1D(rng, round);
    const TransferFunction2D tf2 = shapetf::toTransferFunction2D(tf1);
    for (const auto& p : tf2.primitives) REQUIRE(shapetf::coversFullGradientRange(p));
    const int n = round == 0 ? 4096 : 256;
    const int m = round == 0 ? 256 : 7;
    Lut lut1;
    shapetf::sampleLut(tf1, n, lut1);
    Lut2D lut2;
    shapetf::sampleLut2D(tf2, n, m, lut2);
    REQUIRE(lut2.size() == n * m);
    int differing = 0;
    for (int g = 0; g < m; ++g) {
      for (int v = 0; v < n; ++v) {
        const int i = lut2.index(v, g);
        if (lut2.alpha[i] != lut1.alpha[v] || !(lut2.colors[i] == lut1.colors[v])) ++differing;
      }
    }
    INFO("round " << round);
    REQUIRE(differing == 0);
  }
}

TEST_CASE("2D: layout g * N + v, gradient entry g stands for q = (g + 0.5) / M", "[core][lut2d]") {
  TransferFunction2D tf;
  Trapezoid2D t = shapetf::fullGradientRange(makeTrapezoid(0.0f, 0.0f, 1.0f, 1.0f, 1.0f, {1, 0, 0}));
  setBand(t, 0.25f, 0.5f, 0.5f, 0.75f); // tent on the gradient axis
  tf.primitives.push_back(t);
  Lut2D lut;
  shapetf::sampleLut2D(tf, 4, 4, lut);
  REQUIRE(lut.valueEntries == 4);
  REQUIRE(lut.gradientEntries == 4);
  // q = 0.125, 0.375, 0.625, 0.875 -> tent 0, 0.5, 0.5, 0.
  const float expected[4] = {0.0f, 0.5f, 0.5f, 0.0f};
  for (int g = 0; g < 4; ++g) {
    CHECK(shapetf::gradientBinPosition(g, 4) == Approx((g + 0.5) / 4));
    for (int v = 0; v < 4; ++v) {
      INFO("v " << v << " g " << g);
      CHECK(lut.alpha[g * 4 + v] == Approx(expected[g]));
      CHECK(lut.colors[g * 4 + v] == (expected[g] > 0 ? Rgb{1, 0, 0} : Rgb{}));
    }
  }
  CHECK(tf.toGradientValue(shapetf::gradientBinPosition(0, 4)) == Approx(125.0f)); // default 0..1000 HU/mm
}

TEST_CASE("2D: opacity is height x value shape x gradient shape, a low-gradient band", "[core][lut2d]") {
  TransferFunction2D tf;
  Trapezoid2D vessel = shapetf::fullGradientRange(makeTrapezoid(0.25f, 0.5f, 0.5f, 0.75f, 0.8f, {1, 0, 0}));
  setBand(vessel, 0.0f, 0.0f, 0.25f, 0.5f); // plateau at low gradients, falling to 0 at q = 0.5
  tf.primitives.push_back(vessel);
  Lut2D lut;
  shapetf::sampleLut2D(tf, 16, 8, lut);
  // v = 8 (p = 0.5): value shape 1; g = 0 (q = 1/16) in the plateau, g = 2 (q = 5/16) on the
  // falling slope (shape (0.5 - 5/16) / 0.25 = 0.75), g >= 4 (q >= 9/16) outside.
  CHECK(lut.alpha[lut.index(8, 0)] == Approx(0.8f));
  CHECK(lut.alpha[lut.index(8, 2)] == Approx(0.8f * 0.75f));
  CHECK(lut.alpha[lut.index(8, 4)] == 0.0f);
  // v = 6 (p = 0.375): value shape 0.5.
  CHECK(lut.alpha[lut.index(6, 2)] == Approx(0.8f * 0.5f * 0.75f));
  CHECK(shapetf::trapezoid2DAlpha(vessel, 0.375f, 5.0f / 16) == Approx(0.8f * 0.5f * 0.75f));
  // A gradient ramp: open towards high gradients.
  Trapezoid2D edge = vessel;
  edge.gradientIsSimple = true;
  setBand(edge, 0.5f, 0.75f, 1.0f, 1.0f);
  REQUIRE(shapetf::isValid(edge));
  CHECK(shapetf::gradientShape(edge, 0.99f) == 1.0f);
  CHECK(shapetf::gradientShape(edge, 0.625f) == Approx(0.5f));
}

TEST_CASE("2D: the fast sampler equals a naive per-entry evaluation on random TFs", "[core][lut2d][property]") {
  std::mt19937 rng(2016);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int round = 0; round < 120; ++round) {
    const TransferFunction tf1 = random1D(rng, round);
    TransferFunction2D tf = shapetf::toTransferFunction2D(tf1);
    for (size_t k = 0; k < tf.primitives.size(); ++k) {
      Trapezoid2D& p = tf.primitives[k];
      float e[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
      if (round % 5 == 0) e[1] = e[0];
      std::sort(e, e + 4);
      setBand(p, e[0], e[1], e[2], e[3]);
      if (k % 4 == 1) {
        p.gradientIsSimple = true;
        p.gradientUpperRight = p.gradientLowerRight = 1.0f;
      }
      if (k % 4 == 3) setBand(p, 0.0f, 0.0f, 1.0f, 1.0f);
      if (round % 9 == 4 && k == 0) std::swap(p.gradientLowerLeft, p.gradientLowerRight); // repaired
    }
    const int n = 64 + 64 * (round % 3);
    const int m = 1 + round % 23;
    Lut2D lut;
    shapetf::sampleLut2D(tf, n, m, lut);
    double alphaError = 0, colorError = 0;
    for (int g = 0; g < m; ++g) {
      const float q = (g + 0.5f) / m;
      for (int v = 0; v < n; ++v) {
        const float p = static_cast<float>(v) / n;
        float alpha = 0, weight = 0;
        Rgb sum{};
        for (const auto& raw : tf.primitives) {
          if (!raw.value.active) continue;
          const Trapezoid2D t = shapetf::repairTrapezoid2D(raw);
          const float a = shapetf::trapezoidAlpha(t.value, p) * shapetf::gradientShape(t, q);
          if (a <= 0) continue;
          const Rgb c = t.value.useGlobalColors ? shapetf::colorAt(tf.globalColors, p)
                                                : shapetf::trapezoidColor(t.value, p);
          sum = {sum.r + a * c.r, sum.g + a * c.g, sum.b + a * c.b};
          weight += a;
          alpha = std::max(alpha, a);
        }
        const Rgb expected = weight > 0 ? Rgb{sum.r / weight, sum.g / weight, sum.b / weight}
                                        : shapetf::colorAt(tf.globalColors, p);
        const int i = lut.index(v, g);
        alphaError = std::max(alphaError, double(std::fabs(lut.alpha[i] - alpha)));
        colorError = std::max({colorError, double(std::fabs(lut.colors[i].r - expected.r)),
                               double(std::fabs(lut.colors[i].g - expected.g)),
                               double(std::fabs(lut.colors[i].b - expected.b))});
      }
    }
    INFO("round " << round << ": " << n << " x " << m);
    REQUIRE(alphaError <= 1e-5);
    REQUIRE(colorError <= 1e-4);
  }
}

TEST_CASE("2D: sizes and bits outside their ranges are refused by value", "[core][lut2d]") {
  Lut2D lut;
  const TransferFunction2D tf;
  CHECK_THROWS_WITH(shapetf::sampleLut2D(tf, 0, 4, lut), Catch::Contains("value entries 0"));
  CHECK_THROWS_WITH(shapetf::sampleLut2D(tf, 16, 0, lut), Catch::Contains("gradient entries 0"));
  CHECK_THROWS_WITH(shapetf::sampleLut2D(tf, 16, 4097, lut), Catch::Contains("gradient entries 4097"));
  CHECK_THROWS_WITH(shapetf::sampleLut2D(tf, 65536, 512, lut), Catch::Contains("above the limit"));
  TransferFunction2D bad;
  bad.bitsUsed = 0;
  CHECK_THROWS_WITH(shapetf::sampleLut2D(bad), Catch::Contains("bitsUsed 0"));
  const Lut2D empty = shapetf::sampleLut2D(tf);
  REQUIRE(empty.size() == 4096 * 256);
  CHECK(std::all_of(empty.alpha.begin(), empty.alpha.end(), [](float a) { return a == 0.0f; }));
}

TEST_CASE("2D: restrictions on each axis name the gradient fields", "[core][tf2d]") {
  Trapezoid2D t = shapetf::fullGradientRange(makeTrapezoid(0.2f, 0.3f, 0.4f, 0.5f, 1.0f));
  REQUIRE(shapetf::isValid(t));
  setBand(t, 0.1f, 0.6f, 0.4f, 0.9f);
  auto v = shapetf::checkTrapezoid2D(t);
  REQUIRE(v.size() == 1);
  CHECK(v[0].field == "gradientUpperRight");
  CHECK(v[0].message == "gradientUpperLeft 0.6 > gradientUpperRight 0.4");
  setBand(t, 0.0f, 0.0f, 1.0f, 1.2f);
  v = shapetf::checkTrapezoid2D(t);
  REQUIRE(v.size() == 1);
  CHECK(v[0].message == "gradientLowerRight 1.2 is outside [0, 1]");
  setBand(t, 0.0f, 0.2f, 0.6f, 0.8f);
  t.gradientIsSimple = true;
  v = shapetf::checkTrapezoid2D(t);
  REQUIRE(v.size() == 1);
  CHECK_THAT(v[0].message, Catch::StartsWith("a gradient ramp (gradientIsSimple) needs gradientUpperRight = "
                                              "gradientLowerRight = 1"));
  const Trapezoid2D r = shapetf::repairTrapezoid2D(t);
  CHECK(shapetf::isValid(r));
  CHECK(r.gradientUpperRight == 1.0f);
  CHECK(r.gradientLowerRight == 1.0f);
  CHECK(r.value == t.value);
  // Both axes at once: value violations first, with the 1D names.
  t.value.height = 2.0f;
  setBand(t, std::nanf(""), 0.2f, 0.6f, 0.8f);
  t.gradientIsSimple = false;
  v = shapetf::checkTrapezoid2D(t);
  REQUIRE(v.size() == 2);
  CHECK(v[0].field == "height");
  CHECK(v[1].field == "gradientLowerLeft");
  CHECK_THAT(v[1].message, Catch::Contains("not a finite number"));
}

TEST_CASE("2D: gradient ranges must be finite, non-empty, ordered, not negative", "[core][tf2d]") {
  CHECK(shapetf::checkGradientRange(0, 1000).empty());
  CHECK_THAT(shapetf::checkGradientRange(5, 5), Catch::Contains("5 .. 5 HU/mm is empty"));
  CHECK_THAT(shapetf::checkGradientRange(900, 100), Catch::Contains("reversed"));
  CHECK_THAT(shapetf::checkGradientRange(0, std::nanf("")), Catch::Contains("not finite"));
  CHECK_THAT(shapetf::checkGradientRange(-1, 10), Catch::Contains("below 0"));
  CHECK_THROWS_WITH(shapetf::toTransferFunction2D(TransferFunction{}, 10, 10), Catch::Contains("empty"));
}

TEST_CASE("2D: the parameter vector is the 1D five then the four gradient positions", "[core][tf2d]") {
  TransferFunction2D tf;
  Trapezoid2D a = shapetf::fullGradientRange(makeTrapezoid(0.1f, 0.2f, 0.3f, 0.4f, 0.5f));
  setBand(a, 0.05f, 0.15f, 0.25f, 0.35f);
  tf.primitives = {a, shapetf::fullGradientRange(makeTrapezoid(0.6f, 0.7f, 0.8f, 0.9f, 1.0f))};
  const std::vector<float> params = shapetf::parameterVector(tf);
  const std::vector<float> expected = {0.1f, 0.4f, 0.2f, 0.3f, 0.5f, 0.05f, 0.35f, 0.15f, 0.25f,
                                       0.6f, 0.9f, 0.7f, 0.8f, 1.0f, 0.0f,  1.0f,  0.0f,  1.0f};
  CHECK(params == expected);
  TransferFunction2D copy = tf;
  for (auto& p : copy.primitives) p = shapetf::fullGradientRange(Trapezoid{});
  copy.primitives[0].value.tissue = "vessels";
  shapetf::setParameterVector(copy, params);
  CHECK(shapetf::parameterVector(copy) == expected);
  CHECK(copy.primitives[0].value.tissue == "vessels"); // labels stay
  const TransferFunction2D before = copy;
  std::vector<float> shortVector(params.begin(), params.begin() + 10);
  CHECK_THROWS_WITH(shapetf::setParameterVector(copy, shortVector),
                    Catch::Contains("has 10 entries") && Catch::Contains("2 primitives needs 18"));
  CHECK_THROWS_WITH(shapetf::setParameterVector(copy, std::vector<float>(10, 0.5f)),
                    Catch::Contains("length of a 1D vector"));
  std::vector<float> withNan = params;
  withNan[13] = std::nanf("");
  CHECK_THROWS_WITH(shapetf::setParameterVector(copy, withNan),
                    Catch::Contains("entry 13 (primitive 1) is not a finite number"));
  CHECK(copy.primitives == before.primitives); // refused vectors change nothing
}

TEST_CASE("2D: conversion from 1D keeps everything and the value axis gives it back", "[core][tf2d]") {
  TransferFunction tf1;
  Trapezoid t = makeTrapezoid(0.4662f, 0.5451f, 1.0f, 1.0f, 1.0f);
  t.isSimple = true;
  t.tissue = "bone";
  tf1.trapezoids = {t, makeTrapezoid(0.28f, 0.29f, 0.30f, 0.305f, 0.23f, {1, 0, 0})};
  tf1.globalColors.positions = {0.0f, 1.0f};
  tf1.globalColors.colors = {{0, 0, 0}, {1, 1, 1}};
  tf1.dataMin = -1000;
  tf1.dataMax = 3000;
  tf1.bitsUsed = 10;
  const TransferFunction2D tf2 = shapetf::toTransferFunction2D(tf1, 0, 500);
  CHECK(tf2.gradientMin == 0);
  CHECK(tf2.gradientMax == 500);
  CHECK(tf2.bitsUsed == 10);
  const TransferFunction back = shapetf::valueAxis(tf2);
  CHECK(back.trapezoids == tf1.trapezoids);
  CHECK(back.globalColors.colors == tf1.globalColors.colors);
  CHECK(back.dataMin == tf1.dataMin);
  CHECK(shapetf::primitiveTissues(tf2) == std::vector<std::string>{"bone", ""});
}

TEST_CASE("2D: the 1D drag rules work on the gradient axis through gradientTrapezoid()", "[core][tf2d][editing]") {
  Trapezoid2D t = shapetf::fullGradientRange(makeTrapezoid(0.2f, 0.3f, 0.4f, 0.5f, 0.8f));
  setBand(t, 0.0f, 0.0f, 0.25f, 0.4f);
  // Drag the band's upper right point far right: it stops at gradientLowerRight (the limit of
  // thesis 4.2.1), the value axis is untouched and the gradient height stays 1.
  const Trapezoid dragged =
      shapetf::projectPart(shapetf::gradientTrapezoid(t), shapetf::TrapezoidPart::UpperRight, 0.5f, 0.0f);
  Trapezoid2D moved = t;
  shapetf::setGradientTrapezoid(moved, dragged);
  CHECK(moved.gradientUpperRight == Approx(0.4f));
  CHECK(moved.gradientLowerRight == Approx(0.4f));
  CHECK(moved.value == t.value);
  CHECK(shapetf::isValid(moved));
  CHECK(dragged.height == 1.0f);
  // The whole band moved left stops at 0.
  const Trapezoid shifted =
      shapetf::projectPart(shapetf::gradientTrapezoid(t), shapetf::TrapezoidPart::Plateau, -0.3f, 0.0f);
  CHECK(shifted.lowerLeft == 0.0f);
  CHECK(shifted.lowerRight == Approx(0.4f));
}
