// The shipped networks (iv/networks/*.iv): each reads cleanly, renders offscreen like its stored
// reference (tests/reference/network-*.png, PSNR), and a change at one end of each connection
// arrives at the other end.
#include <catch2/catch.hpp>

#include "NetworkFixture.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFExaminer.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/SoDB.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <cstdint>
#include <vector>

namespace {

using Net = shapetf::test::NetworkFixture;
using shapetf::test::checkAgainstReference;
using shapetf::test::renderNetwork;

void checkLutConnections(Net& net) {
  auto* tf = net.get<SoTFParams1D>("TF");
  auto* editor = net.get<SoTransferEditor>("Editor");
  auto* lut = net.get<SoLut>("Lut");
  // params: the engine samples the editor's description.
  CHECK(editor->params.getValue() == tf);
  // bitsUsed: description -> SoLUT1D -> SoLut, and the arrays follow.
  CHECK(lut->bitsUsed.getValue() == 12);
  CHECK(lut->arrayColor.getNum() == 4096);
  tf->bitsUsed = 10;
  CHECK(lut->bitsUsed.getValue() == 10);
  CHECK(lut->arrayColor.getNum() == 1024);
  CHECK(lut->arrayAlpha.getNum() == 1024);
  tf->bitsUsed = 12;
  // arrayAlpha / arrayColor: an edit of the vessel trapezoid reaches the renderer's table.
  SoTrapezoid* vessel = tf->getTrapezoid(1);
  REQUIRE(vessel);
  const int centre = int((vessel->upperLeft.getValue() + vessel->upperRight.getValue()) / 2.0f * 4096.0f);
  const float alphaBefore = lut->arrayAlpha[centre];
  vessel->height = 0.9f;
  CHECK(lut->arrayAlpha[centre] == Approx(0.9f).margin(1e-4f));
  CHECK(alphaBefore != Approx(0.9f).margin(1e-4f));
  const SbColor green(0, 1, 0);
  for (int i = 0; i < 6; ++i) vessel->colors.set1Value(i, green);
  CHECK(lut->arrayColor[centre] == green);
  // dataRange: description -> SoLut.
  tf->dataRange = SbVec2f(-1000, 3000);
  CHECK(lut->dataRange.getValue() == SbVec2f(-1000, 3000));
  // A new description in the editor is what SoLUT1D samples from then on.
  auto* other = new SoTFParams1D;
  editor->params = other;
  CHECK(lut->arrayAlpha.getNum() == 4096);
  CHECK(lut->arrayAlpha[centre] == 0.0f);
  editor->params = tf;
  // histogram: loader -> editor.
  auto* loader = net.get<SoLoadRaw>("Loader");
  REQUIRE(loader->update());
  CHECK(loader->histogram.getNum() == 256);
  CHECK(editor->histogram.getNum() == loader->histogram.getNum());
  loader->histogramBins = 64;
  REQUIRE(loader->update());
  CHECK(editor->histogram.getNum() == 64);
  CHECK(editor->histogramRange.getValue() == loader->histogramRange.getValue());
}

} // namespace

TEST_CASE("networks: basic.iv renders like its reference", "[networks]") {
  Net net("basic");
  checkAgainstReference(renderNetwork(net.root), "basic");
}

TEST_CASE("networks: basic.iv connections (params, arrayColor, arrayAlpha, bitsUsed, histogram)", "[networks]") {
  Net net("basic");
  checkLutConnections(net);
}

TEST_CASE("networks: advanced.iv renders like its reference", "[networks]") {
  Net net("advanced");
  checkAgainstReference(renderNetwork(net.root), "advanced");
}

TEST_CASE("networks: advanced.iv connections (LUT, GUI node, interaction quality)", "[networks]") {
  Net net("advanced");
  checkLutConnections(net);
  auto* gui = net.get<SoTFEditorGUI>("Gui");
  auto* editor = net.get<SoTransferEditor>("Editor");
  gui->zoom = 4.0f;
  CHECK(editor->zoom.getValue() == 4.0f);
  editor->selected = 0;
  CHECK(gui->selected.getValue() == 0);
  CHECK(gui->isSimple.getValue() == TRUE);
  gui->addTrapezoid.touch();
  CHECK(net.get<SoTFParams1D>("TF")->getNumTrapezoids() == 3);
  auto* examiner = net.get<SoTFExaminer>("Examiner");
  auto* quality = net.get<SoSwitch>("Quality");
  auto* slicer = net.get<SoVolumeSlicer>("Slicer");
  CHECK(quality->whichChild.getValue() == 0);
  examiner->interacting = TRUE;
  CHECK(quality->whichChild.getValue() == 1);
  CHECK(slicer->interacting.getValue() == TRUE);
  examiner->interacting = FALSE;
  CHECK(quality->whichChild.getValue() == 0);
  CHECK(slicer->interacting.getValue() == FALSE);
}

TEST_CASE("networks: pca.iv renders like its reference, and its slider drives TF and image", "[networks]") {
  Net net("pca");
  auto* pca = net.get<SoPCA>("PCA");
  auto* tf = net.get<SoTFParams1D>("TF");
  CHECK(pca->params.getValue() == tf);
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(pca->numEigenvectors.getValue() == 1);
  REQUIRE(pca->percentages.getNum() >= 1);
  CHECK(pca->percentages[0] == Approx(95.62f).margin(0.01f)); // thesis Table 7.3: 95.6247
  checkAgainstReference(renderNetwork(net.root), "pca");

  pca->sliders.set1Value(0, 0.1f);
  const std::vector<float> low = tf->getParameterVector();
  const std::vector<std::uint8_t> imageLow = renderNetwork(net.root);
  pca->sliders.set1Value(0, 0.9f);
  const std::vector<float> high = tf->getParameterVector();
  const std::vector<std::uint8_t> imageHigh = renderNetwork(net.root);
  REQUIRE(low.size() == 10);
  CHECK(low != high);
  // The bone ramp is the same in all twelve TFs: only the vessel trapezoid moves.
  for (int i = 0; i < 5; ++i) CHECK(low[i] == Approx(high[i]).margin(1e-5f));
  CHECK(shapetf::psnr(imageLow, imageHigh) < 60.0);
  // The GUI node sees the PCA's writes (they are edits of the description).
  CHECK(net.get<SoTFEditorGUI>("Gui")->modified.getValue() == TRUE);
}
