// SoTFViewportGroup without GL: region arithmetic, invalid regions, event routing to the child
// under the mouse with region-relative positions, and draggers driven inside a region.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFViewportGroup.h>

#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/draggers/SoTranslate1Dragger.h>
#include <Inventor/elements/SoViewportRegionElement.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/misc/SoState.h>
#include <Inventor/nodes/SoEventCallback.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <vector>

namespace {

struct Received {
  int child = -1;
  SbVec2f normalized;
  SbVec2s regionSize;
};

struct Probe {
  int child;
  std::vector<Received>* log;
};

void record(void* data, SoEventCallback* node) {
  auto* probe = static_cast<Probe*>(data);
  const SbViewportRegion& vp = SoViewportRegionElement::get(node->getAction()->getState());
  probe->log->push_back({probe->child, node->getEvent()->getNormalizedPosition(vp), vp.getViewportSizePixels()});
}

SoSeparator* childWith(SoNode* content) {
  auto* sep = new SoSeparator;
  auto* cam = new SoOrthographicCamera;
  cam->height = 4.0f;
  sep->addChild(cam);
  sep->addChild(content);
  return sep;
}

void send(SoNode* root, const SbViewportRegion& vp, SoEvent& event, short x, short y) {
  event.setPosition(SbVec2s(x, y));
  SoHandleEventAction action(vp);
  action.setEvent(&event);
  action.apply(root);
}

} // namespace

TEST_CASE("SoTFViewportGroup: default regions are equal columns, explicit ones scale with the viewport",
          "[viewport]") {
  SoTFViewportGroup* group = new SoTFViewportGroup;
  group->ref();
  group->addChild(new SoSeparator);
  group->addChild(new SoSeparator);
  CHECK(group->regions.getNum() == 0);
  SbViewportRegion full(200, 100);
  SbViewportRegion r;
  REQUIRE(group->getChildViewport(1, full, r));
  CHECK(r.getViewportOriginPixels() == SbVec2s(100, 0));
  CHECK(r.getViewportSizePixels() == SbVec2s(100, 100));

  // A viewport that is itself offset (a group inside a group) offsets its regions.
  full.setViewportPixels(10, 20, 400, 300);
  group->regions.set1Value(0, SbVec4f(0.0f, 0.0f, 1.0f, 0.25f));
  group->regions.set1Value(1, SbVec4f(0.0f, 0.25f, 1.0f, 0.75f));
  REQUIRE(group->getChildViewport(0, full, r));
  CHECK(r.getViewportOriginPixels() == SbVec2s(10, 20));
  CHECK(r.getViewportSizePixels() == SbVec2s(400, 75));
  REQUIRE(group->getChildViewport(1, full, r));
  CHECK(r.getViewportOriginPixels() == SbVec2s(10, 95));
  CHECK(r.getViewportSizePixels() == SbVec2s(400, 225));
  CHECK(group->getChildAt(SbVec2s(50, 94), full) == 0);
  CHECK(group->getChildAt(SbVec2s(50, 95), full) == 1);
  CHECK(group->getChildAt(SbVec2s(5, 95), full) == -1);
  group->unref();
}

TEST_CASE("SoTFViewportGroup: invalid or missing regions hide the child with a warning naming it", "[viewport]") {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(
      "#Inventor V2.1 ascii\nSoTFViewportGroup { regions [ 0 0 0.5 1, 0.6 0 0.5 1 ] Separator {} Separator {} "
      "Separator {} }",
      "regions.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* group = static_cast<SoTFViewportGroup*>(ShapeTF::findFirstNode(root, SoTFViewportGroup::getClassTypeId()));
  REQUIRE(group);
  SbViewportRegion r;
  std::string problem;
  CHECK(group->getChildViewport(0, SbViewportRegion(100, 100), r, &problem));
  CHECK_FALSE(group->getChildViewport(1, SbViewportRegion(100, 100), r, &problem));
  CHECK(problem.find("regions[1]") != std::string::npos);
  CHECK_FALSE(group->getChildViewport(2, SbViewportRegion(100, 100), r, &problem));
  CHECK(problem.find("no region for child 2") != std::string::npos);
  group->regions.set1Value(0, SbVec4f(NAN, 0.0f, 0.5f, 1.0f));
  CHECK_FALSE(group->getChildViewport(0, SbViewportRegion(100, 100), r));

  // Traversal warns once per problem, not once per frame.
  shapetf::test::CoinMessages messages;
  SoKeyboardEvent key;
  for (int i = 0; i < 3; ++i) send(root, SbViewportRegion(100, 100), key, 10, 10);
  SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
  bbox.apply(root);
  bbox.apply(root);
  CHECK(messages.count("regions[1]") == 1);
  CHECK(messages.count("no region for child 2") == 1);
  root->unref();
}

TEST_CASE("SoTFViewportGroup: events go to the child under the mouse, normalized in its region", "[viewport]") {
  std::vector<Received> log;
  Probe left{0, &log}, right{1, &log};
  auto* group = new SoTFViewportGroup;
  group->ref();
  auto* cbLeft = new SoEventCallback;
  auto* cbRight = new SoEventCallback;
  cbLeft->addEventCallback(SoEvent::getClassTypeId(), record, &left);
  cbRight->addEventCallback(SoEvent::getClassTypeId(), record, &right);
  group->addChild(childWith(cbLeft));
  group->addChild(childWith(cbRight));
  const SbViewportRegion window(400, 100);

  SoLocation2Event move;
  send(group, window, move, 300, 25);
  REQUIRE(log.size() == 1);
  CHECK(log[0].child == 1);
  CHECK(group->getLastEventChild() == 1);
  CHECK(log[0].regionSize == SbVec2s(200, 100));
  CHECK(log[0].normalized[0] == Approx(0.5f).margin(0.01f));
  CHECK(log[0].normalized[1] == Approx(0.25f).margin(0.01f));

  SoKeyboardEvent key;
  key.setKey(SoKeyboardEvent::Z);
  key.setState(SoButtonEvent::DOWN);
  send(group, window, key, 50, 75);
  REQUIRE(log.size() == 2);
  CHECK(log[1].child == 0);
  CHECK(log[1].normalized[0] == Approx(0.25f).margin(0.01f));

  // Outside every region (only the left half is laid out now): nobody gets it.
  group->regions.set1Value(0, SbVec4f(0.0f, 0.0f, 0.5f, 1.0f));
  group->regions.set1Value(1, SbVec4f(0.5f, 0.0f, 0.5f, 0.5f));
  send(group, window, move, 300, 75);
  CHECK(log.size() == 2);
  CHECK(group->getLastEventChild() == -1);
  group->unref();
}

TEST_CASE("SoTFViewportGroup: a dragger in the right region moves by region-relative amounts, the other stays",
          "[viewport]") {
  auto* group = new SoTFViewportGroup;
  group->ref();
  auto* leftDragger = new SoTranslate1Dragger;
  auto* rightDragger = new SoTranslate1Dragger;
  group->addChild(childWith(leftDragger));
  group->addChild(childWith(rightDragger));
  // Two 256 x 256 regions; the camera shows 4 units over 256 px, so 64 px are one unit.
  const SbViewportRegion window(512, 256);
  // One action for the whole drag, as a render area keeps one: the grab lives in the action.
  SoHandleEventAction action(window);
  auto sendTo = [&](SoEvent& event, short x, short y) {
    event.setPosition(SbVec2s(x, y));
    action.setEvent(&event);
    action.apply(group);
  };
  SoMouseButtonEvent press;
  press.setButton(SoMouseButtonEvent::BUTTON1);
  press.setState(SoButtonEvent::DOWN);
  sendTo(press, 256 + 128, 128);
  SoLocation2Event move;
  sendTo(move, 256 + 160, 128);
  CHECK(rightDragger->translation.getValue()[0] == Approx(0.5f).margin(0.02f));
  sendTo(move, 256 + 192, 128);
  SoMouseButtonEvent release;
  release.setButton(SoMouseButtonEvent::BUTTON1);
  release.setState(SoButtonEvent::UP);
  sendTo(release, 256 + 192, 128);
  CHECK(rightDragger->translation.getValue()[0] == Approx(1.0f).margin(0.02f));
  CHECK(leftDragger->translation.getValue()[0] == Approx(0.0f).margin(1e-6f));

  // A drag that leaves the region stays with its dragger (it grabs the action's events) until the
  // button is released: 1 + (-64 - 192) / 64 = -3.
  sendTo(press, 256 + 192, 128);
  sendTo(move, 256 + 128, 128);
  sendTo(move, 192, 128);
  sendTo(release, 192, 128);
  CHECK(rightDragger->translation.getValue()[0] == Approx(-3.0f).margin(0.02f));
  CHECK(leftDragger->translation.getValue()[0] == Approx(0.0f).margin(1e-6f));
  sendTo(move, 192, 128);
  CHECK(group->getLastEventChild() == 0);
  group->unref();
}
