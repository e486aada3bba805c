// SoPCA in files: round trips, sign stability, unusable stored sets read from a file, copies.
#include <catch2/catch.hpp>

#include "CtaTraining.h"
#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using shapetf::test::loadCta;
using shapetf::test::saveCtas;
using shapetf::test::sourcePath;

namespace {

SoPCA* trained(float keep) {
  SoPCA* pca = new SoPCA;
  pca->ref();
  pca->informationPercentage.setValue(keep);
  saveCtas(*pca, 1, 12);
  return pca;
}

// Reads .iv text and returns its first SoPCA, referenced; NULL with `error` set on failure.
SoPCA* readPca(const std::string& text, std::string* error, std::vector<std::string>* warnings = nullptr) {
  SoSeparator* root = ShapeTF::readIvString(text, "test.iv", error, warnings);
  if (!root) return nullptr;
  root->ref();
  auto* pca = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  if (pca) pca->ref();
  root->unref();
  return pca;
}

std::vector<float> values(const SoMFFloat& f) { return std::vector<float>(f.getValues(0), f.getValues(0) + f.getNum()); }

std::vector<float> paramsVector(SoPCA* pca) {
  return static_cast<SoTFParams1D*>(pca->params.getValue())->getParameterVector();
}

bool noNaN(SoPCA* pca) {
  for (SoMFFloat* f : {&pca->percentages, &pca->mean, &pca->dataAdjust, &pca->eigenvalues, &pca->eigenvectors,
                       &pca->featureVector, &pca->finalDataMins, &pca->finalDataMaxs, &pca->finalDataAdjust,
                       &pca->sliders})
    for (float v : values(*f))
      if (std::isnan(v)) return false;
  return true;
}

const char* kHeader = "#Inventor V2.1 ascii\n";

} // namespace

TEST_CASE("SoPCA file: a written node reads back with the same TFs, names, model and output", "[pca]") {
  SoPCA* a = trained(0.99f);
  REQUIRE(a->numEigenvectors.getValue() == 2);
  a->selected.setValue(3);
  a->newName.setValue("the fourth");
  a->rename.touch();
  const float s[2] = {0.3f, 0.7f};
  a->sliders.setValues(0, 2, s);
  const std::vector<float> output = paramsVector(a);
  const std::string text = ShapeTF::writeIvString(a);

  std::string error;
  SoPCA* b = readPca(text, &error);
  INFO(error);
  REQUIRE(b);
  CHECK(b->numTFs.getValue() == 12);
  CHECK(values(b->data) == values(a->data));
  REQUIRE(b->tfNames.getNum() == 12);
  for (int i = 0; i < 12; ++i) CHECK(std::string(b->tfNames[i].getString()) == a->tfNames[i].getString());
  CHECK(std::string(b->tfNames[3].getString()) == "the fourth");
  CHECK(b->numEigenvectors.getValue() == 2);
  // Refitted from the same floats: the same eigenvectors, signs included, bit for bit.
  CHECK(values(b->eigenvectors) == values(a->eigenvectors));
  CHECK(values(b->eigenvalues) == values(a->eigenvalues));
  CHECK(values(b->finalDataMins) == values(a->finalDataMins));
  CHECK(values(b->sliders) == values(a->sliders));
  // Reading does not write into the description; the same sliders then give the same TF.
  CHECK(paramsVector(b) == output);
  static_cast<SoTFParams1D*>(b->params.getValue())->getTrapezoid(1)->height.setValue(0.9f);
  b->perform.touch();
  const std::vector<float> again = paramsVector(b);
  REQUIRE(again.size() == output.size());
  for (size_t i = 0; i < output.size(); ++i) CHECK(again[i] == Approx(output[i]).margin(1e-7));
  b->unref();
  a->unref();
}

TEST_CASE("SoPCA file: slider directions come from the data, not from signs stored in the file", "[pca]") {
  SoPCA* a = trained(0.95f);
  const std::vector<float> eigen = values(a->eigenvectors);
  a->sliders.setValue(0.8f);
  const std::vector<float> output = paramsVector(a);
  // A file whose eigenvectors were flipped by another program still reads with the sign rule.
  std::string text = ShapeTF::writeIvString(a);
  a->unref();
  std::vector<float> flipped;
  for (float v : eigen) flipped.push_back(-v);
  SoPCA* edit = readPca(text, nullptr);
  REQUIRE(edit);
  edit->eigenvectors.setValues(0, static_cast<int>(flipped.size()), flipped.data());
  REQUIRE(values(edit->eigenvectors) == flipped);
  text = ShapeTF::writeIvString(edit);
  edit->unref();
  SoPCA* b = readPca(text, nullptr);
  REQUIRE(b);
  CHECK(values(b->eigenvectors) == eigen);
  b->perform.touch();
  CHECK(paramsVector(b) == output);
  b->unref();
}

TEST_CASE("SoPCA file: a stored set that does not fit together reads, fits no model and says why", "[pca]") {
  const std::string tf = "params SoTFParams1D { trapezoids [ SoTrapezoid { }, SoTrapezoid { } ] }\n";
  struct Case {
    std::string fields;
    std::string expected;
  };
  const Case cases[] = {
      {"numTFs 2 numParamsPerTF 10 data [ 0.1, 0.2, 0.3 ] tfNames [ \"a\", \"b\" ]", "data has 3 values"},
      {"numTFs 2 numParamsPerTF 4 data [ 0, 0, 0, 0, 1, 1, 1, 1 ] tfNames [ \"a\", \"b\" ]", "not a positive multiple of 5"},
      {"numTFs 2 numParamsPerTF 5 data [ 0.1, 0.4, 0.2, 0.3, 0.5, 0.2, 0.5, 0.3, 0.4, 0.6 ] tfNames [ \"a\" ]",
       "tfNames has 1 names for 2 TFs"},
      {"numTFs -1", "negative"},
  };
  for (const auto& c : cases) {
    std::string error;
    std::vector<std::string> warnings;
    SoPCA* pca = readPca(std::string(kHeader) + "SoPCA { " + tf + c.fields + " sliders [ 0.5 ] }\n", &error, &warnings);
    INFO(c.fields << "\n" << error);
    REQUIRE(pca);
    const std::string status = pca->status.getValue().getString();
    CHECK(status.find(c.expected) != std::string::npos);
    // The warning reaches the reader's caller (readIvFile's warnings).
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].find(c.expected) != std::string::npos);
    CHECK(pca->numEigenvectors.getValue() == 0);
    CHECK(pca->sliders.getNum() == 0);
    CHECK(pca->eigenvalues.getNum() == 0);
    CHECK(noNaN(pca));
    // The stored values are kept as read, nothing is thrown away.
    CHECK(pca->numTFs.getValue() == (c.expected == "negative" ? -1 : 2));
    // Actions on the unusable set are refused, not crashed on.
    pca->save.touch();
    pca->perform.touch();
    const std::string after = pca->status.getValue().getString();
    CHECK((after.find("refused") != std::string::npos || after.find("not written") != std::string::npos));
    pca->unref();
  }
}

TEST_CASE("SoPCA file: NaN in the data is refused by the reader or named by the node", "[pca]") {
  // Coin cannot read "nan" into a float field: the file fails with a message naming the field.
  std::string error;
  SoPCA* none = readPca(std::string(kHeader) +
                            "SoPCA { numTFs 2 numParamsPerTF 5 data [ 0.1, nan, 0.2, 0.3, 0.5, 0.2, 0.5, 0.3, 0.4, 0.6 ] }\n",
                        &error);
  CHECK(none == nullptr);
  CHECK(error.find("test.iv") != std::string::npos);
  CHECK(error.find("data") != std::string::npos);
  // A NaN put into the field by a program: the model is dropped, the status names the entry.
  SoPCA* pca = trained(0.95f);
  pca->data.set1Value(17, std::nanf(""));
  const std::string status = pca->status.getValue().getString();
  CHECK(status.find("data[17] (TF 2, parameter 7)") != std::string::npos);
  CHECK(pca->numEigenvectors.getValue() == 0);
  CHECK(noNaN(pca));
  pca->unref();
}

TEST_CASE("SoPCA file: sliders that do not fit the model are put at the mean's projection", "[pca]") {
  SoPCA* a = trained(0.95f);
  const float mean = a->sliders[0];
  std::string text = ShapeTF::writeIvString(a);
  a->unref();
  const size_t at = text.find("sliders ");
  REQUIRE(at != std::string::npos);
  text.replace(at, text.find('\n', at) - at, "sliders [ 1.7, 0.2 ]");
  SoPCA* b = readPca(text, nullptr);
  REQUIRE(b);
  REQUIRE(b->sliders.getNum() == 1);
  CHECK(b->sliders[0] == mean);
  b->unref();
}

TEST_CASE("SoPCA: own writes do not re-trigger it, outside edits of the description leave the model", "[pca]") {
  SoPCA* pca = trained(0.95f);
  const std::vector<float> data = values(pca->data);
  const std::vector<float> eigen = values(pca->eigenvectors);
  pca->sliders.setValue(0.25f);
  CHECK(std::string(pca->status.getValue().getString()).rfind("output written", 0) == 0);
  CHECK(values(pca->data) == data);
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(pca->sliders[0] == 0.25f);
  // An editor moving a point of the description: the stored set and the sliders stay.
  auto* params = static_cast<SoTFParams1D*>(pca->params.getValue());
  params->getTrapezoid(1)->height.setValue(0.3f);
  CHECK(values(pca->data) == data);
  CHECK(values(pca->eigenvectors) == eigen);
  CHECK(pca->sliders[0] == 0.25f);
  // A copy holds the same model.
  auto* copy = static_cast<SoPCA*>(pca->copy());
  copy->ref();
  CHECK(values(copy->eigenvectors) == eigen);
  CHECK(copy->numEigenvectors.getValue() == 1);
  copy->unref();
  pca->unref();
}

TEST_CASE("SoPCA file: the network of docs/pca.md reads and its LUT follows the slider", "[pca]") {
  const std::string text = std::string(kHeader) +
                           "DEF TF SoTFParams1D { trapezoids [ SoTrapezoid { isSimple TRUE lowerLeft 0.6 upperLeft 0.7 upperRight 1 "
                           "lowerRight 1 }, SoTrapezoid { } ] }\n"
                           "DEF PCA SoPCA { params USE TF }\n"
                           "Material { diffuseColor = DEF LUT SoLUT1D { params USE TF } . arrayColor }\n";
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "network.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* pca = static_cast<SoPCA*>(SoNode::getByName("PCA"));
  auto* tf = static_cast<SoTFParams1D*>(SoNode::getByName("TF"));
  REQUIRE(pca);
  REQUIRE(tf);
  REQUIRE(pca->params.getValue() == tf);
  // Two expert TFs: the second trapezoid narrower and lower.
  pca->save.touch();
  tf->getTrapezoid(1)->lowerLeft.setValue(0.3f);
  tf->getTrapezoid(1)->height.setValue(0.4f);
  pca->save.touch();
  REQUIRE(pca->numEigenvectors.getValue() == 1);
  auto* material = static_cast<SoMaterial*>(root->getChild(2));
  pca->sliders.setValue(0.0f);
  const SbColor low = material->diffuseColor[900];
  const float heightLow = tf->getTrapezoid(1)->height.getValue();
  pca->sliders.setValue(1.0f);
  const float heightHigh = tf->getTrapezoid(1)->height.getValue();
  CHECK(heightLow == Approx(0.4f));
  CHECK(heightHigh == Approx(1.0f));
  CHECK(tf->getTrapezoid(1)->lowerLeft.getValue() == Approx(0.25f));
  // Entry 900 (p = 0.22) lies left of the first TF's trapezoid, inside neither: same colour. The
  // LUT follows the description: at p = 0.28 (entry 1147) the first TF covers, the second not.
  CHECK(material->diffuseColor[900] == low);
  CHECK(material->diffuseColor.getNum() == 4096);
  pca->sliders.setValue(0.0f);
  const SbColor at1147Low = material->diffuseColor[1147];
  pca->sliders.setValue(1.0f);
  CHECK(material->diffuseColor[1147] != at1147Low);
  root->unref();
}
