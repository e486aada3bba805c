// Offscreen rendering with no X display: a plain Coin scene rendered through the EGL callbacks.
#include <catch2/catch.hpp>

#include <ShapeTF/render/HeadlessGL.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTranslation.h>

#include <string>

namespace {

struct Pixel {
  int r, g, b;
};

Pixel pixelAt(const unsigned char* buffer, int width, int x, int y) {
  const unsigned char* p = buffer + 3 * (y * width + x);
  return {p[0], p[1], p[2]};
}

// A red square on the left half, a green one on the right, blue background; 4 x 2 units seen by a
// 4 x 2 orthographic camera at 64 x 32 pixels, so each unit is 16 pixels.
SoSeparator* makeScene() {
  auto* root = new SoSeparator;
  root->ref();
  auto* camera = new SoOrthographicCamera;
  camera->position.setValue(0, 0, 5);
  camera->height = 2.0f;
  camera->aspectRatio = 2.0f;
  root->addChild(camera);
  auto* lightModel = new SoLightModel;
  lightModel->model = SoLightModel::BASE_COLOR;
  root->addChild(lightModel);
  auto* red = new SoSeparator;
  auto* redColor = new SoBaseColor;
  redColor->rgb.setValue(1, 0, 0);
  auto* left = new SoTranslation;
  left->translation.setValue(-1, 0, 0);
  auto* redCube = new SoCube;
  redCube->width = 1;
  redCube->height = 1;
  red->addChild(redColor);
  red->addChild(left);
  red->addChild(redCube);
  root->addChild(red);
  auto* green = new SoSeparator;
  auto* greenColor = new SoBaseColor;
  greenColor->rgb.setValue(0, 1, 0);
  auto* right = new SoTranslation;
  right->translation.setValue(1, 0, 0);
  auto* greenCube = new SoCube;
  greenCube->width = 1;
  greenCube->height = 1;
  green->addChild(greenColor);
  green->addChild(right);
  green->addChild(greenCube);
  root->addChild(green);
  return root;
}

} // namespace

TEST_CASE("enableHeadlessRendering is idempotent and gives the same answer twice", "[headless]") {
  std::string first, second;
  const bool a = ShapeTF::enableHeadlessRendering(&first);
  const bool b = ShapeTF::enableHeadlessRendering(&second);
  CHECK(a == b);
  CHECK(first == second);
  REQUIRE(a); // this machine has Mesa's EGL; the message says why if not
  INFO(first);
}

TEST_CASE("SoOffscreenRenderer draws a Coin scene through EGL with exact colours", "[headless]") {
  std::string error;
  REQUIRE(ShapeTF::enableHeadlessRendering(&error));
  SoSeparator* root = makeScene();
  const int width = 64, height = 32;
  SoOffscreenRenderer renderer{SbViewportRegion(width, height)};
  renderer.setComponents(SoOffscreenRenderer::RGB);
  renderer.setBackgroundColor(SbColor(0, 0, 1));
  REQUIRE(renderer.render(root));
  const unsigned char* buffer = renderer.getBuffer();
  REQUIRE(buffer != nullptr);
  // Rows from the bottom. Red square covers x 8..23, green 40..55, y 8..23.
  const Pixel red = pixelAt(buffer, width, 16, 16);
  const Pixel green = pixelAt(buffer, width, 48, 16);
  const Pixel background = pixelAt(buffer, width, 32, 16);
  const Pixel corner = pixelAt(buffer, width, 1, 30);
  CHECK((red.r == 255 && red.g == 0 && red.b == 0));
  CHECK((green.r == 0 && green.g == 255 && green.b == 0));
  CHECK((background.r == 0 && background.g == 0 && background.b == 255));
  CHECK((corner.r == 0 && corner.g == 0 && corner.b == 255));
  // Square edges where the geometry says: 8 pixels left of the red centre is red, 9 is not.
  CHECK(pixelAt(buffer, width, 9, 16).r == 255);
  CHECK(pixelAt(buffer, width, 6, 16).r == 0);
  root->unref();
}

TEST_CASE("two offscreen renderers in a row render the same pixels", "[headless]") {
  REQUIRE(ShapeTF::enableHeadlessRendering());
  SoSeparator* root = makeScene();
  std::string images[2];
  for (auto& image : images) {
    SoOffscreenRenderer renderer{SbViewportRegion(64, 32)};
    renderer.setBackgroundColor(SbColor(0, 0, 1));
    REQUIRE(renderer.render(root));
    image.assign(reinterpret_cast<const char*>(renderer.getBuffer()), 64 * 32 * 3);
  }
  CHECK(images[0] == images[1]);
  root->unref();
}
