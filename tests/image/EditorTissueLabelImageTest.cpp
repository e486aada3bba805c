// The editor's tissue labels rendered offscreen (EGL): the name of a named primitive appears as
// light text just above its plateau, and disappears when the name is cleared. With
// SHAPETF_TISSUE_LABEL_IMAGE set, the frame is also written there as a PNG.
#include "EditorImageScene.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoOrthographicCamera.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

using namespace shapetf;

namespace {

TransferFunction cta() {
  TransferFunction tf; // 12-bit CT, -1024..3072 HU, as iv/tf/cta_01.iv
  auto p = [&](float hu) { return tf.toPosition(hu); };
  Trapezoid vessels;
  vessels.lowerLeft = p(120);
  vessels.upperLeft = p(170);
  vessels.upperRight = p(420);
  vessels.lowerRight = p(480);
  vessels.height = 0.45f;
  vessels.colors.fill({0.8f, 0.1f, 0.1f});
  vessels.tissue = "vessels";
  Trapezoid bone;
  bone.lowerLeft = p(900);
  bone.upperLeft = p(1500);
  bone = toRamp(bone);
  bone.height = 0.85f;
  bone.colors.fill({1.0f, 0.95f, 0.85f});
  bone.tissue = "bone";
  tf.trapezoids = {vessels, bone};
  return tf;
}

/// Pixels brighter than 170 in every channel (the labels' light grey) in the world rectangle.
int lightPixels(const std::vector<std::uint8_t>& image, int width, int height, const SbViewVolume& vv, float x0,
                float x1, float y0, float y1) {
  SbVec3f a, b;
  vv.projectToScreen(SbVec3f(x0, y0, 0), a);
  vv.projectToScreen(SbVec3f(x1, y1, 0), b);
  int count = 0;
  for (int row = std::max(0, int(a[1] * height)); row <= std::min(height - 1, int(b[1] * height)); ++row)
    for (int x = std::max(0, int(a[0] * width)); x <= std::min(width - 1, int(b[0] * width)); ++x) {
      const std::uint8_t* px = &image[3 * (std::size_t(row) * width + x)];
      if (px[0] > 170 && px[1] > 170 && px[2] > 170) ++count;
    }
  return count;
}

} // namespace

TEST_CASE("the editor draws each primitive's tissue name over it", "[image][editor][tissue]") {
  const int width = 640, height = 400;
  const TransferFunction tf = cta();
  auto* params = new SoTFParams1D;
  params->setFromModel(tf);
  test::EditorImageScene scene(params);
  const std::vector<std::uint8_t> named = scene.render(width, height);
  REQUIRE(named.size() == std::size_t(width) * height * 3);
  const SbViewVolume vv = scene.viewVolume(width, height);
  const float ppu = height / scene.editor()->getCamera()->height.getValue();
  const float top = 0.45f * layout::kCurveHeight;
  // A band a line high over the vessels' plateau, above its corner draggers (half size 0.015).
  const float bandLow = top + 0.016f + 1.0f / ppu, bandHigh = top + 0.016f + 14.0f / ppu;
  auto vesselLabel = [&](const std::vector<std::uint8_t>& image) {
    return lightPixels(image, width, height, vv, tf.trapezoids[0].upperLeft - 0.02f, tf.trapezoids[0].upperRight + 0.02f,
                       bandLow, bandHigh);
  };
  // The same band further right, over empty curve area: the background there.
  auto emptyBand = [&](const std::vector<std::uint8_t>& image) {
    return lightPixels(image, width, height, vv, tf.toPosition(600), tf.toPosition(850), bandLow, bandHigh);
  };
  const int withName = vesselLabel(named);
  CHECK(withName >= 12);
  CHECK(emptyBand(named) == 0);
  params->getTrapezoid(0)->tissue = "";
  const std::vector<std::uint8_t> unnamed = scene.render(width, height);
  CHECK(vesselLabel(unnamed) == 0);
  // Above the bone ramp's plateau (height 0.85): its label too.
  const float boneTop = 0.85f * layout::kCurveHeight;
  CHECK(lightPixels(unnamed, width, height, vv, tf.trapezoids[1].upperLeft + 0.02f, 0.98f, boneTop + 0.016f + 1.0f / ppu,
                    boneTop + 0.016f + 14.0f / ppu) >= 12);
  if (const char* out = std::getenv("SHAPETF_TISSUE_LABEL_IMAGE")) writePng(out, width, height, 3, named, true);
}
