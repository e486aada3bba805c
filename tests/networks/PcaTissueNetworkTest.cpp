// iv/networks/pca.iv names its tissues (issue 17): the editor's description calls its trapezoids
// "bone" and "vessels", SoPCA stores the names of its twelve TFs and offers a vessels slider that
// moves the vessels only, and a command on the network's description is one undo step of its
// editor (Coin only; the rendering is checked against the reference in TestNetworks.cpp).
#include <catch2/catch.hpp>

#include "NetworkFixture.h"
#include "support/TestSupport.h"

#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFCommand.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SoDB.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <cmath>
#include <string>
#include <vector>

using shapetf::test::NetworkFixture;

TEST_CASE("networks: pca.iv names bone and vessels, and its vessels slider moves the vessels only",
          "[networks][tissue]") {
  NetworkFixture net("pca");
  auto* tf = NetworkFixture::get<SoTFParams1D>("TF");
  auto* pca = NetworkFixture::get<SoPCA>("PCA");
  auto* editor = NetworkFixture::get<SoTransferEditor>("Editor");
  const shapetf::TransferFunction model = tf->toModel();
  REQUIRE(model.trapezoids.size() == 2);
  CHECK(model.trapezoids[0].tissue == "bone");
  CHECK(model.trapezoids[1].tissue == "vessels");
  REQUIRE(pca->primitiveTissues.getNum() == 24);
  for (int i = 0; i < 24; ++i) CHECK(pca->primitiveTissues[i] == (i % 2 == 0 ? "bone" : "vessels"));
  CHECK(pca->perTissue.getValue() == TRUE);
  INFO(pca->tissueStatus.getValue().getString());
  REQUIRE(pca->tissues.getNum() == 1); // the bone ramp is the same in all twelve: no slider
  CHECK(pca->tissues[0] == "vessels");
  REQUIRE(pca->tissueSliders.getNum() == 1);
  // Reading fitted the tissue models without moving the description off the stored mean.
  const std::vector<float> start = tf->getParameterVector();
  REQUIRE(start.size() == 10);
  REQUIRE(pca->mean.getNum() == 10);
  for (int i = 0; i < 10; ++i) CHECK(start[i] == Approx(pca->mean[i]).margin(1e-4));

  pca->tissueSliders.set1Value(0, 0.9f);
  const std::vector<float> moved = tf->getParameterVector();
  for (int i = 0; i < 5; ++i) CHECK(moved[i] == start[i]);
  bool vesselsMoved = false;
  for (int i = 5; i < 10; ++i) vesselsMoved = vesselsMoved || std::fabs(moved[i] - start[i]) > 1e-3f;
  CHECK(vesselsMoved);

  // A command on the network's description: one undo step of its editor, although SoPCA and the
  // editor's GUI node watch the same description.
  const std::size_t steps = editor->getUndoCount();
  auto* command = new SoTFCommand;
  command->ref();
  command->params = tf;
  command->command = "make the arteries much more opaque";
  SoDB::getSensorManager()->processDelayQueue(FALSE);
  SoDB::getSensorManager()->processDelayQueue(FALSE);
  CHECK(command->accepted.getValue() == TRUE);
  CHECK(tf->toModel().trapezoids[1].height > model.trapezoids[1].height);
  CHECK(editor->getUndoCount() == steps + 1);
  editor->undo.touch();
  CHECK(tf->getParameterVector() == moved);
  command->unref();
}
