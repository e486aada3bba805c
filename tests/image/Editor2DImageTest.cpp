// SoTransferEditor with a 2D description rendered offscreen (EGL): the joint histogram's grey is
// in the plane where its counts are, the selected primitive's footprint outline is amber where
// its edges are, another's is grey-blue. With SHAPETF_EDITOR_2D_IMAGE set
// (scripts/make-editor-image.sh) iv/tf/2d/cta_01_2d.iv is also rendered at 960 x 720 over the joint
// histogram of the 256^3 head phantom (core/HeadPhantom.h, gradients of core/GradientVolume.h)
// and written there as a PNG.
#include "EditorImageScene.h"

#include <support/TestSupport.h>

#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/JointHistogram.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

using namespace shapetf;

namespace {

struct Frame {
  std::vector<std::uint8_t> rgb;
  int width = 0, height = 0;
  SbViewVolume volume;
  /// The pixels within `radius` of world (x, y).
  std::vector<std::array<int, 3>> around(float x, float y, int radius) const {
    SbVec3f s;
    volume.projectToScreen(SbVec3f(x, y, 0), s);
    const int cx = static_cast<int>(s[0] * width), cy = static_cast<int>(s[1] * height);
    std::vector<std::array<int, 3>> out;
    for (int j = cy - radius; j <= cy + radius; ++j)
      for (int i = cx - radius; i <= cx + radius; ++i) {
        if (i < 0 || j < 0 || i >= width || j >= height) continue;
        const std::uint8_t* p = &rgb[3 * (std::size_t(j) * width + i)];
        out.push_back({p[0], p[1], p[2]});
      }
    return out;
  }
};

bool anyNear(const std::vector<std::array<int, 3>>& pixels, int r, int g, int b, int tolerance = 12) {
  for (const auto& p : pixels)
    if (std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance)
      return true;
  return false;
}

Frame render(test::EditorImageScene& scene, int w, int h) {
  Frame f;
  f.rgb = scene.render(w, h);
  f.width = w;
  f.height = h;
  f.volume = scene.viewVolume(w, h);
  return f;
}

} // namespace

TEST_CASE("the editor's 2D plane: histogram grey and footprint outlines where expected", "[image][editor][2d]") {
  TransferFunction2D tf;
  Trapezoid2D a; // the selected one: value 0.2 .. 0.5, gradients 0.2 .. 0.7
  a.value.lowerLeft = 0.2f;
  a.value.upperLeft = 0.25f;
  a.value.upperRight = 0.45f;
  a.value.lowerRight = 0.5f;
  a.gradientLowerLeft = 0.2f;
  a.gradientUpperLeft = 0.3f;
  a.gradientUpperRight = 0.6f;
  a.gradientLowerRight = 0.7f;
  Trapezoid2D b = a; // another: value 0.7 .. 0.9
  b.value.lowerLeft = 0.7f;
  b.value.upperLeft = 0.75f;
  b.value.upperRight = 0.85f;
  b.value.lowerRight = 0.9f;
  tf.primitives = {a, b};
  auto* params = new SoTFParams2D;
  params->setFromModel(tf);
  test::EditorImageScene scene(params);
  SoTransferEditor* editor = scene.editor();
  // 8 x 4 bins over the whole plane: one full bin at value bin 0, gradient bin 3 (top left),
  // everything else empty.
  std::vector<float> counts(32, 0.0f);
  counts[3 * 8 + 0] = 500.0f;
  editor->jointHistogram.setValues(0, 32, counts.data());
  editor->jointSize.setValue(8, 4);
  editor->selected = 0;
  const Frame f = render(scene, 256, 192);
  REQUIRE(f.rgb.size() == 256u * 192u * 3u);
  auto y = [](float q) { return layout::planeY(q); };
  // The selected footprint's inner top edge (amber, 2 px) and outer left edge (amber, 1 px).
  CHECK(anyNear(f.around(0.35f, y(0.6f), 1), 255, 204, 51));
  CHECK(anyNear(f.around(0.2f, y(0.45f), 1), 255, 204, 51));
  // The other one's edges grey-blue, not amber.
  CHECK(anyNear(f.around(0.8f, y(0.6f), 1), 140, 179, 242));
  CHECK_FALSE(anyNear(f.around(0.8f, y(0.6f), 1), 255, 204, 51));
  // The full bin: light grey (0.8 x 255); an empty bin: black (the image covers the plane).
  const auto full = f.around(1.0f / 16, y(7.0f / 8), 0);
  REQUIRE(full.size() == 1);
  CHECK(anyNear(full, 204, 204, 204, 6));
  const auto empty = f.around(0.6f, y(1.0f / 8), 0);
  CHECK(anyNear(empty, 0, 0, 0, 3));
  // Inside the selected footprint, away from its edges: the histogram shows through (outlines only).
  CHECK(anyNear(f.around(0.35f, y(0.52f), 0), 0, 0, 0, 3));
  // Outside the plane, left of the value axis: the background.
  CHECK(anyNear(f.around(-0.05f, 0.5f * (layout::kPlaneTop + 0.56f), 0), 23, 26, 31, 3));

  if (const char* out = std::getenv("SHAPETF_EDITOR_2D_IMAGE")) {
    std::string error;
    auto* loaded = SoTFParams2D::readFile(test::sourcePath("iv/tf/2d/cta_01_2d.iv"), &error);
    REQUIRE(loaded);
    editor->params = loaded;
    loaded->unref();
    const Volume phantom = makeHeadPhantom(256);
    const JointHistogram h = computeJointHistogram(phantom, computeGradientMagnitude(phantom), 512, 200, -1024.0f,
                                                   3072.0f, 0.0f, 1000.0f);
    editor->jointHistogram.setValues(0, static_cast<int>(h.counts.size()), h.counts.data());
    editor->jointSize.setValue(h.valueBins, h.gradientBins);
    editor->zoom = 2.5f;
    editor->scroll = 0.2f;
    editor->selected = 1;
    const Frame big = render(scene, 960, 720);
    writePng(out, big.width, big.height, 3, big.rgb, true);
    writePng(std::string(out) + ".small.png", f.width, f.height, 3, f.rgb, true);
  }
}
