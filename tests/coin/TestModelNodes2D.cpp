// The 2D model nodes (SoTrapezoid2D, SoTFParams2D) and SoLUT2D in Coin without GL: defaults as the
// headers document, .iv round trips with enum names, connections, empty and NULL inputs, copy(),
// parameter vectors, and 2D files that are refused with a message naming file, field and value.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/LutSampler2D.h>
#include <ShapeTF/engines/SoLUT2D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>

#include <fstream>

namespace {

SoTFParams2D* makeTwoPrimitives() {
  auto* params = new SoTFParams2D;
  params->ref();
  auto* bone = new SoTrapezoid2D;
  bone->lowerLeft = 0.4662f;
  bone->upperLeft = 0.5451f;
  bone->upperRight = 1.0f;
  bone->lowerRight = 1.0f;
  bone->isSimple = TRUE;
  bone->tissue = "bone";
  auto* vessel = new SoTrapezoid2D;
  vessel->lowerLeft = 0.2801f;
  vessel->upperLeft = 0.2894f;
  vessel->upperRight = 0.3005f;
  vessel->lowerRight = 0.3051f;
  vessel->height = 0.2274f;
  vessel->tissue = "vessels";
  vessel->gradientUpperRight = 0.1f;
  vessel->gradientLowerRight = 0.2f;
  params->trapezoids.set1Value(0, bone);
  params->trapezoids.set1Value(1, vessel);
  auto* bar = new SoGlobalLUT;
  bar->positions.setValues(0, 2, std::vector<float>{0.0f, 1.0f}.data());
  bar->colors.setNum(2);
  bar->colors.set1Value(0, SbColor(0, 0, 0));
  bar->colors.set1Value(1, SbColor(1, 1, 1));
  params->globalLUT = bar;
  params->gradientRange.setValue(0, 800);
  return params;
}

std::string writeTemp(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string twoDFile(const std::string& trapezoidFields, const std::string& paramsFields = "") {
  return "#Inventor V2.1 ascii\nSoTFParams2D {\n  trapezoids [ SoTrapezoid2D { " + trapezoidFields + " } ]\n  " +
         paramsFields + "\n}\n";
}

} // namespace

TEST_CASE("SoTrapezoid2D defaults match its header: the 1D defaults and the full gradient range", "[coin][nodes2d]") {
  auto* t = new SoTrapezoid2D;
  t->ref();
  CHECK(t->isOfType(SoTrapezoid::getClassTypeId()));
  CHECK(t->lowerLeft.getValue() == 0.25f);
  CHECK(t->upperLeft.getValue() == 0.375f);
  CHECK(t->upperRight.getValue() == 0.625f);
  CHECK(t->lowerRight.getValue() == 0.75f);
  CHECK(t->height.getValue() == 1.0f);
  CHECK(t->tissue.getValue() == "");
  CHECK(t->gradientLowerLeft.getValue() == 0.0f);
  CHECK(t->gradientUpperLeft.getValue() == 0.0f);
  CHECK(t->gradientUpperRight.getValue() == 1.0f);
  CHECK(t->gradientLowerRight.getValue() == 1.0f);
  CHECK(t->gradientIsSimple.getValue() == FALSE);
  const shapetf::Trapezoid2D m = t->toModel2D();
  CHECK(shapetf::coversFullGradientRange(m));
  CHECK(m.value == shapetf::Trapezoid{});
  t->unref();
}

TEST_CASE("SoTFParams2D and SoLUT2D defaults match their headers", "[coin][nodes2d]") {
  auto* p = new SoTFParams2D;
  p->ref();
  CHECK(p->trapezoids.getNum() == 0);
  CHECK(p->globalLUT.getValue() == nullptr);
  CHECK(p->dataRange.getValue() == SbVec2f(-1024, 3072));
  CHECK(p->bitsUsed.getValue() == 12);
  CHECK(p->units.getValue() == SoTFParams2D::HOUNSFIELD);
  CHECK(p->gradientRange.getValue() == SbVec2f(0, 1000));
  CHECK(p->gradientUnits.getValue() == SoTFParams2D::HOUNSFIELD_PER_MM);
  CHECK(p->check().empty());
  auto* e = new SoLUT2D;
  e->ref();
  CHECK(e->params.getValue() == nullptr);
  CHECK(e->bitsUsed.getValue() == 12);
  CHECK(e->gradientEntries.getValue() == 256);
  e->unref();
  p->unref();
}

TEST_CASE("a 2D description survives an .iv round trip, enum names included", "[coin][nodes2d][iv]") {
  SoTFParams2D* params = makeTwoPrimitives();
  params->gradientUnits = SoTFParams2D::NORMALIZED_GRADIENT;
  params->getTrapezoid(1)->gradientIsSimple = FALSE;
  const std::string text = ShapeTF::writeIvString(params);
  CHECK(text.find("gradientUnits NORMALIZED_GRADIENT") != std::string::npos);
  CHECK(text.find("gradientRange 0 800") != std::string::npos);
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "round trip", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* back = static_cast<SoTFParams2D*>(ShapeTF::findFirstNode(root, SoTFParams2D::getClassTypeId()));
  REQUIRE(back);
  CHECK(back->toModel().primitives == params->toModel().primitives);
  CHECK(back->gradientRange.getValue() == SbVec2f(0, 800));
  CHECK(back->gradientUnits.getValue() == SoTFParams2D::NORMALIZED_GRADIENT);
  CHECK(back->getTrapezoid(1)->tissue.getValue() == "vessels");
  root->unref();
  params->unref();
}

TEST_CASE("copy() of a 2D description shares no node with the original", "[coin][nodes2d]") {
  SoTFParams2D* params = makeTwoPrimitives();
  auto* copy = static_cast<SoTFParams2D*>(params->copy());
  copy->ref();
  REQUIRE(copy->getNumTrapezoids() == 2);
  CHECK(copy->getTrapezoid(1) != params->getTrapezoid(1));
  CHECK(copy->globalLUT.getValue() != params->globalLUT.getValue());
  CHECK(copy->toModel().primitives == params->toModel().primitives);
  copy->getTrapezoid(1)->gradientUpperRight = 0.15f;
  CHECK(params->getTrapezoid(1)->gradientUpperRight.getValue() == 0.1f);
  copy->unref();
  params->unref();
}

TEST_CASE("SoTFParams2D parameter vectors: nine per primitive, a wrong length changes nothing", "[coin][nodes2d][params]") {
  SoTFParams2D* params = makeTwoPrimitives();
  std::vector<float> v = params->getParameterVector();
  REQUIRE(v.size() == 18);
  CHECK(v[9 + 5] == 0.0f);  // vessel gradientLowerLeft
  CHECK(v[9 + 6] == 0.2f);  // gradientLowerRight
  CHECK(v[9 + 8] == 0.1f);  // gradientUpperRight
  SoTrapezoid2D* vessel = params->getTrapezoid(1);
  v[9 + 8] = 0.12f;
  std::string error;
  REQUIRE(params->setParameterVector(v, &error));
  CHECK(params->getTrapezoid(1) == vessel); // in place
  CHECK(vessel->gradientUpperRight.getValue() == 0.12f);
  const std::vector<float> before = params->getParameterVector();
  CHECK_FALSE(params->setParameterVector(std::vector<float>(10, 0.5f), &error));
  CHECK(error.find("has 10 entries") != std::string::npos);
  CHECK(error.find("2 primitives needs 18") != std::string::npos);
  CHECK(params->getParameterVector() == before);
  params->unref();
}

TEST_CASE("SoLUT2D with NULL, foreign and empty descriptions gives black transparent tables", "[coin][engine2d]") {
  shapetf::test::CoinMessages messages;
  auto* engine = new SoLUT2D;
  engine->ref();
  engine->bitsUsed = 4;
  engine->gradientEntries = 3;
  auto* receiver = new SoMaterial;
  receiver->ref();
  receiver->transparency.connectFrom(&engine->arrayAlpha);
  receiver->diffuseColor.connectFrom(&engine->arrayColor);
  REQUIRE(receiver->transparency.getNum() == 16 * 3);
  REQUIRE(receiver->diffuseColor.getNum() == 16 * 3);
  for (int i = 0; i < 48; ++i) {
    CHECK(receiver->transparency[i] == 0.0f);
    CHECK(receiver->diffuseColor[i] == SbColor(0, 0, 0));
  }
  auto* oneD = new SoTFParams1D;
  engine->params = oneD;
  CHECK(receiver->transparency.getNum() == 48);
  CHECK(messages.contains("params holds a SoTFParams1D, not an SoTFParams2D"));
  auto* empty = new SoTFParams2D;
  engine->params = empty;
  REQUIRE(receiver->transparency.getNum() == 48);
  CHECK(receiver->transparency[47] == 0.0f);
  engine->gradientEntries = 0;
  CHECK(receiver->transparency.getNum() == 16);
  CHECK(messages.contains("gradientEntries 0 is outside [1, 4096]: using 1"));
  engine->gradientEntries = 5000;
  CHECK(engine->getLut().gradientEntries == 4096);
  CHECK(messages.contains("gradientEntries 5000 is outside [1, 4096]: using 4096"));
  engine->bitsUsed = 0;
  engine->gradientEntries = 2;
  CHECK(receiver->transparency.getNum() == 4);
  CHECK(messages.contains("bitsUsed 0 is outside [1, 16]: using 1"));
  receiver->unref();
  engine->unref();
}

TEST_CASE("SoLUT2D follows its description, equals sampleLut2D and names an invalid primitive", "[coin][engine2d][connection]") {
  shapetf::test::CoinMessages messages;
  SoTFParams2D* params = makeTwoPrimitives();
  params->bitsUsed = 8;
  auto* engine = new SoLUT2D;
  engine->ref();
  engine->params = params;
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  engine->gradientEntries = 16;
  auto* receiver = new SoMaterial;
  receiver->ref();
  receiver->transparency.connectFrom(&engine->arrayAlpha);
  shapetf::Lut2D expected;
  shapetf::sampleLut2D(params->toModel(), 256, 16, expected);
  REQUIRE(receiver->transparency.getNum() == 256 * 16);
  for (int i = 0; i < 256 * 16; ++i) REQUIRE(receiver->transparency[i] == expected.alpha[i]);
  // v = 76 (p = 0.297, inside the vessel plateau): the low-gradient band [0, 0.1] covers rows 0
  // and 1 (q = 1/32, 3/32) fully, row 2 (q = 5/32) on the falling slope, none from row 4 on.
  const int v = 76;
  CHECK(receiver->transparency[0 * 256 + v] == Approx(0.2274f));
  CHECK(receiver->transparency[2 * 256 + v] == Approx(0.2274f * (0.2f - 5.0f / 32) / 0.1f));
  CHECK(receiver->transparency[4 * 256 + v] == 0.0f);
  // A field change of one primitive reaches the output.
  params->getTrapezoid(1)->gradientLowerRight = 1.0f;
  params->getTrapezoid(1)->gradientUpperRight = 1.0f;
  CHECK(receiver->transparency[15 * 256 + v] == Approx(0.2274f));
  params->bitsUsed = 6;
  CHECK(receiver->transparency.getNum() == 64 * 16);
  params->getTrapezoid(1)->gradientUpperLeft = 0.5f; // > gradientUpperRight? no: 0.5 <= 1, valid
  params->getTrapezoid(1)->gradientLowerLeft = 0.7f; // > gradientUpperLeft: invalid
  CHECK(receiver->transparency.getNum() == 64 * 16);
  CHECK(messages.contains("primitive 1 is invalid (gradientLowerLeft 0.7 > gradientUpperLeft 0.5): repaired"));
  receiver->unref();
  engine->unref();
  params->unref();
}

TEST_CASE("the 2D network's connections read from an .iv file, SoLut-style fields included", "[coin][engine2d][iv]") {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(
      "#Inventor V2.1 ascii\n"
      "Separator {\n"
      "  DEF P SoTFParams2D { trapezoids SoTrapezoid2D { lowerLeft 0 upperLeft 0 upperRight 1 lowerRight 1"
      "                       height 0.5 gradientUpperRight 0.5 gradientLowerRight 0.5 } bitsUsed 5 }\n"
      "  DEF M Material {\n"
      "    transparency = DEF L SoLUT2D { params USE P bitsUsed = USE P.bitsUsed gradientEntries 8 } . arrayAlpha\n"
      "  }\n"
      "  DEF M2 Material { transparency = DEF L2 SoLUT2D { params USE P gradientEntries = USE L.gradientEntries } . arrayAlpha }\n"
      "}\n",
      "network", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* material = static_cast<SoMaterial*>(ShapeTF::findFirstNode(root, SoMaterial::getClassTypeId()));
  REQUIRE(material);
  REQUIRE(material->transparency.getNum() == 32 * 8);
  CHECK(material->transparency[3 * 32 + 10] == 0.5f); // q = 7/16 < 0.5
  CHECK(material->transparency[4 * 32 + 10] == 0.0f); // q = 9/16 > 0.5
  auto* params = static_cast<SoTFParams2D*>(ShapeTF::findFirstNode(root, SoTFParams2D::getClassTypeId()));
  params->getTrapezoid(0)->height = 0.25f;
  CHECK(material->transparency[3 * 32 + 10] == 0.25f);
  SoLUT2D* second = static_cast<SoLUT2D*>(SoBase::getNamedBase("L2", SoLUT2D::getClassTypeId()));
  REQUIRE(second);
  CHECK(second->gradientEntries.getValue() == 8); // an engine input connects to another's input
  second->getLut();
  CHECK(second->getLut().gradientEntries == 8);
  root->unref();
}

TEST_CASE("bad 2D files are refused with file, field and value, and change nothing", "[coin][nodes2d][files]") {
  const std::string dir = shapetf::test::makeTempDir("tf2d-files");
  SoTFParams2D* target = makeTwoPrimitives();
  const std::string before = ShapeTF::writeIvString(target);
  struct Case {
    const char* name;
    std::string text;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"empty-range.iv", twoDFile("", "gradientRange 5 5"), {"SoTFParams2D.gradientRange", "5 .. 5 HU/mm is empty"}},
      {"reversed.iv", twoDFile("", "gradientRange 900 100"), {"900 .. 100 HU/mm is reversed"}},
      {"nan.iv", twoDFile("", "gradientRange 0 nan"), {"line 4", "field \"gradientRange\""}}, // Coin reads no NaN
      {"order.iv", twoDFile("gradientUpperLeft 0.6 gradientUpperRight 0.4"),
       {"SoTFParams2D.trapezoids[0] gradientUpperRight: gradientUpperLeft 0.6 > gradientUpperRight 0.4"}},
      {"outside.iv", twoDFile("gradientLowerRight 1.5"), {"gradientLowerRight 1.5 is outside [0, 1]"}},
      {"value-axis.iv", twoDFile("height 1.5"), {"trapezoids[0] height: height 1.5 is outside [0, 1]"}},
      {"foreign.iv", "#Inventor V2.1 ascii\nSoTFParams2D { trapezoids [ SoTrapezoid { } ] }\n",
       {"trapezoids[0] is SoTrapezoid, not an SoTrapezoid2D"}},
      {"count.iv", twoDFile("", "gradientRange 5"), {"count.iv line"}},
      {"one-d.iv", "#Inventor V2.1 ascii\nSoTFParams1D { }\n", {"holds an SoTFParams1D", "convert --to 2d"}},
  };
  for (const Case& c : cases) {
    const std::string path = writeTemp(dir, c.name, c.text);
    std::string error;
    INFO(c.name);
    CHECK_FALSE(target->loadFile(path, &error));
    INFO(error);
    CHECK(error.find(path) == 0);
    for (const auto& e : c.expected) CHECK(error.find(e) != std::string::npos);
    CHECK(ShapeTF::writeIvString(target) == before);
  }
  const std::string good = writeTemp(dir, "good.iv", twoDFile("gradientUpperRight 0.3 gradientLowerRight 0.4", "gradientRange 0 600"));
  std::string error;
  REQUIRE(target->loadFile(good, &error));
  CHECK(target->getNumTrapezoids() == 1);
  CHECK(target->gradientRange.getValue() == SbVec2f(0, 600));
  CHECK(target->getTrapezoid(0)->gradientLowerRight.getValue() == 0.4f);
  target->unref();
}
