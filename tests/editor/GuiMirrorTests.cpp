// SoTFEditorGUI mirrors the editor from one declared list (SHAPETF_TRANSFER_EDITOR_GUI_FIELDS):
// every listed field exists in both nodes with the same type and default, enum names included.
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SoInput.h>
#include <Inventor/SoDB.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

TEST_CASE("the GUI node mirrors every field of the editor's list, same type and default", "[editor][gui]") {
  auto* editor = new SoTransferEditor;
  editor->ref();
  auto* gui = new SoTFEditorGUI;
  gui->ref();
  const auto names = SoTFEditorGUI::mirroredFieldNames();
  REQUIRE(names.size() == 21);
  CHECK(names.front() == "params");
  CHECK(names.back() == "readout");
  for (const std::string& name : names) {
    INFO(name);
    SoField* mine = gui->getField(name.c_str());
    SoField* theirs = editor->getField(name.c_str());
    REQUIRE(mine);
    REQUIRE(theirs);
    CHECK(mine->getTypeId() == theirs->getTypeId());
    SbString a, b;
    mine->get(a);
    theirs->get(b);
    CHECK(std::string(a.getString()) == b.getString());
  }
  // Enum value names come from the editor: a file can say selectedPart UPPER_LEFT to either node.
  const char text[] = "#Inventor V2.1 ascii\nSoTFEditorGUI { selectedPart UPPER_LEFT }\n";
  SoInput in;
  in.setBuffer(text, std::strlen(text));
  SoSeparator* read = SoDB::readAll(&in);
  REQUIRE(read);
  read->ref();
  auto* loaded = static_cast<SoTFEditorGUI*>(read->getChild(0));
  CHECK(loaded->selectedPart.getValue() == SoTransferEditor::UPPER_LEFT);
  read->unref();
  // Connected: the editor's read-out and part reach the GUI node.
  gui->editor = editor;
  editor->selectedPart = SoTransferEditor::RIGHT_SLOPE;
  CHECK(gui->selectedPart.getValue() == SoTransferEditor::RIGHT_SLOPE);
  gui->unref();
  editor->unref();
}
