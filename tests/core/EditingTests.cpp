// The editor's rules in plain C++: part motion, restrictions, ramps, new trapezoids, the view
// mapping and ticks, the edit history, colour-position drags.
#include <ShapeTF/core/ColorBarEditing.h>
#include <ShapeTF/core/EditHistory.h>
#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <catch2/catch.hpp>

#include "support/TrapezoidShapes.h"

#include <cmath>

using namespace shapetf;
using shapetf::test::makeTrapezoid;

TEST_CASE("each part moves the way thesis Figure 4.7 shows", "[editing]") {
  const Trapezoid s = makeTrapezoid(0.2f, 0.3f, 0.5f, 0.6f, 0.5f);
  Trapezoid t = movePart(s, TrapezoidPart::LowerLeft, 0.05f, 0.2f);
  CHECK(t.lowerLeft == Approx(0.25f));
  CHECK(t.height == 0.5f); // lower points ignore vertical motion
  t = movePart(s, TrapezoidPart::UpperLeft, -0.05f, 0.2f);
  CHECK(t.upperLeft == Approx(0.25f));
  CHECK(t.height == Approx(0.7f));
  CHECK(t.lowerLeft == 0.2f);
  t = movePart(s, TrapezoidPart::RightSlope, 0.1f, 0.3f);
  CHECK(t.upperRight == Approx(0.6f));
  CHECK(t.lowerRight == Approx(0.7f));
  CHECK(t.height == 0.5f);
  t = movePart(s, TrapezoidPart::Plateau, -0.1f, -0.2f);
  CHECK(t.lowerLeft == Approx(0.1f));
  CHECK(t.lowerRight == Approx(0.5f));
  CHECK(t.height == Approx(0.3f));
}

TEST_CASE("a ramp's right points never move horizontally", "[editing]") {
  const Trapezoid r = toRamp(makeTrapezoid(0.2f, 0.3f, 0.5f, 0.6f, 0.5f));
  CHECK(r.upperRight == 1.0f);
  CHECK(r.lowerRight == 1.0f);
  CHECK(r.lowerLeft == 0.2f);
  CHECK(r.upperLeft == 0.3f);
  CHECK_FALSE(partMovesX(r, TrapezoidPart::UpperRight));
  CHECK(partMovesHeight(r, TrapezoidPart::UpperRight));
  Trapezoid t = movePart(r, TrapezoidPart::Plateau, -0.1f, 0.1f);
  CHECK(t.lowerLeft == Approx(0.1f));
  CHECK(t.upperRight == 1.0f);
  CHECK(t.lowerRight == 1.0f);
  t = movePart(r, TrapezoidPart::LowerRight, -0.3f, 0.0f);
  CHECK(t == r);
  const Trapezoid back = fromRamp(r);
  CHECK_FALSE(back.isSimple);
  CHECK(isValid(back));
  CHECK(back.upperRight == Approx(0.9f)); // mirrors the left slope's width
}

TEST_CASE("dragPart keeps the last valid state when a restriction would break", "[editing]") {
  const Trapezoid s = makeTrapezoid(0.2f, 0.3f, 0.5f, 0.6f, 0.5f);
  Trapezoid current = s;
  REQUIRE(dragPart(current, s, TrapezoidPart::LowerLeft, 0.05f, 0));
  CHECK(current.lowerLeft == Approx(0.25f));
  // Into the plateau's base projection.
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::LowerLeft, 0.15f, 0));
  CHECK(current.lowerLeft == Approx(0.25f));
  // Out of the data range, height outside [0,1], upper-left past upper-right and back.
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::Plateau, -0.25f, 0));
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::Plateau, 0.45f, 0));
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::Plateau, 0, 0.6f));
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::UpperLeft, 0, -0.6f));
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::UpperLeft, 0.25f, 0));
  CHECK_FALSE(dragPart(current, s, TrapezoidPart::UpperRight, -0.25f, 0));
  CHECK(current.lowerLeft == Approx(0.25f));
  CHECK(current.upperLeft == 0.3f);
  // The limits themselves are valid: a tent and a step.
  CHECK(dragPart(current, s, TrapezoidPart::UpperLeft, 0.2f, 0));
  CHECK(current.upperLeft == Approx(0.5f));
  CHECK(dragPart(current, s, TrapezoidPart::Plateau, 0, 0.5f));
  CHECK(current.height == Approx(1.0f));
}

TEST_CASE("a new trapezoid is centred in the visible window", "[editing]") {
  Trapezoid t = newTrapezoidInView(0.0f, 1.0f);
  CHECK(t.lowerLeft == Approx(0.3f));
  CHECK(t.lowerRight == Approx(0.7f));
  CHECK(t.upperLeft == Approx(0.4f));
  CHECK(t.upperRight == Approx(0.6f));
  CHECK(t.height == kNewTrapezoidHeight);
  t = newTrapezoidInView(0.5f, 0.1f);
  CHECK(0.5f * (t.lowerLeft + t.lowerRight) == Approx(0.55f));
  CHECK(t.lowerRight - t.lowerLeft == Approx(0.04f));
  CHECK(isValid(t));
}

TEST_CASE("the view maps zoom and scroll to a window of the range", "[editing][view]") {
  EditorView v;
  v.zoom = 4.0f;
  v.scroll = 1.0f;
  CHECK(v.visibleStart() == Approx(0.75f));
  CHECK(v.toView(0.875f) == Approx(0.5f));
  CHECK(v.toPosition(0.5f) == Approx(0.875f));
  v.scroll = 0.5f;
  CHECK(v.visibleStart() == Approx(0.375f));
  EditorView bad;
  bad.zoom = 30.0f;
  bad.scroll = std::nanf("");
  CHECK(checkView(bad).size() == 2);
  const EditorView fixed = repairView(bad);
  CHECK(fixed.zoom == kMaxZoom);
  CHECK(fixed.scroll == 0.0f);
}

TEST_CASE("axis ticks are round values in the description's units", "[editing][view]") {
  TransferFunction tf; // -1024..3072 HU, 12 bits
  EditorView v;
  auto ticks = axisTicks(tf, AxisUnits::Hounsfield, v);
  REQUIRE(ticks.size() == 5);
  CHECK(ticks.front().label == "-1000");
  CHECK(ticks.back().label == "3000");
  CHECK(ticks[1].position == Approx((0.0 + 1024) / 4096));
  ticks = axisTicks(tf, AxisUnits::Normalized, v);
  CHECK(ticks.front().label == "0.0");
  CHECK(ticks.back().label == "1.0");
  ticks = axisTicks(tf, AxisUnits::Scalar, v);
  CHECK(ticks.front().label == "0");
  CHECK(ticks.back().value == 4000);
  CHECK(toAxisValue(tf, AxisUnits::Scalar, 1.0) == 4096.0);
  // Zoomed 21x: a window of 195 HU gets steps of 50 HU.
  v.zoom = 21.0f;
  v.scroll = 0.5f;
  ticks = axisTicks(tf, AxisUnits::Hounsfield, v);
  REQUIRE(ticks.size() >= 4);
  CHECK(ticks[1].value - ticks[0].value == Approx(50.0));
  for (const auto& t : ticks) {
    CHECK(t.position >= v.visibleStart() - 1e-6f);
    CHECK(t.position <= v.visibleStart() + v.visibleWidth() + 1e-6f);
  }
}

TEST_CASE("undo and redo hand back exact states", "[editing][history]") {
  TransferFunction a, b, c;
  b.trapezoids.push_back(makeTrapezoid(0.1f, 0.2f, 0.3f, 0.4f, 0.5f));
  c = b;
  c.trapezoids[0].height = 0.9f;
  EditHistory h(2);
  TransferFunction current = a;
  h.record(current);
  current = b;
  h.record(current);
  current = c;
  REQUIRE(h.undo(current));
  CHECK(sameTransferFunction(current, b));
  REQUIRE(h.undo(current));
  CHECK(sameTransferFunction(current, a));
  CHECK_FALSE(h.undo(current));
  REQUIRE(h.redo(current));
  REQUIRE(h.redo(current));
  CHECK(sameTransferFunction(current, c));
  CHECK_FALSE(h.redo(current));
  // A new edit clears the redo states; the capacity drops the oldest.
  h.undo(current);
  h.record(current);
  CHECK(h.redoCount() == 0);
  h.record(current);
  CHECK(h.undoCount() == 2);
}

TEST_CASE("colour positions move between their neighbours only", "[editing][colorbar]") {
  ColorBar bar;
  bar.positions = {0.0f, 0.4f, 0.8f};
  bar.colors = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}};
  CHECK(dragColorPosition(bar, 1, 0.4f, 0.2f));
  CHECK(bar.positions[1] == Approx(0.6f));
  CHECK_FALSE(dragColorPosition(bar, 1, 0.4f, 0.5f));
  CHECK(bar.positions[1] == Approx(0.6f));
  CHECK(dragColorPosition(bar, 1, 0.4f, 0.4f)); // equal to the neighbour: a step
  CHECK_FALSE(dragColorPosition(bar, 2, 0.8f, 0.3f));
  CHECK_FALSE(dragColorPosition(bar, 5, 0.0f, 0.0f));
}
