// SoTFEditorGUI with a 2D description (SoTFParams2D): loadTF/saveTF round trip with the gradient
// band and units, a 1D file refused naming the missing type, the modified flag following edits.
#include <catch2/catch.hpp>

#include "EditorGuiRig.h"
#include "support/TestSupport.h"

#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoSeparator.h>

namespace {

using Rig2D = shapetf::test::EditorGuiRig<SoTFParams2D, SoTrapezoid2D>;

std::string statusOf(const SoTFEditorGUI* gui) { return gui->status.getValue().getString(); }

} // namespace

TEST_CASE("SoTFEditorGUI: a 2D description loads, saves and reloads with its gradient band", "[gui][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("gui_2d");
  Rig2D rig;
  REQUIRE(rig.gui->params.getValue() == rig.params);
  rig.gui->tfFile = shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv").c_str();
  rig.gui->loadTF.touch();
  INFO(statusOf(rig.gui));
  REQUIRE(rig.params->trapezoids.getNum() == 2);
  auto* vessels = static_cast<SoTrapezoid2D*>(rig.params->trapezoids[1]);
  CHECK(vessels->gradientLowerRight.getValue() == Approx(0.4f));
  CHECK(vessels->gradientUpperRight.getValue() == Approx(0.25f));
  CHECK(rig.params->gradientRange.getValue()[1] == Approx(1000.0f));
  CHECK(rig.gui->failed.getValue() == FALSE);
  CHECK(rig.gui->modified.getValue() == FALSE);
  CHECK(statusOf(rig.gui).find("Loaded 2 primitive(s)") != std::string::npos);

  // An edit of the description counts as unsaved; saving clears it and writes a 2D file.
  vessels->gradientLowerRight = 0.45f;
  CHECK(rig.gui->modified.getValue() == TRUE);
  rig.params->gradientUnits = SoTFParams2D::NORMALIZED_GRADIENT;
  const std::vector<float> edited = rig.params->getParameterVector();
  rig.gui->tfFile = (dir + "/tf2d.iv").c_str();
  rig.gui->saveTF.touch();
  CHECK(rig.gui->modified.getValue() == FALSE);
  const std::string text = shapetf::test::readTextFile(dir + "/tf2d.iv");
  CHECK(text.find("SoTFParams2D") != std::string::npos);
  CHECK(text.find("NORMALIZED_GRADIENT") != std::string::npos);
  CHECK(text.find("SoTFEditorGUI") == std::string::npos);

  rig.gui->tfFile = shapetf::test::sourcePath("iv/tf/2d/cta_07_2d.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(rig.params->getParameterVector() != edited);
  rig.gui->tfFile = (dir + "/tf2d.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(rig.params->getParameterVector() == edited);
  CHECK(rig.params->gradientUnits.getValue() == SoTFParams2D::NORMALIZED_GRADIENT);
}

TEST_CASE("SoTFEditorGUI: a 1D file does not load into a 2D description, which stays as it was", "[gui][tf2d]") {
  Rig2D rig;
  shapetf::test::CoinMessages messages;
  const std::vector<float> before = rig.params->getParameterVector();
  rig.gui->tfFile = shapetf::test::sourcePath("iv/tf/cta_01.iv").c_str();
  rig.gui->loadTF.touch();
  CHECK(statusOf(rig.gui).find("cta_01.iv holds no SoTFParams2D") != std::string::npos);
  CHECK(rig.gui->failed.getValue() == TRUE);
  CHECK(rig.params->getParameterVector() == before);
  CHECK(messages.contains("holds no SoTFParams2D"));
}
