// SoVolumeRaycaster rendered offscreen (EGL): both backends against the ray-cast CPU reference
// and against each other, on every mode, with clip planes and opaque geometry.
#include <catch2/catch.hpp>

#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <cmath>

using shapetf::test::litPixels;

namespace {

constexpr int kSize = 128;

const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(48); }

void setVolume(void* data, SoAction* action) {
  if (!action->isOfType(SoGLRenderAction::getClassTypeId()) && !action->isOfType(SoGetBoundingBoxAction::getClassTypeId()))
    return;
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(),
                             *static_cast<std::shared_ptr<const shapetf::Volume>*>(data), 1);
}

// camera, [extra], volume source, SoLut, SoVolumeRaycaster: reuses SliceScene's table writer.
struct RaycastScene {
  explicit RaycastScene(float azimuth, float elevation, SoNode* extra = nullptr,
                        std::shared_ptr<const shapetf::Volume> data = smallPhantom())
      : slices(data, azimuth, elevation, kSize, kSize), volume(data) {
    slices.setTable(shapetf::test::phantomTable());
    root = new SoSeparator;
    root->ref();
    camera = ShapeTF::makeOrbitCamera(shapetf::volumeBox(*volume), azimuth, elevation, kSize, kSize);
    root->addChild(camera);
    if (extra) root->addChild(extra);
    auto* source = new SoCallback;
    source->setCallback(setVolume, &volume);
    root->addChild(source);
    root->addChild(slices.lut);
    raycaster = new SoVolumeRaycaster;
    // The backend comparisons below are POST (the GPU backend's only classification).
    raycaster->classification = SoVolumeRaycaster::POST;
    root->addChild(raycaster);
  }
  ~RaycastScene() { root->unref(); }

  shapetf::RayCastView view() const { return shapetf::test::cameraRayCastView(*camera, kSize, kSize); }
  shapetf::RayCastParameters parameters() const {
    shapetf::RayCastParameters p;
    const int m = raycaster->compositing.getValue();
    p.mode = m == SoVolumeRaycaster::MIP ? shapetf::CompositingMode::Mip
                                         : (m == SoVolumeRaycaster::AIP ? shapetf::CompositingMode::Aip : shapetf::CompositingMode::Alpha);
    p.shading.enabled = raycaster->shading.getValue();
    p.jitter = raycaster->jitter.getValue();
    p.sampleDistance = raycaster->sampleDistance.getValue();
    if (raycaster->classification.getValue() == SoVolumeRaycaster::PREINTEGRATED)
      p.classification = shapetf::ClassificationMode::PreIntegrated;
    p.preIntegrationQuality = raycaster->preIntegrationQuality.getValue();
    p.edgeRefinement = raycaster->edgeRefinement.getValue();
    p.edgeThreshold = raycaster->edgeThreshold.getValue();
    return p;
  }
  std::vector<std::uint8_t> reference(const shapetf::RayCastView& v) const {
    return shapetf::rayCastReference(*volume, *slices.lut->getTable(), parameters(), v, {0, 0, 0});
  }

  shapetf::test::SliceScene slices; // owns the SoLut
  std::shared_ptr<const shapetf::Volume> volume;
  SoSeparator* root = nullptr;
  SoOrthographicCamera* camera = nullptr;
  SoVolumeRaycaster* raycaster = nullptr;
};

const shapetf::test::PngPairKeeper keep{"raycaster-", kSize, kSize, "rendered.png", "expected.png"};

// Renders with both backends; checks each against the reference and the two against each other.
void checkBackends(RaycastScene& scene, const std::vector<std::uint8_t>& ref, const std::string& name) {
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  const auto cpu = renderer.render(scene.root);
  CHECK(scene.raycaster->getLastBackend() == SoVolumeRaycaster::CPU);
  scene.raycaster->backend = SoVolumeRaycaster::GPU;
  const auto gpu = renderer.render(scene.root);
  CHECK(scene.raycaster->getLastBackend() == SoVolumeRaycaster::GPU);
  const double cpuRef = shapetf::psnr(cpu, ref), gpuRef = shapetf::psnr(gpu, ref), both = shapetf::psnr(cpu, gpu);
  INFO(name << ": CPU/reference " << cpuRef << " dB, GPU/reference " << gpuRef << " dB, CPU/GPU " << both << " dB, "
            << litPixels(ref) << " pixels lit");
  if (cpuRef < 40.0 || gpuRef < 35.0 || both < 40.0) {
    keep(name + "-cpu", cpu, ref);
    keep(name + "-gpu", gpu, ref);
  }
  CHECK(litPixels(ref) > kSize * kSize / 20);
  CHECK(cpuRef >= 40.0);
  CHECK(gpuRef >= 35.0);
  CHECK(both >= 40.0);
}

} // namespace

TEST_CASE("defaults and enum names of SoVolumeRaycaster", "[image][raycaster]") {
  auto* node = new SoVolumeRaycaster;
  node->ref();
  CHECK(node->compositing.getValue() == SoVolumeRaycaster::ALPHA);
  CHECK(node->sampleDistance.getValue() == 1.0f);
  CHECK(node->terminationThreshold.getValue() == Approx(0.99f));
  CHECK(node->skipEmptySpace.getValue());
  CHECK_FALSE(node->shading.getValue());
  CHECK_FALSE(node->jitter.getValue());
  CHECK_FALSE(node->interacting.getValue());
  CHECK(node->interactiveSampleDistance.getValue() == 2.0f);
  CHECK(node->interactiveHalfResolution.getValue());
  CHECK(node->backend.getValue() == SoVolumeRaycaster::AUTO);
  CHECK(node->classification.getValue() == SoVolumeRaycaster::PREINTEGRATED);
  CHECK(node->preIntegrationQuality.getValue() == 0.5f);
  node->backend = SoVolumeRaycaster::CPU;
  node->classification = SoVolumeRaycaster::POST;
  node->compositing = SoVolumeRaycaster::MIP;
  SbString text;
  node->get(text);
  CHECK(std::string(text.getString()).find("backend CPU") != std::string::npos);
  CHECK(std::string(text.getString()).find("compositing MIP") != std::string::npos);
  CHECK(std::string(text.getString()).find("classification POST") != std::string::npos);
  node->unref();
}

TEST_CASE("ray casting matches the reference on both backends: ALPHA, MIP, AIP", "[image][raycaster]") {
  {
    RaycastScene scene(30.0f, 20.0f);
    checkBackends(scene, scene.reference(scene.view()), "alpha");
  }
  {
    RaycastScene scene(-50.0f, 10.0f);
    scene.raycaster->compositing = SoVolumeRaycaster::MIP;
    checkBackends(scene, scene.reference(scene.view()), "mip");
  }
  {
    RaycastScene scene(120.0f, -25.0f);
    scene.slices.setTable(shapetf::test::phantomTable(1.0f));
    scene.raycaster->compositing = SoVolumeRaycaster::AIP;
    checkBackends(scene, scene.reference(scene.view()), "aip");
  }
}

TEST_CASE("ray casting matches the reference with shading, jitter and half-voxel steps", "[image][raycaster]") {
  RaycastScene scene(30.0f, 20.0f);
  scene.raycaster->shading = TRUE;
  scene.raycaster->terminationThreshold = 1.0f;
  checkBackends(scene, scene.reference(scene.view()), "shaded");
  scene.raycaster->shading = FALSE;
  scene.raycaster->jitter = TRUE;
  scene.raycaster->sampleDistance = 0.5f;
  checkBackends(scene, scene.reference(scene.view()), "jitter");
}

TEST_CASE("clip planes cut the rays on both backends", "[image][raycaster]") {
  auto* clip = new SoClipPlane;
  clip->plane.setValue(SbPlane(SbVec3f(1, 0.3f, 0), 2.0f)); // keeps x + 0.3 y >= 2 (times |n|)
  RaycastScene scene(30.0f, 20.0f, clip);
  shapetf::RayCastView v = scene.view();
  const SbPlane plane = clip->plane.getValue();
  v.clipPlanes.push_back({plane.getNormal()[0], plane.getNormal()[1], plane.getNormal()[2], -plane.getDistanceFromOrigin()});
  const auto ref = scene.reference(v);
  CHECK(ref != scene.reference(scene.view()));
  checkBackends(scene, ref, "clip");
}

TEST_CASE("opaque geometry drawn before the volume ends the rays", "[image][raycaster]") {
  // A black slab perpendicular to the view (looking along +y) over the right half of the image,
  // at y = 0.3 mm: the volume behind it must vanish there.
  auto* group = new SoSeparator;
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(0, 0, 0);
  material->ambientColor.setValue(0, 0, 0);
  material->specularColor.setValue(0, 0, 0);
  group->addChild(material);
  auto* move = new SoTranslation;
  move->translation.setValue(500.0f, 0.3f - 0.05f, 0.0f);
  group->addChild(move);
  auto* slab = new SoCube;
  slab->width = 1000.0f;
  slab->height = 0.1f;
  slab->depth = 1000.0f;
  group->addChild(slab);
  RaycastScene scene(0.0f, 0.0f, group);
  shapetf::RayCastView v = scene.view();
  // Orbit camera: near = diagonal, far = 3 diagonals, eye 2 diagonals before the centre (y = 0).
  const float diagonal = shapetf::length(shapetf::volumeBox(*scene.volume).size());
  const float depth = (2.0f * diagonal + 0.25f - diagonal) / (2.0f * diagonal);
  v.depth.assign(static_cast<std::size_t>(kSize) * kSize, 1.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x = kSize / 2; x < kSize; ++x) v.depth[static_cast<std::size_t>(y) * kSize + x] = depth;
  const auto ref = scene.reference(v);
  CHECK(ref != scene.reference(scene.view()));
  checkBackends(scene, ref, "depth");
}

TEST_CASE("AUTO picks the CPU on a software rasterizer, interaction coarsens, a TF change re-prepares the table", "[image][raycaster]") {
  RaycastScene scene(30.0f, 20.0f);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto still = renderer.render(scene.root);
  const std::string gl = scene.raycaster->getLastRendererName();
  INFO("GL_RENDERER " << gl);
  const bool software = gl.find("llvmpipe") != std::string::npos || gl.find("softpipe") != std::string::npos;
  CHECK(scene.raycaster->getLastBackend() == (software ? SoVolumeRaycaster::CPU : SoVolumeRaycaster::GPU));
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  renderer.render(scene.root);
  const auto fullSamples = scene.raycaster->getCasterStatistics().samples;
  scene.raycaster->interacting = TRUE;
  const auto moving = renderer.render(scene.root);
  CHECK(scene.raycaster->getCasterStatistics().samples * 4 < fullSamples);
  CHECK(moving != still);
  CHECK(shapetf::psnr(moving, still) >= 20.0); // the same picture, coarser
  scene.raycaster->interacting = FALSE;
  const auto stats = scene.raycaster->getCasterStatistics();
  scene.slices.setTable(shapetf::test::phantomTable(0.9f));
  const auto changed = renderer.render(scene.root);
  CHECK(changed != still);
  CHECK(scene.raycaster->getCasterStatistics().volumePreparations == stats.volumePreparations);
  CHECK(scene.raycaster->getCasterStatistics().tablePreparations == stats.tablePreparations + 1);
  CHECK(shapetf::psnr(changed, scene.reference(scene.view())) >= 40.0);
}

TEST_CASE("the raycaster without volume or LUT draws nothing, out-of-range fields warn", "[image][raycaster]") {
  ShapeTF::OffscreenImageRenderer renderer(64, 64);
  auto* root = new SoSeparator;
  root->ref();
  root->addChild(new SoLut);
  auto* node = new SoVolumeRaycaster;
  root->addChild(node);
  CHECK(litPixels(renderer.render(root)) == 0);
  CHECK(node->getLastBackend() == SoVolumeRaycaster::AUTO); // never drew
  root->unref();
  RaycastScene scene(30.0f, 20.0f);
  scene.raycaster->sampleDistance = 100.0f;
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  shapetf::test::CoinMessages messages;
  ShapeTF::OffscreenImageRenderer big(kSize, kSize);
  const auto clamped = big.render(scene.root);
  CHECK(messages.contains("sampleDistance"));
  scene.raycaster->sampleDistance = 16.0f;
  CHECK(big.render(scene.root) == clamped);
}

TEST_CASE("PREINTEGRATED: the CPU backend matches the reference, a TF change rebuilds only the table", "[image][raycaster]") {
  RaycastScene scene(30.0f, 20.0f);
  scene.raycaster->classification = SoVolumeRaycaster::PREINTEGRATED;
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto pre = renderer.render(scene.root);
  const auto ref = scene.reference(scene.view());
  INFO("CPU/reference " << shapetf::psnr(pre, ref) << " dB");
  CHECK(litPixels(ref) > kSize * kSize / 20);
  CHECK(shapetf::psnr(pre, ref) >= 40.0);
  const auto stats = scene.raycaster->getCasterStatistics();
  CHECK(stats.preIntegrations == 1);
  scene.raycaster->classification = SoVolumeRaycaster::POST;
  CHECK(renderer.render(scene.root) != pre);
  scene.raycaster->classification = SoVolumeRaycaster::PREINTEGRATED;
  scene.slices.setTable(shapetf::test::phantomTable(0.9f));
  const auto changed = renderer.render(scene.root);
  CHECK(changed != pre);
  CHECK(scene.raycaster->getCasterStatistics().volumePreparations == stats.volumePreparations);
  CHECK(scene.raycaster->getCasterStatistics().preIntegrations == stats.preIntegrations + 1);
  CHECK(shapetf::psnr(changed, scene.reference(scene.view())) >= 40.0);
  // Out of range: clamped with a warning naming the field.
  shapetf::test::CoinMessages messages;
  scene.raycaster->preIntegrationQuality = 3.0f;
  renderer.render(scene.root);
  CHECK(messages.contains("preIntegrationQuality"));
}

TEST_CASE("PREINTEGRATED matches the reference on both backends, plain and shaded", "[image][raycaster]") {
  RaycastScene scene(30.0f, 20.0f);
  scene.raycaster->classification = SoVolumeRaycaster::PREINTEGRATED;
  checkBackends(scene, scene.reference(scene.view()), "preintegrated");
  scene.raycaster->shading = TRUE;
  scene.raycaster->jitter = TRUE;
  checkBackends(scene, scene.reference(scene.view()), "preintegrated-shaded");
  // Once per GL context (each checkBackends renders in its own), not per frame.
  CHECK(scene.raycaster->getStatistics().preIntegrationUploads == 2);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  scene.raycaster->backend = SoVolumeRaycaster::GPU;
  const auto gpuPre = renderer.render(scene.root);
  renderer.render(scene.root);
  CHECK(scene.raycaster->getStatistics().preIntegrationUploads == 3);
  scene.raycaster->classification = SoVolumeRaycaster::POST;
  const auto gpuPost = renderer.render(scene.root);
  CHECK(scene.raycaster->getLastBackend() == SoVolumeRaycaster::GPU);
  CHECK(gpuPre != gpuPost);
  CHECK(shapetf::psnr(gpuPost, scene.reference(scene.view())) >= 35.0);
}

TEST_CASE("quality: pre-integrated at one voxel is closer to 8x the samples than post on the phantom with cta_01", "[image][raycaster][quality]") {
  std::string error;
  SoTFParams1D* params = shapetf::test::loadTransferFunction(shapetf::test::sourcePath("iv/tf/cta_01.iv"), &error);
  INFO(error);
  REQUIRE(params);
  auto* engine = new SoLUT1D;
  engine->ref();
  engine->params.setValue(params);
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  // 96^3: the phantom's skull then spans enough voxels for the rings to dominate the error.
  RaycastScene scene(30.0f, 20.0f, nullptr, shapetf::test::phantom(96));
  scene.slices.lut->arrayColor.connectFrom(&engine->arrayColor);
  scene.slices.lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  scene.slices.lut->bitsUsed.connectFrom(&params->bitsUsed);
  scene.slices.lut->dataRange.connectFrom(&params->dataRange);
  scene.raycaster->backend = SoVolumeRaycaster::CPU;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  auto render = [&](SoVolumeRaycaster::Classification c, float distance) {
    scene.raycaster->classification = c;
    scene.raycaster->sampleDistance = distance;
    return renderer.render(scene.root);
  };
  // The classifications compared as before edge refinement (its gain is checked at the end).
  scene.raycaster->edgeRefinement = 1;
  const auto fine = render(SoVolumeRaycaster::PREINTEGRATED, 0.125f);
  const auto finePost = render(SoVolumeRaycaster::POST, 0.125f);
  const auto pre = render(SoVolumeRaycaster::PREINTEGRATED, 1.0f);
  const auto post = render(SoVolumeRaycaster::POST, 1.0f);
  const double preDb = shapetf::psnr(pre, fine), postDb = shapetf::psnr(post, fine);
  const double preDbPost = shapetf::psnr(pre, finePost), postDbPost = shapetf::psnr(post, finePost);
  INFO("against 8x pre-integrated: pre " << preDb << " dB, post " << postDb << " dB; against 8x post: pre " << preDbPost
                                         << " dB, post " << postDbPost << " dB; fine pre/post " << shapetf::psnr(fine, finePost)
                                         << " dB; " << litPixels(fine) << " pixels lit");
  CHECK(litPixels(fine) > kSize * kSize / 20);
  // Measured 32.0 against 28.8 dB. The rest of the error is first order in the step for both (the
  // same at half the step: 37.8 against 35.1 dB): the data is not linear between samples one voxel
  // apart across the phantom's sharp edges, and the slab colour neglects the attenuation inside.
  CHECK(preDb >= postDb + 2.0);
  CHECK(preDbPost >= postDbPost + 2.0);
  keep("quality-cta01", pre, post);
  // Edge refinement at its defaults (docs/raycasting.md, "Edge refinement"): measured 40.4 dB
  // against 32.0 dB without, against the same 8x image.
  scene.raycaster->edgeRefinement = 3;
  const double refinedDb = shapetf::psnr(render(SoVolumeRaycaster::PREINTEGRATED, 1.0f), fine);
  INFO("pre-integrated with edge refinement " << refinedDb << " dB");
  CHECK(refinedDb >= 38.0);
  CHECK(refinedDb >= preDb + 5.0);
  engine->unref();
  params->unref();
}
