// Random drag sequences over random valid transfer functions (fixed seed): after every event all
// restrictions hold and the SoLUT1D connected to the same description equals sampleLut().
#include "EditorRig.h"

#include <ShapeTF/core/ColorBar.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace shapetf;

namespace {

TransferFunction randomTransferFunction(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  TransferFunction tf;
  tf.bitsUsed = 10; // a 1024-entry table keeps thousands of comparisons fast
  const int n = 1 + static_cast<int>(rng() % 3);
  for (int i = 0; i < n; ++i) {
    float p[4] = {u(rng), u(rng), u(rng), u(rng)};
    std::sort(p, p + 4);
    Trapezoid t;
    t.lowerLeft = p[0];
    t.upperLeft = p[1];
    t.upperRight = p[2];
    t.lowerRight = p[3];
    t.height = 0.1f + 0.85f * u(rng);
    if (rng() % 4 == 0) t = toRamp(t);
    t.useGlobalColors = rng() % 2 == 0;
    for (auto& c : t.colors) c = {u(rng), u(rng), u(rng)};
    tf.trapezoids.push_back(t);
  }
  tf.globalColors.positions = {0.0f, 0.3f + 0.4f * u(rng), 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {1, 0.5f, 0}, {1, 1, 1}};
  return tf;
}

void checkInvariants(test::EditorRig& rig) {
  const TransferFunction tf = rig.model();
  for (const Trapezoid& t : tf.trapezoids) {
    INFO("trapezoid " << t.lowerLeft << " " << t.upperLeft << " " << t.upperRight << " " << t.lowerRight << " h "
                      << t.height);
    REQUIRE(isValid(t));
  }
  REQUIRE(checkColorBar(tf.globalColors).empty());
  const Lut expected = sampleLut(tf);
  // The engine's outputs as a connected node reads them.
  const SoMFFloat* alpha = &rig.lutSink->positions;
  const SoMFColor* color = &rig.lutSink->colors;
  REQUIRE(alpha->getNum() == expected.size());
  REQUIRE(color->getNum() == expected.size());
  for (int i = 0; i < expected.size(); ++i) {
    if ((*alpha)[i] != expected.alpha[i] || (*color)[i] != SbColor(expected.colors[i].r, expected.colors[i].g,
                                                                     expected.colors[i].b)) {
      FAIL("LUT entry " << i << " differs from sampleLut");
    }
  }
}

} // namespace

TEST_CASE("random drags keep every restriction and the LUT follows", "[editor][property]") {
  std::mt19937 rng(20261214);
  int events = 0;
  for (int round = 0; round < 60; ++round) {
    test::EditorRig rig(randomTransferFunction(rng));
    rig.editor->zoom = 1.0f + static_cast<float>(rng() % 4);
    rig.editor->scroll = static_cast<float>(rng() % 5) / 4.0f;
    checkInvariants(rig);
    for (int sequence = 0; sequence < 25; ++sequence) {
      const int n = static_cast<int>(rig.model().trapezoids.size());
      SbVec3f grab;
      if (rng() % 6 == 0) {
        grab = rig.editor->getColorPositionGrabPoint(static_cast<int>(rng() % 3));
      } else {
        grab = rig.editor->getPartGrabPoint(static_cast<int>(rng() % n),
                                            static_cast<TrapezoidPart>(rng() % kTrapezoidPartCount));
      }
      SbVec2s at = rig.toPixel(grab);
      rig.press(at);
      ++events;
      checkInvariants(rig);
      const int moves = 1 + static_cast<int>(rng() % 4);
      for (int m = 0; m < moves; ++m) {
        at = SbVec2s(static_cast<short>(at[0] + static_cast<int>(rng() % 241) - 120),
                     static_cast<short>(at[1] + static_cast<int>(rng() % 241) - 120));
        rig.moveTo(at);
        ++events;
        checkInvariants(rig);
      }
      rig.release(at);
      ++events;
      checkInvariants(rig);
    }
  }
  CHECK(events > 5000);
}
