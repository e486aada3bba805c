// The editor's command fields (as a GUI node or a script drives them) and bad input.
#include "EditorRig.h"

#include <support/TestSupport.h>

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoOutput.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <cstring>

using namespace shapetf;
using shapetf::test::EditorRig;

TEST_CASE("addTrapezoid centres a new trapezoid in the visible window", "[editor][command]") {
  EditorRig rig(TransferFunction{});
  rig.editor->addTrapezoid.touch();
  REQUIRE(rig.model().trapezoids.size() == 1);
  Trapezoid t = rig.model().trapezoids[0];
  CHECK(t.lowerLeft == Approx(0.3f));
  CHECK(t.lowerRight == Approx(0.7f));
  CHECK(t.upperLeft == Approx(0.4f));
  CHECK(t.upperRight == Approx(0.6f));
  CHECK(rig.editor->selected.getValue() == 0);
  // Zoomed 4x and scrolled to the right end: window [0.75, 1].
  rig.editor->zoom = 4.0f;
  rig.editor->scroll = 1.0f;
  rig.editor->addTrapezoid.touch();
  REQUIRE(rig.model().trapezoids.size() == 2);
  t = rig.model().trapezoids[1];
  CHECK(t.lowerLeft == Approx(0.825f));
  CHECK(t.lowerRight == Approx(0.925f));
  CHECK(isValid(t));
  CHECK(rig.editor->selected.getValue() == 1);
}

TEST_CASE("removeSelected, selected and the property fields edit the selected primitive", "[editor][command]") {
  EditorRig rig(test::sampleTransferFunction());
  rig.editor->selected = 1;
  CHECK(rig.editor->active.getValue() == TRUE);
  CHECK(rig.editor->currentTrapezoidColors.getNum() == 6);
  CHECK(rig.editor->currentTrapezoidColors[0] == SbColor(0, 0, 1));
  rig.editor->isSimple = TRUE;
  Trapezoid t = rig.model().trapezoids[1];
  CHECK(t.isSimple);
  CHECK(t.lowerLeft == 0.55f);
  CHECK(t.upperLeft == 0.65f);
  CHECK(t.upperRight == 1.0f);
  CHECK(t.lowerRight == 1.0f);
  rig.editor->active = FALSE;
  CHECK_FALSE(rig.model().trapezoids[1].active);
  rig.editor->useGlobalColors = TRUE;
  CHECK(rig.model().trapezoids[1].useGlobalColors);
  SbColor six[6] = {SbColor(1, 0, 0), SbColor(0, 1, 0), SbColor(0, 0, 1), SbColor(1, 1, 0), SbColor(0, 1, 1),
                    SbColor(1, 0, 1)};
  rig.editor->currentTrapezoidColors.setValues(0, 6, six);
  CHECK(rig.model().trapezoids[1].colors[3].g == 1.0f);
  // Selecting the other one reflects its state.
  rig.editor->selected = 0;
  CHECK(rig.editor->isSimple.getValue() == FALSE);
  CHECK(rig.editor->active.getValue() == TRUE);
  CHECK(rig.editor->currentTrapezoidColors[0] == SbColor(1, 0, 0));
  // Back to a trapezoid: left points stay, the result is valid.
  rig.editor->selected = 1;
  rig.editor->isSimple = FALSE;
  t = rig.model().trapezoids[1];
  CHECK_FALSE(t.isSimple);
  CHECK(isValid(t));
  CHECK(t.lowerLeft == 0.55f);
  rig.editor->removeSelected.touch();
  REQUIRE(rig.model().trapezoids.size() == 1);
  CHECK(rig.model().trapezoids[0].lowerLeft == 0.1f);
  CHECK(rig.editor->selected.getValue() == 0);
  // Every one of those was one undo step: undo them all.
  const std::size_t steps = rig.editor->getUndoCount();
  CHECK(steps == 6); // isSimple, active, useGlobalColors, colours, isSimple, remove
  for (std::size_t i = 0; i < steps; ++i) rig.editor->undo.touch();
  CHECK(rig.model().trapezoids == test::sampleTransferFunction().trapezoids);
}

TEST_CASE("selected out of range is refused with a message", "[editor][badinput]") {
  EditorRig rig(test::sampleTransferFunction());
  rig.editor->selected = 1;
  test::CoinMessages messages;
  rig.editor->selected = 7;
  CHECK(rig.editor->selected.getValue() == 1);
  CHECK(messages.contains("selected 7 is out of range"));
  rig.editor->selected = -3;
  CHECK(rig.editor->selected.getValue() == 1);
}

TEST_CASE("params of another type or empty: no crash, a clear message", "[editor][badinput]") {
  test::CoinMessages messages;
  SoTransferEditor* editor = new SoTransferEditor;
  editor->ref();
  editor->params = new SoCube;
  editor->update();
  CHECK(messages.contains("not an SoTFParams1D or SoTFParams2D: nothing to draw or edit"));
  CHECK(messages.contains("Cube"));
  editor->addTrapezoid.touch();
  CHECK(messages.contains("addTrapezoid: params holds no SoTFParams1D"));
  editor->selected = 0;
  CHECK(editor->selected.getValue() == -1);
  messages.clear();
  SoTFParams1D* empty = new SoTFParams1D;
  editor->params = empty;
  editor->update();
  editor->removeSelected.touch();
  CHECK(messages.contains("removeSelected: no trapezoid is selected"));
  editor->undo.touch();
  CHECK(messages.contains("undo: nothing to undo"));
  editor->isSimple = TRUE;
  CHECK(editor->isSimple.getValue() == FALSE);
  CHECK(messages.contains("no trapezoid is selected"));
  editor->zoom = 40.0f;
  CHECK(editor->zoom.getValue() == 21.0f);
  CHECK(messages.contains("zoom 40"));
  editor->unref();
}

TEST_CASE("an invalid trapezoid from a file is drawn repaired with a warning", "[editor][badinput]") {
  const char* text =
      "#Inventor V2.1 ascii\n"
      "SoTransferEditor { params SoTFParams1D { trapezoids [ SoTrapezoid { lowerLeft 0.2 upperLeft 0.6 "
      "upperRight 0.5 lowerRight 0.8 height 1.4 } ] } selected 0 }\n";
  test::CoinMessages messages;
  SoInput in;
  in.setBuffer(text, std::strlen(text));
  SoSeparator* root = SoDB::readAll(&in);
  REQUIRE(root);
  root->ref();
  auto* editor = static_cast<SoTransferEditor*>(root->getChild(0));
  editor->update();
  CHECK(messages.contains("trapezoid 0 is invalid"));
  CHECK(messages.contains("drawn repaired"));
  const Trapezoid repaired = repairTrapezoid(static_cast<SoTFParams1D*>(editor->params.getValue())->toModel().trapezoids[0]);
  // The draggers sit at the repaired shape.
  CHECK(editor->getPartGrabPoint(0, TrapezoidPart::UpperLeft)[0] == Approx(repaired.upperLeft));
  CHECK(editor->getPartGrabPoint(0, TrapezoidPart::UpperLeft)[1] == Approx(0.5f * repaired.height));
  // The same problem is not repeated at every refresh.
  const int count = messages.count("trapezoid 0 is invalid");
  editor->update();
  CHECK(messages.count("trapezoid 0 is invalid") == count);
  root->unref();
}

TEST_CASE("the editor writes only its fields and reads back", "[editor][file]") {
  EditorRig rig(test::sampleTransferFunction());
  rig.editor->zoom = 3.0f;
  rig.editor->selected = 1;
  const std::string text = ShapeTF::writeIvString(rig.editor);
  CHECK(text.find("zoom 3") != std::string::npos);
  CHECK(text.find("selected 1") != std::string::npos);
  CHECK(text.find("Dragger") == std::string::npos);
  CHECK(text.find("OrthographicCamera") == std::string::npos);
  std::string error;
  SoSeparator* back = ShapeTF::readIvString(text, "editor.iv", &error);
  INFO(error);
  REQUIRE(back);
  back->ref();
  auto* editor = static_cast<SoTransferEditor*>(back->getChild(0));
  CHECK(editor->zoom.getValue() == 3.0f);
  CHECK(editor->selected.getValue() == 1);
  CHECK(static_cast<SoTFParams1D*>(editor->params.getValue())->toModel().trapezoids ==
        test::sampleTransferFunction().trapezoids);
  back->unref();
}

TEST_CASE("a new description starts a new history", "[editor][undo]") {
  EditorRig rig(test::sampleTransferFunction());
  rig.editor->addTrapezoid.touch();
  REQUIRE(rig.editor->getUndoCount() == 1);
  SoTFParams1D* other = new SoTFParams1D;
  other->ref();
  rig.editor->params = other;
  CHECK(rig.editor->getUndoCount() == 0);
  rig.editor->undo.touch();
  CHECK(other->getNumTrapezoids() == 0);
  rig.editor->params = rig.params;
  other->unref();
}

TEST_CASE("a copied editor edits its own copy of the description", "[editor][copy]") {
  EditorRig rig(test::sampleTransferFunction());
  auto* copy = static_cast<SoTransferEditor*>(rig.editor->copy());
  copy->ref();
  auto* copiedParams = static_cast<SoTFParams1D*>(copy->params.getValue());
  REQUIRE(copiedParams != nullptr);
  CHECK(copiedParams != rig.params);
  CHECK(copiedParams->toModel().trapezoids == rig.params->toModel().trapezoids);
  SoTransferEditor* original = rig.editor;
  original->ref();
  rig.root->replaceChild(original, copy);
  const float before = rig.model().trapezoids[0].lowerLeft;
  rig.drag(rig.toPixel(copy->getPartGrabPoint(0, TrapezoidPart::LowerLeft)), SbVec2s(-10, 0));
  CHECK(copiedParams->toModel().trapezoids[0].lowerLeft < before);
  CHECK(rig.model().trapezoids[0].lowerLeft == before);
  rig.root->replaceChild(copy, original);
  original->unref();
  copy->unref();
}

TEST_CASE("touched commands are not written: reading a saved editor runs none of them", "[editor][file]") {
  EditorRig rig(test::sampleTransferFunction());
  rig.editor->addTrapezoid.touch();
  rig.editor->undo.touch();
  rig.editor->redo.touch();
  const int count = rig.params->getNumTrapezoids();
  const std::string text = ShapeTF::writeIvString(rig.editor);
  // The names stand in the "fields [ ... ]" header Coin writes for extension nodes; a written
  // value would start a line of its own.
  for (const char* command : {"addTrapezoid", "undo", "redo"}) {
    INFO(text);
    CHECK(text.find(std::string("\n  ") + command) == std::string::npos);
    CHECK(text.find(std::string(" ") + command + "\n") == std::string::npos);
  }
  std::string error;
  SoSeparator* back = ShapeTF::readIvString(text, "editor.iv", &error);
  INFO(error);
  REQUIRE(back);
  back->ref();
  auto* editor = static_cast<SoTransferEditor*>(back->getChild(0));
  CHECK(static_cast<SoTFParams1D*>(editor->params.getValue())->getNumTrapezoids() == count);
  back->unref();
}
