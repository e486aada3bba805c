// SoLUT1D through ordinary Coin connections: empty inputs, the connection chain
// SoTFParams1D -> SoLUT1D -> a receiving node, warnings for invalid input.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>

namespace {

SoTFParams1D* makeParams() {
  auto* params = new SoTFParams1D;
  params->ref();
  auto* t = new SoTrapezoid;
  t->lowerLeft = 0.25f;
  t->upperLeft = 0.5f;
  t->upperRight = 0.5f;
  t->lowerRight = 0.75f;
  t->height = 1.0f;
  params->trapezoids.set1Value(0, t);
  params->bitsUsed = 4;
  return params;
}

// A receiving node: SoMaterial's transparency and diffuseColor take the engine's outputs.
struct Chain {
  SoTFParams1D* params = makeParams();
  SoLUT1D* engine = new SoLUT1D;
  SoMaterial* receiver = new SoMaterial;
  Chain() {
    engine->ref();
    receiver->ref();
    engine->params = params;
    engine->bitsUsed.connectFrom(&params->bitsUsed);
    receiver->transparency.connectFrom(&engine->arrayAlpha);
    receiver->diffuseColor.connectFrom(&engine->arrayColor);
  }
  ~Chain() {
    receiver->unref();
    engine->unref();
    params->unref();
  }
  Chain(const Chain&) = delete;
  Chain& operator=(const Chain&) = delete;
};

} // namespace

TEST_CASE("SoLUT1D with no description gives 2^bitsUsed black transparent entries", "[coin][engine]") {
  SoLUT1D* engine = new SoLUT1D;
  engine->ref();
  SoMaterial* receiver = new SoMaterial;
  receiver->ref();
  receiver->transparency.connectFrom(&engine->arrayAlpha);
  receiver->diffuseColor.connectFrom(&engine->arrayColor);
  CHECK(engine->params.getValue() == nullptr);
  CHECK(engine->bitsUsed.getValue() == 12);
  REQUIRE(receiver->transparency.getNum() == 4096);
  REQUIRE(receiver->diffuseColor.getNum() == 4096);
  for (int i = 0; i < 4096; i += 97) {
    CHECK(receiver->transparency[i] == 0.0f);
    CHECK(receiver->diffuseColor[i] == SbColor(0, 0, 0));
  }
  engine->bitsUsed = 1;
  CHECK(receiver->transparency.getNum() == 2);
  receiver->unref();
  engine->unref();
}

TEST_CASE("SoLUT1D with a node that is not a description warns and stays black", "[coin][engine]") {
  shapetf::test::CoinMessages messages;
  SoLUT1D* engine = new SoLUT1D;
  engine->ref();
  engine->params = new SoCube;
  engine->bitsUsed = 3;
  SoMaterial* receiver = new SoMaterial;
  receiver->ref();
  receiver->transparency.connectFrom(&engine->arrayAlpha);
  REQUIRE(receiver->transparency.getNum() == 8);
  for (int i = 0; i < 8; ++i) CHECK(receiver->transparency[i] == 0.0f);
  CHECK(messages.contains("params holds a Cube, not an SoTFParams1D"));
  receiver->unref();
  engine->unref();
}

TEST_CASE("the chain follows a change of one trapezoid field", "[coin][engine][connection]") {
  Chain c;
  REQUIRE(c.receiver->transparency.getNum() == 16);
  CHECK(c.receiver->transparency[6] == Approx(0.5f));
  CHECK(c.receiver->transparency[8] == Approx(1.0f));
  c.params->getTrapezoid(0)->height = 0.5f;
  CHECK(c.receiver->transparency[8] == Approx(0.5f));
  CHECK(c.receiver->transparency[6] == Approx(0.25f));
  c.params->getTrapezoid(0)->colors.set1Value(2, SbColor(0, 1, 0));
  CHECK(c.receiver->diffuseColor[6][1] == Approx(1.0f));
  c.params->getTrapezoid(0)->active = FALSE;
  CHECK(c.receiver->transparency[8] == 0.0f);
}

TEST_CASE("the chain follows list, colourbar and bitsUsed changes", "[coin][engine][connection]") {
  Chain c;
  auto* ramp = new SoTrapezoid;
  ramp->isSimple = TRUE;
  ramp->lowerLeft = 0.875f;
  ramp->upperLeft = 0.875f;
  ramp->upperRight = 1.0f;
  ramp->lowerRight = 1.0f;
  c.params->trapezoids.set1Value(1, ramp);
  CHECK(c.receiver->transparency[15] == 1.0f);
  c.params->trapezoids.deleteValues(0, 1);
  CHECK(c.receiver->transparency[8] == 0.0f);
  CHECK(c.receiver->transparency[15] == 1.0f);

  auto* bar = new SoGlobalLUT;
  bar->positions.set1Value(0, 0.0f);
  bar->colors.set1Value(0, SbColor(0, 0, 1));
  c.params->globalLUT = bar;
  CHECK(c.receiver->diffuseColor[3] == SbColor(0, 0, 1));
  bar->colors.set1Value(0, SbColor(1, 1, 0));
  CHECK(c.receiver->diffuseColor[3] == SbColor(1, 1, 0));

  c.params->bitsUsed = 12;
  CHECK(c.receiver->transparency.getNum() == 4096);
}

TEST_CASE("SoLUT1D output equals sampleLut of the description", "[coin][engine]") {
  Chain c;
  c.params->bitsUsed = 12;
  const shapetf::Lut direct = shapetf::sampleLut(c.params->toModel());
  REQUIRE(c.receiver->transparency.getNum() == direct.size());
  for (int i = 0; i < direct.size(); ++i) {
    REQUIRE(c.receiver->transparency[i] == direct.alpha[i]);
    REQUIRE(c.receiver->diffuseColor[i][0] == direct.colors[i].r);
  }
}

TEST_CASE("an invalid trapezoid is repaired for the LUT and named in one warning", "[coin][engine]") {
  shapetf::test::CoinMessages messages;
  Chain c;
  c.params->getTrapezoid(0)->height = 1.5f;
  CHECK(c.receiver->transparency[8] == 1.0f);
  CHECK(messages.count("trapezoid 0 is invalid (height 1.5 is outside [0, 1])") == 1);
  // Re-evaluating for another reason does not repeat the warning.
  c.params->getTrapezoid(0)->colors.set1Value(0, SbColor(1, 0, 0));
  CHECK(c.receiver->transparency[8] == 1.0f);
  CHECK(messages.count("trapezoid 0 is invalid") == 1);
}

TEST_CASE("bitsUsed outside [1, 16] is clamped with a warning naming it", "[coin][engine]") {
  shapetf::test::CoinMessages messages;
  Chain c;
  c.engine->bitsUsed.disconnect();
  c.engine->bitsUsed = 20;
  CHECK(c.receiver->transparency.getNum() == 65536);
  CHECK(messages.contains("bitsUsed 20 is outside [1, 16]: using 16"));
  c.engine->bitsUsed = 0;
  CHECK(c.receiver->transparency.getNum() == 2);
}

TEST_CASE("the thesis's connections read from an .iv file", "[coin][engine][iv]") {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(
      "#Inventor V2.1 ascii\n"
      "Separator {\n"
      "  DEF P SoTFParams1D { trapezoids SoTrapezoid { lowerLeft 0 upperLeft 0 upperRight 1 lowerRight 1 height 0.5 }"
      "                       bitsUsed 6 }\n"
      "  DEF M Material {\n"
      "    transparency = DEF L SoLUT1D { params USE P bitsUsed = USE P.bitsUsed } . arrayAlpha\n"
      "  }\n"
      "}\n",
      "network", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* material = static_cast<SoMaterial*>(ShapeTF::findFirstNode(root, SoMaterial::getClassTypeId()));
  REQUIRE(material);
  REQUIRE(material->transparency.getNum() == 64);
  CHECK(material->transparency[10] == 0.5f);
  auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  params->getTrapezoid(0)->height = 0.25f;
  CHECK(material->transparency[10] == 0.25f);
  root->unref();
}
