// Opacity and colour of a single trapezoid, against values computed by hand.
#include <catch2/catch.hpp>

#include "support/TrapezoidShapes.h"

#include <ShapeTF/core/Trapezoid.h>

using shapetf::Rgb;
using shapetf::Trapezoid;
using shapetf::test::makeTrapezoid;

TEST_CASE("trapezoid alpha is zero outside, linear on the slopes, height on the plateau", "[core][trapezoid]") {
  const Trapezoid t = makeTrapezoid(0.2f, 0.4f, 0.6f, 1.0f, 0.8f);
  CHECK(shapetf::trapezoidAlpha(t, 0.0f) == 0.0f);
  CHECK(shapetf::trapezoidAlpha(t, 0.19f) == 0.0f);
  CHECK(shapetf::trapezoidAlpha(t, 0.2f) == 0.0f);
  CHECK(shapetf::trapezoidAlpha(t, 0.3f) == Approx(0.4f));
  CHECK(shapetf::trapezoidAlpha(t, 0.4f) == Approx(0.8f));
  CHECK(shapetf::trapezoidAlpha(t, 0.5f) == Approx(0.8f));
  CHECK(shapetf::trapezoidAlpha(t, 0.6f) == Approx(0.8f));
  CHECK(shapetf::trapezoidAlpha(t, 0.7f) == Approx(0.6f));
  CHECK(shapetf::trapezoidAlpha(t, 0.9f) == Approx(0.2f));
  CHECK(shapetf::trapezoidAlpha(t, 1.0f) == 0.0f);
}

TEST_CASE("a zero-width slope is a step", "[core][trapezoid]") {
  const Trapezoid box = makeTrapezoid(0.3f, 0.3f, 0.5f, 0.5f, 1.0f);
  CHECK(shapetf::trapezoidAlpha(box, 0.2999f) == 0.0f);
  CHECK(shapetf::trapezoidAlpha(box, 0.3f) == 1.0f);
  CHECK(shapetf::trapezoidAlpha(box, 0.5f) == 1.0f);
  CHECK(shapetf::trapezoidAlpha(box, 0.5001f) == 0.0f);
}

TEST_CASE("a ramp keeps its plateau to the right end", "[core][trapezoid]") {
  Trapezoid ramp = makeTrapezoid(0.4662f, 0.5451f, 1.0f, 1.0f, 1.0f);
  ramp.isSimple = true;
  CHECK(shapetf::trapezoidAlpha(ramp, 1.0f) == 1.0f);
  CHECK(shapetf::trapezoidAlpha(ramp, 0.75f) == 1.0f);
  CHECK(shapetf::trapezoidAlpha(ramp, 0.5f) == Approx((0.5 - 0.4662) / (0.5451 - 0.4662)));
}

TEST_CASE("a tent (single-point plateau) peaks at its tip", "[core][trapezoid]") {
  const Trapezoid tent = makeTrapezoid(0.2f, 0.5f, 0.5f, 0.8f, 0.6f);
  CHECK(shapetf::trapezoidAlpha(tent, 0.5f) == Approx(0.6f));
  CHECK(shapetf::trapezoidAlpha(tent, 0.35f) == Approx(0.3f));
  CHECK(shapetf::trapezoidAlpha(tent, 0.65f) == Approx(0.3f));
}

TEST_CASE("trapezoid colours interpolate between the six anchors", "[core][trapezoid][color]") {
  Trapezoid t = makeTrapezoid(0.2f, 0.4f, 0.6f, 1.0f, 1.0f);
  t.colors = {{{0, 0, 0}, {0.5f, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0.5f, 0}, {0, 0, 0}}};
  const auto anchors = t.colorAnchors();
  CHECK(anchors[1] == Approx(0.3f));
  CHECK(anchors[4] == Approx(0.8f));
  CHECK(shapetf::trapezoidColor(t, 0.1f) == Rgb{0, 0, 0});
  CHECK(shapetf::trapezoidColor(t, 0.25f).r == Approx(0.25f));
  CHECK(shapetf::trapezoidColor(t, 0.35f).r == Approx(0.75f));
  const Rgb mid = shapetf::trapezoidColor(t, 0.5f);
  CHECK(mid.r == Approx(0.5f));
  CHECK(mid.b == Approx(0.5f));
  CHECK(shapetf::trapezoidColor(t, 0.7f).b == Approx(0.5f));
  CHECK(shapetf::trapezoidColor(t, 0.7f).g == Approx(0.25f));
  CHECK(shapetf::trapezoidColor(t, 1.0f) == Rgb{0, 0, 0});
}

TEST_CASE("at a step the point takes the plateau's colour as it takes its opacity", "[core][trapezoid][color]") {
  Trapezoid box = makeTrapezoid(0.3f, 0.3f, 0.5f, 0.5f, 1.0f);
  box.colors = {{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}}};
  CHECK(shapetf::trapezoidColor(box, 0.3f) == Rgb{1, 0, 0});
  CHECK(shapetf::trapezoidColor(box, 0.5f) == Rgb{0, 0, 1});
  CHECK(shapetf::trapezoidColor(box, 0.29f) == Rgb{0, 0, 0});
}
