// Keyboard editing (arrows nudge the selected part by LUT entries, Tab cycles parts, Delete; each
// one undo step) and the read-outs (value and opacity under the pointer, the dragged part's values).
#include "EditorRig.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <string>

using namespace shapetf;

namespace {

void key(test::EditorRig& rig, SoKeyboardEvent::Key k, bool shift = false) { rig.key(k, shift); }

void hover(test::EditorRig& rig, SbVec2s at) { rig.moveTo(at); }

} // namespace

TEST_CASE("arrow keys nudge the selected part by one LUT entry, Shift by ten, each one undo step",
          "[editor][keys]") {
  test::EditorRig rig(test::sampleTransferFunction());
  const float entry = 1.0f / 4096.0f; // 12 bits
  rig.editor->selected = 1;
  rig.editor->selectedPart = SoTransferEditor::LOWER_LEFT;
  const Trapezoid s = rig.model().trapezoids[1];
  key(rig, SoKeyboardEvent::RIGHT_ARROW);
  CHECK(rig.model().trapezoids[1].lowerLeft == Approx(s.lowerLeft + entry).margin(1e-7));
  key(rig, SoKeyboardEvent::LEFT_ARROW, true);
  CHECK(rig.model().trapezoids[1].lowerLeft == Approx(s.lowerLeft - 9 * entry).margin(1e-7));
  CHECK(rig.editor->getUndoCount() == 2);
  CHECK(rig.editor->readout.getValue() == "lowerLeft of #1: 1220 HU"); // (0.55 - 9/4096) * 4096 - 1024
  rig.editor->undo.touch();
  rig.editor->undo.touch();
  CHECK(rig.model().trapezoids[1] == s);
  // Height: Up/Down in hundredths on a part that has one; the plateau moves everything.
  rig.editor->selectedPart = SoTransferEditor::PLATEAU;
  key(rig, SoKeyboardEvent::UP_ARROW, true);
  CHECK(rig.model().trapezoids[1].height == Approx(s.height + 0.1f).margin(1e-6));
  key(rig, SoKeyboardEvent::UP_ARROW, true);
  key(rig, SoKeyboardEvent::UP_ARROW, true); // slides to the limit, 1
  CHECK(rig.model().trapezoids[1].height == 1.0f);
  key(rig, SoKeyboardEvent::RIGHT_ARROW, true);
  CHECK(rig.model().trapezoids[1].upperRight == Approx(s.upperRight + 10 * entry).margin(1e-6));
  // Nothing selected: the arrows scroll (at zoom 1 there is nothing to scroll: scroll stays 0..1).
  rig.editor->selected = -1;
  rig.editor->zoom = 2.0f;
  key(rig, SoKeyboardEvent::RIGHT_ARROW);
  CHECK(rig.editor->scroll.getValue() == Approx(0.1f));
}

TEST_CASE("Tab cycles the parts and on to the next primitive, Delete removes the selected one", "[editor][keys]") {
  TransferFunction tf = test::sampleTransferFunction();
  tf.trapezoids[1] = toRamp(tf.trapezoids[1]);
  test::EditorRig rig(tf);
  rig.editor->selected = 0;
  rig.editor->selectedPart = SoTransferEditor::LOWER_LEFT;
  std::vector<int> seen;
  for (int i = 0; i < 7; ++i) {
    key(rig, SoKeyboardEvent::TAB);
    seen.push_back(rig.editor->selected.getValue() * 10 + rig.editor->selectedPart.getValue());
  }
  // Parts 1..6 of #0, then #1 (a ramp: no lower-right point (3) or right slope (5)).
  CHECK(seen == std::vector<int>{1, 2, 3, 4, 5, 6, 10});
  key(rig, SoKeyboardEvent::TAB, true); // Shift+Tab: back
  CHECK(rig.editor->selected.getValue() == 0);
  CHECK(rig.editor->selectedPart.getValue() == SoTransferEditor::PLATEAU);
  key(rig, SoKeyboardEvent::DELETE);
  CHECK(rig.model().trapezoids.size() == 1);
  CHECK(rig.editor->getUndoCount() == 1);
  rig.editor->undo.touch();
  CHECK(rig.model().trapezoids.size() == 2);
}

TEST_CASE("read-outs: value and opacity under the pointer, the dragged part's values", "[editor][readout]") {
  test::EditorRig rig(test::sampleTransferFunction());
  auto* gui = new SoTFEditorGUI;
  gui->ref();
  gui->editor = rig.editor;
  // Over the plateau of #0 (0.2 .. 0.3, height 0.6), at 0.25 and half height.
  hover(rig, rig.toPixel(SbVec3f(0.25f, 0.15f, 0)));
  CHECK(rig.editor->pointerInside.getValue());
  const double wpp = rig.worldPerPixel();
  CHECK(rig.editor->pointerValue.getValue() == Approx(0.25 * 4096 - 1024).margin(wpp * 4096));
  CHECK(rig.editor->pointerOpacity.getValue() == Approx(0.6f));
  const std::string line = rig.editor->readout.getValue().getString();
  CHECK(line.find(" HU, opacity 0.60") != std::string::npos);
  CHECK(gui->readout.getValue() == rig.editor->readout.getValue()); // for the app's status bar
  CHECK(gui->pointerValue.getValue() == rig.editor->pointerValue.getValue());
  // trackPointer FALSE: the pointer read-outs stay as they are.
  rig.editor->trackPointer = FALSE;
  hover(rig, rig.toPixel(SbVec3f(0.7f, 0.1f, 0)));
  CHECK(rig.editor->readout.getValue() == line.c_str());
  rig.editor->trackPointer = TRUE;
  // Outside the curve area: no read-out.
  hover(rig, rig.toPixel(SbVec3f(0.5f, -0.25f, 0)));
  CHECK_FALSE(rig.editor->pointerInside.getValue());
  CHECK(rig.editor->readout.getValue() == "");
  // While dragging, the part's new values: the plateau of #0, 41 px right (0.059 of the range).
  const SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(0, TrapezoidPart::Plateau));
  rig.press(at);
  rig.moveTo(SbVec2s(at[0] + 41, at[1]));
  const Trapezoid t = rig.model().trapezoids[0];
  char expected[96];
  std::snprintf(expected, sizeof expected, "plateau of #0: %.0f HU .. %.0f HU, height 0.60", t.upperLeft * 4096.0 - 1024,
                t.upperRight * 4096.0 - 1024);
  CHECK(rig.editor->readout.getValue() == expected);
  rig.release(SbVec2s(at[0] + 41, at[1]));
  // Read-outs are outputs: not written to files.
  CHECK(rig.editor->readout.isDefault());
  CHECK(rig.editor->pointerValue.isDefault());
  gui->unref();
}
