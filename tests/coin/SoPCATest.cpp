// SoPCA against the thesis (Table 7.3, Figure 7.4) and its actions, refusals and defaults.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using shapetf::test::CoinMessages;
using shapetf::test::sourcePath;

namespace {

// The first SoTFParams1D of a file, referenced.
SoTFParams1D* loadTF(const std::string& path) {
  std::string error;
  SoTFParams1D* tf = shapetf::test::loadTransferFunction(path, &error);
  INFO(error);
  REQUIRE(tf);
  return tf;
}

using shapetf::test::ctaPath;

// An SoPCA holding the twelve CTA TFs, `params` left at a copy of CTA_1 (the output template).
SoPCA* trainedOnCta() {
  SoPCA* pca = new SoPCA;
  pca->ref();
  for (int i = 1; i <= 12; ++i) {
    SoTFParams1D* tf = loadTF(ctaPath(i));
    pca->params.setValue(tf);
    pca->save.touch();
    tf->unref();
  }
  pca->params.setValue(loadTF(ctaPath(1)));
  pca->params.getValue()->unref();
  return pca;
}

std::vector<float> values(const SoMFFloat& f) { return std::vector<float>(f.getValues(0), f.getValues(0) + f.getNum()); }

SoTFParams1D* paramsOf(SoPCA* pca) { return static_cast<SoTFParams1D*>(pca->params.getValue()); }

bool anyNaN(SoPCA* pca) {
  for (SoMFFloat* f : {&pca->percentages, &pca->data, &pca->mean, &pca->dataAdjust, &pca->eigenvalues,
                       &pca->eigenvectors, &pca->featureVector, &pca->finalDataMins, &pca->finalDataMaxs,
                       &pca->finalDataAdjust, &pca->sliders})
    for (float v : values(*f))
      if (std::isnan(v)) return true;
  return std::isnan(pca->minHeight.getValue()) || std::isnan(pca->maxHeight.getValue());
}

std::string statusOf(SoPCA* pca) { return pca->status.getValue().getString(); }

} // namespace

TEST_CASE("SoPCA: defaults match the documented file format", "[pca]") {
  SoPCA* pca = new SoPCA;
  pca->ref();
  CHECK(pca->params.getValue() == nullptr);
  CHECK(pca->numTFs.getValue() == 0);
  CHECK(pca->numParamsPerTF.getValue() == 0);
  CHECK(pca->informationPercentage.getValue() == Approx(0.95f));
  CHECK(pca->numEigenvectors.getValue() == 0);
  CHECK(pca->minHeight.getValue() == 0.0f);
  CHECK(pca->maxHeight.getValue() == 1.0f);
  for (SoMFFloat* f : {&pca->percentages, &pca->data, &pca->mean, &pca->dataAdjust, &pca->eigenvalues,
                       &pca->eigenvectors, &pca->featureVector, &pca->finalDataMins, &pca->finalDataMaxs,
                       &pca->finalDataAdjust, &pca->sliders}) {
    CHECK(f->getNum() == 0);
  }
  CHECK(pca->tfNames.getNum() == 0);
  CHECK(pca->selected.getValue() == 0);
  CHECK(pca->newName.getValue() == "");
  CHECK(statusOf(pca).empty());
  // No field value is written for a default node (only the fields [ ... ] header).
  const std::string text = ShapeTF::writeIvString(pca);
  CHECK(text.find("\n  numTFs ") == std::string::npos);
  CHECK(text.find("\n  informationPercentage ") == std::string::npos);
  pca->unref();
}

TEST_CASE("SoPCA: the twelve CTA TFs reproduce Table 7.3", "[pca]") {
  SoPCA* pca = trainedOnCta();
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(pca->numParamsPerTF.getValue() == 10);
  CHECK(pca->data.getNum() == 120);
  REQUIRE(pca->eigenvalues.getNum() == 10);
  int nonZero = 0;
  for (float v : values(pca->eigenvalues)) nonZero += v > 0.0f;
  CHECK(nonZero == 5);
  const double table73[5] = {95.6247, 3.9745, 0.2855, 0.0933, 0.0220};
  for (int i = 0; i < 5; ++i) CHECK(pca->percentages[i] == Approx(table73[i]).margin(0.01));
  for (int i = 5; i < 10; ++i) CHECK(pca->percentages[i] == 0.0f);
  CHECK(pca->numEigenvectors.getValue() == 1);
  CHECK(pca->featureVector.getNum() == 10);
  CHECK(pca->sliders.getNum() == 1);
  CHECK(pca->minHeight.getValue() == Approx(0.1130f));
  CHECK(pca->maxHeight.getValue() == 1.0f);
  // The bone ramp is the same in every TF: its mean is exact and its share of each eigenvector 0.
  for (int i = 0; i < 5; ++i) CHECK(pca->dataAdjust[i] == 0.0f);
  for (int i = 0; i < 5; ++i) CHECK(pca->featureVector[i] == 0.0f);
  CHECK(statusOf(pca).find("1 of 5 components") != std::string::npos);
  // informationPercentage picks k from the cumulated percentages (99.5992 at two components).
  pca->informationPercentage.setValue(0.99f);
  CHECK(pca->numEigenvectors.getValue() == 2);
  CHECK(pca->sliders.getNum() == 2);
  pca->informationPercentage.setValue(1.5f);
  CHECK(pca->numEigenvectors.getValue() == 0);
  CHECK(pca->sliders.getNum() == 0);
  CHECK(statusOf(pca).find("informationPercentage") != std::string::npos);
  CHECK_FALSE(anyNaN(pca));
  pca->unref();
}

TEST_CASE("SoPCA: slider positions A-F (Figure 7.4) give valid TFs with a monotonic vessel trapezoid", "[pca]") {
  SoPCA* pca = trainedOnCta();
  SoTFParams1D* out = paramsOf(pca);
  std::vector<std::vector<float>> vessel;
  const char* letters = "ABCDEF";
  for (int i = 0; i < 6; ++i) {
    pca->sliders.setValue(0.2f * i);
    INFO("slider " << 0.2f * i << ": " << statusOf(pca));
    CHECK(statusOf(pca).rfind("output written", 0) == 0);
    const shapetf::TransferFunction tf = out->toModel();
    REQUIRE(tf.trapezoids.size() == 2);
    for (const auto& t : tf.trapezoids) CHECK(shapetf::isValid(t));
    const auto v = out->getParameterVector();
    vessel.emplace_back(v.begin() + 5, v.end());
    // The bone ramp stays where every expert put it.
    CHECK(v[0] == Approx(0.4662f));
    CHECK(v[2] == Approx(0.5451f));
    // The committed iv/tf/pca_X.iv files are this output (scripts/make-pca-tfs.sh).
    SoTFParams1D* file = loadTF(sourcePath(std::string("iv/tf/pca_") + letters[i] + ".iv"));
    const auto fv = file->getParameterVector();
    file->unref();
    REQUIRE(fv.size() == v.size());
    for (size_t k = 0; k < v.size(); ++k) CHECK(fv[k] == Approx(v[k]).margin(1e-6));
  }
  // Each vessel parameter moves in one direction along the slider; the height, the eigenvector's
  // largest component (hence positive), rises strictly.
  for (int p = 0; p < 5; ++p) {
    const double dir = vessel[5][p] - vessel[0][p];
    for (int i = 1; i < 6; ++i) CHECK((vessel[i][p] - vessel[i - 1][p]) * dir >= 0.0);
  }
  for (int i = 1; i < 6; ++i) CHECK(vessel[i][4] > vessel[i - 1][4]);
  CHECK(vessel[0][4] == Approx(pca->minHeight.getValue()));
  // A slider outside [0, 1] writes nothing and says so.
  const auto last = out->getParameterVector();
  pca->sliders.setValue(1.5f);
  CHECK(statusOf(pca).find("sliders[0] = 1.5 is outside [0, 1]") != std::string::npos);
  CHECK(out->getParameterVector() == last);
  // Neither does a description with another number of trapezoids.
  SoTFParams1D* other = new SoTFParams1D;
  other->ref();
  other->trapezoids.set1Value(0, new SoTrapezoid);
  pca->params.setValue(other);
  pca->sliders.setValue(0.5f);
  CHECK(statusOf(pca).find("1 trapezoids (5 parameters), the model 10 parameters") != std::string::npos);
  CHECK(other->getTrapezoid(0)->lowerLeft.getValue() == 0.25f);
  other->unref();
  pca->unref();
}

TEST_CASE("SoPCA: a connected SoLUT1D follows a slider move", "[pca]") {
  SoPCA* pca = trainedOnCta();
  SoLUT1D* lut = new SoLUT1D;
  lut->ref();
  lut->params.setValue(pca->params.getValue());
  // HU 200, index 1224 of 4096: inside every output vessel trapezoid's plateau region or slopes.
  pca->sliders.setValue(0.0f);
  const float low = lut->getLut().alpha[1224];
  const auto tfLow = paramsOf(pca)->toModel();
  pca->sliders.setValue(1.0f);
  const float high = lut->getLut().alpha[1224];
  const auto tfHigh = paramsOf(pca)->toModel();
  shapetf::Lut expectLow, expectHigh;
  shapetf::sampleLut(tfLow, 4096, expectLow);
  shapetf::sampleLut(tfHigh, 4096, expectHigh);
  CHECK(low == expectLow.alpha[1224]);
  CHECK(high == expectHigh.alpha[1224]);
  CHECK(high != low);
  for (int i = 0; i < 4096; i += 7) CHECK(lut->getLut().alpha[i] == expectHigh.alpha[i]);
  lut->unref();
  pca->unref();
}

TEST_CASE("SoPCA: refused saves change nothing and say why", "[pca]") {
  SoPCA* pca = trainedOnCta();
  // Everything but `params` (which the test swaps) and `status` (which says why).
  auto snapshot = [pca] {
    std::string s;
    for (const char* name : {"numTFs", "numParamsPerTF", "data", "tfNames", "mean", "eigenvalues", "eigenvectors",
                             "percentages", "numEigenvectors", "featureVector", "finalDataMins", "finalDataMaxs",
                             "finalDataAdjust", "sliders", "minHeight", "maxHeight"}) {
      SbString value;
      pca->getField(name)->get(value);
      s += std::string(name) + " " + value.getString() + "\n";
    }
    return s;
  };
  const std::string before = snapshot();
  auto unchanged = [&] { return snapshot() == before; };
  CoinMessages messages;
  SoNode* keep = pca->params.getValue();
  keep->ref();

  pca->params.setValue(nullptr);
  pca->save.touch();
  CHECK(statusOf(pca).find("no SoTFParams1D is connected") != std::string::npos);
  CHECK(messages.contains("save refused"));
  CHECK(unchanged());

  SoTFParams1D* three = loadTF(ctaPath(2));
  three->trapezoids.set1Value(2, new SoTrapezoid);
  pca->params.setValue(three);
  pca->save.touch();
  CHECK(statusOf(pca).find("15 parameters") != std::string::npos);
  CHECK(statusOf(pca).find("have 10") != std::string::npos);
  CHECK(unchanged());
  three->unref();

  SoTFParams1D* again = loadTF(ctaPath(7));
  pca->params.setValue(again);
  pca->save.touch();
  CHECK(statusOf(pca).find("identical TF is stored as \"TF 7\"") != std::string::npos);
  CHECK(unchanged());

  again->getTrapezoid(1)->upperLeft.setValue(0.9f);
  pca->save.touch();
  CHECK(statusOf(pca).find("not valid") != std::string::npos);
  CHECK(statusOf(pca).find("trapezoid 1") != std::string::npos);
  CHECK(unchanged());
  again->unref();

  pca->params.setValue(keep);
  keep->unref();
  pca->unref();
}

TEST_CASE("SoPCA: remove, rename, applySaved and clearAll", "[pca]") {
  SoPCA* pca = trainedOnCta();
  CHECK(std::string(pca->tfNames[2].getString()) == "TF 3");
  pca->selected.setValue(2);
  pca->newName.setValue("CTA_3");
  pca->rename.touch();
  CHECK(std::string(pca->tfNames[2].getString()) == "CTA_3");
  pca->selected.setValue(4);
  pca->rename.touch();
  CHECK(statusOf(pca).find("already the name") != std::string::npos);
  CHECK(std::string(pca->tfNames[4].getString()) == "TF 5");

  // applySaved writes the stored TF into the description exactly.
  pca->selected.setValue(8);
  pca->applySaved.touch();
  SoTFParams1D* cta9 = loadTF(ctaPath(9));
  CHECK(paramsOf(pca)->getParameterVector() == cta9->getParameterVector());
  cta9->unref();
  CHECK(statusOf(pca) == "applied \"TF 9\"");
  // The model was not touched by it.
  CHECK(pca->numTFs.getValue() == 12);

  const float firstEigenvalue = pca->eigenvalues[0];
  pca->selected.setValue(8);
  pca->remove.touch();
  CHECK(pca->numTFs.getValue() == 11);
  CHECK(pca->data.getNum() == 110);
  CHECK(pca->tfNames.getNum() == 11);
  CHECK(std::string(pca->tfNames[8].getString()) == "TF 10");
  CHECK(pca->eigenvalues[0] < firstEigenvalue); // CTA_9 has the largest vessel height
  pca->selected.setValue(11);
  pca->remove.touch();
  CHECK(statusOf(pca).find("not a stored TF") != std::string::npos);
  CHECK(pca->numTFs.getValue() == 11);

  // Saving CTA_9 again takes the first unused default name ("TF 3" was renamed to "CTA_3").
  SoTFParams1D* back = loadTF(ctaPath(9));
  pca->params.setValue(back);
  pca->save.touch();
  back->unref();
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(std::string(pca->tfNames[11].getString()) == "TF 3");

  pca->clearAll.touch();
  CHECK(pca->numTFs.getValue() == 0);
  CHECK(pca->numParamsPerTF.getValue() == 0);
  CHECK(pca->data.getNum() == 0);
  CHECK(pca->numEigenvectors.getValue() == 0);
  CHECK(pca->eigenvalues.getNum() == 0);
  CHECK(pca->sliders.getNum() == 0);
  CHECK(statusOf(pca).find("0 stored TFs") != std::string::npos);
  // Without a model a perform writes nothing.
  const auto tfBefore = paramsOf(pca)->getParameterVector();
  pca->perform.touch();
  CHECK(statusOf(pca).find("output not written") != std::string::npos);
  CHECK(paramsOf(pca)->getParameterVector() == tfBefore);
  pca->unref();
}

TEST_CASE("SoPCA: one or identical TFs give no sliders, no NaN and a clear status", "[pca]") {
  SoPCA* pca = new SoPCA;
  pca->ref();
  SoTFParams1D* tf = loadTF(ctaPath(4));
  pca->params.setValue(tf);
  pca->save.touch();
  CHECK(pca->numTFs.getValue() == 1);
  CHECK(pca->numEigenvectors.getValue() == 0);
  CHECK(pca->sliders.getNum() == 0);
  CHECK(pca->mean.getNum() == 10);
  CHECK(statusOf(pca).find("at least two are needed") != std::string::npos);
  // The same TF twice through the fields (save refuses it): zero variance.
  const auto v = tf->getParameterVector();
  pca->data.setValues(10, 10, v.data());
  pca->tfNames.set1Value(1, "copy");
  pca->numTFs.setValue(2);
  CHECK(pca->numEigenvectors.getValue() == 0);
  CHECK(pca->eigenvalues.getNum() == 0);
  CHECK(statusOf(pca).find("identical") != std::string::npos);
  CHECK_FALSE(anyNaN(pca));
  tf->unref();
  pca->unref();
}
