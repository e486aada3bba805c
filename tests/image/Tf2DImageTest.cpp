// SoVolumeSlicer with a 2D lookup table (value x gradient magnitude) against the CPU reference,
// and against the same renderer with 1D tables.
#include <catch2/catch.hpp>

#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>

using shapetf::test::litPixels;
using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 128;
constexpr int kRows = 32;

const std::shared_ptr<const shapetf::Volume>& phantom() {
  static const auto volume = shapetf::test::phantom(56);
  return volume;
}

const shapetf::Volume& gradient() {
  static const shapetf::Volume g = shapetf::computeGradientMagnitude(*phantom());
  return g;
}

float gradientTop() { return 0.6f * gradient().maxValue; }

// Writes a 2D table into the SoLut: rows g of `row(g)` (4096 RGBA entries each), over
// [0, gradientTop()].
template <typename Row>
void setTable2D(SoLut* lut, Row row) {
  lut->arrayColor.setNum(4096 * kRows);
  lut->arrayAlpha.setNum(4096 * kRows);
  SbColor* c = lut->arrayColor.startEditing();
  float* a = lut->arrayAlpha.startEditing();
  for (int g = 0; g < kRows; ++g) {
    const shapetf::Classification t = row(g);
    for (int v = 0; v < 4096; ++v) {
      const float* e = &t.rgba[4 * static_cast<std::size_t>(v)];
      c[g * 4096 + v].setValue(e[0], e[1], e[2]);
      a[g * 4096 + v] = e[3];
    }
  }
  lut->arrayColor.finishEditing();
  lut->arrayAlpha.finishEditing();
  lut->bitsUsed = 12;
  lut->dataRange.setValue(-1024.0f, 3072.0f);
  lut->gradientEntries = kRows;
  lut->gradientRange.setValue(0.0f, gradientTop());
}

// The phantom table with the vessel range kept only at low gradient (vessel interiors), fading
// out over the rows 8..14: the bone-edge voxels that pass through the vessel range vanish.
shapetf::Classification lowGradientRow(int g, float vesselAlpha = 0.4f) {
  shapetf::Classification t = shapetf::test::phantomTable(vesselAlpha);
  const float keep = std::clamp((14.0f - static_cast<float>(g)) / 6.0f, 0.0f, 1.0f);
  for (int v = 0; v < 4096; ++v) {
    const float hu = -1024.0f + static_cast<float>(v);
    if (hu >= 150.0f && hu <= 500.0f) t.rgba[4 * static_cast<std::size_t>(v) + 3] *= keep;
  }
  return t;
}

const shapetf::test::PngPairKeeper keep{"tf2d-", kSize, kSize, "a.png", "b.png"};

} // namespace

TEST_CASE("a 2D LUT on the 3D path matches the CPU reference with 2D classification", "[image][slicer][tf2d]") {
  for (auto mode : {SoVolumeSlicer::ALPHA, SoVolumeSlicer::MIP}) {
    SliceScene scene(phantom(), 30.0f, 20.0f, kSize, kSize);
    setTable2D(scene.lut, [](int g) { return lowGradientRow(g); });
    scene.slicer->numSlices = 90;
    scene.slicer->classification = SoVolumeSlicer::POST;
    scene.slicer->compositing = mode;
    shapetf::test::CoinMessages messages;
    ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
    const auto gl = renderer.render(scene.root);
    shapetf::ReferenceOptions options;
    options.gradient = &gradient();
    const auto ref = scene.reference(options, nullptr, nullptr);
    const double p = shapetf::psnr(gl, ref);
    if (p < 35.0) keep(mode == SoVolumeSlicer::ALPHA ? "alpha" : "mip", gl, ref);
    INFO("PSNR " << p << " dB, " << litPixels(ref) << " pixels lit");
    CHECK(litPixels(ref) > kSize * kSize / 20);
    CHECK(p >= 35.0);
    CHECK_FALSE(messages.contains("SoVolumeSlicer"));
    CHECK_FALSE(messages.contains("SoLut"));
    CHECK(scene.slicer->getStatistics().frames2D == 1);
    // The gradient band matters: the 1D reference with the envelope differs visibly.
    const auto envelope = scene.reference();
    CHECK(shapetf::psnr(gl, envelope) < p - 5.0);
  }
}

TEST_CASE("a 2D LUT whose rows all equal a 1D LUT renders that 1D LUT's image", "[image][slicer][tf2d]") {
  SliceScene scene(phantom(), -40.0f, 15.0f, kSize, kSize);
  scene.slicer->numSlices = 90;
  scene.slicer->classification = SoVolumeSlicer::POST;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  scene.setTable(shapetf::test::phantomTable());
  const auto oneD = renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().frames2D == 0);
  setTable2D(scene.lut, [](int) { return shapetf::test::phantomTable(); });
  const auto twoD = renderer.render(scene.root);
  CHECK(scene.slicer->getStatistics().frames2D == 1);
  const double p = shapetf::psnr(oneD, twoD);
  INFO("PSNR " << p << " dB");
  if (p < 45.0) keep("rows", oneD, twoD);
  CHECK(litPixels(oneD) > kSize * kSize / 20);
  CHECK(p >= 45.0);
}

TEST_CASE("2D LUT: the gradient is uploaded once, a TF change uploads only the 2D table", "[image][slicer][tf2d]") {
  SliceScene scene(phantom(), 10.0f, 30.0f, kSize, kSize);
  scene.slicer->numSlices = 40;
  scene.slicer->classification = SoVolumeSlicer::POST;
  setTable2D(scene.lut, [](int g) { return lowGradientRow(g); });
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto first = renderer.render(scene.root);
  const auto& stats = scene.slicer->getStatistics();
  CHECK(stats.volumeUploads == 1);
  CHECK(stats.gradientUploads == 1);
  CHECK(stats.lut2DUploads == 1);
  CHECK(stats.gradientTextureBytes == stats.textureBytes);
  setTable2D(scene.lut, [](int g) { return lowGradientRow(g, 0.8f); });
  const auto second = renderer.render(scene.root);
  CHECK(stats.volumeUploads == 1);
  CHECK(stats.gradientUploads == 1);
  CHECK(stats.lut2DUploads == 2);
  CHECK(first != second);
}

TEST_CASE("2D LUT: PREINTEGRATED falls back to POST, TEXTURE_2D to the envelope, each with one warning", "[image][slicer][tf2d]") {
  SliceScene scene(phantom(), 30.0f, 20.0f, kSize, kSize);
  scene.slicer->numSlices = 60;
  setTable2D(scene.lut, [](int g) { return lowGradientRow(g); });
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  shapetf::test::CoinMessages messages;
  scene.slicer->classification = SoVolumeSlicer::PREINTEGRATED;
  const auto pre = renderer.render(scene.root);
  renderer.render(scene.root);
  CHECK(messages.count("PREINTEGRATED needs a 4D table") == 1);
  scene.slicer->classification = SoVolumeSlicer::POST;
  const auto post = renderer.render(scene.root);
  CHECK(pre == post);
  CHECK(scene.slicer->getStatistics().preIntegrationUploads == 0);

  scene.slicer->textureMode = SoVolumeSlicer::TEXTURE_2D;
  messages.clear();
  const auto path2D = renderer.render(scene.root);
  renderer.render(scene.root);
  CHECK(messages.count("TEXTURE_2D classifies with its value envelope") == 1);
  // The same as the envelope given as a 1D table.
  scene.setTable(*scene.lut->getTable());
  scene.lut->gradientEntries = 1;
  const auto envelope = renderer.render(scene.root);
  CHECK(shapetf::psnr(path2D, envelope) >= 60.0);
}

TEST_CASE("2D LUT on a bricked upload: the gradient takes the value texture's bricks, no seams", "[image][slicer][tf2d]") {
  SliceScene scene(phantom(), 30.0f, 20.0f, kSize, kSize);
  scene.slicer->numSlices = 60;
  scene.slicer->classification = SoVolumeSlicer::POST;
  setTable2D(scene.lut, [](int g) { return lowGradientRow(g); });
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto whole = renderer.render(scene.root);
  scene.slicer->maxBrickMegabytes = 0.08f; // 56^3 * 2 bytes = 0.33 MiB
  shapetf::test::CoinMessages messages;
  const auto bricked = renderer.render(scene.root);
  const auto& stats = scene.slicer->getStatistics();
  CHECK(stats.textureBricks > 1);
  CHECK(stats.gradientUploads == 2);
  CHECK(stats.frames2D == 2);
  CHECK_FALSE(messages.contains("SoVolumeSlicer"));
  CHECK(shapetf::psnr(whole, bricked) >= 45.0);
}
