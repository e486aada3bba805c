// SoPCA's actions run from immediate field sensors (issue 14): at once with no main loop, also
// when the change comes from inside another sensor's callback, where Coin defers them.
#include <catch2/catch.hpp>

#include "CtaTraining.h"
#include "support/TestSupport.h"

#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/SoDB.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/sensors/SoFieldSensor.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <functional>
#include <string>
#include <vector>

using shapetf::test::loadCta;
using shapetf::test::saveCtas;

namespace {

// Runs `body` inside the callback of an immediate sensor, as another node's sensor would.
void insideImmediateSensor(const std::function<void()>& body) {
  SoMaterial* trigger = new SoMaterial;
  trigger->ref();
  SoFieldSensor sensor([](void* data, SoSensor*) { (*static_cast<const std::function<void()>*>(data))(); },
                       const_cast<std::function<void()>*>(&body));
  sensor.setPriority(0);
  sensor.attach(&trigger->shininess);
  trigger->shininess.setValue(0.5f);
  sensor.detach();
  trigger->unref();
}

} // namespace

TEST_CASE("SoPCA sensors: save and sliders act before the change returns, with an empty delay queue", "[pca][sensor]") {
  SoPCA* pca = new SoPCA;
  pca->ref();
  saveCtas(*pca, 1, 12, [pca](int i) { CHECK(pca->numTFs.getValue() == i); });
  // Nothing was left for a main loop to do.
  CHECK_FALSE(SoDB::getSensorManager()->isDelaySensorPending());
  REQUIRE(pca->numEigenvectors.getValue() >= 1);
  auto* tf = static_cast<SoTFParams1D*>(pca->params.getValue());
  const std::vector<float> saved = tf->getParameterVector();
  pca->sliders.set1Value(0, 1.0f);
  CHECK(tf->getParameterVector() != saved);
  CHECK(std::string(pca->status.getValue().getString()).rfind("output written", 0) == 0);
  pca->unref();
}

TEST_CASE("SoPCA sensors: an action run inside another sensor's callback is not re-triggered by its own writes",
          "[pca][sensor]") {
  SoPCA* pca = new SoPCA;
  pca->ref();
  saveCtas(*pca, 1, 11);
  SoTFParams1D* last = loadCta(12);
  pca->params.setValue(last);
  const std::vector<float> description = last->getParameterVector();
  // Saving refits the model and puts the sliders at the mean; deferred, the sliders' sensor would
  // then write the mean TF over the description that was just saved.
  insideImmediateSensor([&] { pca->save.touch(); });
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(last->getParameterVector() == description);
  CHECK(std::string(pca->status.getValue().getString()).rfind("saved \"TF 12\"", 0) == 0);

  // A user change made inside a callback still acts, once that callback returns.
  insideImmediateSensor([&] { pca->sliders.set1Value(0, 0.9f); });
  CHECK(last->getParameterVector() != description);
  CHECK(std::string(pca->status.getValue().getString()).rfind("output written", 0) == 0);
  REQUIRE(pca->finalDataAdjust.getNum() == pca->numEigenvectors.getValue());
  last->unref();
  pca->unref();
}
