// The volume nodes as shapes in a GL frame (SoTFVolumeShape): opaque geometry AFTER the volume in
// the graph is still drawn first (delayed transparency), and SoDrawStyle LINES / POINTS draw the
// volume's box instead of the volume. Offscreen (EGL), small images, against the CPU reference
// and against the same box drawn by an SoCube.
#include <catch2/catch.hpp>

#include "CubeFixture.h"
#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>

using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 96;

const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(40); }
const shapetf::test::PngPairKeeper save{"volume-shape-", kSize, kSize, "gl.png", "expected.png"};

int countPixels(const std::vector<std::uint8_t>& rgb, bool (*test)(const std::uint8_t*)) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) n += test(&rgb[i]) ? 1 : 0;
  return n;
}

} // namespace

TEST_CASE("an opaque cube AFTER the volume in the graph is drawn first and hides the volume behind it", "[image][shape][depth]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable(0.6f));
  scene.slicer->numSlices = 50;
  const shapetf::test::CubeFixture box{{10.0f, -5.0f, 15.0f}, 60.0f};
  SoSeparator* cube = box.makeNode();
  cube->ref();
  scene.root->addChild(cube); // after the slicer

  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto background = shapetf::test::CubeFixture::renderAlone(renderer, scene.camera, cube);
  REQUIRE(shapetf::test::CubeFixture::cubePixels(background) > kSize * kSize / 10);

  shapetf::ReferenceOptions options;
  options.backgroundImage = &background;
  options.depthLimit = box.entryDistance(ShapeTF::referenceView(*scene.camera, kSize, kSize));
  const auto reference = scene.reference(options, nullptr, nullptr);
  const auto slicerAfter = renderer.render(scene.root);
  const double p = shapetf::psnr(slicerAfter, reference);
  INFO("slicer, cube after the volume: PSNR " << p << " dB against the CPU reference with the cube");
  if (p < 38.0) save("cube-after", slicerAfter, reference);
  CHECK(p >= 38.0);
  // The same with the other transparency types that delay transparent shapes (the default is
  // SORTED_OBJECT_BLEND).
  for (const auto type : {SoGLRenderAction::DELAYED_BLEND, SoGLRenderAction::DELAYED_ADD, SoGLRenderAction::SORTED_OBJECT_BLEND}) {
    SoOffscreenRenderer typed(SbViewportRegion(kSize, kSize));
    // docs/rendering.md states this default of Coin 4.0 (what OffscreenImageRenderer renders with).
    if (type == SoGLRenderAction::DELAYED_BLEND) CHECK(typed.getGLRenderAction()->getTransparencyType() == SoGLRenderAction::SORTED_OBJECT_BLEND);
    typed.setComponents(SoOffscreenRenderer::RGB);
    typed.setBackgroundColor(SbColor(0, 0, 0));
    typed.getGLRenderAction()->setTransparencyType(type);
    REQUIRE(typed.render(scene.root));
    const std::vector<std::uint8_t> image(typed.getBuffer(), typed.getBuffer() + kSize * kSize * 3);
    const double pt = shapetf::psnr(image, reference);
    INFO("transparency type " << int(type) << ": PSNR " << pt << " dB");
    if (pt < 38.0) save("cube-after-type" + std::to_string(int(type)), image, reference);
    CHECK(pt >= 38.0);
  }
  // Drawn in place (before the cube), the volume would be painted over by the whole cube.
  CHECK(shapetf::test::CubeFixture::coveredPixels(slicerAfter, background) > 30);

  // The ray caster: the same frame whether the cube is before or after it in the graph.
  auto* raycaster = new SoVolumeRaycaster;
  raycaster->backend = SoVolumeRaycaster::CPU;
  scene.root->replaceChild(scene.slicer, raycaster);
  scene.slicer = nullptr;
  const auto casterAfter = renderer.render(scene.root);
  scene.root->removeChild(cube);
  scene.root->insertChild(cube, 1);
  const auto casterBefore = renderer.render(scene.root);
  const double q = shapetf::psnr(casterAfter, casterBefore);
  INFO("ray caster, cube after vs before: PSNR " << q << " dB");
  if (q < 50.0) save("caster-order", casterAfter, casterBefore);
  CHECK(q >= 50.0);
  CHECK(shapetf::psnr(casterAfter, background) < 30.0); // the volume is there
  cube->unref();
}

TEST_CASE("SoDrawStyle LINES and POINTS draw the volume's box, as an SoCube of its size", "[image][shape][drawstyle]") {
  for (const bool caster : {false, true}) {
    for (const auto style : {SoDrawStyle::LINES, SoDrawStyle::POINTS}) {
      INFO((caster ? "SoVolumeRaycaster" : "SoVolumeSlicer") << (style == SoDrawStyle::LINES ? ", LINES" : ", POINTS"));
      SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
      scene.setTable(shapetf::test::phantomTable(0.6f));
      if (caster) {
        auto* raycaster = new SoVolumeRaycaster;
        raycaster->backend = SoVolumeRaycaster::CPU;
        scene.root->replaceChild(scene.slicer, raycaster);
        scene.slicer = nullptr;
      }
      // Style and colour in front of the volume node; the camera is zoomed out a little so the
      // box's corners are inside the image.
      scene.camera->height = scene.camera->height.getValue() * 1.3f;
      auto* drawStyle = new SoDrawStyle;
      drawStyle->style = style;
      drawStyle->lineWidth = 1.0f;
      drawStyle->pointSize = 3.0f;
      auto* model = new SoLightModel;
      model->model = SoLightModel::BASE_COLOR;
      auto* color = new SoBaseColor;
      color->rgb.setValue(1.0f, 1.0f, 0.0f);
      const int at = scene.root->findChild(scene.lut) + 1;
      scene.root->insertChild(color, at);
      scene.root->insertChild(model, at);
      scene.root->insertChild(drawStyle, at);
      ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
      const auto box = renderer.render(scene.root);

      // The same style and colour on an SoCube of the box's size.
      const shapetf::Box b = shapetf::volumeBox(*smallPhantom());
      auto* expectedRoot = new SoSeparator;
      expectedRoot->ref();
      expectedRoot->addChild(scene.camera);
      expectedRoot->addChild(drawStyle);
      expectedRoot->addChild(model);
      expectedRoot->addChild(color);
      auto* cube = new SoCube;
      cube->width = b.size().x;
      cube->height = b.size().y;
      cube->depth = b.size().z;
      expectedRoot->addChild(cube);
      const auto expected = renderer.render(expectedRoot);
      expectedRoot->unref();

      auto yellow = [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 200 && p[2] < 60; };
      const int lit = countPixels(box, yellow);
      const int expectedLit = countPixels(expected, yellow);
      int differing = 0;
      for (std::size_t i = 0; i < box.size(); i += 3) differing += yellow(&box[i]) != yellow(&expected[i]) ? 1 : 0;
      INFO(lit << " box pixels, " << expectedLit << " from the SoCube, " << differing << " differ");
      if (differing * 20 > expectedLit) save(style == SoDrawStyle::LINES ? "lines" : "points", box, expected);
      CHECK(expectedLit > (style == SoDrawStyle::LINES ? 3 * kSize : 8 * 4));
      CHECK(differing * 20 <= expectedLit); // at most 5% of the box's pixels differ
      // Only the box: nothing but yellow and the black background (no red vessels of the volume).
      CHECK(countPixels(box, [](const std::uint8_t* p) { return p[0] > 60 && p[2] < 60 && p[1] < 150; }) == 0);
    }
  }
}
