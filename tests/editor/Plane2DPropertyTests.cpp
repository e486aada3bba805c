// Random drags over the 2D editor (fixed seed): 200 press/drag/release on random handles of the
// plane and the 1D view; afterwards every primitive keeps the restrictions on both axes, and
// undoing back to the start restores the exact original parameters.
#include "EditorRig2D.h"

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <catch2/catch.hpp>

#include <random>

using namespace shapetf;

TEST_CASE("2D: 200 random drags keep both axes valid, undo returns exactly to the start", "[editor][property][2d]") {
  std::mt19937 rng(20261216);
  TransferFunction2D start = test::sampleTransferFunction2D();
  start.primitives[1].gradientIsSimple = false;
  Trapezoid2D ramp = start.primitives[0]; // a third primitive, a ramp on both axes
  ramp.value = toRamp(ramp.value);
  ramp.value.lowerLeft = 0.9f;
  ramp.value.upperLeft = 0.95f;
  ramp.gradientLowerLeft = 0.6f;
  ramp.gradientUpperLeft = 0.8f;
  ramp.gradientUpperRight = ramp.gradientLowerRight = 1.0f;
  ramp.gradientIsSimple = true;
  start.primitives.push_back(ramp);
  REQUIRE(isValid(start.primitives[2]));
  test::EditorRig2D rig(start);
  const std::vector<float> original = rig.params->getParameterVector();
  std::uniform_int_distribution<int> offset(-60, 60);
  int moved = 0;
  for (int step = 0; step < 200; ++step) {
    const int n = static_cast<int>(rig.model().primitives.size());
    const int index = static_cast<int>(rng() % n);
    const std::vector<float> before = rig.params->getParameterVector();
    if (rng() % 4 == 0) {
      // The 1D view's parts (value axis and height).
      rig.dragPart(index, static_cast<TrapezoidPart>(rng() % kTrapezoidPartCount),
                   SbVec2s(static_cast<short>(offset(rng)), static_cast<short>(offset(rng))), 3);
    } else {
      // Edges and corners are shown for the selected primitive only: select it first (a press
      // on the body of another primitive selects that one, as a user would).
      const int handle = static_cast<int>(rng() % kPlaneHandleCount);
      if (rng() % 5 != 0) rig.editor->selected = index;
      rig.dragPlane(index, planeHandle(handle), SbVec2s(static_cast<short>(offset(rng)), static_cast<short>(offset(rng))),
                    3);
    }
    if (rig.params->getParameterVector() != before) ++moved;
    const TransferFunction2D tf = rig.model();
    for (std::size_t i = 0; i < tf.primitives.size(); ++i) {
      INFO("step " << step << " primitive " << i << ": " << describeViolations(checkTrapezoid2D(tf.primitives[i])));
      REQUIRE(checkTrapezoid2D(tf.primitives[i]).empty());
    }
  }
  CHECK(moved > 100); // most drags hit a handle and changed something
  REQUIRE(rig.editor->getUndoCount() == static_cast<std::size_t>(moved));
  while (rig.editor->getUndoCount() > 0) rig.editor->undo.touch();
  CHECK(rig.params->getParameterVector() == original);
  CHECK(rig.model().primitives == start.primitives);
}
