// SoTFExaminer without GL: keys and mouse drags orbit the camera about the focal point and zoom;
// `interacting` follows the drag; bad fields pass events through with a warning.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/SoTFExaminer.h>

#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>

namespace {

struct Scene {
  explicit Scene(SoCamera* cam) : camera(cam) {
    root = new SoSeparator;
    root->ref();
    examiner = new SoTFExaminer;
    examiner->camera = camera;
    camera->position = SbVec3f(0, 0, 10);
    camera->focalDistance = 10.0f;
    root->addChild(camera);
    root->addChild(examiner);
    root->addChild(new SoCube);
  }
  ~Scene() { root->unref(); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void send(SoEvent& event, short x = 100, short y = 100) {
    event.setPosition(SbVec2s(x, y));
    action.setEvent(&event);
    action.apply(root);
  }
  void key(SoKeyboardEvent::Key k) {
    SoKeyboardEvent e;
    e.setKey(k);
    e.setState(SoButtonEvent::DOWN);
    send(e);
  }
  SbVec3f direction() const {
    SbVec3f d;
    camera->orientation.getValue().multVec(SbVec3f(0, 0, -1), d);
    return d;
  }
  SbVec3f focalPoint() const { return camera->position.getValue() + direction() * camera->focalDistance.getValue(); }

  SoSeparator* root;
  SoCamera* camera;
  SoTFExaminer* examiner;
  SoHandleEventAction action{SbViewportRegion(200, 200)};
};

bool near(const SbVec3f& a, const SbVec3f& b, float eps = 1e-4f) { return (a - b).length() < eps; }

} // namespace

TEST_CASE("SoTFExaminer: arrow keys orbit about the focal point, +/- zoom", "[examiner]") {
  Scene s(new SoOrthographicCamera);
  auto* ortho = static_cast<SoOrthographicCamera*>(s.camera);
  ortho->height = 4.0f;
  s.examiner->rotationStep = 90.0f;
  s.key(SoKeyboardEvent::RIGHT_ARROW);
  CHECK(near(s.camera->position.getValue(), SbVec3f(-10, 0, 0)));
  CHECK(near(s.direction(), SbVec3f(1, 0, 0)));
  CHECK(near(s.focalPoint(), SbVec3f(0, 0, 0)));
  s.key(SoKeyboardEvent::LEFT_ARROW);
  CHECK(near(s.camera->position.getValue(), SbVec3f(0, 0, 10)));
  s.key(SoKeyboardEvent::UP_ARROW);
  CHECK(near(s.focalPoint(), SbVec3f(0, 0, 0)));
  CHECK(std::abs(s.camera->position.getValue()[1]) == Approx(10.0f).margin(1e-3f));
  CHECK(s.action.isHandled());

  s.key(SoKeyboardEvent::EQUAL);
  CHECK(ortho->height.getValue() == Approx(3.2f));
  s.key(SoKeyboardEvent::MINUS);
  CHECK(ortho->height.getValue() == Approx(4.0f));
  s.key(SoKeyboardEvent::A); // not ours: passes through
  CHECK_FALSE(s.action.isHandled());
}

TEST_CASE("SoTFExaminer: a mouse drag orbits by rotationSpeed per pixel and sets interacting", "[examiner]") {
  Scene s(new SoPerspectiveCamera);
  SoMouseButtonEvent press;
  press.setButton(SoMouseButtonEvent::BUTTON1);
  press.setState(SoButtonEvent::DOWN);
  s.send(press, 100, 100);
  CHECK(s.examiner->interacting.getValue() == TRUE);
  SoLocation2Event move;
  s.send(move, 280, 100); // 180 px * 0.5 = 90 degrees
  CHECK(near(s.direction(), SbVec3f(1, 0, 0)));
  CHECK(near(s.focalPoint(), SbVec3f(0, 0, 0)));
  SoMouseButtonEvent release;
  release.setButton(SoMouseButtonEvent::BUTTON1);
  release.setState(SoButtonEvent::UP);
  s.send(release, 280, 100);
  CHECK(s.examiner->interacting.getValue() == FALSE);
  // Without a pressed button a move does nothing.
  s.send(move, 100, 100);
  CHECK(near(s.direction(), SbVec3f(1, 0, 0)));

  // Wheel zoom on a perspective camera: the focal point stays, the distance shrinks.
  SoMouseButtonEvent wheel;
  wheel.setButton(SoMouseButtonEvent::BUTTON4);
  wheel.setState(SoButtonEvent::DOWN);
  s.send(wheel);
  CHECK(s.camera->focalDistance.getValue() == Approx(8.0f));
  CHECK(near(s.focalPoint(), SbVec3f(0, 0, 0)));
}

TEST_CASE("SoTFExaminer: a camera of another type or a zoom factor <= 1 is refused with a warning", "[examiner]") {
  Scene s(new SoOrthographicCamera);
  auto* ortho = static_cast<SoOrthographicCamera*>(s.camera);
  shapetf::test::CoinMessages messages;
  s.examiner->zoomFactor = 0.5f;
  s.key(SoKeyboardEvent::EQUAL);
  CHECK(ortho->height.getValue() == Approx(2.0f)); // SoOrthographicCamera's default, unchanged
  CHECK(messages.contains("zoomFactor"));
  s.examiner->camera = new SoCube;
  s.key(SoKeyboardEvent::LEFT_ARROW);
  CHECK_FALSE(s.action.isHandled());
  CHECK(messages.contains("not an SoCamera"));
  CHECK(near(s.camera->position.getValue(), SbVec3f(0, 0, 10)));
}
