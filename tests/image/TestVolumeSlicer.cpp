// SoVolumeSlicer rendered offscreen (EGL) against the CPU reference compositor.
#include <catch2/catch.hpp>

#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoComplexity.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>

using shapetf::test::litPixels;
using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 128;

// Small phantom so that the whole layer stays fast on two llvmpipe threads.
const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(48); }

// Keeps the pair for a look when a comparison fails (build/test-tmp/...).
const shapetf::test::PngPairKeeper saveForInspection{"slicer-", kSize, kSize, "gl.png", "reference.png"};

double compareWithReference(SliceScene& scene, const std::string& name) {
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto gl = renderer.render(scene.root);
  const auto ref = scene.reference();
  const double p = shapetf::psnr(gl, ref);
  if (p < 35.0) saveForInspection(name, gl, ref);
  INFO(name << ": PSNR " << p << " dB, " << litPixels(ref) << " reference pixels lit");
  CHECK(litPixels(ref) > kSize * kSize / 20);
  return p;
}

void setup(SliceScene& scene, SoVolumeSlicer::Compositing mode, SoVolumeSlicer::TextureMode path) {
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = 80;
  scene.slicer->compositing = mode;
  scene.slicer->textureMode = path;
}

} // namespace

TEST_CASE("3D and 2D slicing match the CPU reference for ALPHA compositing", "[image][slicer]") {
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
    setup(scene, SoVolumeSlicer::ALPHA, path);
    CHECK(compareWithReference(scene, path == SoVolumeSlicer::TEXTURE_3D ? "alpha-3d" : "alpha-2d") >= 35.0);
  }
}

TEST_CASE("3D and 2D slicing match the CPU reference for MIP", "[image][slicer]") {
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    SliceScene scene(smallPhantom(), -50.0f, 10.0f, kSize, kSize);
    setup(scene, SoVolumeSlicer::MIP, path);
    CHECK(compareWithReference(scene, path == SoVolumeSlicer::TEXTURE_3D ? "mip-3d" : "mip-2d") >= 35.0);
  }
}

TEST_CASE("3D and 2D slicing match the CPU reference for AIP", "[image][slicer]") {
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    SliceScene scene(smallPhantom(), 120.0f, -25.0f, kSize, kSize);
    setup(scene, SoVolumeSlicer::AIP, path);
    // AIP averages over all planes: brighten the vessels so the image is not nearly black.
    scene.setTable(shapetf::test::phantomTable(1.0f));
    CHECK(compareWithReference(scene, path == SoVolumeSlicer::TEXTURE_3D ? "aip-3d" : "aip-2d") >= 35.0);
  }
}

TEST_CASE("Blinn-Phong shading matches the shaded CPU reference", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  setup(scene, SoVolumeSlicer::ALPHA, SoVolumeSlicer::TEXTURE_3D);
  scene.slicer->shading = TRUE;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto shaded = renderer.render(scene.root);
  CHECK(compareWithReference(scene, "shaded") >= 35.0);
  scene.slicer->shading = FALSE;
  CHECK(renderer.render(scene.root) != shaded);
}

TEST_CASE("the same input renders the same bytes twice", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 10.0f, 30.0f, kSize, kSize);
  setup(scene, SoVolumeSlicer::ALPHA, SoVolumeSlicer::TEXTURE_3D);
  ShapeTF::OffscreenImageRenderer a(kSize, kSize);
  const auto first = a.render(scene.root);
  const auto second = a.render(scene.root);
  ShapeTF::OffscreenImageRenderer b(kSize, kSize);
  const auto third = b.render(scene.root);
  CHECK(first == second);
  CHECK(first == third);
}

TEST_CASE("a TF change changes the image and uploads only the LUT", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  setup(scene, SoVolumeSlicer::ALPHA, SoVolumeSlicer::TEXTURE_3D);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto before = renderer.render(scene.root);
  const auto& stats = scene.slicer->getStatistics();
  REQUIRE(stats.volumeUploads == 1);
  const auto lutUploads = stats.lutUploads;
  scene.setTable(shapetf::test::phantomTable(0.9f));
  const auto after = renderer.render(scene.root);
  CHECK(after != before);
  CHECK(stats.volumeUploads == 1);
  CHECK(stats.lutUploads == lutUploads + 1);
  // Rendering again without a change uploads nothing.
  renderer.render(scene.root);
  CHECK(stats.lutUploads == lutUploads + 1);
  CHECK(shapetf::psnr(after, scene.reference()) >= 35.0);
}

TEST_CASE("empty-space skipping skips bricks but changes no pixel beyond 45 dB", "[image][slicer]") {
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
    setup(scene, SoVolumeSlicer::ALPHA, path);
    scene.slicer->brickSize = 8;
    ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
    scene.slicer->skipEmptySpace = FALSE;
    const auto full = renderer.render(scene.root);
    CHECK(scene.slicer->getStatistics().bricksSkipped == 0);
    scene.slicer->skipEmptySpace = TRUE;
    const auto skipped = renderer.render(scene.root);
    CHECK(scene.slicer->getStatistics().bricksSkipped > 0);
    CHECK(shapetf::psnr(full, skipped) >= 45.0);
  }
}

TEST_CASE("a volume over the brick budget is uploaded as several bricks without seams", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  setup(scene, SoVolumeSlicer::ALPHA, SoVolumeSlicer::TEXTURE_3D);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto whole = renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().textureBricks == 1);
  scene.slicer->maxBrickMegabytes = 0.05f; // 48^3 * 2 bytes = 0.21 MiB
  const auto bricked = renderer.render(scene.root);
  const auto& stats = scene.slicer->getStatistics();
  CHECK(stats.textureBricks > 1);
  CHECK(stats.volumeUploads == 2);
  CHECK(stats.textureBytes > stats.voxelBytes); // the one-voxel borders
  CHECK(shapetf::psnr(whole, bricked) >= 45.0);
}

TEST_CASE("no volume, no LUT or empty LUT arrays draw nothing and do not fail", "[image][slicer]") {
  ShapeTF::OffscreenImageRenderer renderer(64, 64);
  {
    auto* root = new SoSeparator;
    root->ref();
    root->addChild(new SoLut);
    root->addChild(new SoVolumeSlicer);
    CHECK(litPixels(renderer.render(root)) == 0);
    root->unref();
  }
  SliceScene scene(smallPhantom(), 0.0f, 0.0f, 64, 64);
  CHECK(litPixels(renderer.render(scene.root)) == 0); // empty arrays
  scene.root->removeChild(scene.lut);
  CHECK(litPixels(renderer.render(scene.root)) == 0); // no SoLut at all
  CHECK(scene.slicer->getStatistics().volumeUploads == 0);
}

TEST_CASE("numSlices 0 follows SoComplexity, interacting caps the slices", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 0.0f, 0.0f, 64, 64);
  scene.setTable(shapetf::test::phantomTable());
  ShapeTF::OffscreenImageRenderer renderer(64, 64);
  renderer.render(scene.root);
  // Looking along +y at a 48^3 phantom at Coin's default complexity 0.5: pre-integrated on
  // TEXTURE_3D one slab per two voxels (6 samples each), POST and TEXTURE_2D one slice per voxel.
  CHECK(scene.slicer->getStatistics().slices == 24);
  CHECK(scene.slicer->getSlabSamples() == 6);
  scene.slicer->classification = SoVolumeSlicer::POST;
  renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().slices == 48);
  scene.slicer->classification = SoVolumeSlicer::PREINTEGRATED;
  scene.slicer->textureMode = SoVolumeSlicer::TEXTURE_2D;
  renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().slices == 48);
  CHECK(scene.slicer->getSlabSamples() == 3);
  scene.slicer->textureMode = SoVolumeSlicer::TEXTURE_3D;
  auto* complexity = new SoComplexity;
  complexity->value = 1.0f;
  scene.root->insertChild(complexity, 1);
  renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().slices == 48);
  scene.slicer->classification = SoVolumeSlicer::POST;
  renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().slices == 96);
  scene.slicer->interacting = TRUE;
  scene.slicer->interactiveSlices = 12;
  const auto coarse = renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().slices == 12);
  scene.slicer->numSlices = 12;
  scene.slicer->interacting = FALSE;
  CHECK(renderer.render(scene.root) == coarse);
}

TEST_CASE("GL objects live per context and go when Coin destroys the context", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 0.0f, 0.0f, 32, 32);
  scene.setTable(shapetf::test::phantomTable());
  {
    ShapeTF::OffscreenImageRenderer a(32, 32);
    ShapeTF::OffscreenImageRenderer b(32, 32);
    a.render(scene.root);
    b.render(scene.root);
    CHECK(scene.slicer->getContextCount() == 2);
    CHECK(scene.slicer->getStatistics().volumeUploads == 2);
  }
  CHECK(scene.slicer->getContextCount() == 0);
}

TEST_CASE("neighbouring 16-bit values stay apart: no 8-bit squeeze, 65536-entry tables", "[image][slicer]") {
  // Left half of the volume stores 40000, right half 40001; the 16-bit table makes 40000 red and
  // 40001 green. Any reduction below 16 bits would give both halves the same colour.
  auto v = std::make_shared<shapetf::Volume>();
  v->dims = {{16, 16, 16}};
  v->bitsUsed = 16;
  v->voxels.resize(v->voxelCount());
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) v->voxels[(static_cast<std::size_t>(z) * 16 + y) * 16 + x] = x < 8 ? 40000 : 40001;
  std::vector<shapetf::Rgb> colors(65536, {0, 0, 0});
  std::vector<float> alpha(65536, 0.0f);
  colors[40000] = {1, 0, 0};
  colors[40001] = {0, 1, 0};
  alpha[40000] = alpha[40001] = 1.0f;
  SliceScene scene(v, 0.0f, 90.0f, 32, 32); // looking down z: x to the right
  scene.setTable(shapetf::makeClassification(colors, alpha, 0.0f, 65536.0f));
  scene.slicer->compositing = SoVolumeSlicer::MIP;
  scene.slicer->numSlices = 8;
  ShapeTF::OffscreenImageRenderer renderer(32, 32);
  const auto image = renderer.render(scene.root);
  const auto reference = scene.reference();
  CHECK(shapetf::psnr(image, reference) >= 35.0);
  // Find a pure red and a pure green pixel on the centre row.
  bool red = false, green = false;
  for (int x = 0; x < 32; ++x) {
    const std::uint8_t* p = &image[(16 * 32 + static_cast<std::size_t>(x)) * 3];
    red = red || (p[0] == 255 && p[1] == 0);
    green = green || (p[0] == 0 && p[1] == 255);
  }
  CHECK(red);
  CHECK(green);
  CHECK(scene.slicer->getStatistics().textureBytes == 16u * 16u * 16u * 2u); // GL_R16
}

TEST_CASE("a new volume with the same revision, or a new brick size, is noticed", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, 64, 64);
  setup(scene, SoVolumeSlicer::ALPHA, SoVolumeSlicer::TEXTURE_2D);
  scene.slicer->numSlices = 40;
  ShapeTF::OffscreenImageRenderer renderer(64, 64);
  renderer.render(scene.root);
  const int skippedAt16 = scene.slicer->getStatistics().bricksSkipped;
  scene.slicer->brickSize = 4;
  renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().bricksSkipped > skippedAt16); // finer bricks skip more
  CHECK(shapetf::psnr(renderer.render(scene.root), scene.reference()) >= 35.0);
  // Another volume object under the same revision number: uploaded, not mistaken for the old one.
  const auto uploads = scene.slicer->getStatistics().volumeUploads;
  scene.volume = shapetf::test::phantom(40);
  const auto image = renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().volumeUploads == uploads + 1);
  CHECK(shapetf::psnr(image, scene.reference()) >= 35.0);
}

TEST_CASE("SoLoadRaw feeds the slicer: its phantom renders like the reference, a reload re-uploads", "[image][slicer]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  setup(scene, SoVolumeSlicer::ALPHA, SoVolumeSlicer::TEXTURE_3D);
  auto* loader = new SoLoadRaw;
  loader->phantomSize = 40;
  scene.root->replaceChild(scene.source, loader);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto first = renderer.render(scene.root);
  scene.volume = loader->getVolume();
  REQUIRE(scene.volume);
  CHECK(scene.volume->dims[0] == 40);
  CHECK(shapetf::psnr(first, scene.reference()) >= 35.0);
  CHECK(scene.slicer->getStatistics().volumeUploads == 1);
  loader->phantomSize = 32;
  const auto second = renderer.render(scene.root);
  scene.volume = loader->getVolume();
  CHECK(scene.volume->dims[0] == 32);
  CHECK(scene.slicer->getStatistics().volumeUploads == 2);
  CHECK(shapetf::psnr(second, scene.reference()) >= 35.0);
}

TEST_CASE("out-of-range slicer fields are clamped with a warning naming the value", "[image][slicer]") {
  shapetf::test::CoinMessages messages;
  SliceScene scene(smallPhantom(), 0.0f, 0.0f, 32, 32);
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = -5;
  scene.slicer->brickSize = 1;
  scene.slicer->maxBrickMegabytes = NAN;
  ShapeTF::OffscreenImageRenderer renderer(32, 32);
  renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().slices == 24); // automatic: pre-integrated 3D, two voxels a slab
  CHECK(messages.contains("numSlices -5"));
  renderer.render(scene.root);
  CHECK(messages.count("numSlices -5") == 1); // not again for the same problem
  scene.slicer->numSlices = 48;
  renderer.render(scene.root);
  CHECK(messages.contains("brickSize 1"));
  scene.slicer->brickSize = 16;
  renderer.render(scene.root);
  CHECK(messages.contains("maxBrickMegabytes nan"));
}
