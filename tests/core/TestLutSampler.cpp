// LUT entries against values computed by hand: overlaps, ramps, steps, inactive primitives,
// global colours, empty descriptions. Tables of 16 entries keep the arithmetic checkable:
// entry i stands for p = i / 16.
#include <catch2/catch.hpp>

#include "support/TrapezoidShapes.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <random>

using shapetf::Lut;
using shapetf::Rgb;
using shapetf::TransferFunction;
using shapetf::Trapezoid;
using shapetf::test::makeTrapezoid;

namespace {
Lut sample(const TransferFunction& tf, int n = 16) {
  Lut lut;
  shapetf::sampleLut(tf, n, lut);
  return lut;
}
} // namespace

TEST_CASE("no trapezoids: black and transparent everywhere", "[core][lut]") {
  const Lut lut = sample(TransferFunction{}, 4096);
  REQUIRE(lut.size() == 4096);
  for (int i = 0; i < lut.size(); ++i) {
    REQUIRE(lut.alpha[i] == 0.0f);
    REQUIRE(lut.colors[i] == Rgb{});
  }
}

TEST_CASE("one trapezoid: entry i stands for p = i / N", "[core][lut]") {
  TransferFunction tf;
  tf.trapezoids.push_back(makeTrapezoid(0.25f, 0.5f, 0.5f, 0.75f, 1.0f, {1, 0, 0}));
  const Lut lut = sample(tf);
  const float expected[16] = {0, 0, 0, 0, 0, 0.25f, 0.5f, 0.75f, 1, 0.75f, 0.5f, 0.25f, 0, 0, 0, 0};
  for (int i = 0; i < 16; ++i) {
    INFO("entry " << i);
    CHECK(lut.alpha[i] == Approx(expected[i]).margin(1e-6));
    CHECK(lut.colors[i] == (expected[i] > 0 ? Rgb{1, 0, 0} : Rgb{}));
  }
}

TEST_CASE("the 12-bit CT defaults: entry i is -1024 + i HU", "[core][lut]") {
  TransferFunction tf;
  // A step at 0 HU (p = 0.25) to the end: entries 1024.. are opaque.
  tf.trapezoids.push_back(makeTrapezoid(0.25f, 0.25f, 1.0f, 1.0f, 1.0f));
  const Lut lut = shapetf::sampleLut(tf);
  REQUIRE(lut.size() == 4096);
  CHECK(lut.alpha[1023] == 0.0f);
  CHECK(lut.alpha[1024] == 1.0f);
  CHECK(lut.alpha[4095] == 1.0f);
  CHECK(tf.toDataValue(1024.0f / 4096) == -0.0f);
}

TEST_CASE("overlap: alpha is the maximum, colour the alpha-weighted mean", "[core][lut]") {
  TransferFunction tf;
  tf.trapezoids.push_back(makeTrapezoid(0.0f, 0.5f, 0.5f, 1.0f, 1.0f, {1, 0, 0}));   // tent, red
  tf.trapezoids.push_back(makeTrapezoid(0.25f, 0.25f, 0.75f, 0.75f, 0.5f, {0, 0, 1})); // box, blue, 0.5
  const Lut lut = sample(tf);
  // p = 0.25 (i = 4): tent 0.5, box 0.5 -> alpha 0.5, colour (0.5, 0, 0.5).
  CHECK(lut.alpha[4] == Approx(0.5f));
  CHECK(lut.colors[4].r == Approx(0.5f));
  CHECK(lut.colors[4].b == Approx(0.5f));
  // p = 0.375 (i = 6): tent 0.75, box 0.5 -> alpha 0.75, colour (0.6, 0, 0.4).
  CHECK(lut.alpha[6] == Approx(0.75f));
  CHECK(lut.colors[6].r == Approx(0.6f));
  CHECK(lut.colors[6].b == Approx(0.4f));
  // p = 0.125 (i = 2): only the tent.
  CHECK(lut.alpha[2] == Approx(0.25f));
  CHECK(lut.colors[2] == Rgb{1, 0, 0});
}

TEST_CASE("inactive trapezoids do not enter the LUT", "[core][lut]") {
  TransferFunction tf;
  tf.trapezoids.push_back(makeTrapezoid(0.0f, 0.0f, 1.0f, 1.0f, 1.0f, {0, 1, 0}));
  tf.trapezoids[0].active = false;
  const Lut lut = sample(tf);
  for (int i = 0; i < 16; ++i) CHECK(lut.alpha[i] == 0.0f);
}

TEST_CASE("a ramp covers up to the last entry", "[core][lut]") {
  TransferFunction tf;
  Trapezoid ramp = makeTrapezoid(0.5f, 0.75f, 1.0f, 1.0f, 0.8f);
  ramp.isSimple = true;
  tf.trapezoids.push_back(ramp);
  const Lut lut = sample(tf);
  CHECK(lut.alpha[8] == 0.0f);
  CHECK(lut.alpha[10] == Approx(0.4f));
  CHECK(lut.alpha[12] == Approx(0.8f));
  CHECK(lut.alpha[15] == Approx(0.8f));
}

TEST_CASE("global colours: trapezoids that use them and uncovered entries read the colourbar", "[core][lut]") {
  TransferFunction tf;
  tf.globalColors.positions = {0.0f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {1, 1, 1}};
  Trapezoid t = makeTrapezoid(0.5f, 0.5f, 0.75f, 0.75f, 1.0f, {1, 0, 0});
  t.useGlobalColors = true;
  tf.trapezoids.push_back(t);
  const Lut lut = sample(tf);
  // Covered: p = 0.625 -> grey 0.625 from the bar, not the trapezoid's red.
  CHECK(lut.colors[10].r == Approx(0.625f));
  CHECK(lut.colors[10].g == Approx(0.625f));
  // Uncovered: alpha 0, colour of the bar.
  CHECK(lut.alpha[2] == 0.0f);
  CHECK(lut.colors[2].g == Approx(0.125f));
  // Without useGlobalColors the trapezoid's own colour wins where it covers.
  tf.trapezoids[0].useGlobalColors = false;
  const Lut own = sample(tf);
  CHECK(own.colors[10] == Rgb{1, 0, 0});
  CHECK(own.colors[2].g == Approx(0.125f));
}

TEST_CASE("an invalid trapezoid is sampled as its repaired form", "[core][lut]") {
  TransferFunction broken;
  broken.trapezoids.push_back(makeTrapezoid(0.25f, 0.6f, 0.4f, 0.75f, 1.5f));
  TransferFunction repaired;
  repaired.trapezoids.push_back(shapetf::repairTrapezoid(broken.trapezoids[0]));
  const Lut a = sample(broken, 256);
  const Lut b = sample(repaired, 256);
  CHECK(a.alpha == b.alpha);
  for (float v : a.alpha) CHECK(v <= 1.0f);
}

TEST_CASE("sizes outside [1, 65536] and bad bitsUsed are refused", "[core][lut]") {
  Lut lut;
  CHECK_THROWS_AS(shapetf::sampleLut(TransferFunction{}, 0, lut), shapetf::Error);
  CHECK_THROWS_AS(shapetf::sampleLut(TransferFunction{}, 65537, lut), shapetf::Error);
  TransferFunction tf;
  tf.bitsUsed = 17;
  CHECK_THROWS_WITH(shapetf::sampleLut(tf), Catch::Contains("bitsUsed 17"));
  shapetf::sampleLut(TransferFunction{}, 1, lut);
  CHECK(lut.size() == 1);
}

TEST_CASE("the sampler agrees with trapezoidAlpha/trapezoidColor for one trapezoid", "[core][lut]") {
  TransferFunction tf;
  Trapezoid t = makeTrapezoid(0.2801f, 0.2894f, 0.3005f, 0.3051f, 0.2274f);
  t.colors = {{{0, 0, 0}, {0.5f, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0.5f, 0, 0}, {0, 0, 0}}};
  tf.trapezoids.push_back(t);
  const Lut lut = sample(tf, 4096);
  for (int i = 0; i < 4096; ++i) {
    const float p = static_cast<float>(i) / 4096;
    const float a = shapetf::trapezoidAlpha(t, p);
    REQUIRE(lut.alpha[i] == Approx(a).margin(1e-6));
    if (a > 0) REQUIRE(lut.colors[i].r == Approx(shapetf::trapezoidColor(t, p).r));
  }
}

TEST_CASE("the fast sampler equals a naive per-entry evaluation on random TFs", "[core][lut][property]") {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int round = 0; round < 200; ++round) {
    TransferFunction tf;
    const int count = 1 + round % 6;
    for (int k = 0; k < count; ++k) {
      float e[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
      if (round % 4 == 0) e[1] = e[0]; // steps
      std::sort(e, e + 4);
      Trapezoid t = makeTrapezoid(e[0], e[1], e[2], e[3], unit(rng));
      if (k % 3 == 1) {
        t.isSimple = true;
        t.upperRight = t.lowerRight = 1.0f;
      }
      for (auto& c : t.colors) c = {unit(rng), unit(rng), unit(rng)};
      t.useGlobalColors = k % 4 == 2;
      t.active = k % 5 != 3;
      tf.trapezoids.push_back(t);
    }
    if (round % 2) {
      tf.globalColors.positions = {0.1f, 0.5f, 0.5f, 0.9f};
      tf.globalColors.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    }
    const int n = round % 3 == 0 ? 4096 : 256;
    const Lut lut = sample(tf, n);
    for (int i = 0; i < n; ++i) {
      const float p = static_cast<float>(i) / n;
      float alpha = 0, weight = 0;
      Rgb sum{};
      for (const auto& t : tf.trapezoids) {
        if (!t.active) continue;
        const float a = shapetf::trapezoidAlpha(t, p);
        if (a <= 0) continue;
        const Rgb c = t.useGlobalColors ? shapetf::colorAt(tf.globalColors, p) : shapetf::trapezoidColor(t, p);
        sum = {sum.r + a * c.r, sum.g + a * c.g, sum.b + a * c.b};
        weight += a;
        alpha = std::max(alpha, a);
      }
      const Rgb expected = weight > 0 ? Rgb{sum.r / weight, sum.g / weight, sum.b / weight}
                                      : shapetf::colorAt(tf.globalColors, p);
      INFO("round " << round << " entry " << i);
      REQUIRE(lut.alpha[i] == Approx(alpha).margin(1e-5));
      REQUIRE(lut.colors[i].r == Approx(expected.r).margin(1e-4));
      REQUIRE(lut.colors[i].g == Approx(expected.g).margin(1e-4));
      REQUIRE(lut.colors[i].b == Approx(expected.b).margin(1e-4));
    }
  }
}
