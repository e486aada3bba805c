// SoTFViewportGroup rendered offscreen: each child draws only into its region, with its own
// camera aspect, and a child without a region draws nothing.
#include <catch2/catch.hpp>

#include <ShapeTF/nodes/SoTFViewportGroup.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdint>
#include <vector>

namespace {

// A child that fills its region with `color`: an orthographic camera of height 2 over a 100-unit
// cube, so every pixel of the region is covered whatever its aspect.
SoSeparator* filled(const SbColor& color, float cubeSize = 100.0f) {
  auto* sep = new SoSeparator;
  auto* cam = new SoOrthographicCamera;
  cam->height = 2.0f;
  cam->position = SbVec3f(0, 0, 200);
  cam->nearDistance = 1.0f;
  cam->farDistance = 400.0f;
  sep->addChild(cam);
  auto* model = new SoLightModel;
  model->model = SoLightModel::BASE_COLOR;
  sep->addChild(model);
  auto* base = new SoBaseColor;
  base->rgb = color;
  sep->addChild(base);
  auto* cube = new SoCube;
  cube->width = cube->height = cube->depth = cubeSize;
  sep->addChild(cube);
  return sep;
}

SbColor pixel(const std::vector<std::uint8_t>& rgb, int width, int x, int y) {
  const std::uint8_t* p = &rgb[3 * (std::size_t(y) * width + x)];
  return SbColor(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
}

} // namespace

TEST_CASE("SoTFViewportGroup image: children draw only into their regions", "[networks][viewport]") {
  auto* group = new SoTFViewportGroup;
  group->ref();
  group->addChild(filled(SbColor(1, 0, 0)));
  group->addChild(filled(SbColor(0, 1, 0)));
  group->addChild(filled(SbColor(0, 0, 1))); // no region: not drawn
  group->regions.set1Value(0, SbVec4f(0.0f, 0.0f, 0.5f, 1.0f));
  group->regions.set1Value(1, SbVec4f(0.5f, 0.5f, 0.5f, 0.5f));
  ShapeTF::OffscreenImageRenderer renderer(64, 32);
  const std::vector<std::uint8_t> image = renderer.render(group);
  int red = 0, green = 0, black = 0, other = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) {
      const SbColor c = pixel(image, 64, x, y);
      const bool inLeft = x < 32;
      const bool inTopRight = x >= 32 && y >= 16;
      if (c == SbColor(1, 0, 0)) red += inLeft ? 1 : 1000;
      else if (c == SbColor(0, 1, 0)) green += inTopRight ? 1 : 1000;
      else if (c == SbColor(0, 0, 0)) black += (!inLeft && !inTopRight) ? 1 : 1000;
      else ++other;
    }
  }
  CHECK(red == 32 * 32);
  CHECK(green == 32 * 16);
  CHECK(black == 32 * 16);
  CHECK(other == 0);
  group->unref();
}

TEST_CASE("SoTFViewportGroup image: a camera takes its aspect ratio from its region", "[networks][viewport]") {
  // A 1 x 1 square under a camera of height 2 covers half the region's height and, with the
  // region's aspect, a square of pixels: 16 x 16 in a 64 x 32 region of a 128 x 32 image.
  auto* group = new SoTFViewportGroup;
  group->ref();
  group->addChild(filled(SbColor(1, 1, 1), 1.0f));
  group->regions.set1Value(0, SbVec4f(0.5f, 0.0f, 0.5f, 1.0f));
  ShapeTF::OffscreenImageRenderer renderer(128, 32);
  const std::vector<std::uint8_t> image = renderer.render(group);
  int minX = 1000, maxX = -1, minY = 1000, maxY = -1;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 128; ++x) {
      if (pixel(image, 128, x, y) != SbColor(1, 1, 1)) continue;
      minX = std::min(minX, x);
      maxX = std::max(maxX, x);
      minY = std::min(minY, y);
      maxY = std::max(maxY, y);
    }
  }
  CHECK(maxX - minX + 1 == 16);
  CHECK(maxY - minY + 1 == 16);
  CHECK((minX + maxX + 1) / 2 == 96); // centred in the right half
  CHECK((minY + maxY + 1) / 2 == 16);
  group->unref();
}
