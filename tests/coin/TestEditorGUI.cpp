// SoTFEditorGUI without GL: its fields mirror the editor's both ways, own the description's units
// and colourbar, load and save TFs and colourbars, and refuse bad input keeping the state.
#include <catch2/catch.hpp>

#include "EditorGuiRig.h"
#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoSeparator.h>

#include <fstream>

namespace {

using Rig = shapetf::test::EditorGuiRig<SoTFParams1D, SoTrapezoid>;

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

} // namespace

TEST_CASE("SoTFEditorGUI: mirrored fields drive the editor and follow it", "[gui]") {
  Rig rig;
  CHECK(rig.gui->params.getValue() == rig.params);
  CHECK(rig.gui->status.getValue() == "");
  rig.gui->addTrapezoid.touch();
  REQUIRE(rig.params->getNumTrapezoids() == 2);
  CHECK(rig.editor->selected.getValue() == 1);
  CHECK(rig.gui->selected.getValue() == 1);
  CHECK(rig.gui->active.getValue() == TRUE);

  rig.gui->isSimple = TRUE;
  CHECK(rig.params->getTrapezoid(1)->isSimple.getValue() == TRUE);
  CHECK(rig.params->getTrapezoid(1)->lowerRight.getValue() == 1.0f);

  rig.editor->selected = 0; // a click in the 2D view selects through the editor
  CHECK(rig.gui->selected.getValue() == 0);
  CHECK(rig.gui->isSimple.getValue() == FALSE);

  const SbColor red(1, 0, 0);
  SbColor six[6];
  for (auto& c : six) c = red;
  rig.gui->currentTrapezoidColors.setValues(0, 6, six);
  CHECK(rig.params->getTrapezoid(0)->colors[3] == red);

  rig.gui->zoom = 3.0f;
  CHECK(rig.editor->zoom.getValue() == 3.0f);
  rig.gui->undo.touch(); // undoes the colour edit
  CHECK(rig.params->getTrapezoid(0)->colors[3] == SbColor(1, 1, 1));
  rig.gui->redo.touch();
  CHECK(rig.params->getTrapezoid(0)->colors[3] == red);
  rig.gui->selected = 1;
  rig.gui->removeSelected.touch();
  CHECK(rig.params->getNumTrapezoids() == 1);
}

TEST_CASE("SoTFEditorGUI: units and the global colourbar are the description's", "[gui]") {
  Rig rig;
  rig.gui->units = SoTFEditorGUI::NORMALIZED;
  CHECK(rig.params->units.getValue() == SoTFParams1D::NORMALIZED);
  rig.params->units = SoTFParams1D::SCALAR;
  CHECK(rig.gui->units.getValue() == SoTFEditorGUI::SCALAR);

  // No colourbar yet: writing one gives the description an SoGlobalLUT.
  CHECK(rig.params->globalLUT.getValue() == nullptr);
  const float positions[] = {0.0f, 1.0f};
  const SbColor colors[] = {SbColor(0, 0, 0), SbColor(1, 1, 0)};
  rig.gui->globalLUTColors.setValues(0, 2, colors);
  rig.gui->globalLUTPositions.setValues(0, 2, positions);
  auto* lut = dynamic_cast<SoGlobalLUT*>(rig.params->globalLUT.getValue());
  REQUIRE(lut);
  CHECK(lut->colors.getNum() == 2);
  CHECK(lut->positions.getNum() == 2);
  CHECK(lut->colors[1] == SbColor(1, 1, 0));
  lut->positions.set1Value(1, 0.5f);
  CHECK(rig.gui->globalLUTPositions[1] == 0.5f);
  // Out of order: kept, named in status.
  rig.gui->globalLUTPositions.set1Value(0, 0.9f);
  CHECK(lut->positions[0] == 0.9f);
  CHECK(std::string(rig.gui->status.getValue().getString()).find("repaired") != std::string::npos);
}

TEST_CASE("SoTFEditorGUI: saveTF/loadTF round trip and the modified flag", "[gui]") {
  const std::string dir = shapetf::test::makeTempDir("gui_files");
  Rig rig;
  CHECK(rig.gui->modified.getValue() == FALSE);
  rig.gui->addTrapezoid.touch();
  CHECK(rig.gui->modified.getValue() == TRUE);
  const std::vector<float> before = rig.params->getParameterVector();
  rig.gui->tfFile = (dir + "/tf.iv").c_str();
  rig.gui->saveTF.touch();
  CHECK(rig.gui->modified.getValue() == FALSE);
  const std::string text = shapetf::test::readTextFile(dir + "/tf.iv");
  CHECK(text.find("SoTFParams1D") != std::string::npos);
  CHECK(text.find("SoTFEditorGUI") == std::string::npos); // connections are not saved with the TF

  rig.gui->tfFile = shapetf::test::sourcePath("iv/tf/cta_01.iv").c_str();
  rig.gui->loadTF.touch();
  INFO(rig.gui->status.getValue().getString());
  REQUIRE(rig.params->getNumTrapezoids() == 2);
  CHECK(rig.params->getTrapezoid(1)->height.getValue() == Approx(0.2274f));
  CHECK(rig.gui->modified.getValue() == FALSE);
  CHECK(std::string(rig.gui->status.getValue().getString()).find("Loaded 2") != std::string::npos);
  CHECK(rig.gui->failed.getValue() == FALSE);

  rig.gui->tfFile = (dir + "/tf.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(rig.params->getParameterVector() == before);
}

TEST_CASE("SoTFEditorGUI: bad files and bad nodes are refused, naming them, with nothing changed", "[gui]") {
  const std::string dir = shapetf::test::makeTempDir("gui_bad");
  Rig rig;
  const std::vector<float> before = rig.params->getParameterVector();
  shapetf::test::CoinMessages messages;
  auto statusText = [&] { return std::string(rig.gui->status.getValue().getString()); };

  rig.gui->tfFile = (dir + "/missing.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(statusText().find("missing.iv") != std::string::npos);
  CHECK(rig.gui->failed.getValue() == TRUE);

  writeText(dir + "/cube.iv", "#Inventor V2.1 ascii\nCube {}\n");
  rig.gui->tfFile = (dir + "/cube.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(statusText().find("holds no SoTFParams1D") != std::string::npos);

  writeText(dir + "/nan.iv", "#Inventor V2.1 ascii\nSoTFParams1D { dataRange nan 3072 trapezoids [ SoTrapezoid {} ] }\n");
  rig.gui->tfFile = (dir + "/nan.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(statusText().find("dataRange") != std::string::npos);

  writeText(dir + "/bar.iv", "#Inventor V2.1 ascii\nSoGlobalLUT { colors [ 1 0 0, 0 1 0 ] positions [ 0.8 0.2 ] }\n");
  rig.gui->colorBarFile = (dir + "/bar.iv").c_str();
  rig.gui->loadColorBar.touch();
  CHECK(statusText().find("not loaded") != std::string::npos);
  CHECK(rig.params->globalLUT.getValue() == nullptr);
  rig.gui->saveColorBar.touch();
  CHECK(statusText().find("no global colourbar") != std::string::npos);

  rig.gui->tfFile = (dir + "/no/such/dir/tf.iv").c_str();
  rig.gui->saveTF.touch();
  CHECK(statusText().find("saveTF") != std::string::npos);

  CHECK(rig.params->getParameterVector() == before);
  CHECK(messages.contains("missing.iv"));

  rig.gui->editor = new SoCube;
  CHECK(statusText().find("not an SoTransferEditor") != std::string::npos);
  rig.gui->zoom = 5.0f;
  CHECK(rig.editor->zoom.getValue() == 1.0f); // the old editor is no longer connected
}

TEST_CASE("SoTFEditorGUI: colourbar files round trip", "[gui]") {
  const std::string dir = shapetf::test::makeTempDir("gui_bar");
  Rig rig;
  writeText(dir + "/bar.iv", "#Inventor V2.1 ascii\nSoGlobalLUT { colors [ 1 0 0, 0 1 0, 0 0 1 ] positions [ 0 0.5 1 ] }\n");
  rig.gui->colorBarFile = (dir + "/bar.iv").c_str();
  rig.gui->loadColorBar.touch();
  REQUIRE(rig.gui->globalLUTColors.getNum() == 3);
  CHECK(rig.gui->globalLUTColors[2] == SbColor(0, 0, 1));
  rig.gui->globalLUTPositions.set1Value(1, 0.25f);
  rig.gui->colorBarFile = (dir + "/bar2.iv").c_str();
  rig.gui->saveColorBar.touch();
  std::string error;
  SoSeparator* back = ShapeTF::readIvFile(dir + "/bar2.iv", &error);
  REQUIRE(back);
  back->ref();
  auto* lut = static_cast<SoGlobalLUT*>(ShapeTF::findFirstNode(back, SoGlobalLUT::getClassTypeId()));
  REQUIRE(lut);
  CHECK(lut->positions[1] == 0.25f);
  back->unref();
}

TEST_CASE("SoTFEditorGUI: in a network file `editor USE` connects it, and a written network reads back connected",
          "[gui]") {
  const char* text = "#Inventor V2.1 ascii\nSeparator {\n"
                     "  DEF TF SoTFParams1D { trapezoids [ SoTrapezoid {} ] }\n"
                     "  DEF Editor SoTransferEditor { params USE TF }\n"
                     "  DEF Gui SoTFEditorGUI { editor USE Editor }\n}\n";
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "net.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* gui = static_cast<SoTFEditorGUI*>(ShapeTF::findFirstNode(root, SoTFEditorGUI::getClassTypeId()));
  auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  REQUIRE(gui);
  CHECK(gui->params.getValue() == params);
  CHECK(gui->modified.getValue() == FALSE);
  gui->addTrapezoid.touch();
  CHECK(params->getNumTrapezoids() == 2);

  const std::string written = ShapeTF::writeIvString(root);
  // The editor and the description hold no connection to the GUI node; the GUI's come after them.
  CHECK(written.find("USE Gui") == std::string::npos);
  SoSeparator* again = ShapeTF::readIvString(written, "written.iv", &error);
  INFO(error);
  REQUIRE(again);
  again->ref();
  auto* gui2 = static_cast<SoTFEditorGUI*>(ShapeTF::findFirstNode(again, SoTFEditorGUI::getClassTypeId()));
  auto* editor2 = static_cast<SoTransferEditor*>(ShapeTF::findFirstNode(again, SoTransferEditor::getClassTypeId()));
  auto* params2 = static_cast<SoTFParams1D*>(gui2->params.getValue());
  REQUIRE(params2);
  CHECK(params2->getNumTrapezoids() == 2);
  gui2->addTrapezoid.touch();
  CHECK(params2->getNumTrapezoids() == 3);
  editor2->selected = 0;
  CHECK(gui2->selected.getValue() == 0);
  again->unref();
  root->unref();
}
