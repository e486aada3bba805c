#include "CubeFixture.h"

#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace shapetf::test {

SoSeparator* CubeFixture::makeNode() const {
  auto* group = new SoSeparator;
  auto* model = new SoLightModel;
  model->model = SoLightModel::BASE_COLOR;
  group->addChild(model);
  auto* color = new SoBaseColor;
  color->rgb.setValue(0.1f, 0.8f, 0.2f);
  group->addChild(color);
  auto* move = new SoTranslation;
  move->translation.setValue(centre.x, centre.y, centre.z);
  group->addChild(move);
  auto* cube = new SoCube;
  cube->width = cube->height = cube->depth = 2 * half;
  group->addChild(cube);
  return group;
}

std::vector<std::uint8_t> CubeFixture::renderAlone(ShapeTF::OffscreenImageRenderer& renderer, SoNode* camera,
                                                   SoNode* cube) {
  return renderAlone([&renderer](SoNode* root) { return renderer.render(root); }, camera, cube);
}

std::vector<std::uint8_t> CubeFixture::renderAlone(const std::function<std::vector<std::uint8_t>(SoNode*)>& render,
                                                   SoNode* camera, SoNode* cube) {
  auto* alone = new SoSeparator;
  alone->ref();
  alone->addChild(camera);
  alone->addChild(cube);
  auto image = render(alone);
  alone->unref();
  return image;
}

float CubeFixture::entry(const Ray& r) const {
  constexpr float kMiss = std::numeric_limits<float>::infinity();
  float t0 = -kMiss, t1 = kMiss;
  for (int a = 0; a < 3; ++a) {
    const float lo = centre[a] - half, hi = centre[a] + half;
    if (r.direction[a] == 0.0f) {
      if (r.origin[a] < lo || r.origin[a] > hi) return kMiss;
      continue;
    }
    float u = (lo - r.origin[a]) / r.direction[a], v = (hi - r.origin[a]) / r.direction[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t0 <= t1 ? t0 : kMiss;
}

std::function<float(int, int)> CubeFixture::entryDistance(const ReferenceView& view) const {
  return [view, box = *this](int x, int y) { return box.entry(view.rayThroughPixel(x, y)); };
}

int CubeFixture::cubePixels(const std::vector<std::uint8_t>& background) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < background.size(); i += 3) n += showsCube(&background[i]) ? 1 : 0;
  return n;
}

int CubeFixture::coveredPixels(const std::vector<std::uint8_t>& image, const std::vector<std::uint8_t>& background) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < image.size() && i + 2 < background.size(); i += 3)
    n += showsCube(&background[i]) && image[i] > background[i] + 20 ? 1 : 0;
  return n;
}

} // namespace shapetf::test
