// The restrictions of thesis 4.2.1: checking lists every violation, repairing finds the nearest
// valid trapezoid.
#include <catch2/catch.hpp>

#include "support/TrapezoidShapes.h"

#include <ShapeTF/core/TrapezoidValidity.h>

#include <cmath>
#include <limits>
#include <random>

using shapetf::Trapezoid;

namespace {
Trapezoid make(float ll, float ul, float ur, float lr, float h, bool simple = false) {
  Trapezoid t = shapetf::test::makeTrapezoid(ll, ul, ur, lr, h);
  t.isSimple = simple;
  return t;
}
bool hasField(const std::vector<shapetf::Violation>& v, const std::string& field) {
  for (const auto& x : v)
    if (x.field == field) return true;
  return false;
}
} // namespace

TEST_CASE("valid trapezoids and ramps have no violations", "[core][validity]") {
  CHECK(shapetf::checkTrapezoid(Trapezoid{}).empty());
  CHECK(shapetf::checkTrapezoid(make(0, 0, 1, 1, 0)).empty());
  CHECK(shapetf::checkTrapezoid(make(0.4662f, 0.5451f, 1, 1, 1, true)).empty());
}

TEST_CASE("each broken restriction is listed with its values", "[core][validity]") {
  const auto v = shapetf::checkTrapezoid(make(-0.1f, 0.6f, 0.5f, 1.2f, 1.5f));
  REQUIRE(v.size() == 4);
  CHECK(hasField(v, "lowerLeft"));
  CHECK(hasField(v, "lowerRight"));
  CHECK(hasField(v, "upperRight"));
  CHECK(hasField(v, "height"));
  const std::string text = shapetf::describeViolations(v);
  CHECK(text.find("upperLeft 0.6 > upperRight 0.5") != std::string::npos);
  CHECK(text.find("height 1.5 is outside [0, 1]") != std::string::npos);
}

TEST_CASE("a ramp must end at the right end of the range", "[core][validity]") {
  const auto v = shapetf::checkTrapezoid(make(0.2f, 0.3f, 0.8f, 0.9f, 1.0f, true));
  REQUIRE(v.size() == 1);
  CHECK(v[0].message.find("isSimple") != std::string::npos);
  const Trapezoid r = shapetf::repairTrapezoid(make(0.2f, 0.3f, 0.8f, 0.9f, 1.0f, true));
  CHECK(r.upperRight == 1.0f);
  CHECK(r.lowerRight == 1.0f);
  CHECK(r.lowerLeft == 0.2f);
  CHECK(r.upperLeft == 0.3f);
}

TEST_CASE("NaN and infinite fields are violations and are repaired to finite values", "[core][validity]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Trapezoid t = make(0.2f, nan, 0.6f, std::numeric_limits<float>::infinity(), nan);
  const auto v = shapetf::checkTrapezoid(t);
  CHECK(hasField(v, "upperLeft"));
  CHECK(hasField(v, "lowerRight"));
  CHECK(hasField(v, "height"));
  const Trapezoid r = shapetf::repairTrapezoid(t);
  CHECK(shapetf::isValid(r));
  CHECK(r.lowerLeft == 0.2f);
  CHECK(r.upperLeft == 0.2f);
  CHECK(r.upperRight == 0.6f);
  CHECK(r.lowerRight == 0.6f);
  CHECK(r.height == 0.0f);
}

TEST_CASE("repair is the Euclidean projection onto the ordered positions", "[core][validity]") {
  // upperLeft 0.6 and upperRight 0.4 swap order: the nearest ordered pair is their mean.
  const Trapezoid r = shapetf::repairTrapezoid(make(0.1f, 0.6f, 0.4f, 0.9f, 2.0f));
  CHECK(r.upperLeft == Approx(0.5f));
  CHECK(r.upperRight == Approx(0.5f));
  CHECK(r.lowerLeft == Approx(0.1f));
  CHECK(r.lowerRight == Approx(0.9f));
  CHECK(r.height == 1.0f);
  // Out of the range: clamped.
  const Trapezoid c = shapetf::repairTrapezoid(make(-0.5f, 0.2f, 0.3f, 1.5f, -1.0f));
  CHECK(c.lowerLeft == 0.0f);
  CHECK(c.lowerRight == 1.0f);
  CHECK(c.height == 0.0f);
}

TEST_CASE("repair leaves valid trapezoids alone and always yields a valid one", "[core][validity][property]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-0.5f, 1.5f);
  for (int i = 0; i < 5000; ++i) {
    const Trapezoid t = make(any(rng), any(rng), any(rng), any(rng), any(rng), (i % 3) == 0);
    const Trapezoid r = shapetf::repairTrapezoid(t);
    INFO("case " << i);
    REQUIRE(shapetf::isValid(r));
    REQUIRE(shapetf::repairTrapezoid(r) == r);
    // No valid trapezoid on a small grid around r is nearer to t than r (projection property).
    auto dist = [&](const Trapezoid& a) {
      const float d[4] = {a.lowerLeft - t.lowerLeft, a.upperLeft - t.upperLeft, a.upperRight - t.upperRight,
                          a.lowerRight - t.lowerRight};
      return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + d[3] * d[3];
    };
    if (i % 50 == 0) {
      const float best = dist(r);
      for (int k = 0; k < 200; ++k) {
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        float e[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
        std::sort(e, e + 4);
        Trapezoid other = make(e[0], e[1], e[2], e[3], 0.5f, t.isSimple);
        if (t.isSimple) other.upperRight = other.lowerRight = 1.0f;
        REQUIRE(dist(other) >= best - 1e-5f);
      }
    }
  }
}
