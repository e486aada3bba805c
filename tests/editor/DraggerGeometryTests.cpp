// The SoTF draggers on their own: motion through the projector and geometry that is compiled in
// and replaceable from a directory on the SoInput search path.
#include <support/TestSupport.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/draggers/SoTFTriangleDragger.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <unistd.h>
#include <string>

namespace {

void send(SoNode* root, SoEvent& e, SbVec2s at) {
  e.setPosition(at);
  SoHandleEventAction action(SbViewportRegion(512, 512));
  action.setEvent(&e);
  action.apply(root);
}

void dragPixels(SoNode* root, SbVec2s from, SbVec2s to) {
  SoMouseButtonEvent press;
  press.setButton(SoMouseButtonEvent::BUTTON1);
  press.setState(SoButtonEvent::DOWN);
  send(root, press, from);
  SoLocation2Event move;
  send(root, move, SbVec2s((from[0] + to[0]) / 2, (from[1] + to[1]) / 2));
  send(root, move, to);
  SoMouseButtonEvent release;
  release.setButton(SoMouseButtonEvent::BUTTON1);
  release.setState(SoButtonEvent::UP);
  send(root, release, to);
}

// A 2 x 2 unit orthographic view at 512 x 512 pixels: 256 pixels per unit, centre at (256, 256).
SoSeparator* scene(SoNode* dragger) {
  auto* root = new SoSeparator;
  root->ref();
  auto* camera = new SoOrthographicCamera;
  camera->position.setValue(0, 0, 5);
  camera->height = 2.0f;
  root->addChild(camera);
  root->addChild(dragger);
  return root;
}

} // namespace

TEST_CASE("a point dragger follows the pointer in its allowed directions", "[editor][dragger][class]") {
  auto* point = new SoTFPointDragger;
  SoSeparator* root = scene(point);
  dragPixels(root, SbVec2s(256, 256), SbVec2s(320, 288));
  CHECK(point->translation.getValue()[0] == Approx(0.25f).margin(1e-5));
  CHECK(point->translation.getValue()[1] == Approx(0.125f).margin(1e-5));
  point->motion = SoTFDragger::HORIZONTAL;
  dragPixels(root, SbVec2s(320, 288), SbVec2s(256, 352));
  CHECK(point->translation.getValue()[0] == Approx(0.0f).margin(1e-5));
  CHECK(point->translation.getValue()[1] == Approx(0.125f).margin(1e-5));
  // A press away from the handle (beyond its 0.011-unit half size and the pick radius) does nothing.
  dragPixels(root, SbVec2s(100, 100), SbVec2s(200, 200));
  CHECK(point->translation.getValue()[0] == Approx(0.0f).margin(1e-5));
  root->unref();
}

TEST_CASE("a line dragger moves as a whole from a press anywhere on it", "[editor][dragger][class]") {
  auto* line = new SoTFLineDragger;
  line->point0.setValue(-0.5f, -0.5f, 0);
  line->point1.setValue(0.5f, 0.5f, 0);
  line->motion = SoTFDragger::HORIZONTAL;
  SoSeparator* root = scene(line);
  dragPixels(root, SbVec2s(256 + 64, 256 + 64), SbVec2s(256 + 64 + 128, 256));
  CHECK(line->translation.getValue()[0] == Approx(0.5f).margin(1e-5));
  CHECK(line->translation.getValue()[1] == 0.0f);
  root->unref();
}

TEST_CASE("dragger geometry is compiled in under its documented names", "[editor][dragger][class]") {
  auto* kits = new SoSeparator;
  kits->ref();
  kits->addChild(new SoTFPointDragger);
  kits->addChild(new SoTFLineDragger);
  kits->addChild(new SoTFTriangleDragger);
  kits->addChild(new SoTFScrollBarDragger);
  for (const char* name : {"SoTFPointDraggerHandle", "SoTFPointDraggerHandleActive", "SoTFLineDraggerHandle",
                           "SoTFTriangleDraggerHandle", "SoTFScrollBarDraggerHandleActive"}) {
    INFO(name);
    CHECK(SoNode::getByName(name) != nullptr);
  }
  kits->unref();
}

// Run in a child process by the next test: geometry is read once per class, at its first instance.
TEST_CASE("replacement geometry child", "[.geometry-child]") {
  const std::string dir = shapetf::test::makeTempDir("dragger-geometry");
  shapetf::writeFileAtomically(dir + "/SoTFTriangleDragger.iv",
                               "#Inventor V2.1 ascii\n"
                               "DEF SoTFTriangleDraggerHandle Separator { Cube { width 0.123 } }\n"
                               "DEF SoTFTriangleDraggerHandleActive Separator { Cube { width 0.5 } }\n");
  SoInput::addDirectoryFirst(dir.c_str());
  auto* t = new SoTFTriangleDragger;
  t->ref();
  auto* handle = static_cast<SoSeparator*>(SoNode::getByName("SoTFTriangleDraggerHandle"));
  REQUIRE(handle);
  REQUIRE(handle->getNumChildren() == 1);
  REQUIRE(handle->getChild(0)->isOfType(SoCube::getClassTypeId()));
  CHECK(static_cast<SoCube*>(handle->getChild(0))->width.getValue() == 0.123f);
  t->unref();
}

TEST_CASE("dragger geometry is replaced from a directory on the SoInput search path", "[editor][dragger][class]") {
  // The child must be this executable (in the shell, /proc/self/exe would be the shell).
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  REQUIRE(n > 0);
  self[n] = '\0';
  const std::string run = "\"" + std::string(self) + "\" \"replacement geometry child\" > /dev/null 2>&1";
  CHECK(std::system(run.c_str()) == 0);
}

// Run in a child process by the next test: a 3D Studio file where the geometry file is looked for
// would hang Coin's importer; the checked reader refuses it and the compiled-in geometry is used.
TEST_CASE("refused geometry child", "[.geometry-child]") {
  const std::string dir = shapetf::test::makeTempDir("dragger-geometry-3ds");
  shapetf::writeFileAtomically(dir + "/SoTFPointDragger.iv", std::string("MM\x02\x00\x00\x00\x4d\x4d", 9));
  SoInput::addDirectoryFirst(dir.c_str());
  auto* p = new SoTFPointDragger;
  p->ref();
  CHECK(SoNode::getByName("SoTFPointDraggerHandle") != nullptr);
  p->unref();
}

TEST_CASE("a 3D Studio file in place of dragger geometry is refused, not read", "[editor][dragger][class]") {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  REQUIRE(n > 0);
  self[n] = '\0';
  // timeout: a hang fails this test instead of the whole run.
  const std::string run = "timeout 60 \"" + std::string(self) + "\" \"refused geometry child\" > /dev/null 2>&1";
  CHECK(std::system(run.c_str()) == 0);
}
