// SoPCA on 2D TFs (issue 16): the twelve 2D expert TFs of iv/tf/2d (nine parameters per
// primitive), the stride taken from the connected SoTFParams2D, heights at entries 9i + 4, sliders
// that write gradient positions, save/apply, per-tissue models, files, and clear refusals when the
// stored set and the description do not fit together.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using shapetf::test::CoinMessages;
using shapetf::test::sourcePath;

namespace {

std::string expertPath(int i) {
  char name[64];
  std::snprintf(name, sizeof name, "iv/tf/2d/cta_%02d_2d.iv", i);
  return sourcePath(name);
}

SoTFParams2D* load2D(int i) {
  std::string error;
  SoTFParams2D* tf = SoTFParams2D::readFile(expertPath(i), &error);
  INFO(error);
  REQUIRE(tf);
  return tf;
}

// An SoPCA holding the twelve 2D expert TFs, `params` left at a copy of cta_01_2d.
SoPCA* trainedOn2D() {
  SoPCA* pca = new SoPCA;
  pca->ref();
  for (int i = 1; i <= 12; ++i) {
    SoTFParams2D* tf = load2D(i);
    pca->params.setValue(tf);
    pca->save.touch();
    tf->unref();
  }
  SoTFParams2D* start = load2D(1);
  pca->params.setValue(start);
  start->unref();
  return pca;
}

SoTFParams2D* paramsOf(SoPCA* pca) { return static_cast<SoTFParams2D*>(pca->params.getValue()); }

} // namespace

TEST_CASE("SoPCA stores the twelve 2D expert TFs with nine parameters per primitive", "[coin][pca][tf2d]") {
  SoPCA* pca = trainedOn2D();
  INFO(pca->status.getValue().getString());
  CHECK(pca->getParametersPerPrimitive() == 9);
  CHECK(pca->numTFs.getValue() == 12);
  REQUIRE(pca->numParamsPerTF.getValue() == 18);
  // Heights are entries 4 and 13: the bone ramp's 1 and the vessel heights 0.113 .. 0.5772 of
  // Table 7.2 (a stride of 5 would read entries 9 and 14, gradient positions).
  CHECK(pca->minHeight.getValue() == Approx(0.113f).margin(1e-6));
  CHECK(pca->maxHeight.getValue() == 1.0f);
  CHECK(pca->getModel().stride == 9);
  REQUIRE(pca->numEigenvectors.getValue() >= 1);
  // The bone primitive is the same in every TF: its nine entries carry no variance.
  for (int c = 0; c < pca->numEigenvectors.getValue(); ++c)
    for (int i = 0; i < 9; ++i) CHECK(std::fabs(pca->featureVector[c * 18 + i]) < 1e-6f);
  // The vessel band's gradient positions vary with the TFs, so the first component moves them.
  double gradientWeight = 0.0;
  for (int i = 14; i < 18; ++i) gradientWeight += std::abs(pca->featureVector[i]);
  CHECK(gradientWeight > 0.05);
  pca->unref();
}

TEST_CASE("SoPCA's slider writes the 2D TF, gradient positions included", "[coin][pca][tf2d]") {
  SoPCA* pca = trainedOn2D();
  SoTFParams2D* tf = paramsOf(pca);
  REQUIRE(pca->numEigenvectors.getValue() >= 1);
  // Two positions inside the stored range, where no output primitive needs a repair.
  pca->sliders.set1Value(0, 0.25f);
  CHECK(std::string(pca->status.getValue().getString()) == "output written");
  const std::vector<float> low = tf->getParameterVector();
  const float lowFall = tf->getTrapezoid(1)->gradientLowerRight.getValue();
  pca->sliders.set1Value(0, 0.75f);
  CHECK(std::string(pca->status.getValue().getString()) == "output written");
  const std::vector<float> high = tf->getParameterVector();
  const float highFall = tf->getTrapezoid(1)->gradientLowerRight.getValue();
  INFO(pca->status.getValue().getString());
  REQUIRE(low.size() == 18);
  CHECK(std::fabs(highFall - lowFall) > 0.02f);
  // Bone untouched; every output primitive valid on both axes; heights within the stored span.
  for (int i = 0; i < 9; ++i) CHECK(low[i] == high[i]);
  CHECK(tf->check().empty());
  CHECK(high[13] >= pca->minHeight.getValue());
  CHECK(high[13] <= pca->maxHeight.getValue());
  // The output is t = M + P v for the slider's v (up to the repair, which keeps valid ones as they are).
  for (int i = 9; i < 18; ++i) {
    double t = pca->mean[i];
    for (int c = 0; c < pca->numEigenvectors.getValue(); ++c) t += pca->featureVector[c * 18 + i] * pca->finalDataAdjust[c];
    CHECK(high[i] == Approx(t).margin(1e-5));
  }
  pca->unref();
}

TEST_CASE("SoPCA save and applySaved round-trip a 2D TF, and reject a 1D one by both counts", "[coin][pca][tf2d]") {
  SoPCA* pca = trainedOn2D();
  SoTFParams2D* file = load2D(7);
  pca->selected = 6;
  pca->applySaved.touch();
  CHECK(paramsOf(pca)->getParameterVector() == file->getParameterVector());
  CHECK(pca->getStoredTF(6) == file->getParameterVector());
  // Saving it again is refused as a duplicate.
  pca->save.touch();
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(std::string(pca->status.getValue().getString()).find("identical TF is stored as \"TF 7\"") != std::string::npos);
  file->unref();

  // A 1D description connected to a 2D set: the stride follows the description (5), the stored
  // 18 parameters no longer fit, and saving says so with the field and both counts.
  std::string error;
  SoTFParams1D* oneD = shapetf::test::loadTransferFunction(shapetf::test::ctaPath(1), &error);
  REQUIRE(oneD);
  CoinMessages messages;
  pca->params.setValue(oneD);
  pca->save.touch();
  const std::string status = pca->status.getValue().getString();
  INFO(status);
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(status.find("numParamsPerTF 18 is not a positive multiple of 5") != std::string::npos);
  CHECK(pca->numEigenvectors.getValue() == 0);
  oneD->unref();
  pca->unref();
}

TEST_CASE("SoPCA refuses a 2D description against a stored 1D set, naming numParamsPerTF and both counts",
          "[coin][pca][tf2d]") {
  SoPCA* pca = new SoPCA;
  pca->ref();
  std::string error;
  for (int i = 1; i <= 3; ++i) {
    SoTFParams1D* tf = shapetf::test::loadTransferFunction(shapetf::test::ctaPath(i), &error);
    REQUIRE(tf);
    pca->params.setValue(tf);
    pca->save.touch();
    tf->unref();
  }
  REQUIRE(pca->numParamsPerTF.getValue() == 10);
  REQUIRE(pca->numEigenvectors.getValue() >= 1);
  CoinMessages messages;
  SoTFParams2D* twoD = load2D(4);
  pca->params.setValue(twoD);
  pca->sliders.set1Value(0, 0.5f); // any action first refits with the new stride
  std::string status = pca->status.getValue().getString();
  INFO(status);
  CHECK(pca->getParametersPerPrimitive() == 9);
  CHECK(status.find("numParamsPerTF 10 is not a positive multiple of 9 (nine per primitive of the connected "
                    "SoTFParams2D)") != std::string::npos);
  pca->save.touch();
  status = pca->status.getValue().getString();
  CHECK(pca->numTFs.getValue() == 3);
  CHECK(status.find("save refused") != std::string::npos);
  CHECK(status.find("numParamsPerTF 10") != std::string::npos);
  // With the same stride, a different primitive count is named with both counts.
  pca->clearAll.touch();
  pca->save.touch();
  REQUIRE(pca->numParamsPerTF.getValue() == 18);
  twoD->trapezoids.set1Value(2, new SoTrapezoid2D);
  pca->save.touch();
  status = pca->status.getValue().getString();
  CHECK(status.find("the connected SoTFParams2D has 27 parameters (3 primitives x 9), numParamsPerTF of the stored "
                    "TFs is 18") != std::string::npos);
  CHECK(messages.contains("save refused"));
  twoD->unref();
  pca->unref();
}

TEST_CASE("SoPCA per-tissue models on 2D TFs move the vessel primitive only", "[coin][pca][tf2d][tissue]") {
  SoPCA* pca = trainedOn2D();
  REQUIRE(pca->primitiveTissues.getNum() == 24);
  pca->perTissue = TRUE;
  INFO(pca->tissueStatus.getValue().getString());
  REQUIRE(pca->tissues.getNum() == 1);
  CHECK(pca->tissues[0] == "vessels");
  SoTFParams2D* tf = paramsOf(pca);
  const std::vector<float> before = tf->getParameterVector();
  pca->tissueSliders.set1Value(0, 0.95f);
  const std::vector<float> after = tf->getParameterVector();
  for (int i = 0; i < 9; ++i) CHECK(after[i] == before[i]);
  bool gradientMoved = false;
  for (int i = 14; i < 18; ++i) gradientMoved = gradientMoved || std::fabs(after[i] - before[i]) > 1e-3f;
  CHECK(gradientMoved);
  CHECK(tf->check().empty());
  pca->unref();
}

TEST_CASE("SoPCA on 2D TFs writes and reads back to the same model and output", "[coin][pca][tf2d]") {
  SoPCA* pca = trainedOn2D();
  pca->sliders.set1Value(0, 0.8f);
  const std::vector<float> output = paramsOf(pca)->getParameterVector();
  auto* root = new SoSeparator;
  root->ref();
  root->addChild(pca);
  const std::string text = ShapeTF::writeIvString(root);
  std::string error;
  SoSeparator* back = ShapeTF::readIvString(text, "pca2d", &error);
  INFO(error);
  REQUIRE(back);
  back->ref();
  auto* read = static_cast<SoPCA*>(ShapeTF::findFirstNode(back, SoPCA::getClassTypeId()));
  REQUIRE(read);
  CHECK(read->getParametersPerPrimitive() == 9);
  CHECK(read->numEigenvectors.getValue() == pca->numEigenvectors.getValue());
  CHECK(read->sliders[0] == 0.8f);
  read->perform.touch();
  CHECK(static_cast<SoTFParams2D*>(read->params.getValue())->getParameterVector() == output);
  back->unref();
  root->unref();
  pca->unref();
}
