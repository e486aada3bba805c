// Pre-integrated classification in SoVolumeSlicer: GL against the CPU reference on both texture
// paths, POST kept, fewer rings than post-classification at the same slice count, table uploads.
#include <catch2/catch.hpp>

#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>

using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 128;

const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(48); }

// A ball of radius 0.4 of the box in a 40^3 volume, 12-bit values rising smoothly outwards:
// a steep TF on it gives the classic slice rings with post-classification.
const std::shared_ptr<const shapetf::Volume>& ball() {
  static const auto volume = [] {
    auto v = std::make_shared<shapetf::Volume>();
    const int n = 40;
    v->dims = {{n, n, n}};
    v->bitsUsed = 12;
    v->valueOffset = -1024.0f;
    v->voxels.resize(v->voxelCount());
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const double dx = x + 0.5 - n / 2.0, dy = y + 0.5 - n / 2.0, dz = z + 0.5 - n / 2.0;
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz) / (0.4 * n);
          v->voxels[(static_cast<std::size_t>(z) * n + y) * n + x] = static_cast<std::uint16_t>(std::lround(std::min(r, 1.5) * 2000.0));
        }
    return std::shared_ptr<const shapetf::Volume>(v);
  }();
  return volume;
}

// Thin shells: opaque only for values 1000..1040 (radius 0.5 .. 0.52 of the ball), and a faint
// blue ramp inside.
shapetf::Classification shellTable() {
  std::vector<shapetf::Rgb> colors(4096, {0.2f, 0.3f, 1.0f});
  std::vector<float> alpha(4096, 0.0f);
  for (int i = 0; i < 4096; ++i) {
    const float value = static_cast<float>(i) - 1024.0f;
    if (value >= 1000.0f && value <= 1040.0f) {
      colors[static_cast<std::size_t>(i)] = {1.0f, 0.9f, 0.7f};
      alpha[static_cast<std::size_t>(i)] = 0.7f;
    } else if (value < 700.0f) {
      alpha[static_cast<std::size_t>(i)] = 0.01f;
    }
  }
  return shapetf::makeClassification(colors, alpha, -1024.0f, 3072.0f);
}

const shapetf::test::PngPairKeeper save{"preint-", kSize, kSize, "gl.png", "reference.png"};

double glAgainstReference(SliceScene& scene, const std::string& name) {
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto gl = renderer.render(scene.root);
  const auto ref = scene.reference();
  const double p = shapetf::psnr(gl, ref);
  if (p < 40.0) save(name, gl, ref);
  CHECK(shapetf::test::litPixels(ref) > kSize * kSize / 20);
  return p;
}

} // namespace

TEST_CASE("pre-integrated slicing matches the CPU reference on both paths and shaded", "[image][slicer][preintegration]") {
  struct Case {
    const char* name;
    SoVolumeSlicer::TextureMode path;
    bool shading;
  };
  for (const Case& c : {Case{"3d", SoVolumeSlicer::TEXTURE_3D, false}, Case{"2d", SoVolumeSlicer::TEXTURE_2D, false},
                        Case{"3d-shaded", SoVolumeSlicer::TEXTURE_3D, true}}) {
    for (const auto& volume : {smallPhantom(), ball()}) {
      SliceScene scene(volume, 30.0f, 20.0f, kSize, kSize);
      scene.setTable(volume == ball() ? shellTable() : shapetf::test::phantomTable());
      scene.slicer->numSlices = 60;
      scene.slicer->textureMode = c.path;
      scene.slicer->shading = c.shading;
      REQUIRE(scene.slicer->classification.getValue() == SoVolumeSlicer::PREINTEGRATED); // the default
      const double p = glAgainstReference(scene, std::string(c.name) + (volume == ball() ? "-ball" : "-phantom"));
      INFO(c.name << (volume == ball() ? " ball" : " phantom") << ": PSNR " << p << " dB");
      CHECK(p >= 40.0);
      CHECK(scene.slicer->getStatistics().preIntegrationUploads == 1);
    }
  }
}

TEST_CASE("post-classification is still there and matches its reference", "[image][slicer][preintegration]") {
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    SliceScene scene(ball(), -40.0f, 25.0f, kSize, kSize);
    scene.setTable(shellTable());
    scene.slicer->numSlices = 60;
    scene.slicer->textureMode = path;
    scene.slicer->classification = SoVolumeSlicer::POST;
    const double p = glAgainstReference(scene, path == SoVolumeSlicer::TEXTURE_3D ? "post-3d" : "post-2d");
    INFO("post: PSNR " << p << " dB");
    CHECK(p >= 40.0);
    CHECK(scene.slicer->getStatistics().preIntegrationUploads == 0);
  }
}

TEST_CASE("pre-integration removes slice rings: few slices agree with many", "[image][slicer][preintegration]") {
  // The same renderer at 24 and at 192 slices: post-classification misses the thin shell between
  // slices (rings), pre-integration integrates it.
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    double error[2] = {0, 0};
    for (auto mode : {SoVolumeSlicer::POST, SoVolumeSlicer::PREINTEGRATED}) {
      SliceScene scene(ball(), 20.0f, 15.0f, kSize, kSize);
      scene.setTable(shellTable());
      scene.slicer->textureMode = path;
      scene.slicer->classification = mode;
      scene.slicer->numSlices = 192;
      const auto fine = renderer.render(scene.root);
      scene.slicer->numSlices = 24;
      const auto coarse = renderer.render(scene.root);
      error[mode == SoVolumeSlicer::POST ? 0 : 1] = shapetf::psnr(coarse, fine);
      if (mode == SoVolumeSlicer::PREINTEGRATED && error[1] < 30.0) save("rings", coarse, fine);
    }
    INFO((path == SoVolumeSlicer::TEXTURE_3D ? "3D" : "2D") << ": 24 vs 192 slices, post " << error[0] << " dB, pre-integrated "
                                                            << error[1] << " dB");
    CHECK(error[1] >= error[0] + 8.0);
    CHECK(error[1] >= 30.0);
  }
}

TEST_CASE("a TF change uploads the tables, never the volume, a new view uploads nothing", "[image][slicer][preintegration]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, 64, 64);
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = 40;
  ShapeTF::OffscreenImageRenderer renderer(64, 64);
  const auto before = renderer.render(scene.root);
  const auto& stats = scene.slicer->getStatistics();
  CHECK(stats.volumeUploads == 1);
  CHECK(stats.preIntegrationUploads == 1);
  CHECK(stats.preIntegrationSize == 512); // 12-bit phantom at the default quality 0.5
  scene.setTable(shapetf::test::phantomTable(0.9f));
  const auto after = renderer.render(scene.root);
  CHECK(after != before);
  CHECK(stats.volumeUploads == 1);
  CHECK(stats.preIntegrationUploads == 2);
  auto* turned = ShapeTF::makeOrbitCamera(shapetf::volumeBox(*scene.volume), 75.0f, -10.0f, 64, 64);
  scene.root->replaceChild(scene.camera, turned);
  scene.camera = turned;
  renderer.render(scene.root);
  CHECK(stats.preIntegrationUploads == 2); // the slab length is applied per fragment
  for (const auto& [quality, size] : {std::pair{0.0f, 256}, {1.0f, 1024}}) {
    scene.slicer->preIntegrationQuality = quality;
    renderer.render(scene.root);
    CHECK(stats.preIntegrationSize == size);
  }
  CHECK(stats.volumeUploads == 1);
  CHECK(shapetf::psnr(renderer.render(scene.root), scene.reference()) >= 40.0);
}

TEST_CASE("MIP and AIP ignore the classification field", "[image][slicer][preintegration]") {
  for (auto mode : {SoVolumeSlicer::MIP, SoVolumeSlicer::AIP}) {
    SliceScene scene(smallPhantom(), 30.0f, 20.0f, 64, 64);
    scene.setTable(shapetf::test::phantomTable(1.0f));
    scene.slicer->numSlices = 40;
    scene.slicer->compositing = mode;
    ShapeTF::OffscreenImageRenderer renderer(64, 64);
    const auto pre = renderer.render(scene.root);
    scene.slicer->classification = SoVolumeSlicer::POST;
    CHECK(renderer.render(scene.root) == pre);
    CHECK(scene.slicer->getStatistics().preIntegrationUploads == 0);
  }
}

TEST_CASE("the pre-integration fields: defaults, names in files, out-of-range warnings", "[image][slicer][preintegration]") {
  SoVolumeSlicer* slicer = new SoVolumeSlicer;
  slicer->ref();
  CHECK(slicer->classification.getValue() == SoVolumeSlicer::PREINTEGRATED);
  CHECK(slicer->preIntegrationQuality.getValue() == 0.5f);
  CHECK(slicer->slabSamples.getValue() == 0); // automatic
  CHECK(slicer->getSlabSamples() == 6);        // numSlices 0 on TEXTURE_3D
  slicer->numSlices = 40;
  CHECK(slicer->getSlabSamples() == 3);
  slicer->numSlices = 0;
  slicer->textureMode = SoVolumeSlicer::TEXTURE_2D;
  CHECK(slicer->getSlabSamples() == 3);
  CHECK(slicer->opacityUnitDistance.getValue() == 0.0f);
  CHECK(slicer->classification.set("POST"));
  CHECK(slicer->classification.getValue() == SoVolumeSlicer::POST);
  CHECK_FALSE(slicer->classification.set("PREINTEGRATE"));
  slicer->unref();

  shapetf::test::CoinMessages messages;
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, 32, 32);
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = 20;
  scene.slicer->slabSamples = 80;
  scene.slicer->preIntegrationQuality = 3.0f;
  ShapeTF::OffscreenImageRenderer renderer(32, 32);
  const auto clamped = renderer.render(scene.root);
  CHECK(messages.contains("slabSamples 80"));
  CHECK(messages.contains("preIntegrationQuality 3"));
  CHECK(scene.slicer->getStatistics().preIntegrationSize == 1024);
  scene.slicer->slabSamples = 64;
  scene.slicer->preIntegrationQuality = 1.0f;
  CHECK(renderer.render(scene.root) == clamped);
}
