// The model nodes in Coin without GL: defaults as documented, .iv round trips, copy().
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>

namespace {

// Reads one node of type T from .iv text; the returned node is referenced.
template <class T>
T* readOne(const std::string& text) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "test", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* node = static_cast<T*>(ShapeTF::findFirstNode(root, T::getClassTypeId()));
  REQUIRE(node);
  node->ref();
  root->unref();
  return node;
}

template <class T>
T* roundTrip(T* node) {
  return readOne<T>(ShapeTF::writeIvString(node));
}

SoTFParams1D* makeTwoTrapezoids() {
  auto* params = new SoTFParams1D;
  params->ref();
  auto* a = new SoTrapezoid;
  a->lowerLeft = 0.1f;
  a->upperLeft = 0.2f;
  a->upperRight = 0.3f;
  a->lowerRight = 0.4f;
  a->height = 0.5f;
  a->colors.set1Value(2, SbColor(1, 0, 0));
  auto* b = new SoTrapezoid;
  b->isSimple = TRUE;
  b->upperRight = 1.0f;
  b->lowerRight = 1.0f;
  b->active = FALSE;
  b->useGlobalColors = TRUE;
  params->trapezoids.set1Value(0, a);
  params->trapezoids.set1Value(1, b);
  auto* bar = new SoGlobalLUT;
  const float positions[] = {0.0f, 0.5f, 1.0f};
  const SbColor colors[] = {SbColor(0, 0, 0), SbColor(1, 0, 0), SbColor(1, 1, 1)};
  bar->positions.setValues(0, 3, positions);
  bar->colors.setValues(0, 3, colors);
  params->globalLUT = bar;
  params->dataRange.setValue(0, 255);
  params->bitsUsed = 8;
  params->units = SoTFParams1D::SCALAR;
  return params;
}

} // namespace

TEST_CASE("SoTrapezoid defaults match its header", "[coin][nodes]") {
  SoTrapezoid* t = new SoTrapezoid;
  t->ref();
  CHECK(t->lowerLeft.getValue() == 0.25f);
  CHECK(t->lowerRight.getValue() == 0.75f);
  CHECK(t->upperLeft.getValue() == 0.375f);
  CHECK(t->upperRight.getValue() == 0.625f);
  CHECK(t->height.getValue() == 1.0f);
  CHECK(t->isSimple.getValue() == FALSE);
  CHECK(t->active.getValue() == TRUE);
  CHECK(t->useGlobalColors.getValue() == FALSE);
  REQUIRE(t->colors.getNum() == 6);
  for (int i = 0; i < 6; ++i) CHECK(t->colors[i] == SbColor(1, 1, 1));
  CHECK(t->toModel() == shapetf::Trapezoid{});
  t->unref();
}

TEST_CASE("SoTFParams1D and SoGlobalLUT defaults match their headers", "[coin][nodes]") {
  SoTFParams1D* p = new SoTFParams1D;
  p->ref();
  CHECK(p->trapezoids.getNum() == 0);
  CHECK(p->globalLUT.getValue() == nullptr);
  CHECK(p->dataRange.getValue() == SbVec2f(-1024, 3072));
  CHECK(p->bitsUsed.getValue() == 12);
  CHECK(p->units.getValue() == SoTFParams1D::HOUNSFIELD);
  p->unref();
  SoGlobalLUT* g = new SoGlobalLUT;
  g->ref();
  CHECK(g->colors.getNum() == 0);
  CHECK(g->positions.getNum() == 0);
  g->unref();
}

TEST_CASE("a description survives an .iv round trip, enum names included", "[coin][nodes][iv]") {
  SoTFParams1D* params = makeTwoTrapezoids();
  const std::string text = ShapeTF::writeIvString(params);
  CHECK(text.find("units SCALAR") != std::string::npos);
  SoTFParams1D* back = roundTrip(params);
  CHECK(back->getNumTrapezoids() == 2);
  const shapetf::TransferFunction a = params->toModel();
  const shapetf::TransferFunction b = back->toModel();
  CHECK(a.trapezoids == b.trapezoids);
  CHECK(a.globalColors == b.globalColors);
  CHECK(b.dataMin == 0.0f);
  CHECK(b.dataMax == 255.0f);
  CHECK(b.bitsUsed == 8);
  CHECK(back->units.getValue() == SoTFParams1D::SCALAR);
  back->unref();
  params->unref();
}

TEST_CASE("the twelve CTA files hold the thesis's values and round-trip unchanged", "[coin][nodes][iv][thesis]") {
  const float vessels[12][5] = {
      {0.2801f, 0.3051f, 0.2894f, 0.3005f, 0.2274f}, {0.2893f, 0.3656f, 0.3198f, 0.3243f, 0.1130f},
      {0.2705f, 0.3069f, 0.2830f, 0.2935f, 0.2012f}, {0.2790f, 0.3253f, 0.3023f, 0.3113f, 0.3498f},
      {0.2743f, 0.3243f, 0.2914f, 0.3077f, 0.3761f}, {0.2745f, 0.3431f, 0.2967f, 0.3243f, 0.2449f},
      {0.2926f, 0.3589f, 0.3198f, 0.3243f, 0.1399f}, {0.2856f, 0.3202f, 0.2924f, 0.3103f, 0.2099f},
      {0.2773f, 0.3178f, 0.3023f, 0.3113f, 0.5772f}, {0.3097f, 0.3599f, 0.3198f, 0.3292f, 0.1662f},
      {0.2949f, 0.3635f, 0.3198f, 0.3243f, 0.1487f}, {0.2794f, 0.3132f, 0.2926f, 0.3003f, 0.1853f}};
  for (int i = 0; i < 12; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "iv/tf/cta_%02d.iv", i + 1);
    INFO(name);
    const std::string path = shapetf::test::sourcePath(name);
    std::string error;
    SoSeparator* root = ShapeTF::readIvFile(path, &error);
    INFO(error);
    REQUIRE(root);
    root->ref();
    auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
    REQUIRE(params);
    const std::vector<float> v = params->getParameterVector();
    const std::vector<float> expected = {0.4662f,         1.0f,          0.5451f,       1.0f,          1.0f,
                                         vessels[i][0], vessels[i][1], vessels[i][2], vessels[i][3], vessels[i][4]};
    CHECK(v == expected);
    auto* bone = params->getTrapezoid(0);
    CHECK(bone->isSimple.getValue() == TRUE);
    CHECK(bone->colors[0] == SbColor(0, 0, 0));
    CHECK(bone->colors[2] == SbColor(1, 1, 1));
    auto* vessel = params->getTrapezoid(1);
    CHECK(vessel->colors[0] == SbColor(0, 0, 0));
    CHECK(vessel->colors[2] == SbColor(1, 0, 0));
    CHECK(vessel->colors[5] == SbColor(0, 0, 0));
    SoTFParams1D* back = roundTrip(params);
    CHECK(back->toModel().trapezoids == params->toModel().trapezoids);
    CHECK(back->getParameterVector() == expected);
    back->unref();
    root->unref();
  }
}

TEST_CASE("copy() shares no node with the original", "[coin][nodes]") {
  SoTFParams1D* params = makeTwoTrapezoids();
  auto* copy = static_cast<SoTFParams1D*>(params->copy());
  copy->ref();
  REQUIRE(copy->getNumTrapezoids() == 2);
  CHECK(copy->getTrapezoid(0) != params->getTrapezoid(0));
  CHECK(copy->getTrapezoid(1) != params->getTrapezoid(1));
  CHECK(copy->globalLUT.getValue() != params->globalLUT.getValue());
  CHECK(copy->toModel().trapezoids == params->toModel().trapezoids);
  copy->getTrapezoid(0)->height = 0.9f;
  static_cast<SoGlobalLUT*>(copy->globalLUT.getValue())->positions.set1Value(0, 0.3f);
  CHECK(params->getTrapezoid(0)->height.getValue() == 0.5f);
  CHECK(static_cast<SoGlobalLUT*>(params->globalLUT.getValue())->positions[0] == 0.0f);
  copy->unref();
  params->unref();
}

TEST_CASE("setParameterVector writes in place and refuses a wrong length", "[coin][nodes][params]") {
  SoTFParams1D* params = makeTwoTrapezoids();
  SoTrapezoid* first = params->getTrapezoid(0);
  std::vector<float> v = params->getParameterVector();
  REQUIRE(v.size() == 10);
  v[4] = 0.25f;
  std::string error;
  REQUIRE(params->setParameterVector(v, &error));
  CHECK(params->getTrapezoid(0) == first);
  CHECK(first->height.getValue() == 0.25f);
  CHECK_FALSE(params->setParameterVector(std::vector<float>(7, 0.1f), &error));
  CHECK(error.find("has 7 entries") != std::string::npos);
  CHECK(params->getParameterVector() == v);
  params->unref();
}

TEST_CASE("foreign nodes in the description are skipped and named", "[coin][nodes]") {
  SoTFParams1D* params = readOne<SoTFParams1D>(
      "#Inventor V2.1 ascii\nSoTFParams1D { trapezoids [ SoTrapezoid {}, SoCube {} ] globalLUT SoSphere {}"
      " dataRange 5 5 bitsUsed 40 }");
  std::vector<std::string> problems;
  const shapetf::TransferFunction tf = params->toModel(&problems);
  CHECK(tf.trapezoids.size() == 1);
  CHECK(params->getNumTrapezoids() == 1);
  REQUIRE(problems.size() == 4);
  CHECK(problems[0].find("trapezoids[1] is Cube") != std::string::npos);
  CHECK(problems[1].find("globalLUT is Sphere") != std::string::npos);
  CHECK(problems[2] == "SoTFParams1D.dataRange 5 5 is not a finite range with min < max: using -1024 3072");
  CHECK(problems[3].find("bitsUsed 40") != std::string::npos);
  CHECK(tf.dataMin == -1024.0f);
  CHECK(tf.bitsUsed == 12);
  params->unref();
}
