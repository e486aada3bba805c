// SoVolumeRaycaster under a 2D SoLut (gradientEntries > 1) draws the table's value envelope and
// says so itself: one SoDebugError warning naming the node and the LUT field per LUT change, not
// one per frame (seen through an SoDebugError handler). Offscreen (EGL), 64 x 64.
#include <catch2/catch.hpp>

#include "SliceScene.h"

#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>

#include <string>
#include <vector>

namespace {

constexpr int kSize = 64;

std::vector<std::string> warnings;
void collect(const SoError* error, void*) { warnings.emplace_back(error->getDebugString().getString()); }

int twoDWarnings(std::string* last = nullptr) {
  int n = 0;
  for (const std::string& w : warnings)
    if (w.find("SoVolumeRaycaster") != std::string::npos && w.find("2D table") != std::string::npos) {
      ++n;
      if (last) *last = w;
    }
  return n;
}

// N = 256 value entries x M gradient rows: vessels (value entries 150..200) red, opaque on every
// row but the first, so the value envelope shows them.
void setTable2D(SoLut* lut, int m, float alpha) {
  const int n = 256;
  lut->bitsUsed = 8;
  lut->dataRange.setValue(-1024.0f, 3072.0f);
  lut->gradientEntries = m;
  lut->gradientRange.setValue(0.0f, 500.0f);
  lut->arrayColor.setNum(n * m);
  lut->arrayAlpha.setNum(n * m);
  SbColor* c = lut->arrayColor.startEditing();
  float* a = lut->arrayAlpha.startEditing();
  for (int g = 0; g < m; ++g)
    for (int v = 0; v < n; ++v) {
      c[g * n + v].setValue(1.0f, 0.2f, 0.1f);
      a[g * n + v] = v >= 72 && v < 100 && (g > 0 || m == 1) ? alpha : 0.0f;
    }
  lut->arrayColor.finishEditing();
  lut->arrayAlpha.finishEditing();
}

int lit(const std::vector<std::uint8_t>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) n += rgb[i] > 30 ? 1 : 0;
  return n;
}

} // namespace

TEST_CASE("SoVolumeRaycaster warns once per LUT change that it draws a 2D table's value envelope", "[image][raycaster][tf2d]") {
  shapetf::test::SliceScene scene(shapetf::test::phantom(32), 30.0f, 20.0f, kSize, kSize);
  auto* caster = new SoVolumeRaycaster;
  caster->setName("Caster");
  caster->backend = SoVolumeRaycaster::CPU;
  scene.root->replaceChild(scene.slicer, caster);
  scene.slicer = nullptr;
  setTable2D(scene.lut, 4, 0.5f);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);

  void* previousData = SoDebugError::getHandlerData();
  SoErrorCB* previous = SoDebugError::getHandlerCallback();
  SoDebugError::setHandlerCallback(collect, nullptr);
  warnings.clear();

  std::vector<std::uint8_t> image;
  for (int frame = 0; frame < 3; ++frame) image = renderer.render(scene.root);
  std::string message;
  const int afterThreeFrames = twoDWarnings(&message);
  // The vessels of the value envelope are drawn.
  const int drawn = lit(image);

  // An edit of the 2D table is a LUT change: one more warning, again not one per frame.
  setTable2D(scene.lut, 4, 0.8f);
  for (int frame = 0; frame < 2; ++frame) renderer.render(scene.root);
  const int afterEdit = twoDWarnings();

  // A 1D table: nothing to warn about.
  setTable2D(scene.lut, 1, 0.5f);
  for (int frame = 0; frame < 2; ++frame) image = renderer.render(scene.root);
  const int after1D = twoDWarnings();
  const int drawn1D = lit(image);

  SoDebugError::setHandlerCallback(previous, previousData);
  INFO("warning: " << message);
  CHECK(afterThreeFrames == 1);
  CHECK(message.find("'Caster'") != std::string::npos);      // the node
  CHECK(message.find("gradientEntries 4") != std::string::npos); // the LUT field
  CHECK(message.find("value envelope") != std::string::npos);
  CHECK(afterEdit == 2);
  CHECK(after1D == 2);
  CHECK(drawn > 20);
  CHECK(drawn1D > 20);
}
