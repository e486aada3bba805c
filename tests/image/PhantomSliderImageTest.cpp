// The PCA slider on the CTA phantom: pca_A.iv and pca_F.iv (slider ends, thesis Figure 7.4) change
// the rendered vessels and aneurysm, seen from above inside the open skull, not the head's rim.
#include <catch2/catch.hpp>

#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace {

constexpr int kSize = 128;

std::vector<std::uint8_t> renderWithTf(shapetf::test::SliceScene& scene, const std::string& tf) {
  std::string error;
  SoTFParams1D* params = shapetf::test::loadTransferFunction(shapetf::test::sourcePath(tf), &error);
  INFO(error);
  REQUIRE(params);
  auto* engine = new SoLUT1D;
  engine->ref();
  engine->params.setValue(params);
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  scene.lut->arrayColor.connectFrom(&engine->arrayColor);
  scene.lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  scene.lut->bitsUsed.connectFrom(&params->bitsUsed);
  scene.lut->dataRange.connectFrom(&params->dataRange);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  auto image = renderer.render(scene.root);
  for (SoField* f : std::vector<SoField*>{&scene.lut->arrayColor, &scene.lut->arrayAlpha, &scene.lut->bitsUsed, &scene.lut->dataRange})
    f->disconnect();
  engine->unref();
  params->unref();
  return image;
}

} // namespace

TEST_CASE("phantom: the PCA slider changes the vessels seen from above, not the rim", "[image][phantom]") {
  shapetf::HeadPhantomOptions options;
  options.size = 64;
  const shapetf::HeadPhantomImage phantom = shapetf::makeHeadPhantomImage(options);
  auto volume = std::make_shared<const shapetf::Volume>(phantom.volume);
  shapetf::test::SliceScene scene(volume, 180.0f, 60.0f, kSize, kSize); // shapetf render's phantom view
  const auto a = renderWithTf(scene, "iv/tf/pca_A.iv");
  const auto f = renderWithTf(scene, "iv/tf/pca_F.iv");

  // Where the vessels and the head project, from the label volume.
  const SbViewVolume vv = scene.camera->getViewVolume(1.0f);
  std::vector<std::uint8_t> vessel(kSize * kSize, 0), head(kSize * kSize, 0);
  const auto& d = volume->dims;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const auto label = static_cast<shapetf::HeadPhantomLabel>(phantom.labels[(std::size_t(k) * d[1] + j) * d[0] + i]);
        if (label == shapetf::HeadPhantomLabel::AIR) continue;
        const float s = volume->spacing[0];
        SbVec3f screen;
        vv.projectToScreen(SbVec3f((i + 0.5f - d[0] / 2.0f) * s, (j + 0.5f - d[1] / 2.0f) * s, (k + 0.5f - d[2] / 2.0f) * s), screen);
        // A voxel covers about one pixel: splat 3 x 3 so that the masks have no holes.
        const int cx = static_cast<int>(screen[0] * kSize), cy = static_cast<int>(screen[1] * kSize);
        for (int y = cy - 1; y <= cy + 1; ++y)
          for (int x = cx - 1; x <= cx + 1; ++x) {
            if (x < 0 || y < 0 || x >= kSize || y >= kSize) continue;
            head[std::size_t(y) * kSize + x] = 1;
            if (label == shapetf::HeadPhantomLabel::VESSEL || label == shapetf::HeadPhantomLabel::ANEURYSM)
              vessel[std::size_t(y) * kSize + x] = 1;
          }
      }
  // The rim: head pixels within 4 pixels of the silhouette.
  double vesselDiff = 0.0, rimDiff = 0.0;
  int vesselPixels = 0, rimPixels = 0;
  for (int y = 4; y < kSize - 4; ++y)
    for (int x = 4; x < kSize - 4; ++x) {
      const std::size_t p = std::size_t(y) * kSize + x;
      if (!head[p]) continue;
      bool rim = false;
      for (int v = -4; v <= 4 && !rim; ++v)
        for (int u = -4; u <= 4 && !rim; ++u) rim = !head[std::size_t(y + v) * kSize + x + u];
      double diff = 0.0;
      for (int c = 0; c < 3; ++c) diff += std::abs(int(a[3 * p + c]) - int(f[3 * p + c])) / 3.0;
      if (rim) {
        rimDiff += diff;
        ++rimPixels;
      } else if (vessel[p]) {
        vesselDiff += diff;
        ++vesselPixels;
      }
    }
  INFO("head pixels " << std::count(head.begin(), head.end(), 1) << ", vessel pixels " << std::count(vessel.begin(), vessel.end(), 1));
  REQUIRE(vesselPixels > 100);
  REQUIRE(rimPixels > 100);
  vesselDiff /= vesselPixels;
  rimDiff /= rimPixels;
  INFO("mean |A - F| over " << vesselPixels << " vessel pixels: " << vesselDiff << ", over " << rimPixels
                            << " rim pixels: " << rimDiff);
  CHECK(vesselDiff > 20.0);
  CHECK(vesselDiff > 3.0 * rimDiff);
}
