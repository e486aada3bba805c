// The interpolation field (CUBIC: the cubic B-spline of core/CubicSampling.h) of SoVolumeSlicer's
// 3D path and of SoVolumeRaycaster's two backends, rendered offscreen (EGL) against the CPU
// references with the same reconstruction.
#include <catch2/catch.hpp>

#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <string>

using shapetf::test::litPixels;
using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 96;

const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(40); }
const shapetf::test::PngPairKeeper keep{"cubic-", kSize, kSize, "rendered.png", "reference.png"};

double againstReference(const std::vector<std::uint8_t>& image, const std::vector<std::uint8_t>& ref, const std::string& name) {
  const double p = shapetf::psnr(image, ref);
  INFO(name << ": " << p << " dB, " << litPixels(ref) << " reference pixels lit");
  CHECK(litPixels(ref) > kSize * kSize / 20);
  if (p < 40.0) keep(name, image, ref);
  return p;
}

std::string lastWarning;
void catchWarning(const SoError* error, void*) { lastWarning += error->getDebugString().getString(); }

// The slicer's scene with its slicer swapped for a ray caster (the slicer stays alive for
// SliceScene, out of the graph).
struct RaycastScene {
  RaycastScene(float azimuth, float elevation) : slices(smallPhantom(), azimuth, elevation, kSize, kSize) {
    slices.setTable(shapetf::test::phantomTable());
    slices.slicer->ref();
    raycaster = new SoVolumeRaycaster;
    raycaster->interpolation = SoVolumeRaycaster::CUBIC;
    slices.root->replaceChild(slices.slicer, raycaster);
  }
  ~RaycastScene() { slices.slicer->unref(); }
  std::vector<std::uint8_t> reference(shapetf::RayCastParameters p) const {
    p.interpolation = shapetf::Interpolation::Cubic;
    p.shading.enabled = raycaster->shading.getValue();
    p.edgeRefinement = raycaster->edgeRefinement.getValue();
    p.edgeThreshold = raycaster->edgeThreshold.getValue();
    return shapetf::rayCastReference(*slices.volume, *slices.lut->getTable(), p,
                                     shapetf::test::cameraRayCastView(*slices.camera, kSize, kSize), {0, 0, 0});
  }
  SliceScene slices;
  SoVolumeRaycaster* raycaster = nullptr;
};

} // namespace

TEST_CASE("interpolation is LINEAR by default and CUBIC reads by name", "[image][cubic]") {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString("#Inventor V2.1 ascii\nSoSeparator { SoVolumeSlicer { interpolation CUBIC } "
                                            "SoVolumeRaycaster { interpolation CUBIC } SoVolumeSlicer { } }",
                                            "test", &error);
  REQUIRE(root);
  root->ref();
  CHECK(static_cast<SoVolumeSlicer*>(root->getChild(0))->interpolation.getValue() == SoVolumeSlicer::CUBIC);
  CHECK(static_cast<SoVolumeRaycaster*>(root->getChild(1))->interpolation.getValue() == SoVolumeRaycaster::CUBIC);
  CHECK(static_cast<SoVolumeSlicer*>(root->getChild(2))->interpolation.getValue() == SoVolumeSlicer::LINEAR);
  root->unref();
  auto* caster = new SoVolumeRaycaster;
  caster->ref();
  CHECK(caster->interpolation.getValue() == SoVolumeRaycaster::LINEAR);
  caster->unref();
}

TEST_CASE("3D slicing with CUBIC matches the cubic CPU reference: POST, PREINTEGRATED, shading, MIP", "[image][cubic]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = 64;
  scene.slicer->interpolation = SoVolumeSlicer::CUBIC;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  scene.slicer->classification = SoVolumeSlicer::POST;
  const auto cubicPost = renderer.render(scene.root);
  CHECK(againstReference(cubicPost, scene.reference(), "slicer-post") >= 35.0);
  scene.slicer->classification = SoVolumeSlicer::PREINTEGRATED;
  const auto cubicPre = renderer.render(scene.root);
  CHECK(againstReference(cubicPre, scene.reference(), "slicer-pre") >= 35.0);
  scene.slicer->shading = TRUE;
  CHECK(againstReference(renderer.render(scene.root), scene.reference(), "slicer-shaded") >= 35.0);
  scene.slicer->shading = FALSE;
  scene.slicer->compositing = SoVolumeSlicer::MIP;
  CHECK(againstReference(renderer.render(scene.root), scene.reference(), "slicer-mip") >= 35.0);
  scene.slicer->compositing = SoVolumeSlicer::ALPHA;
  // A different reconstruction: CUBIC is not the LINEAR image; interacting frames are LINEAR.
  scene.slicer->interpolation = SoVolumeSlicer::LINEAR;
  const auto linearPre = renderer.render(scene.root);
  CHECK(shapetf::psnr(linearPre, cubicPre) < 40.0);
  scene.slicer->interpolation = SoVolumeSlicer::CUBIC;
  scene.slicer->interacting = TRUE;
  scene.slicer->interactiveSlices = 64;
  CHECK(renderer.render(scene.root) == linearPre);
}

TEST_CASE("2D slicing refuses CUBIC with one warning naming the field and draws LINEAR", "[image][cubic]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = 48;
  scene.slicer->textureMode = SoVolumeSlicer::TEXTURE_2D;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto linear = renderer.render(scene.root);
  scene.slicer->interpolation = SoVolumeSlicer::CUBIC;
  lastWarning.clear();
  SoErrorCB* previous = SoDebugError::getHandlerCallback();
  void* previousData = SoDebugError::getHandlerData();
  SoDebugError::setHandlerCallback(catchWarning, nullptr);
  const auto first = renderer.render(scene.root);
  const std::string warned = lastWarning;
  lastWarning.clear();
  const auto second = renderer.render(scene.root);
  SoDebugError::setHandlerCallback(previous, previousData);
  CHECK(warned.find("interpolation CUBIC") != std::string::npos);
  CHECK(lastWarning.find("interpolation") == std::string::npos); // not on every frame
  CHECK(first == linear);
  CHECK(second == linear);
}

TEST_CASE("ray casting with CUBIC matches the cubic reference on both backends", "[image][cubic]") {
  RaycastScene scene(30.0f, 20.0f);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  struct Case {
    const char* name;
    int classification;
    bool shading;
    int compositing;
  };
  const Case cases[] = {{"post", SoVolumeRaycaster::POST, false, SoVolumeRaycaster::ALPHA},
                        {"pre", SoVolumeRaycaster::PREINTEGRATED, false, SoVolumeRaycaster::ALPHA},
                        {"shaded", SoVolumeRaycaster::POST, true, SoVolumeRaycaster::ALPHA},
                        {"mip", SoVolumeRaycaster::POST, false, SoVolumeRaycaster::MIP}};
  for (const Case& c : cases) {
    scene.raycaster->classification = c.classification;
    scene.raycaster->shading = c.shading;
    scene.raycaster->compositing = c.compositing;
    scene.raycaster->terminationThreshold = 1.0f;
    shapetf::RayCastParameters p;
    p.mode = c.compositing == SoVolumeRaycaster::MIP ? shapetf::CompositingMode::Mip : shapetf::CompositingMode::Alpha;
    p.classification = c.classification == SoVolumeRaycaster::PREINTEGRATED ? shapetf::ClassificationMode::PreIntegrated
                                                                             : shapetf::ClassificationMode::Post;
    const auto ref = scene.reference(p);
    scene.raycaster->backend = SoVolumeRaycaster::CPU;
    const auto cpu = renderer.render(scene.slices.root);
    CHECK(againstReference(cpu, ref, std::string("raycast-cpu-") + c.name) >= 40.0);
    // The GPU backend classifies post only where it has no pre-integrated path; both have one.
    scene.raycaster->backend = SoVolumeRaycaster::GPU;
    const auto gpu = renderer.render(scene.slices.root);
    CHECK(scene.raycaster->getLastBackend() == SoVolumeRaycaster::GPU);
    CHECK(againstReference(gpu, ref, std::string("raycast-gpu-") + c.name) >= 35.0);
    // The GPU's LINEAR frame is not the cubic image (the program did change).
    scene.raycaster->interpolation = SoVolumeRaycaster::LINEAR;
    CHECK(shapetf::psnr(renderer.render(scene.slices.root), gpu) < 45.0);
    scene.raycaster->interpolation = SoVolumeRaycaster::CUBIC;
  }
  // Interacting frames sample LINEAR (and with interactiveSampleDistance, here the same step).
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  scene.raycaster->classification = SoVolumeRaycaster::POST;
  scene.raycaster->shading = FALSE;
  scene.raycaster->compositing = SoVolumeRaycaster::ALPHA;
  scene.raycaster->interactiveSampleDistance = 1.0f;
  scene.raycaster->interactiveHalfResolution = FALSE;
  scene.raycaster->interpolation = SoVolumeRaycaster::LINEAR;
  // ... and without edge refinement (the frame below has the default, 3, which dragging drops).
  scene.raycaster->edgeRefinement = 1;
  const auto linear = renderer.render(scene.slices.root);
  scene.raycaster->edgeRefinement = 3;
  scene.raycaster->interpolation = SoVolumeRaycaster::CUBIC;
  const auto cubic = renderer.render(scene.slices.root);
  scene.raycaster->interacting = TRUE;
  CHECK(renderer.render(scene.slices.root) == linear);
  CHECK(shapetf::psnr(linear, cubic) < 40.0);
}
