// SoTransferEditor's 2D fields without GL: defaults as documented, an SoTFParams2D accepted, a
// network with the joint histogram connected from SoGradientVolume-like outputs reads, writes and
// reads back the same; editing keeps the 2D node type; a bad joint size warns.
#include "EditorRig2D.h"

#include <support/TestSupport.h>

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <string>

using namespace shapetf;

TEST_CASE("2D fields: defaults as documented", "[editor][2d][fields]") {
  auto* editor = new SoTransferEditor;
  editor->ref();
  CHECK(editor->jointHistogram.getNum() == 0);
  CHECK(editor->jointSize.getValue() == SbVec2i32(0, 0));
  CHECK(editor->jointValueRange.getValue() == SbVec2f(0, 0));
  CHECK(editor->jointGradientRange.getValue() == SbVec2f(0, 0));
  // The defaults are not written (the names appear only in the extension node's fields header).
  const std::string text = ShapeTF::writeIvString(editor);
  CHECK(text.find("jointSize 0 0") == std::string::npos);
  CHECK(text.find("jointHistogram [") == std::string::npos);
  CHECK(text.find("jointValueRange 0 0") == std::string::npos);
  editor->unref();
}

TEST_CASE("2D fields: a 2D network reads, writes and reads back with its joint histogram", "[editor][2d][fields]") {
  const std::string text = "#Inventor V2.1 ascii\nSeparator {\n"
                           "  DEF TF SoTFParams2D { trapezoids [ SoTrapezoid2D { gradientUpperRight 0.3 "
                           "gradientLowerRight 0.5 } ] gradientRange 0 800 }\n"
                           "  DEF Editor SoTransferEditor { params USE TF jointHistogram [ 1, 2, 3, 4, 5, 6 ] "
                           "jointSize 3 2 jointValueRange -1000 2000 jointGradientRange 0 600 selected 0 }\n}\n";
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "net2d.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* editor = static_cast<SoTransferEditor*>(ShapeTF::findFirstNode(root, SoTransferEditor::getClassTypeId()));
  REQUIRE(editor);
  REQUIRE(editor->params.getValue());
  CHECK(editor->params.getValue()->isOfType(SoTFParams2D::getClassTypeId()));
  CHECK(editor->jointHistogram.getNum() == 6);
  CHECK(editor->jointSize.getValue() == SbVec2i32(3, 2));
  CHECK(editor->selected.getValue() == 0);
  const std::string written = ShapeTF::writeIvString(root);
  SoSeparator* again = ShapeTF::readIvString(written, "written.iv", &error);
  INFO(written);
  REQUIRE(again);
  again->ref();
  auto* editor2 = static_cast<SoTransferEditor*>(ShapeTF::findFirstNode(again, SoTransferEditor::getClassTypeId()));
  auto* params2 = static_cast<SoTFParams2D*>(ShapeTF::findFirstNode(again, SoTFParams2D::getClassTypeId()));
  REQUIRE(editor2);
  REQUIRE(params2);
  CHECK(editor2->params.getValue() == params2);
  CHECK(editor2->jointHistogram.getNum() == 6);
  CHECK(editor2->jointHistogram[5] == 6.0f);
  CHECK(editor2->jointSize.getValue() == SbVec2i32(3, 2));
  CHECK(editor2->jointValueRange.getValue() == SbVec2f(-1000, 2000));
  CHECK(editor2->jointGradientRange.getValue() == SbVec2f(0, 600));
  const TransferFunction2D a = static_cast<SoTFParams2D*>(editor->params.getValue())->toModel();
  CHECK(params2->toModel().primitives == a.primitives);
  CHECK(params2->toModel().gradientMax == 800.0f);
  // Edits through the read editor keep the primitives 2D.
  editor2->addTrapezoid.touch();
  REQUIRE(params2->getNumTrapezoids() == 2);
  CHECK(params2->trapezoids.getNum() == 2);
  again->unref();
  root->unref();
}

TEST_CASE("2D fields: a joint histogram whose size does not fit is refused with a warning", "[editor][2d][fields]") {
  test::EditorRig2D rig(test::sampleTransferFunction2D());
  test::CoinMessages messages;
  const float counts[5] = {1, 2, 3, 4, 5};
  rig.editor->jointHistogram.setValues(0, 5, counts);
  rig.editor->jointSize.setValue(3, 2);
  rig.editor->update(); // checked when drawn: an engine writes the fields one by one
  CHECK(messages.count("jointHistogram has 5 counts but jointSize is 3 x 2") == 1);
  rig.editor->update();
  rig.editor->zoom = 2.0f; // a redraw of the backdrop does not repeat the warning
  rig.editor->update();
  CHECK(messages.count("jointHistogram has 5 counts") == 1);
  rig.editor->jointGradientRange.setValue(500, 100);
  rig.editor->update();
  CHECK(messages.contains("jointGradientRange 500 100 is not a range"));
  // Written in the order an engine writes them, the histogram first, nothing is reported.
  messages.clear();
  const float six[6] = {1, 2, 3, 4, 5, 6};
  rig.editor->jointGradientRange.setValue(0, 0);
  rig.editor->jointHistogram.setValues(0, 6, six);
  rig.editor->jointHistogram.setNum(6);
  rig.editor->jointSize.setValue(2, 3);
  rig.editor->update();
  CHECK(messages.all().empty());
}
