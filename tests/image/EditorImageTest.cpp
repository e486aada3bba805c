// SoTransferEditor rendered offscreen (EGL) for a known CT transfer function: the colourbars have
// the expected colours under known positions. With SHAPETF_EDITOR_IMAGE set (scripts/
// make-editor-image.sh) the frame is also written there as a binary PPM.
#include "EditorImageScene.h"

#include <support/TestSupport.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

using namespace shapetf;

namespace {

const Rgb kTissue{0.85f, 0.45f, 0.35f};
const Rgb kBone{1.0f, 0.95f, 0.85f};

TransferFunction ctTransferFunction() {
  TransferFunction tf; // 12-bit CT, -1024..3072 HU
  auto p = [&](float hu) { return tf.toPosition(hu); };
  Trapezoid tissue;
  tissue.lowerLeft = p(-250);
  tissue.upperLeft = p(-50);
  tissue.upperRight = p(150);
  tissue.lowerRight = p(250);
  tissue.height = 0.35f;
  tissue.colors.fill(kTissue);
  Trapezoid bone;
  bone.lowerLeft = p(300);
  bone.upperLeft = p(700);
  bone = toRamp(bone);
  bone.height = 0.85f;
  bone.colors.fill(kBone);
  Trapezoid lung; // switched off: drawn dashed and grey, not in the LUT
  lung.lowerLeft = p(-950);
  lung.upperLeft = p(-850);
  lung.upperRight = p(-650);
  lung.lowerRight = p(-500);
  lung.height = 0.2f;
  lung.active = false;
  lung.colors.fill({0.4f, 0.7f, 1.0f});
  tf.trapezoids = {tissue, bone, lung};
  tf.globalColors.positions = {0.0f, 0.3f, 0.6f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {0.6f, 0.1f, 0.05f}, {1.0f, 0.6f, 0.1f}, {1, 1, 1}};
  return tf;
}

// A CT-like histogram: air, fat/soft tissue, a bone tail (counts per 16 HU).
std::vector<float> ctHistogram() {
  std::vector<float> h(256);
  for (int i = 0; i < 256; ++i) {
    const double hu = -1024 + 16 * (i + 0.5);
    h[i] = static_cast<float>(9000 * std::exp(-std::pow((hu + 1000) / 40, 2)) +
                              5000 * std::exp(-std::pow((hu - 40) / 60, 2)) +
                              1800 * std::exp(-std::pow((hu + 90) / 40, 2)) + 300 * std::exp(-(hu - 200) / 500.0) *
                                                                                  (hu > 200));
  }
  return h;
}

struct Pixel {
  int r, g, b;
};

bool near(const Pixel& p, const Rgb& c, int tolerance = 3) {
  return std::abs(p.r - int(std::lround(c.r * 255))) <= tolerance &&
         std::abs(p.g - int(std::lround(c.g * 255))) <= tolerance &&
         std::abs(p.b - int(std::lround(c.b * 255))) <= tolerance;
}

Rgb scaled(const Rgb& c, float a) { return {c.r * a, c.g * a, c.b * a}; }

} // namespace

TEST_CASE("the editor's colourbars show the description's colours", "[image][editor]") {
  const int width = 1200, height = 760;
  const TransferFunction tf = ctTransferFunction();
  auto* params = new SoTFParams1D;
  params->setFromModel(tf);
  test::EditorImageScene scene(params);
  SoTransferEditor* editor = scene.editor();
  const std::vector<float> histogram = ctHistogram();
  editor->histogram.setValues(0, static_cast<int>(histogram.size()), histogram.data());
  editor->histogramRange.setValue(-1024, 3072);
  editor->logHistogram = TRUE;
  editor->selected = 0;
  const std::vector<std::uint8_t> image = scene.render(width, height);
  REQUIRE(image.size() == std::size_t(width) * height * 3);

  const SbViewVolume vv = scene.viewVolume(width, height);
  auto pixel = [&](float p, float y) {
    SbVec3f screen;
    vv.projectToScreen(SbVec3f(p, y, 0), screen); // zoom 1: view x == normalized position
    const int x = std::lround(screen[0] * width), row = std::lround(screen[1] * height);
    const std::uint8_t* px = &image[3 * (std::size_t(row) * width + x)];
    return Pixel{px[0], px[1], px[2]};
  };
  namespace L = layout;
  const float barA = 0.5f * (L::kBarABottom + L::kBarATop), barB = 0.5f * (L::kBarBBottom + L::kBarBTop),
              barC = 0.5f * (L::kBarCBottom + L::kBarCTop);
  // (B) the LUT times alpha: tissue plateau, bone plateau, air (nothing).
  CHECK(near(pixel(tf.toPosition(50), barB), scaled(kTissue, 0.35f)));
  CHECK(near(pixel(tf.toPosition(1500), barB), scaled(kBone, 0.85f)));
  CHECK(near(pixel(tf.toPosition(-800), barB), {0, 0, 0}));
  // (A) the selected tissue trapezoid's own colour under its base.
  CHECK(near(pixel(tf.toPosition(50), barA), kTissue));
  // (C) the global colourbar: at a colour position and halfway between two.
  CHECK(near(pixel(0.3f, barC), {0.6f, 0.1f, 0.05f}));
  CHECK(near(pixel(0.8f, barC), {1.0f, 0.8f, 0.55f}));

  // Modulation off: bar B shows the plain colour.
  editor->modulateLutByAlpha = FALSE;
  const std::vector<std::uint8_t> plain = scene.render(width, height);
  {
    SbVec3f screen;
    vv.projectToScreen(SbVec3f(tf.toPosition(50), barB, 0), screen);
    const std::uint8_t* px = &plain[3 * (std::size_t(std::lround(screen[1] * height)) * width +
                                         std::lround(screen[0] * width))];
    CHECK(near(Pixel{px[0], px[1], px[2]}, kTissue));
  }
  editor->modulateLutByAlpha = TRUE;

  // Zoomed 4x, scrolled: the same data value is under another pixel, with the same colour.
  editor->zoom = 4.0f;
  editor->scroll = 0.3f;
  editor->selected = 1;
  const std::vector<std::uint8_t> zoomed = scene.render(width, height);
  EditorView view;
  view.zoom = 4.0f;
  view.scroll = 0.3f;
  {
    SbVec3f screen;
    vv.projectToScreen(SbVec3f(view.toView(tf.toPosition(50)), barB, 0), screen);
    const std::uint8_t* px = &zoomed[3 * (std::size_t(std::lround(screen[1] * height)) * width +
                                          std::lround(screen[0] * width))];
    CHECK(near(Pixel{px[0], px[1], px[2]}, scaled(kTissue, 0.35f)));
    vv.projectToScreen(SbVec3f(view.toView(tf.toPosition(800)), barA, 0), screen);
    px = &zoomed[3 * (std::size_t(std::lround(screen[1] * height)) * width + std::lround(screen[0] * width))];
    CHECK(near(Pixel{px[0], px[1], px[2]}, kBone)); // bar A now under the selected bone ramp
  }

  if (const char* out = std::getenv("SHAPETF_EDITOR_IMAGE")) {
    const std::vector<std::uint8_t>* frames[2] = {&image, &zoomed};
    const std::string names[2] = {std::string(out), std::string(out) + ".zoom.ppm"};
    for (int f = 0; f < 2; ++f) {
      std::string ppm = "P6\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
      for (int row = height - 1; row >= 0; --row)
        ppm.append(reinterpret_cast<const char*>(&(*frames[f])[3 * std::size_t(row) * width]), 3 * std::size_t(width));
      writeFileAtomically(names[f], ppm);
    }
  }
}
