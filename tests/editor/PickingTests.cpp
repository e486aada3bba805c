// Picking under overlapping handles: the handle nearest to the pointer wins (points before lines
// before areas at equal distance), Shift+press cycles through the handles under the pointer.
// At zoom 1 on a 10 px wide trapezoid, each of its seven parts can be grabbed.
#include "EditorRig.h"

#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFViewportGroup.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <Inventor/SbVec4f.h>

#include <set>

using namespace shapetf;
using shapetf::test::EditorRig;

namespace {

// A 10 px wide trapezoid (at zoom 1 in the rig's 960 x 600 viewport) next to a wide one.
TransferFunction narrowTransferFunction(double worldPerPixel, float height) {
  TransferFunction tf = test::sampleTransferFunction();
  Trapezoid t;
  const float px = static_cast<float>(worldPerPixel); // zoom 1: one view unit is the whole range
  t.lowerLeft = 0.5f;
  t.upperLeft = 0.5f + 3 * px;
  t.upperRight = 0.5f + 7 * px;
  t.lowerRight = 0.5f + 10 * px;
  t.height = height;
  tf.trapezoids.push_back(t);
  return tf;
}

void shiftPress(EditorRig& rig, SbVec2s at) {
  SoMouseButtonEvent e;
  e.setButton(SoMouseButtonEvent::BUTTON1);
  e.setState(SoButtonEvent::DOWN);
  e.setShiftDown(TRUE);
  e.setPosition(at);
  SoHandleEventAction action(rig.viewport);
  action.setEvent(&e);
  action.apply(rig.root);
}

} // namespace

TEST_CASE("each of the seven parts of a 10 px wide trapezoid can be grabbed", "[editor][picking]") {
  const double wpp = [] {
    EditorRig probe(test::sampleTransferFunction());
    return probe.worldPerPixel();
  }();
  for (float height : {0.6f, 0.05f}) { // tall, and so low that the top and bottom points overlap
    EditorRig rig(narrowTransferFunction(wpp, height));
    for (int p = 0; p < kTrapezoidPartCount; ++p) {
      const auto part = static_cast<TrapezoidPart>(p);
      INFO("height " << height << ", part " << partName(part));
      const SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(2, part));
      rig.press(at);
      const auto c = rig.editor->getLastPressCandidates();
      REQUIRE(!c.empty());
      CHECK(c.front().first == 2);
      CHECK(c.front().second == part);
      // And the drag moves that part: 3 px to the left.
      const Trapezoid before = rig.model().trapezoids[2];
      rig.moveTo(SbVec2s(at[0] - 3, at[1]));
      rig.release(SbVec2s(at[0] - 3, at[1]));
      const Trapezoid after = rig.model().trapezoids[2];
      const bool llMoved = after.lowerLeft != before.lowerLeft, ulMoved = after.upperLeft != before.upperLeft;
      const bool urMoved = after.upperRight != before.upperRight, lrMoved = after.lowerRight != before.lowerRight;
      switch (part) {
        case TrapezoidPart::LowerLeft: CHECK((llMoved && !ulMoved && !urMoved && !lrMoved)); break;
        case TrapezoidPart::UpperLeft: CHECK((!llMoved && ulMoved && !urMoved && !lrMoved)); break;
        case TrapezoidPart::UpperRight: CHECK((!llMoved && !ulMoved && urMoved && !lrMoved)); break;
        case TrapezoidPart::LowerRight: CHECK((!llMoved && !ulMoved && !urMoved && lrMoved)); break;
        case TrapezoidPart::LeftSlope: CHECK((llMoved && ulMoved && !urMoved && !lrMoved)); break;
        case TrapezoidPart::RightSlope: CHECK((!llMoved && !ulMoved && urMoved && lrMoved)); break;
        case TrapezoidPart::Plateau: CHECK((llMoved && ulMoved && urMoved && lrMoved)); break;
      }
      rig.editor->undo.touch();
    }
  }
}

TEST_CASE("the nearest handle wins, points before lines at equal distance", "[editor][picking]") {
  EditorRig rig(test::sampleTransferFunction());
  // On the upper-left point: the point, the left slope and the plateau all pass through it.
  SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(0, TrapezoidPart::UpperLeft));
  rig.press(at);
  auto c = rig.editor->getLastPressCandidates();
  rig.release(at);
  REQUIRE(c.size() >= 3);
  CHECK(c[0].second == TrapezoidPart::UpperLeft);
  std::set<TrapezoidPart> rest = {c[1].second, c[2].second};
  CHECK(rest == std::set<TrapezoidPart>{TrapezoidPart::LeftSlope, TrapezoidPart::Plateau});
  // 4 px right of it, on the plateau: the plateau (0 px) beats the point (4 px), although the
  // point's square still covers the pointer.
  rig.press(SbVec2s(at[0] + 4, at[1]));
  c = rig.editor->getLastPressCandidates();
  rig.release(SbVec2s(at[0] + 4, at[1]));
  REQUIRE(c.size() >= 2);
  CHECK(c[0].second == TrapezoidPart::Plateau);
  CHECK(c[1].second == TrapezoidPart::UpperLeft);
  // Nothing of the editor under the pointer: no candidates, nothing grabbed.
  rig.press(rig.toPixel(SbVec3f(0.45f, 0.4f, 0)));
  CHECK(rig.editor->getLastPressCandidates().empty());
  rig.release(rig.toPixel(SbVec3f(0.45f, 0.4f, 0)));
}

TEST_CASE("Shift+press at the same place cycles through the handles under the pointer", "[editor][picking]") {
  EditorRig rig(test::sampleTransferFunction());
  const SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(1, TrapezoidPart::UpperRight));
  std::vector<TrapezoidPart> chosen;
  rig.press(at);
  chosen.push_back(rig.editor->getLastPressCandidates().front().second);
  rig.release(at);
  const std::size_t n = rig.editor->getLastPressCandidates().size();
  REQUIRE(n == 3); // the point, the plateau, the right slope
  for (std::size_t i = 0; i < n; ++i) {
    shiftPress(rig, at);
    chosen.push_back(rig.editor->getLastPressCandidates().front().second);
    rig.release(at);
  }
  CHECK(chosen.front() == TrapezoidPart::UpperRight);
  CHECK(std::set<TrapezoidPart>(chosen.begin(), chosen.begin() + 3).size() == 3);
  CHECK(chosen.back() == chosen.front()); // round the cycle
  // The cycled-to part is the one that moves.
  shiftPress(rig, at);
  const TrapezoidPart part = rig.editor->getLastPressCandidates().front().second;
  CHECK(part == chosen[1]);
  CHECK(rig.editor->selectedPart.getValue() == static_cast<int>(part));
  rig.release(at);
}

TEST_CASE("the nearest handle wins also in an offset region of a viewport group", "[editor][picking]") {
  EditorRig rig(test::sampleTransferFunction());
  // The editor in the right part of a 1920 x 800 window, in a 960 x 600 region at (960, 200).
  auto* window = new SoSeparator;
  window->ref();
  auto* group = new SoTFViewportGroup;
  group->regions.set1Value(0, SbVec4f(0.5f, 0.25f, 0.5f, 0.75f));
  group->addChild(rig.editor);
  window->addChild(group);
  const SbViewportRegion full(1920, 800);
  const SbVec2s inRegion = rig.toPixel(rig.editor->getPartGrabPoint(0, TrapezoidPart::UpperLeft));
  const SbVec2s at(static_cast<short>(960 + inRegion[0] + 4), static_cast<short>(200 + inRegion[1]));
  SoMouseButtonEvent e;
  e.setButton(SoMouseButtonEvent::BUTTON1);
  e.setState(SoButtonEvent::DOWN);
  e.setPosition(at);
  SoHandleEventAction press(full);
  press.setEvent(&e);
  press.apply(window);
  const auto c = rig.editor->getLastPressCandidates();
  REQUIRE(c.size() >= 2);
  CHECK(c[0].second == TrapezoidPart::Plateau); // 0 px, the upper-left point is 4 px away
  e.setState(SoButtonEvent::UP);
  SoHandleEventAction release(full);
  release.setEvent(&e);
  release.apply(window);
  window->unref();
}
