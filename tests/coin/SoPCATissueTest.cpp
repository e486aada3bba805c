// SoPCA's per-tissue models: fields, sliders that move one tissue, refusals, persistence.
#include <catch2/catch.hpp>

#include "CtaTraining.h"
#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoSeparator.h>

#include <string>
#include <vector>

using shapetf::test::loadCta;
using shapetf::test::saveCtas;

namespace {

// The twelve CTA TFs saved into a fresh SoPCA (referenced), params left at CTA_1.
SoPCA* trained(bool perTissue) {
  auto* pca = new SoPCA;
  pca->ref();
  pca->perTissue.setValue(perTissue ? TRUE : FALSE);
  saveCtas(*pca, 12, 1);
  return pca;
}

} // namespace

TEST_CASE("SoPCA per tissue: off by default, names stored by save", "[coin][pca][semantic]") {
  SoPCA* pca = trained(false);
  CHECK(pca->perTissue.getValue() == FALSE);
  CHECK(pca->tissues.getNum() == 0);
  REQUIRE(pca->primitiveTissues.getNum() == 24);
  CHECK(pca->primitiveTissues[0] == "bone");
  CHECK(pca->primitiveTissues[23] == "vessels");
  pca->selected.setValue(3);
  pca->remove.touch();
  CHECK(pca->primitiveTissues.getNum() == 22);
  pca->unref();
}

TEST_CASE("SoPCA per tissue: a vessels slider that moves only the vessels", "[coin][pca][semantic]") {
  SoPCA* pca = trained(true);
  INFO(pca->tissueStatus.getValue().getString());
  // The bone ramp is the same in every CTA TF: no variance, no slider; the vessels get one.
  REQUIRE(pca->tissues.getNum() == 1);
  CHECK(pca->tissues[0] == "vessels");
  CHECK_THAT(pca->tissueStatus.getValue().getString(), Catch::Contains("bone: no model") && Catch::Contains("no slider"));
  CHECK(pca->tissuePercentages[0] == Approx(95.62).margin(0.01));
  REQUIRE(pca->tissueSliders.getNum() == 1);
  // The global model is untouched by the tissue models.
  CHECK(pca->numEigenvectors.getValue() == 1);
  auto* tf = static_cast<SoTFParams1D*>(pca->params.getValue());
  const std::vector<float> before = tf->getParameterVector();
  pca->tissueSliders.set1Value(0, 1.0f);
  const std::vector<float> after = tf->getParameterVector();
  INFO(pca->tissueStatus.getValue().getString());
  CHECK_THAT(pca->tissueStatus.getValue().getString(), Catch::Contains("moved vessels"));
  for (int i = 0; i < 5; ++i) CHECK(after[i] == before[i]);
  CHECK(after[5] != before[5]);
  // Slider 1 of the vessels model equals slider 1 of the global model here (the bone is fixed).
  const shapetf::TissueModel* m = pca->getTissueModel(0);
  REQUIRE(m);
  CHECK(m->trapezoids == std::vector<int>{1});
  pca->tissueSliders.set1Value(0, 1.5f);
  CHECK_THAT(pca->tissueStatus.getValue().getString(), Catch::Contains("outside [0, 1]"));
  CHECK(tf->getParameterVector() == after);
  pca->unref();
}

TEST_CASE("SoPCA per tissue: inconsistent names are refused, the global model stays", "[coin][pca][semantic]") {
  SoPCA* pca = trained(true);
  SoTFParams1D* odd = loadCta(5);
  odd->getTrapezoid(0)->tissue.setValue("vessels");
  odd->getTrapezoid(1)->tissue.setValue("bone");
  odd->getTrapezoid(1)->height.setValue(0.3f); // not identical to a stored one
  pca->params.setValue(odd);
  pca->save.touch();
  CHECK(pca->numTFs.getValue() == 13);
  CHECK(pca->tissues.getNum() == 0);
  CHECK_THAT(pca->tissueStatus.getValue().getString(),
             Catch::Contains("refused") && Catch::Contains("TF 13 calls trapezoid 0 \"vessels\", TF 1 \"bone\""));
  CHECK(pca->numEigenvectors.getValue() >= 1);
  odd->unref();
  pca->unref();
}

TEST_CASE("SoPCA per tissue: a written model re-reads to the same tissue sliders and output", "[coin][pca][semantic]") {
  SoPCA* pca = trained(true);
  pca->tissueSliders.set1Value(0, 0.8f);
  const std::vector<float> output = static_cast<SoTFParams1D*>(pca->params.getValue())->getParameterVector();
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(ShapeTF::writeIvString(pca), "pca.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* again = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  REQUIRE(again);
  CHECK(again->perTissue.getValue() == TRUE);
  REQUIRE(again->tissueSliders.getNum() == 1);
  CHECK(again->tissueSliders[0] == 0.8f);
  CHECK(again->tissues[0] == "vessels");
  CHECK(static_cast<SoTFParams1D*>(again->params.getValue())->getParameterVector() == output);
  root->unref();
  pca->unref();
}

TEST_CASE("SoPCA: sliders still write the output when another node holds the SoPCA in a field", "[coin][pca][semantic]") {
  SoPCA* pca = trained(false);
  // One auditor (an SoSFNode field) receives the notification list itself and appends to it.
  auto* holder = new SoPCA;
  holder->ref();
  holder->params.setValue(pca);
  auto* tf = static_cast<SoTFParams1D*>(pca->params.getValue());
  pca->sliders.set1Value(0, 0.1f);
  const std::vector<float> a = tf->getParameterVector();
  pca->sliders.set1Value(0, 0.9f);
  CHECK(tf->getParameterVector() != a);
  holder->unref();
  pca->unref();
}

TEST_CASE("SoPCA: derived outputs are not written, the file re-reads to the same model", "[coin][pca][semantic]") {
  SoPCA* pca = trained(true);
  pca->sliders.set1Value(0, 0.7f);
  const std::string text = ShapeTF::writeIvString(pca);
  for (const char* derived : {"\n  eigenvectors ", "\n  dataAdjust ", "\n  featureVector ", "\n  mean ", "\n  status ",
                              "\n  percentages ", "\n  tissueStatus ", "\n  numEigenvectors "}) {
    INFO(derived);
    CHECK(text.find(derived) == std::string::npos);
  }
  for (const char* input : {"\n  data ", "\n  tfNames ", "\n  sliders ", "\n  primitiveTissues ", "\n  perTissue "}) {
    INFO(input);
    CHECK(text.find(input) != std::string::npos);
  }
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "lean.iv", &error);
  REQUIRE(root);
  root->ref();
  auto* again = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  REQUIRE(again);
  auto floats = [](const SoMFFloat& f) { return std::vector<float>(f.getValues(0), f.getValues(0) + f.getNum()); };
  CHECK(floats(again->eigenvectors) == floats(pca->eigenvectors));
  CHECK(floats(again->finalDataAdjust) == floats(pca->finalDataAdjust));
  CHECK(again->numEigenvectors.getValue() == pca->numEigenvectors.getValue());
  // The node still has its outputs after writing.
  CHECK(pca->eigenvectors.getNum() == 10 * pca->numParamsPerTF.getValue());
  root->unref();
  pca->unref();
}
