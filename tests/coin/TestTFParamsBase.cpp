// SoTFParams, the abstract base of SoTFParams1D and SoTFParams2D: its registration, the virtual
// functions answered by each node through a base pointer, the .iv form of both nodes (byte for
// byte what they wrote before the base existed), copy(), files of the wrong kind, and the users
// that hold "a description": SoTFEditorGUI's colourbar and units on a 2D one, SessionAutosave.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SessionAutosave.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <fstream>

namespace {

// The text both nodes wrote before SoTFParams existed (the build of main at cebc455).
const char* const kMixedFile = R"(#Inventor V2.1 ascii


Separator {

  SoTFParams1D {
    fields [ MFNode trapezoids, SFNode globalLUT, SFVec2f dataRange, SFInt32 bitsUsed, SFEnum units ]
    trapezoids 
      SoTrapezoid {
        fields [ SFFloat lowerLeft, SFFloat lowerRight, SFFloat upperLeft, SFFloat upperRight, SFFloat height, SFBool isSimple, SFBool active, MFColor colors, SFBool useGlobalColors, SFString tissue ]
        tissue "bone"

      }
    globalLUT 
    SoGlobalLUT {
      fields [ MFColor colors, MFFloat positions ]
      colors [ 1 0 0,
          0 0 1 ]
      positions [ 0, 1 ]

    }
    dataRange -1000 2000
    units SCALAR

  }
  SoTFParams2D {
    fields [ MFNode trapezoids, SFNode globalLUT, SFVec2f dataRange, SFInt32 bitsUsed, SFEnum units, SFVec2f gradientRange, SFEnum gradientUnits ]
    trapezoids 
      SoTrapezoid2D {
        fields [ SFFloat lowerLeft, SFFloat lowerRight, SFFloat upperLeft, SFFloat upperRight, SFFloat height, SFBool isSimple, SFBool active, MFColor colors, SFBool useGlobalColors, SFString tissue, SFFloat gradientLowerLeft, SFFloat gradientLowerRight, SFFloat gradientUpperLeft, SFFloat gradientUpperRight, SFBool gradientIsSimple ]
        gradientUpperRight 0.5

      }
    units NORMALIZED
    gradientRange 0 700
    gradientUnits NORMALIZED_GRADIENT

  }
}
)";

SoSeparator* readText(const std::string& text) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "test", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  return root;
}

template <class T> T* first(SoNode* root) { return static_cast<T*>(ShapeTF::findFirstNode(root, T::getClassTypeId())); }

shapetf::TransferFunction twoTrapezoids() {
  shapetf::TransferFunction tf;
  tf.dataMin = -1024;
  tf.dataMax = 3071;
  shapetf::Trapezoid bone;
  bone.lowerLeft = 0.45f, bone.upperLeft = 0.55f, bone.upperRight = 1.0f, bone.lowerRight = 1.0f, bone.isSimple = true;
  bone.tissue = "bone";
  shapetf::Trapezoid vessels;
  vessels.lowerLeft = 0.28f, vessels.upperLeft = 0.29f, vessels.upperRight = 0.30f, vessels.lowerRight = 0.31f;
  vessels.height = 0.25f;
  vessels.tissue = "vessels";
  tf.trapezoids = {bone, vessels};
  return tf;
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

} // namespace

TEST_CASE("SoTFParams is an abstract Coin node type, both descriptions derive from it", "[coin][params-base]") {
  const SoType base = SoTFParams::getClassTypeId();
  CHECK(SoType::fromName("SoTFParams") == base);
  CHECK(base.isDerivedFrom(SoNode::getClassTypeId()));
  CHECK_FALSE(base.canCreateInstance());
  CHECK(SoTFParams1D::getClassTypeId().getParent() == base);
  CHECK(SoTFParams2D::getClassTypeId().getParent() == base);
  // An abstract node cannot stand in a file.
  shapetf::test::CoinMessages messages;
  std::string error;
  SoSeparator* root = ShapeTF::readIvString("#Inventor V2.1 ascii\nSeparator { SoTFParams { } }\n", "abstract", &error);
  if (root) root->ref();
  CHECK((root == nullptr || first<SoTFParams>(root) == nullptr));
  if (root) root->unref();
}

TEST_CASE("both descriptions read and write their .iv form unchanged by the base", "[coin][params-base][iv]") {
  SoSeparator* root = readText(kMixedFile);
  CHECK(ShapeTF::writeIvString(root) == kMixedFile);
  // Through the base: the fields are the same objects the nodes read.
  auto* oneD = static_cast<SoTFParams*>(first<SoTFParams1D>(root));
  auto* twoD = static_cast<SoTFParams*>(first<SoTFParams2D>(root));
  REQUIRE(oneD);
  REQUIRE(twoD);
  CHECK(oneD->units.getValue() == SoTFParams::SCALAR);
  CHECK(twoD->units.getValue() == SoTFParams::NORMALIZED);
  CHECK(oneD->dataRange.getValue() == SbVec2f(-1000, 2000));
  CHECK(SoTFParams1D::SCALAR == SoTFParams::SCALAR); // the enum is the base's, names unchanged
  root->unref();
  for (const char* name : {"SoTFParams1D", "SoTFParams2D"}) {
    auto* n = static_cast<SoNode*>(SoType::fromName(name).createInstance());
    n->ref();
    const std::string fields = std::string(name) == "SoTFParams1D"
                                   ? "MFNode trapezoids, SFNode globalLUT, SFVec2f dataRange, SFInt32 bitsUsed, SFEnum units"
                                   : "MFNode trapezoids, SFNode globalLUT, SFVec2f dataRange, SFInt32 bitsUsed, SFEnum "
                                     "units, SFVec2f gradientRange, SFEnum gradientUnits";
    CHECK(ShapeTF::writeIvString(n) ==
          "#Inventor V2.1 ascii\n\n\n" + std::string(name) + " {\n  fields [ " + fields + " ]\n\n}\n");
    n->unref();
  }
}

TEST_CASE("the virtual functions answer for each kind through a base pointer", "[coin][params-base]") {
  auto* oneD = new SoTFParams1D;
  auto* twoD = new SoTFParams2D;
  oneD->ref();
  twoD->ref();
  twoD->gradientRange.setValue(0, 600);
  const shapetf::TransferFunction tf = twoTrapezoids();
  for (SoTFParams* p : {static_cast<SoTFParams*>(oneD), static_cast<SoTFParams*>(twoD)}) p->setFromModel1D(tf);

  SoTFParams* one = oneD;
  SoTFParams* two = twoD;
  CHECK(one->getParametersPerPrimitive() == 5);
  CHECK(two->getParametersPerPrimitive() == 9);
  CHECK(one->getNumTrapezoids() == 2);
  CHECK(two->getNumTrapezoids() == 2);
  CHECK(two->getTrapezoid(1)->isOfType(SoTrapezoid2D::getClassTypeId()));
  CHECK(one->getTrapezoid(1)->tissue.getValue() == "vessels");
  CHECK(one->getParameterVector().size() == 10);
  CHECK(two->getParameterVector().size() == 18);
  CHECK(one->getRampFlags() == std::vector<bool>{true, false});
  CHECK(two->getRampFlags() == std::vector<bool>{true, false, false, false});
  // A 1D TF on a 2D description: its 2D form over the description's own gradient range.
  CHECK(twoD->gradientRange.getValue() == SbVec2f(0, 600));
  CHECK(two->getNumGradientRestricted() == 0);
  CHECK(twoD->toModel().primitives == shapetf::toTransferFunction2D(tf).primitives);
  CHECK(one->toModel1D().trapezoids == two->toModel1D().trapezoids);
  CHECK(one->toModel2D().primitives == two->toModel2D().primitives);

  // Parameter vectors of the other kind's length are refused, naming the node, changing nothing.
  std::string error;
  const std::vector<float> before = one->getParameterVector();
  CHECK_FALSE(one->setParameterVector(two->getParameterVector(), &error));
  CHECK(error.rfind("SoTFParams1D: ", 0) == 0);
  CHECK(one->getParameterVector() == before);
  CHECK_FALSE(two->setParameterVector(before, &error));
  CHECK(error.rfind("SoTFParams2D: ", 0) == 0);

  // A gradient limit is counted (it is no broken restriction); a crossed value trapezoid is both.
  twoD->getTrapezoid(1)->gradientUpperRight = 0.4f;
  twoD->getTrapezoid(1)->gradientLowerRight = 0.5f;
  CHECK(two->getNumGradientRestricted() == 1);
  CHECK(two->getNumInvalidPrimitives() == 0);
  CHECK(two->check().empty());
  oneD->getTrapezoid(1)->upperLeft = 0.35f; // past upperRight
  CHECK(one->getNumInvalidPrimitives() == 1);
  const std::vector<std::string> problems = one->check();
  REQUIRE_FALSE(problems.empty());
  for (const auto& p : problems) CHECK(p.rfind("SoTFParams1D.trapezoids[1] ", 0) == 0);
  oneD->unref();
  twoD->unref();
}

TEST_CASE("copyValuesFrom() copies within a kind and converts across kinds", "[coin][params-base]") {
  auto* oneD = new SoTFParams1D;
  auto* twoD = new SoTFParams2D;
  auto* target2D = new SoTFParams2D;
  for (SoNode* n : {static_cast<SoNode*>(oneD), static_cast<SoNode*>(twoD), static_cast<SoNode*>(target2D)}) n->ref();
  oneD->setFromModel(twoTrapezoids());
  oneD->units = SoTFParams::NORMALIZED;
  shapetf::TransferFunction2D limited = shapetf::toTransferFunction2D(twoTrapezoids(), 0, 500);
  limited.primitives[1].gradientUpperRight = 0.3f;
  limited.primitives[1].gradientLowerRight = 0.4f;
  twoD->setFromModel(limited);
  twoD->gradientUnits = SoTFParams2D::NORMALIZED_GRADIENT;
  twoD->units = SoTFParams::SCALAR;

  target2D->copyValuesFrom(*twoD);
  CHECK(ShapeTF::writeIvString(target2D) == ShapeTF::writeIvString(twoD));
  target2D->gradientRange.setValue(0, 900);
  target2D->copyValuesFrom(*oneD); // 1D into 2D: the 2D form over the target's own range
  CHECK(target2D->gradientRange.getValue() == SbVec2f(0, 900));
  CHECK(target2D->units.getValue() == SoTFParams::NORMALIZED);
  CHECK(target2D->gradientUnits.getValue() == SoTFParams2D::NORMALIZED_GRADIENT);
  CHECK(target2D->toModel().primitives == shapetf::toTransferFunction2D(twoTrapezoids()).primitives);
  oneD->copyValuesFrom(*twoD); // 2D into 1D: the value axis
  CHECK(oneD->toModel().trapezoids == shapetf::valueAxis(limited).trapezoids);
  CHECK(oneD->units.getValue() == SoTFParams::SCALAR);
  for (SoNode* n : {static_cast<SoNode*>(oneD), static_cast<SoNode*>(twoD), static_cast<SoNode*>(target2D)}) n->unref();
}

TEST_CASE("copy() through the base keeps the kind and the .iv form and shares no primitive", "[coin][params-base]") {
  SoSeparator* root = readText(kMixedFile);
  for (SoTFParams* p : {static_cast<SoTFParams*>(first<SoTFParams1D>(root)),
                        static_cast<SoTFParams*>(first<SoTFParams2D>(root))}) {
    auto* copy = static_cast<SoTFParams*>(p->copy());
    copy->ref();
    CHECK(copy->getTypeId() == p->getTypeId());
    CHECK(ShapeTF::writeIvString(copy) == ShapeTF::writeIvString(p));
    REQUIRE(copy->getNumTrapezoids() == 1);
    CHECK(copy->getTrapezoid(0) != p->getTrapezoid(0));
    copy->getTrapezoid(0)->height = 0.5f;
    CHECK(p->getTrapezoid(0)->height.getValue() == 1.0f);
    copy->unref();
  }
  root->unref();
}

TEST_CASE("readFile() and loadFile() name a file of the other kind and change nothing", "[coin][params-base][files]") {
  const std::string dir = shapetf::test::makeTempDir("params-base");
  const std::string oneFile = shapetf::test::sourcePath("iv/tf/cta_01.iv");
  const std::string twoFile = shapetf::test::sourcePath("iv/tf/2d/cta_07_2d.iv");
  std::string error;
  CHECK(SoTFParams::readFile(oneFile, SoTFParams2D::getClassTypeId(), &error) == nullptr);
  CHECK(error == oneFile + ": holds no SoTFParams2D node (it holds an SoTFParams1D, a 1D TF: `shapetf convert --to 2d` "
                           "makes a 2D one)");
  CHECK(SoTFParams::readFile(twoFile, SoTFParams1D::getClassTypeId(), &error) == nullptr);
  CHECK(error == twoFile + ": holds no SoTFParams1D node (it holds an SoTFParams2D, a 2D TF)");

  auto* oneD = new SoTFParams1D;
  oneD->ref();
  oneD->setFromModel(twoTrapezoids());
  const std::string before = ShapeTF::writeIvString(oneD);
  CHECK_FALSE(oneD->loadFile(twoFile, &error));
  const std::string broken = writeFile(dir, "broken.iv",
                                       "#Inventor V2.1 ascii\nSoTFParams1D { trapezoids [ SoTrapezoid { upperLeft 0.9 "
                                       "upperRight 0.2 } ] }\n");
  CHECK_FALSE(oneD->loadFile(broken, &error));
  CHECK(error.find("broken.iv: SoTFParams1D.trapezoids[0] ") != std::string::npos);
  CHECK(ShapeTF::writeIvString(oneD) == before);
  REQUIRE(oneD->loadFile(oneFile, &error));
  SoTFParams* read = SoTFParams::readFile(oneFile, SoTFParams1D::getClassTypeId(), &error);
  REQUIRE(read);
  CHECK(oneD->getParameterVector() == read->getParameterVector());
  read->unref();
  oneD->unref();
}

TEST_CASE("SoTFEditorGUI mirrors units and the colourbar of a 2D description too", "[coin][params-base][gui]") {
  auto* gui = new SoTFEditorGUI;
  gui->ref();
  auto* twoD = new SoTFParams2D;
  twoD->setFromModel1D(twoTrapezoids());
  twoD->units = SoTFParams::SCALAR;
  gui->params = twoD;
  CHECK(gui->modified.getValue() == FALSE);
  CHECK(gui->units.getValue() == SoTFEditorGUI::SCALAR);
  gui->units = SoTFEditorGUI::NORMALIZED;
  CHECK(twoD->units.getValue() == SoTFParams::NORMALIZED);

  const std::string dir = shapetf::test::makeTempDir("params-base-gui");
  const std::string bar = writeFile(dir, "bar.iv", "#Inventor V2.1 ascii\nSoGlobalLUT { colors [ 1 0 0, 0 0 1 ] positions [ 0, 1 ] }\n");
  gui->colorBarFile = bar.c_str();
  gui->loadColorBar.touch();
  INFO(gui->status.getValue().getString());
  CHECK(gui->failed.getValue() == FALSE);
  auto* lut = static_cast<SoGlobalLUT*>(twoD->globalLUT.getValue());
  REQUIRE(lut);
  CHECK(lut->colors.getNum() == 2);
  CHECK(gui->globalLUTColors.getNum() == 2);
  gui->globalLUTColors.set1Value(1, SbColor(0, 1, 0));
  CHECK(lut->colors[1] == SbColor(0, 1, 0));
  CHECK(gui->modified.getValue() == TRUE);

  gui->tfFile = (dir + "/saved2d.iv").c_str();
  gui->saveTF.touch();
  SoTFParams* back = SoTFParams::readFile(dir + "/saved2d.iv", SoTFParams2D::getClassTypeId(), nullptr);
  REQUIRE(back);
  CHECK(back->getParameterVector() == twoD->getParameterVector());
  CHECK(back->units.getValue() == SoTFParams::NORMALIZED);
  back->unref();
  gui->unref();
}

TEST_CASE("SessionAutosave saves and restores a 2D description", "[coin][params-base][autosave]") {
  const std::string dir = shapetf::test::makeTempDir("params-base-autosave") + "/state";
  auto* twoD = new SoTFParams2D;
  twoD->ref();
  shapetf::TransferFunction2D tf = shapetf::toTransferFunction2D(twoTrapezoids(), 0, 640);
  tf.primitives[1].gradientUpperRight = 0.25f;
  tf.primitives[1].gradientLowerRight = 0.5f;
  twoD->setFromModel(tf);
  std::string error;
  {
    ShapeTF::SessionAutosave first(dir);
    REQUIRE(first.begin(&error));
    REQUIRE(first.save(twoD, nullptr, &error));
  }
  ShapeTF::SessionAutosave second(dir);
  REQUIRE(second.hasRecovery());
  SoTFParams* back = nullptr;
  REQUIRE(second.readRecovery(&back, nullptr, &error));
  REQUIRE(back);
  CHECK(back->getTypeId() == SoTFParams2D::getClassTypeId());
  CHECK(ShapeTF::writeIvString(back) == ShapeTF::writeIvString(twoD));
  back->unref();
  second.finish();
  twoD->unref();
}
