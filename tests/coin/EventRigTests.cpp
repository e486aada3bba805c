// shapetf::EventRig (ShapeTF/testing/EventRig.h), the public helper that drives draggers with
// synthesized events: Coin's own draggers follow it as they would follow the mouse.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/testing/EventRig.h>

#include <Inventor/draggers/SoTranslate1Dragger.h>
#include <Inventor/draggers/SoTranslate2Dragger.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

namespace {

SoSeparator* sceneWith(SoNode* dragger) {
  SoSeparator* root = new SoSeparator;
  auto* camera = new SoOrthographicCamera;
  camera->height = 4.0f;
  camera->position = SbVec3f(0, 0, 5);
  root->addChild(camera);
  root->addChild(dragger);
  return root;
}

} // namespace

TEST_CASE("EventRig: a Translate1 dragger dragged 64 px of 512 over a 4-unit view moves 0.5 units", "[eventrig]") {
  auto* dragger = new SoTranslate1Dragger;
  shapetf::EventRig rig(sceneWith(dragger), SbViewportRegion(512, 512));
  const SbVec2s at = rig.toPixel(SbVec3f(0, 0, 0));
  CHECK(at == SbVec2s(256, 256));
  CHECK(rig.toPixel(SbVec3f(1, 0, 0)) == SbVec2s(384, 256));
  REQUIRE(rig.drag(at, SbVec2s(64, 20), 5)); // Translate1 moves along x only
  CHECK(dragger->translation.getValue()[0] == Approx(0.5f).margin(1e-4));
  CHECK(dragger->translation.getValue()[1] == Approx(0.0f).margin(1e-6));
  // Far from the geometry nothing grabs, and nothing moves.
  CHECK_FALSE(rig.drag(SbVec2s(20, 480), SbVec2s(64, 0)));
  CHECK(dragger->translation.getValue()[0] == Approx(0.5f).margin(1e-4));
}

TEST_CASE("EventRig: press, moves and release one by one drive a Translate2 dragger in both axes", "[eventrig]") {
  auto* dragger = new SoTranslate2Dragger;
  shapetf::EventRig rig(sceneWith(dragger), SbViewportRegion(400, 200));
  const SbVec2s at = rig.toPixel(SbVec3f(0, 0, 0));
  CHECK(at == SbVec2s(200, 100));
  REQUIRE(rig.press(at));
  rig.moveTo(SbVec2s(at[0] + 25, at[1]));
  rig.moveTo(SbVec2s(at[0] + 50, at[1] - 25));
  rig.release(SbVec2s(at[0] + 50, at[1] - 25));
  // 200 px for the 4-unit height: 50 px right is 1 unit, 25 px down is -0.5.
  CHECK(dragger->translation.getValue()[0] == Approx(1.0f).margin(1e-4));
  CHECK(dragger->translation.getValue()[1] == Approx(-0.5f).margin(1e-4));
}

TEST_CASE("EventRig: no root or no camera is an error naming what is missing", "[eventrig]") {
  CHECK_THROWS_WITH(shapetf::EventRig(nullptr), Catch::Contains("root"));
  shapetf::EventRig rig(new SoSeparator);
  CHECK_THROWS_WITH(rig.toPixel(SbVec3f(0, 0, 0)), Catch::Contains("no camera"));
  CHECK_FALSE(rig.press(SbVec2s(10, 10)));
  CHECK_FALSE(rig.keyPress(SoKeyboardEvent::A));
}
