// The 2D plane's draggers (issue 16) driven by synthesized mouse events: every gradient edge as a
// line and through its corner points, the value edges, the body; restrictions slide along their
// limit; the 1D profile follows the selected band; undo restores both axes.
#include "EditorRig2D.h"

#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <catch2/catch.hpp>

#include <string>

using namespace shapetf;
using shapetf::test::EditorRig2D;

namespace {

using P = TrapezoidPart;
using K = PlaneHandleKind;

float gradientAt(const Trapezoid2D& t, P p) {
  switch (p) {
    case P::LowerLeft: return t.gradientLowerLeft;
    case P::UpperLeft: return t.gradientUpperLeft;
    case P::UpperRight: return t.gradientUpperRight;
    default: return t.gradientLowerRight;
  }
}

float valueAt(const Trapezoid2D& t, P p) {
  switch (p) {
    case P::LowerLeft: return t.value.lowerLeft;
    case P::UpperLeft: return t.value.upperLeft;
    case P::UpperRight: return t.value.upperRight;
    default: return t.value.lowerRight;
  }
}

// Normalized change of a drag of `px` pixels on each axis (the plane is 0.5 world units high).
double dp(const EditorRig2D& rig, int px) { return px * rig.worldPerPixel(); }
double dq(const EditorRig2D& rig, int px) { return px * rig.worldPerPixel() / 0.5; }

} // namespace

TEST_CASE("2D: each gradient edge line moves its gradient position alone", "[editor][dragger][2d]") {
  for (P edge : {P::LowerLeft, P::UpperLeft, P::UpperRight, P::LowerRight}) {
    INFO("gradient edge " << partName(edge));
    EditorRig2D rig(test::sampleTransferFunction2D());
    rig.editor->selected = 0;
    const Trapezoid2D before = rig.model().primitives[0];
    rig.dragPlane(0, {K::GradientEdge, P::Plateau, edge}, SbVec2s(9, 12));
    const Trapezoid2D t = rig.model().primitives[0];
    CHECK(gradientAt(t, edge) == Approx(gradientAt(before, edge) + dq(rig, 12)).margin(1e-5));
    CHECK(t.value == before.value); // vertical motion only
    for (P other : {P::LowerLeft, P::UpperLeft, P::UpperRight, P::LowerRight})
      if (other != edge) CHECK(gradientAt(t, other) == gradientAt(before, other));
    CHECK(rig.editor->getUndoCount() == 1);
  }
}

TEST_CASE("2D: each corner point moves a value and a gradient position", "[editor][dragger][2d]") {
  for (int i = 8; i < 16; ++i) {
    const PlaneHandle h = planeHandle(i);
    INFO(planeHandleName(h));
    EditorRig2D rig(test::sampleTransferFunction2D());
    rig.editor->selected = 0;
    const Trapezoid2D before = rig.model().primitives[0];
    rig.dragPlane(0, h, SbVec2s(-10, -8));
    const Trapezoid2D t = rig.model().primitives[0];
    CHECK(valueAt(t, h.valueEdge) == Approx(valueAt(before, h.valueEdge) - dp(rig, 10)).margin(1e-5));
    CHECK(gradientAt(t, h.gradientEdge) == Approx(gradientAt(before, h.gradientEdge) - dq(rig, 8)).margin(1e-5));
    CHECK(t.value.height == before.value.height);
    CHECK(isValid(t));
  }
}

TEST_CASE("2D: value edge lines in the plane move one value position as the 1D points do", "[editor][dragger][2d]") {
  for (P edge : {P::LowerLeft, P::UpperLeft, P::UpperRight, P::LowerRight}) {
    INFO("value edge " << partName(edge));
    EditorRig2D rig(test::sampleTransferFunction2D());
    rig.editor->selected = 0;
    const Trapezoid2D before = rig.model().primitives[0];
    rig.dragPlane(0, {K::ValueEdge, edge, P::Plateau}, SbVec2s(6, 25));
    const Trapezoid2D t = rig.model().primitives[0];
    CHECK(valueAt(t, edge) == Approx(valueAt(before, edge) + dp(rig, 6)).margin(1e-5));
    CHECK(gradientTrapezoid(t) == gradientTrapezoid(before)); // horizontal motion only
    CHECK(t.value.height == before.value.height);
  }
}

TEST_CASE("2D: a press on a body selects its primitive and drags it on both axes", "[editor][dragger][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  rig.editor->selected = 0;
  const Trapezoid2D before = rig.model().primitives[1];
  rig.dragPlane(1, {}, SbVec2s(-15, 10));
  CHECK(rig.editor->selected.getValue() == 1);
  const Trapezoid2D t = rig.model().primitives[1];
  CHECK(t.value.lowerLeft == Approx(before.value.lowerLeft - dp(rig, 15)).margin(1e-5));
  CHECK(t.value.lowerRight == Approx(before.value.lowerRight - dp(rig, 15)).margin(1e-5));
  // B's band starts at gradient 0: moving it up is free.
  CHECK(t.gradientUpperRight == Approx(before.gradientUpperRight + dq(rig, 10)).margin(1e-5));
  CHECK(t.gradientLowerLeft == Approx(dq(rig, 10)).margin(1e-5));
  // Dragged down past 0 it slides along the bottom: the band stays at 0 while the value follows.
  rig.dragPlane(1, {}, SbVec2s(20, -200));
  const Trapezoid2D u = rig.model().primitives[1];
  CHECK(u.gradientLowerLeft == 0.0f);
  CHECK(u.gradientLowerRight == Approx(before.gradientLowerRight).margin(1e-5));
  CHECK(u.value.lowerLeft == Approx(t.value.lowerLeft + dp(rig, 20)).margin(1e-5));
}

TEST_CASE("2D: a gradient edge dragged past its neighbour stops at it, the other axis moves", "[editor][dragger][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  rig.editor->selected = 0;
  rig.dragPlane(0, {K::GradientEdge, P::Plateau, P::UpperLeft}, SbVec2s(0, 300));
  Trapezoid2D t = rig.model().primitives[0];
  CHECK(t.gradientUpperLeft == t.gradientUpperRight);
  CHECK(isValid(t));
  // A corner pushed beyond the range's top on the gradient axis still moves its value edge.
  const Trapezoid2D before = t;
  rig.dragPlane(0, planeHandle(11), SbVec2s(-12, 400)); // lowerRight with gradientLowerRight
  t = rig.model().primitives[0];
  CHECK(t.gradientLowerRight == 1.0f);
  CHECK(t.value.lowerRight == Approx(before.value.lowerRight - dp(rig, 12)).margin(1e-5));
  CHECK(isValid(t));
}

TEST_CASE("2D: undo and redo restore both axes of every primitive", "[editor][dragger][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  const TransferFunction2D start = rig.model();
  rig.editor->selected = 0;
  rig.dragPlane(0, {K::GradientEdge, P::Plateau, P::LowerRight}, SbVec2s(0, 20));
  rig.dragPart(1, P::Plateau, SbVec2s(15, -20)); // the 1D view: value and height
  rig.dragPlane(1, {}, SbVec2s(5, 30));
  const TransferFunction2D edited = rig.model();
  REQUIRE(rig.editor->getUndoCount() == 3);
  for (int i = 0; i < 3; ++i) rig.editor->undo.touch();
  CHECK(rig.model().primitives == start.primitives);
  CHECK(rig.editor->getRedoCount() == 3);
  for (int i = 0; i < 3; ++i) rig.editor->redo.touch();
  CHECK(rig.model().primitives == edited.primitives);
}

TEST_CASE("2D: the 1D view's curve is the profile at the selected primitive's gradient band", "[editor][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  const TransferFunction2D tf = rig.model();
  // B's plateau at p = 0.7; with A selected the profile is taken at A's band centre q = 0.35,
  // where B's gradient shape is (0.45 - 0.35) / 0.15.
  rig.editor->selected = 0;
  rig.hover(SbVec3f(0.7f, 0.1f, 0.0f));
  CHECK(rig.editor->pointerInside.getValue());
  CHECK(rig.editor->pointerOpacity.getValue() == Approx(0.8 * (0.45 - 0.35) / 0.15).margin(2e-3));
  rig.editor->selected = 1; // B's own band centre 0.15: its full height
  rig.hover(SbVec3f(0.7f, 0.12f, 0.0f));
  CHECK(rig.editor->pointerOpacity.getValue() == Approx(0.8).margin(1e-4));
}

TEST_CASE("2D: a new trapezoid covers the whole gradient range, removal and undo restore", "[editor][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  rig.editor->addTrapezoid.touch();
  const TransferFunction2D tf = rig.model();
  REQUIRE(tf.primitives.size() == 3);
  CHECK(coversFullGradientRange(tf.primitives[2]));
  CHECK(rig.editor->selected.getValue() == 2);
  rig.editor->removeSelected.touch();
  CHECK(rig.model().primitives.size() == 2);
  rig.editor->undo.touch();
  rig.editor->undo.touch();
  CHECK(rig.model().primitives == test::sampleTransferFunction2D().primitives);
}

TEST_CASE("2D: zoom acts on the plane's value axis, not on its gradient axis", "[editor][dragger][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  rig.editor->zoom = 3.0f;
  rig.editor->scroll = 0.0f; // the window 0 .. 1/3 holds primitive A
  rig.editor->selected = 0;
  const Trapezoid2D before = rig.model().primitives[0];
  rig.dragPlane(0, planeHandle(12), SbVec2s(9, 10)); // inner corner upperLeft / gradientUpperLeft
  const Trapezoid2D t = rig.model().primitives[0];
  CHECK(t.value.upperLeft == Approx(before.value.upperLeft + dp(rig, 9) / 3.0).margin(1e-5));
  CHECK(t.gradientUpperLeft == Approx(before.gradientUpperLeft + dq(rig, 10)).margin(1e-5));
  // The footprint is drawn at view x: the grab point of the value edge lowerLeft at (0.1 - 0) * 3.
  CHECK(rig.editor->getPlaneGrabPoint(0, {K::ValueEdge, P::LowerLeft, P::Plateau})[0] == Approx(0.3f));
}

TEST_CASE("2D: over the plane the read-outs give the 2D opacity and the gradient", "[editor][2d]") {
  EditorRig2D rig(test::sampleTransferFunction2D());
  rig.editor->selected = 0;
  rig.hover(SbVec3f(0.7f, layout::planeY(0.15f), 0.0f)); // B's inner rectangle
  CHECK(rig.editor->pointerInside.getValue());
  CHECK(rig.editor->pointerOpacity.getValue() == Approx(0.8).margin(1e-4));
  // The pointer lands on a whole pixel: about 150 HU/mm, give or take one pixel's 5 HU/mm.
  const std::string text = rig.editor->readout.getValue().getString();
  INFO(text);
  CHECK((text.find("gradient 14") != std::string::npos || text.find("gradient 15") != std::string::npos));
  CHECK(text.find(" HU/mm") != std::string::npos);
  rig.hover(SbVec3f(0.7f, layout::planeY(0.6f), 0.0f)); // above B's band, outside A's values
  CHECK(rig.editor->pointerOpacity.getValue() == 0.0f);
  rig.hover(SbVec3f(0.25f, layout::planeY(0.35f) + 0.01f, 0.0f)); // A's inner rectangle
  CHECK(rig.editor->pointerOpacity.getValue() == Approx(0.6).margin(1e-4));
  rig.hover(SbVec3f(0.5f, 0.5f * (layout::kPlaneBottom + 0.56f), 0.0f)); // between the views
  CHECK_FALSE(rig.editor->pointerInside.getValue());
}
