// iv/networks/pca2d.iv (issue 16): the PCA network over 2D TFs. It reads cleanly, stores the
// twelve 2D expert TFs of iv/tf/2d with their tissue names, starts at their mean, renders like its
// reference; a slider move changes the 2D TF's gradient band and the image; save/applySaved round
// trip; leave-one-out on the stored set improves on the mean with one and two components.
#include <catch2/catch.hpp>

#include "NetworkFixture.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/LeaveOneOut.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/SoDB.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using shapetf::test::NetworkFixture;

template <class T> T* named(const char* name) { return NetworkFixture::get<T>(name); }

std::vector<float> expertVector(int i) {
  char name[64];
  std::snprintf(name, sizeof name, "iv/tf/2d/cta_%02d_2d.iv", i);
  std::string error;
  SoTFParams2D* tf = SoTFParams2D::readFile(shapetf::test::sourcePath(name), &error);
  INFO(error);
  REQUIRE(tf);
  std::vector<float> v = tf->getParameterVector();
  tf->unref();
  return v;
}

} // namespace

TEST_CASE("networks: pca2d.iv stores the 2D expert set, renders like its reference, its slider moves the band",
          "[networks][pca][tf2d]") {
  NetworkFixture network("pca2d");
  SoSeparator* root = network.root;
  auto* tf = named<SoTFParams2D>("TF");
  auto* pca = named<SoPCA>("PCA");
  auto* lut = named<SoLut>("Lut");
  CHECK(pca->params.getValue() == tf);
  CHECK(pca->getParametersPerPrimitive() == 9);
  REQUIRE(pca->numTFs.getValue() == 12);
  REQUIRE(pca->numParamsPerTF.getValue() == 18);
  for (int i = 1; i <= 12; ++i) CHECK(pca->getStoredTF(i - 1) == expertVector(i));
  REQUIRE(pca->primitiveTissues.getNum() == 24);
  for (int i = 0; i < 24; ++i) CHECK(pca->primitiveTissues[i] == (i % 2 == 0 ? "bone" : "vessels"));
  INFO(pca->status.getValue().getString());
  REQUIRE(pca->numEigenvectors.getValue() == 2);
  CHECK(pca->percentages[0] == Approx(88.21f).margin(0.01f));
  REQUIRE(pca->tissues.getNum() == 1);
  CHECK(pca->tissues[0] == "vessels");
  // The description starts at the stored mean (the sliders' rest position).
  const std::vector<float> start = tf->getParameterVector();
  REQUIRE(start.size() == 18);
  for (int i = 0; i < 18; ++i) CHECK(start[i] == Approx(pca->mean[i]).margin(1e-5));
  CHECK(lut->arrayAlpha.getNum() == 4096 * 256);

  const std::vector<std::uint8_t> image = shapetf::test::renderNetwork(root);
  const std::string dir = shapetf::test::checkAgainstReference(image, "pca2d");

  // The first slider moves the vessel band's gradient positions, the table and the image.
  const std::vector<float> alphaBefore(lut->arrayAlpha.getValues(0), lut->arrayAlpha.getValues(0) + lut->arrayAlpha.getNum());
  pca->sliders.set1Value(0, 1.0f);
  const std::vector<float> moved = tf->getParameterVector();
  for (int i = 0; i < 9; ++i) CHECK(moved[i] == start[i]);
  CHECK(std::fabs(moved[15] - start[15]) > 0.03f); // gradientLowerRight
  CHECK(tf->getTrapezoid(1)->gradientLowerRight.getValue() == moved[15]);
  CHECK(tf->check().empty());
  // The vessel column at the middle of the value plateau: its gradient profile follows the band.
  const int vessel = int((moved[11] + moved[12]) / 2.0f * 4096.0f);
  const int row = int((start[15] + moved[15]) / 2.0f * 256.0f); // between the old and the new zero
  REQUIRE(lut->arrayAlpha.getNum() == int(alphaBefore.size()));
  CHECK((lut->arrayAlpha[row * 4096 + vessel] > 0.0f) != (alphaBefore[std::size_t(row) * 4096 + vessel] > 0.0f));
  const std::vector<std::uint8_t> movedImage = shapetf::test::renderNetwork(root);
  shapetf::writePng(dir + "/network-pca2d-slider.png", shapetf::test::kNetworkWidth, shapetf::test::kNetworkHeight, 3,
                    movedImage, true);
  CHECK(shapetf::psnr(image, movedImage) < 60.0);

  // applySaved writes a stored 2D TF; saving it again is a refused duplicate.
  pca->selected = 3;
  pca->applySaved.touch();
  CHECK(tf->getParameterVector() == expertVector(4));
  pca->save.touch();
  CHECK(pca->numTFs.getValue() == 12);
  // A changed band is a new TF: saved, refitted, then removed again.
  tf->getTrapezoid(1)->gradientLowerRight = 0.6f;
  pca->save.touch();
  CHECK(pca->numTFs.getValue() == 13);
  CHECK(pca->getStoredTF(12)[15] == 0.6f);
  pca->selected = 12;
  pca->remove.touch();
  CHECK(pca->numTFs.getValue() == 12);

  // Leave-one-out on the stored 2D set: the first component carries mostly the vessel height, the
  // second the band with the value window; two components reconstruct the held-out TFs better
  // than the mean on every axis.
  std::vector<std::vector<float>> tfs;
  for (int i = 0; i < 12; ++i) tfs.push_back(pca->getStoredTF(i));
  const shapetf::LooReport r = shapetf::leaveOneOut2D(tfs, {true, false, false, false}, -1024.0, 3072.0, 0.0, 1000.0);
  REQUIRE(r.summary.size() >= 3);
  for (const auto& row : r.summary)
    UNSCOPED_INFO("k " << row.components << ": mean edge " << row.meanEdgeError << " HU, mean gradient "
                       << row.meanGradientError << " HU/mm, mean height " << row.meanHeightError);
  CHECK(r.summary[1].meanHeightError < r.summary[0].meanHeightError);
  CHECK(r.summary[2].meanGradientError < r.summary[0].meanGradientError / 3.0);
  CHECK(r.summary[2].meanEdgeError < r.summary[0].meanEdgeError);
  CHECK(r.summary[2].meanHeightError < r.summary[0].meanHeightError);
  CHECK(r.summary[0].maxGradientError > 50.0); // the bands differ by up to 130 HU/mm
}

TEST_CASE("networks: written pca2d.iv keeps the moved sliders and the 2D TF, without the table's values",
          "[networks][pca][tf2d][lean]") {
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(shapetf::test::sourcePath("iv/networks/pca2d.iv"), &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* pca = named<SoPCA>("PCA");
  pca->sliders.set1Value(1, 0.9f);
  const std::vector<float> moved = named<SoTFParams2D>("TF")->getParameterVector();
  const std::string written = ShapeTF::writeIvString(root);
  root->unref();
  CHECK(written.find("arrayAlpha [") == std::string::npos);
  CHECK(written.find(". arrayColor") != std::string::npos);
  SoSeparator* again = ShapeTF::readIvString(written, "pca2d.iv (written)", &error);
  INFO(error);
  REQUIRE(again);
  again->ref();
  auto* reread = static_cast<SoPCA*>(ShapeTF::findFirstNode(again, SoPCA::getClassTypeId()));
  REQUIRE(reread);
  auto* tf = static_cast<SoTFParams2D*>(reread->params.getValue());
  REQUIRE(tf);
  REQUIRE(tf->isOfType(SoTFParams2D::getClassTypeId()));
  CHECK(tf->getParameterVector() == moved);
  REQUIRE(reread->sliders.getNum() == 2);
  CHECK(reread->sliders[1] == 0.9f);
  reread->perform.touch();
  CHECK(tf->getParameterVector() == moved);
  again->unref();
}
