// SoVolumeRaycaster's edge refinement (edgeRefinement, edgeThreshold; core/RayCastView.h): field
// defaults and .iv round trip, bad values warned and clamped, and both backends (GPU on llvmpipe)
// against the refining CPU reference, linear and cubic, pre-integrated and post.
#include <catch2/catch.hpp>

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

#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <limits>

namespace {

constexpr int kSize = 96;

// The slicer's scene with its slicer swapped for a ray caster (the slicer stays alive for
// SliceScene, out of the graph).
struct EdgeScene {
  EdgeScene() : slices(shapetf::test::phantom(48), 30.0f, 20.0f, kSize, kSize) {
    slices.setTable(shapetf::test::phantomTable());
    slices.slicer->ref();
    raycaster = new SoVolumeRaycaster;
    raycaster->terminationThreshold = 1.0f;
    slices.root->replaceChild(slices.slicer, raycaster);
  }
  ~EdgeScene() { slices.slicer->unref(); }
  EdgeScene(const EdgeScene&) = delete;
  EdgeScene& operator=(const EdgeScene&) = delete;

  std::vector<std::uint8_t> reference(int steps) const {
    SbMatrix affine, projection;
    slices.camera->getViewVolume(1.0f).getMatrices(affine, projection);
    const SbMatrix inverse = (affine * projection).inverse();
    shapetf::RayCastView v;
    v.width = v.height = kSize;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) v.ndcToObject[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = inverse[i][j];
    shapetf::RayCastParameters p;
    p.terminationThreshold = 1.0f;
    p.shading.enabled = raycaster->shading.getValue();
    p.jitter = raycaster->jitter.getValue();
    if (raycaster->classification.getValue() == SoVolumeRaycaster::PREINTEGRATED)
      p.classification = shapetf::ClassificationMode::PreIntegrated;
    if (raycaster->interpolation.getValue() == SoVolumeRaycaster::CUBIC) p.interpolation = shapetf::Interpolation::Cubic;
    p.edgeRefinement = steps;
    p.edgeThreshold = raycaster->edgeThreshold.getValue();
    return shapetf::rayCastReference(*slices.volume, *slices.lut->getTable(), p, v, {0, 0, 0});
  }

  shapetf::test::SliceScene slices;
  SoVolumeRaycaster* raycaster = nullptr;
};

} // namespace

TEST_CASE("edgeRefinement and edgeThreshold: defaults, names, .iv round trip", "[image][raycaster][edges]") {
  auto* node = new SoVolumeRaycaster;
  node->ref();
  CHECK(node->edgeRefinement.getValue() == 3);
  CHECK(node->edgeThreshold.getValue() == Approx(0.02f));
  node->edgeRefinement = 5;
  node->edgeThreshold = 0.125f;
  const std::string text = ShapeTF::writeIvString(node);
  INFO(text);
  CHECK(text.find("edgeRefinement 5") != std::string::npos);
  CHECK(text.find("edgeThreshold 0.125") != std::string::npos);
  node->unref();
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "round trip", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  REQUIRE(root->getNumChildren() == 1);
  const auto* read = static_cast<SoVolumeRaycaster*>(root->getChild(0));
  CHECK(read->edgeRefinement.getValue() == 5);
  CHECK(read->edgeThreshold.getValue() == 0.125f);
  root->unref();
}

TEST_CASE("edge refinement: bad values are clamped with a warning naming the field", "[image][raycaster][edges]") {
  EdgeScene scene;
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  scene.raycaster->classification = SoVolumeRaycaster::PREINTEGRATED;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  scene.raycaster->edgeRefinement = 16;
  const auto most = renderer.render(scene.slices.root);
  scene.raycaster->edgeRefinement = 1;
  const auto off = renderer.render(scene.slices.root);
  CHECK(most != off);
  {
    shapetf::test::CoinMessages messages;
    scene.raycaster->edgeRefinement = 99;
    CHECK(renderer.render(scene.slices.root) == most);
    CHECK(messages.contains("edgeRefinement 99 is outside [1, 16]"));
  }
  {
    shapetf::test::CoinMessages messages;
    scene.raycaster->edgeRefinement = -2;
    CHECK(renderer.render(scene.slices.root) == off);
    CHECK(messages.contains("edgeRefinement -2"));
  }
  scene.raycaster->edgeRefinement = 3;
  scene.raycaster->edgeThreshold = 0.02f;
  const auto defaults = renderer.render(scene.slices.root);
  {
    shapetf::test::CoinMessages messages;
    scene.raycaster->edgeThreshold = std::numeric_limits<float>::quiet_NaN();
    CHECK(renderer.render(scene.slices.root) == defaults);
    CHECK(messages.contains("edgeThreshold"));
  }
  {
    shapetf::test::CoinMessages messages;
    scene.raycaster->edgeThreshold = 7.0f; // clamped to 1: no step of this phantom is refined
    CHECK(renderer.render(scene.slices.root) == off);
    CHECK(messages.contains("edgeThreshold"));
  }
}

TEST_CASE("edge refinement: both backends match the refining reference", "[image][raycaster][edges]") {
  EdgeScene scene;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  struct Case {
    const char* name;
    int classification, interpolation;
    bool shading, jitter;
  };
  const Case cases[] = {{"pre", SoVolumeRaycaster::PREINTEGRATED, SoVolumeRaycaster::LINEAR, true, true},
                        {"post", SoVolumeRaycaster::POST, SoVolumeRaycaster::LINEAR, false, false},
                        {"pre-cubic", SoVolumeRaycaster::PREINTEGRATED, SoVolumeRaycaster::CUBIC, true, false}};
  for (const Case& c : cases) {
    scene.raycaster->classification = c.classification;
    scene.raycaster->interpolation = c.interpolation;
    scene.raycaster->shading = c.shading;
    scene.raycaster->jitter = c.jitter;
    scene.raycaster->edgeRefinement = 4;
    scene.raycaster->edgeThreshold = 0.02f;
    const auto ref = scene.reference(4);
    const auto unrefined = scene.reference(1);
    scene.raycaster->backend = SoVolumeRaycaster::CPU;
    const auto cpu = renderer.render(scene.slices.root);
    scene.raycaster->backend = SoVolumeRaycaster::GPU;
    const auto gpu = renderer.render(scene.slices.root);
    CHECK(scene.raycaster->getLastBackend() == SoVolumeRaycaster::GPU);
    const double cpuRef = shapetf::psnr(cpu, ref), gpuRef = shapetf::psnr(gpu, ref), both = shapetf::psnr(cpu, gpu);
    INFO(c.name << ": CPU/reference " << cpuRef << " dB, GPU/reference " << gpuRef << " dB, CPU/GPU " << both
                << " dB; refined/unrefined reference " << shapetf::psnr(ref, unrefined) << " dB");
    CHECK(ref != unrefined);
    CHECK(cpuRef >= 40.0);
    CHECK(gpuRef >= 35.0);
    CHECK(both >= 40.0);
    // The GPU did refine: off, its image differs.
    scene.raycaster->edgeRefinement = 1;
    CHECK(renderer.render(scene.slices.root) != gpu);
  }
}
