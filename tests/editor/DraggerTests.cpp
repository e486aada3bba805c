// Every editor dragger driven by synthesized mouse events: a press on the part, moves, a release;
// the description changes by the expected amount in data units, moves past a restriction slide
// along the limit.
#include "EditorRig.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <catch2/catch.hpp>

using namespace shapetf;
using shapetf::test::EditorRig;

namespace {
// Normalized change of a drag of `px` pixels at zoom `zoom`.
double normalized(const EditorRig& rig, int px, double zoom = 1.0) { return px * rig.worldPerPixel() / zoom; }
// Height change of a drag of `px` pixels (opacity 1 is 0.5 world units high).
double heightOf(const EditorRig& rig, int px) { return px * rig.worldPerPixel() / 0.5; }
} // namespace

TEST_CASE("lower edge points move horizontally only", "[editor][dragger]") {
  EditorRig rig(test::sampleTransferFunction());
  const Trapezoid before = rig.model().trapezoids[0];
  rig.dragPart(0, TrapezoidPart::LowerLeft, SbVec2s(-20, 30));
  Trapezoid t = rig.model().trapezoids[0];
  CHECK(t.lowerLeft == Approx(before.lowerLeft - normalized(rig, 20)).margin(1e-5));
  CHECK(t.height == before.height);
  CHECK(t.upperLeft == before.upperLeft);
  // In data units: 20 px of the 4096-HU range.
  const TransferFunction tf = rig.model();
  CHECK(tf.toDataValue(t.lowerLeft) - tf.toDataValue(before.lowerLeft) ==
        Approx(-normalized(rig, 20) * 4096.0).margin(0.05));
  rig.dragPart(0, TrapezoidPart::LowerRight, SbVec2s(15, -10));
  t = rig.model().trapezoids[0];
  CHECK(t.lowerRight == Approx(before.lowerRight + normalized(rig, 15)).margin(1e-5));
  CHECK(rig.editor->selected.getValue() == 0);
}

TEST_CASE("upper edge points move in x and set the height", "[editor][dragger]") {
  EditorRig rig(test::sampleTransferFunction());
  const Trapezoid before = rig.model().trapezoids[1];
  rig.dragPart(1, TrapezoidPart::UpperLeft, SbVec2s(-10, 40));
  Trapezoid t = rig.model().trapezoids[1];
  CHECK(t.upperLeft == Approx(before.upperLeft - normalized(rig, 10)).margin(1e-5));
  CHECK(t.height == Approx(before.height + heightOf(rig, 40)).margin(1e-5));
  CHECK(t.upperRight == before.upperRight);
  CHECK(rig.editor->selected.getValue() == 1);
  rig.dragPart(1, TrapezoidPart::UpperRight, SbVec2s(12, -60));
  const Trapezoid u = rig.model().trapezoids[1];
  CHECK(u.upperRight == Approx(before.upperRight + normalized(rig, 12)).margin(1e-5));
  CHECK(u.height == Approx(t.height - heightOf(rig, 60)).margin(1e-5));
}

TEST_CASE("slope lines move both of their points horizontally", "[editor][dragger]") {
  EditorRig rig(test::sampleTransferFunction());
  const Trapezoid before = rig.model().trapezoids[0];
  rig.dragPart(0, TrapezoidPart::LeftSlope, SbVec2s(-25, 50));
  Trapezoid t = rig.model().trapezoids[0];
  const double d = normalized(rig, 25);
  CHECK(t.lowerLeft == Approx(before.lowerLeft - d).margin(1e-5));
  CHECK(t.upperLeft == Approx(before.upperLeft - d).margin(1e-5));
  CHECK(t.height == before.height);
  rig.dragPart(0, TrapezoidPart::RightSlope, SbVec2s(30, 0));
  t = rig.model().trapezoids[0];
  CHECK(t.upperRight == Approx(before.upperRight + normalized(rig, 30)).margin(1e-5));
  CHECK(t.lowerRight == Approx(before.lowerRight + normalized(rig, 30)).margin(1e-5));
}

TEST_CASE("the plateau moves the whole trapezoid and its height", "[editor][dragger]") {
  EditorRig rig(test::sampleTransferFunction());
  const Trapezoid before = rig.model().trapezoids[0];
  rig.dragPart(0, TrapezoidPart::Plateau, SbVec2s(40, -30));
  const Trapezoid t = rig.model().trapezoids[0];
  const double d = normalized(rig, 40);
  CHECK(t.lowerLeft == Approx(before.lowerLeft + d).margin(1e-5));
  CHECK(t.upperLeft == Approx(before.upperLeft + d).margin(1e-5));
  CHECK(t.upperRight == Approx(before.upperRight + d).margin(1e-5));
  CHECK(t.lowerRight == Approx(before.lowerRight + d).margin(1e-5));
  CHECK(t.height == Approx(before.height - heightOf(rig, 30)).margin(1e-5));
}

TEST_CASE("a move past a restriction slides along the limit", "[editor][dragger][restriction]") {
  EditorRig rig(test::sampleTransferFunction());
  const Trapezoid before = rig.model().trapezoids[0];
  const SbVec2s start = rig.toPixel(rig.editor->getPartGrabPoint(0, TrapezoidPart::LowerLeft));
  const int toUpperLeft = static_cast<int>((before.upperLeft - before.lowerLeft) / rig.worldPerPixel());
  rig.press(start);
  rig.moveTo(SbVec2s(start[0] + 10, start[1]));
  CHECK(rig.model().trapezoids[0].lowerLeft == Approx(before.lowerLeft + normalized(rig, 10)).margin(1e-5));
  // Into the plateau's base projection: the point stops at the upper-left point's x.
  rig.moveTo(SbVec2s(start[0] + toUpperLeft + 20, start[1]));
  CHECK(rig.model().trapezoids[0].lowerLeft == before.upperLeft);
  const SbVec3f shown = rig.editor->getPartGrabPoint(0, TrapezoidPart::LowerLeft);
  CHECK(shown[0] == Approx(before.upperLeft).margin(1e-5)); // the dragger shows the accepted position
  // Back inside the valid range, the drag goes on.
  rig.moveTo(SbVec2s(start[0] - 5, start[1]));
  CHECK(rig.model().trapezoids[0].lowerLeft == Approx(before.lowerLeft - normalized(rig, 5)).margin(1e-5));
  rig.release(SbVec2s(start[0] - 5, start[1]));
  const Trapezoid t = rig.model().trapezoids[0];

  // Left border of the data range: the slope stops at 0 and keeps its width.
  rig.dragPart(0, TrapezoidPart::LeftSlope, SbVec2s(-400, 0), 1);
  CHECK(rig.model().trapezoids[0].lowerLeft == 0.0f);
  CHECK(rig.model().trapezoids[0].upperLeft == Approx(t.upperLeft - t.lowerLeft).margin(1e-6));
  // Height above 1: clamped to 1, the horizontal part still moves.
  rig.dragPart(0, TrapezoidPart::Plateau, SbVec2s(12, 400), 1);
  CHECK(rig.model().trapezoids[0].height == 1.0f);
  CHECK(rig.model().trapezoids[0].lowerRight == Approx(t.lowerRight + normalized(rig, 12)).margin(1e-5));
  // The case: the upper-left point at height 1, dragged 10 px right and 5 px up.
  const Trapezoid u = rig.model().trapezoids[0];
  rig.dragPart(0, TrapezoidPart::UpperLeft, SbVec2s(10, 5), 1);
  CHECK(rig.model().trapezoids[0].upperLeft == Approx(u.upperLeft + normalized(rig, 10)).margin(1e-5));
  CHECK(rig.model().trapezoids[0].height == 1.0f);
  // Upper-left past upper-right and back: stops where they meet (a tent).
  rig.dragPart(0, TrapezoidPart::UpperLeft, SbVec2s(300, 0), 1);
  CHECK(rig.model().trapezoids[0].upperLeft == rig.model().trapezoids[0].upperRight);
  // At the tent both upper points are under the pointer; the first (upper-left) is taken, and
  // dragged far left it stops at the lower-left point.
  rig.dragPart(0, TrapezoidPart::UpperRight, SbVec2s(-300, 0), 1);
  CHECK(rig.model().trapezoids[0].upperLeft == rig.model().trapezoids[0].lowerLeft);
  CHECK(isValid(rig.model().trapezoids[0]));
}

TEST_CASE("a ramp keeps its right points at the end of the range", "[editor][dragger]") {
  TransferFunction tf = test::sampleTransferFunction();
  tf.trapezoids[1] = toRamp(tf.trapezoids[1]);
  EditorRig rig(tf);
  const Trapezoid before = rig.model().trapezoids[1];
  rig.dragPart(1, TrapezoidPart::UpperRight, SbVec2s(-30, -40));
  const Trapezoid t = rig.model().trapezoids[1];
  CHECK(t.upperRight == 1.0f);
  CHECK(t.lowerRight == 1.0f);
  CHECK(t.height == Approx(before.height - heightOf(rig, 40)).margin(1e-5));
  rig.dragPart(1, TrapezoidPart::Plateau, SbVec2s(-30, 0));
  const Trapezoid u = rig.model().trapezoids[1];
  CHECK(u.lowerLeft == Approx(before.lowerLeft - normalized(rig, 30)).margin(1e-5));
  CHECK(u.upperRight == 1.0f);
  CHECK(u.lowerRight == 1.0f);
}

TEST_CASE("triangle draggers move global colour positions between their neighbours", "[editor][dragger]") {
  EditorRig rig(test::sampleTransferFunction());
  const SbVec2s at = rig.toPixel(rig.editor->getColorPositionGrabPoint(1));
  rig.drag(at, SbVec2s(50, 0));
  const float moved = rig.model().globalColors.positions[1];
  CHECK(moved == Approx(0.5 + normalized(rig, 50)).margin(1e-5));
  // Past the right neighbour (1.0): it stops at the neighbour (a step), like trapezoid points.
  rig.drag(rig.toPixel(rig.editor->getColorPositionGrabPoint(1)), SbVec2s(600, 0), 1);
  CHECK(rig.model().globalColors.positions[1] == 1.0f);
  CHECK(moved < 1.0f);
}

TEST_CASE("a drag at 21x zoom moves a point 21 times less than at 1x", "[editor][dragger][zoom]") {
  EditorRig rig(test::sampleTransferFunction());
  const float start = rig.model().trapezoids[0].lowerLeft;
  rig.dragPart(0, TrapezoidPart::LowerLeft, SbVec2s(-42, 0));
  const double at1 = start - rig.model().trapezoids[0].lowerLeft;
  rig.editor->undo.touch();
  REQUIRE(rig.model().trapezoids[0].lowerLeft == start);
  rig.editor->zoom = 21.0f;
  // Scroll so that the point is visible: the window [s(1-1/21), +1/21] must contain it.
  rig.editor->scroll = (start - 0.02f) / (1.0f - 1.0f / 21.0f);
  rig.dragPart(0, TrapezoidPart::LowerLeft, SbVec2s(-42, 0));
  const double at21 = start - rig.model().trapezoids[0].lowerLeft;
  CHECK(at1 == Approx(normalized(rig, 42)).margin(1e-5));
  CHECK(at21 * 21.0 == Approx(at1).epsilon(1e-3));
}

TEST_CASE("the scroll thumb and the zoom knob set scroll and zoom", "[editor][dragger][zoom]") {
  EditorRig rig(test::sampleTransferFunction());
  rig.drag(rig.toPixel(rig.editor->getZoomGrabPoint()), SbVec2s(40, 0));
  // The zoom track is 0.16 world units for 20 zoom steps.
  const double expectedZoom = 1.0 + 40 * rig.worldPerPixel() * 20.0 / 0.16;
  CHECK(rig.editor->zoom.getValue() == Approx(expectedZoom).epsilon(1e-4));
  const float z = rig.editor->zoom.getValue();
  rig.drag(rig.toPixel(rig.editor->getScrollGrabPoint()), SbVec2s(30, 0));
  const double travel = (layout::kScrollTrackRight - layout::kScrollTrackLeft) * (1.0 - 1.0 / z);
  CHECK(rig.editor->scroll.getValue() == Approx(30 * rig.worldPerPixel() / travel).epsilon(1e-4));
  // Far right: the scroll stops at 1.
  rig.drag(rig.toPixel(rig.editor->getScrollGrabPoint()), SbVec2s(900, 0), 1);
  CHECK(rig.editor->scroll.getValue() == 1.0f);
  rig.drag(rig.toPixel(rig.editor->getZoomGrabPoint()), SbVec2s(900, 0), 1);
  CHECK(rig.editor->zoom.getValue() == 21.0f);
}

TEST_CASE("each drag is one undo step, undo and redo restore exact states", "[editor][undo]") {
  EditorRig rig(test::sampleTransferFunction());
  const TransferFunction s0 = rig.model();
  rig.dragPart(0, TrapezoidPart::Plateau, SbVec2s(13, -7), 6);
  const TransferFunction s1 = rig.model();
  rig.dragPart(1, TrapezoidPart::UpperLeft, SbVec2s(-9, 11), 3);
  const TransferFunction s2 = rig.model();
  REQUIRE(rig.editor->getUndoCount() == 2);
  rig.editor->undo.touch();
  CHECK(rig.model().trapezoids == s1.trapezoids);
  rig.editor->undo.touch();
  CHECK(rig.model().trapezoids == s0.trapezoids);
  rig.editor->redo.touch();
  CHECK(rig.model().trapezoids == s1.trapezoids);
  rig.editor->redo.touch();
  CHECK(rig.model().trapezoids == s2.trapezoids);
  // A press and release without motion records nothing.
  const SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(0, TrapezoidPart::LowerLeft));
  rig.press(at);
  rig.release(at);
  CHECK(rig.editor->getUndoCount() == 2);
}
