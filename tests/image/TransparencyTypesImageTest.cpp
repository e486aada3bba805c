// The volume nodes under every transparency type of SoGLRenderAction (SoTFVolumeShape): an opaque
// cube AFTER the volume in the graph is drawn first and the volume composites over it, stopped by
// its depth. Offscreen (EGL), 96 x 96, against the CPU references with the cube (the slicer's
// slice compositor, the ray caster's reference caster), at the threshold of
// VolumeShapeImageTest's cube test (38 dB).
#include <catch2/catch.hpp>

#include "CubeFixture.h"
#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/HeadlessGL.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <string>
#include <utility>

using shapetf::test::CubeFixture;
using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 96;
constexpr double kThreshold = 38.0; // VolumeShapeImageTest's cube test
// A flat green, unlit cube that hides part of the volume and lies in front of or behind the rest.
const CubeFixture kCube{{10.0f, -5.0f, 15.0f}, 60.0f};

const std::vector<std::pair<SoGLRenderAction::TransparencyType, const char*>>& allTypes() {
  static const std::vector<std::pair<SoGLRenderAction::TransparencyType, const char*>> types = {
      {SoGLRenderAction::SCREEN_DOOR, "SCREEN_DOOR"},
      {SoGLRenderAction::ADD, "ADD"},
      {SoGLRenderAction::DELAYED_ADD, "DELAYED_ADD"},
      {SoGLRenderAction::SORTED_OBJECT_ADD, "SORTED_OBJECT_ADD"},
      {SoGLRenderAction::BLEND, "BLEND"},
      {SoGLRenderAction::DELAYED_BLEND, "DELAYED_BLEND"},
      {SoGLRenderAction::SORTED_OBJECT_BLEND, "SORTED_OBJECT_BLEND"},
      {SoGLRenderAction::SORTED_OBJECT_SORTED_TRIANGLE_ADD, "SORTED_OBJECT_SORTED_TRIANGLE_ADD"},
      {SoGLRenderAction::SORTED_OBJECT_SORTED_TRIANGLE_BLEND, "SORTED_OBJECT_SORTED_TRIANGLE_BLEND"},
      {SoGLRenderAction::NONE, "NONE"},
      {SoGLRenderAction::SORTED_LAYERS_BLEND, "SORTED_LAYERS_BLEND"},
  };
  return types;
}

const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(40); }
const shapetf::test::PngPairKeeper save{"transparency-", kSize, kSize, "gl.png", "expected.png"};

// One offscreen renderer whose action's transparency type is set per frame (black background).
struct TypedRenderer {
  TypedRenderer() : headless(ShapeTF::enableHeadlessRendering()), renderer(SbViewportRegion(kSize, kSize)) {
    renderer.setComponents(SoOffscreenRenderer::RGB);
    renderer.setBackgroundColor(SbColor(0, 0, 0));
  }
  std::vector<std::uint8_t> render(SoNode* root, SoGLRenderAction::TransparencyType type) {
    renderer.getGLRenderAction()->setTransparencyType(type);
    REQUIRE(renderer.render(root));
    return std::vector<std::uint8_t>(renderer.getBuffer(), renderer.getBuffer() + kSize * kSize * 3);
  }
  SoGLRenderAction::TransparencyType typeNow() { return renderer.getGLRenderAction()->getTransparencyType(); }
  bool headless; // EGL's offscreen contexts installed before the renderer asks for one
  SoOffscreenRenderer renderer;
};

// Coin posts a warning and draws SORTED_LAYERS_BLEND as SORTED_OBJECT_BLEND where the GL cannot
// peel depth layers; the other warnings would be the nodes' own.
int coinWarnings = 0;
void countWarning(const SoError* error, void*) {
  const std::string text = error->getDebugString().getString();
  if (text.find("Sorted layers blend") != std::string::npos) ++coinWarnings;
}

struct WarningCounter {
  WarningCounter() {
    previous = SoDebugError::getHandlerCallback();
    SoDebugError::setHandlerCallback(countWarning, nullptr);
  }
  ~WarningCounter() { SoDebugError::setHandlerCallback(previous, previousData); }
  SoErrorCB* previous;
  void* previousData = SoDebugError::getHandlerData();
};

// `scene`'s graph with the cube after the volume node; returns the frame of the cube alone (the
// background the volume is composited over).
std::vector<std::uint8_t> addCubeAfter(SliceScene& scene, TypedRenderer& renderer) {
  SoSeparator* cube = kCube.makeNode();
  scene.root->addChild(cube);
  const auto background = CubeFixture::renderAlone(
      [&renderer](SoNode* root) { return renderer.render(root, SoGLRenderAction::BLEND); }, scene.camera, cube);
  REQUIRE(CubeFixture::cubePixels(background) > kSize * kSize / 10);
  return background;
}

// SORTED_LAYERS_BLEND where the GL peels depth layers (llvmpipe does): exact is impossible (see
// SoTFVolumeShape.h); the volume is drawn in place into every layer. So the frame is the
// reference where the cube does not cover it and the cube where it does (geometry after the
// volume is drawn over it). Coin blends the layers with SRC_ALPHA (for straight colours): one
// layer holding the volume's premultiplied colour C would give A C; the layers add up to
// C (1 - (1 - A)^layers), closer to C the more layers.
void checkSortedLayers(SoNode* root, const std::vector<std::uint8_t>& image, const std::vector<std::uint8_t>& reference,
                       const std::vector<std::uint8_t>& cubeOnly) {
  std::vector<std::uint8_t> inPlace(reference.size());
  for (std::size_t i = 0; i + 2 < inPlace.size(); i += 3)
    for (std::size_t c = 0; c < 3; ++c) inPlace[i + c] = CubeFixture::showsCube(&cubeOnly[i]) ? cubeOnly[i + c] : reference[i + c];
  const double p = shapetf::psnr(image, inPlace);
  // Coin reads the layer count when an action first peels: a new renderer for one layer.
  setenv("COIN_NUM_SORTED_LAYERS_PASSES", "1", 1);
  std::vector<std::uint8_t> oneLayer;
  {
    TypedRenderer single;
    oneLayer = single.render(root, SoGLRenderAction::SORTED_LAYERS_BLEND);
  }
  unsetenv("COIN_NUM_SORTED_LAYERS_PASSES");
  const double q = shapetf::psnr(oneLayer, inPlace);
  INFO("depth peeling against the reference drawn in place (cube over the volume): PSNR " << p << " dB with Coin's "
       "default layers, " << q << " dB with one layer");
  if (p < kThreshold) save("sorted-layers", image, inPlace);
  CHECK(p >= kThreshold);
  CHECK(q < p);
}

} // namespace

TEST_CASE("every transparency type: a cube after the slicer in the graph is drawn first, the volume over it",
          "[image][shape][transparency]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable(0.6f));
  scene.slicer->numSlices = 50;
  TypedRenderer renderer;
  const auto background = addCubeAfter(scene, renderer);

  const auto view = ShapeTF::referenceView(*scene.camera, kSize, kSize);
  shapetf::ReferenceOptions options;
  options.backgroundImage = &background;
  options.depthLimit = kCube.entryDistance(view);
  const auto reference = scene.reference(options, nullptr, nullptr);
  REQUIRE(CubeFixture::coveredPixels(reference, background) > 30); // the volume lies partly in front of the cube

  WarningCounter warnings;
  for (const auto& [type, name] : allTypes()) {
    INFO("slicer, transparency type " << name);
    coinWarnings = 0;
    const auto image = renderer.render(scene.root, type);
    if (type == SoGLRenderAction::SORTED_LAYERS_BLEND && renderer.typeNow() == type) {
      checkSortedLayers(scene.root, image, reference, background);
      continue;
    }
    const double p = shapetf::psnr(image, reference);
    INFO("PSNR " << p << " dB against the CPU reference with the cube; drawn as "
                 << (renderer.typeNow() == type ? "asked" : "SORTED_OBJECT_BLEND (Coin's fallback)"));
    if (p < kThreshold) save(std::string("slicer-") + name, image, reference);
    CHECK(p >= kThreshold);
    CHECK(CubeFixture::coveredPixels(image, background) > 30);
    if (renderer.typeNow() != type) {
      // Only Coin's own fallback for depth peeling changes the type, and it says so.
      CHECK(type == SoGLRenderAction::SORTED_LAYERS_BLEND);
      CHECK(renderer.typeNow() == SoGLRenderAction::SORTED_OBJECT_BLEND);
      CHECK(coinWarnings == 1);
    }
  }
  // A second frame with a type that draws in place: the delayed path is added once per frame
  // (the same picture again, not the volume twice).
  const auto first = renderer.render(scene.root, SoGLRenderAction::BLEND);
  const auto second = renderer.render(scene.root, SoGLRenderAction::BLEND);
  CHECK(first == second);
}

TEST_CASE("every transparency type: a cube after the ray caster in the graph is drawn first, the volume over it",
          "[image][shape][transparency][raycaster]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable(0.6f));
  auto* caster = new SoVolumeRaycaster;
  caster->backend = SoVolumeRaycaster::CPU;
  caster->classification = SoVolumeRaycaster::POST;
  scene.root->replaceChild(scene.slicer, caster);
  scene.slicer = nullptr;
  TypedRenderer renderer;
  const auto background = addCubeAfter(scene, renderer);

  // The reference caster's rays (core/RayCastView.h), ended at the cube's window depth.
  const SbViewVolume vv = scene.camera->getViewVolume(1.0f);
  SbMatrix affine, projection;
  vv.getMatrices(affine, projection);
  const SbMatrix mvp = affine * projection;
  shapetf::RayCastView v = shapetf::test::cameraRayCastView(*scene.camera, kSize, kSize);
  const auto referenceView = ShapeTF::referenceView(*scene.camera, kSize, kSize);
  v.depth.assign(static_cast<std::size_t>(kSize) * kSize, 1.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const shapetf::Ray r = referenceView.rayThroughPixel(x, y);
      const float t = kCube.entry(r);
      if (!std::isfinite(t)) continue;
      SbVec3f ndc;
      mvp.multVecMatrix(SbVec3f(r.origin.x + t * r.direction.x, r.origin.y + t * r.direction.y, r.origin.z + t * r.direction.z), ndc);
      v.depth[static_cast<std::size_t>(y) * kSize + static_cast<std::size_t>(x)] = 0.5f * ndc[2] + 0.5f;
    }
  shapetf::RayCastParameters parameters;
  parameters.sampleDistance = caster->sampleDistance.getValue();
  parameters.edgeRefinement = caster->edgeRefinement.getValue();
  parameters.edgeThreshold = caster->edgeThreshold.getValue();
  const auto table = scene.lut->getTable();
  REQUIRE(table);
  // C + (1 - A) background, from the reference over black (C) and over white ((1 - A) 255 + C).
  const auto overBlack = shapetf::rayCastReference(*smallPhantom(), *table, parameters, v, {0, 0, 0});
  const auto overWhite = shapetf::rayCastReference(*smallPhantom(), *table, parameters, v, {1, 1, 1});
  std::vector<std::uint8_t> reference(background.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const double transmit = (overWhite[i] - overBlack[i]) / 255.0;
    reference[i] = static_cast<std::uint8_t>(std::clamp(std::lround(overBlack[i] + transmit * background[i]), 0L, 255L));
  }
  REQUIRE(CubeFixture::coveredPixels(reference, background) > 30);

  WarningCounter warnings;
  for (const auto& [type, name] : allTypes()) {
    INFO("ray caster, transparency type " << name);
    const auto image = renderer.render(scene.root, type);
    if (type == SoGLRenderAction::SORTED_LAYERS_BLEND && renderer.typeNow() == type) {
      checkSortedLayers(scene.root, image, reference, background);
      continue;
    }
    const double p = shapetf::psnr(image, reference);
    INFO("PSNR " << p << " dB against the reference caster with the cube");
    if (p < kThreshold) save(std::string("caster-") + name, image, reference);
    CHECK(p >= kThreshold);
    CHECK(CubeFixture::coveredPixels(image, background) > 30);
  }
}
