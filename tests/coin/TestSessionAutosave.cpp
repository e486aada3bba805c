// SessionAutosave: what a crashed session leaves is offered back; a clean end leaves nothing.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/SessionAutosave.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <filesystem>

namespace {
SoTFParams1D* twoTrapezoids(float vesselHeight) {
  auto* tf = new SoTFParams1D;
  tf->ref();
  tf->trapezoids.set1Value(0, new SoTrapezoid);
  auto* vessel = new SoTrapezoid;
  vessel->height = vesselHeight;
  tf->trapezoids.set1Value(1, vessel);
  return tf;
}
} // namespace

TEST_CASE("autosave: a session that did not finish is offered back with its TF and PCA set", "[coin][autosave]") {
  const std::string dir = shapetf::test::makeTempDir("autosave") + "/state";
  SoTFParams1D* tf = twoTrapezoids(0.3f);
  SoPCA* pca = new SoPCA;
  pca->ref();
  pca->params = tf;
  pca->save.touch();
  tf->getTrapezoid(1)->height = 0.6f;
  pca->save.touch();
  REQUIRE(pca->numTFs.getValue() == 2);
  {
    ShapeTF::SessionAutosave first(dir);
    CHECK_FALSE(first.hasRecovery());
    std::string error;
    REQUIRE(first.begin(&error));
    REQUIRE(first.save(tf, pca, &error));
    tf->getTrapezoid(1)->height = 0.45f;
    REQUIRE(first.save(tf, pca, &error));
    // No finish(): the session "crashes".
  }
  ShapeTF::SessionAutosave second(dir);
  REQUIRE(second.hasRecovery());
  SoTFParams* backTf = nullptr;
  SoPCA* backPca = nullptr;
  std::string error;
  REQUIRE(second.readRecovery(&backTf, &backPca, &error));
  REQUIRE(backTf);
  REQUIRE(backPca);
  CHECK(backTf->getParameterVector() == tf->getParameterVector());
  CHECK(backPca->numTFs.getValue() == 2);
  CHECK(backPca->tfNames.getNum() == 2);
  backTf->unref();
  backPca->unref();
  second.finish();
  CHECK_FALSE(std::filesystem::exists(second.autosavePath()));
  ShapeTF::SessionAutosave third(dir);
  CHECK_FALSE(third.hasRecovery());
  pca->unref();
  tf->unref();
}

TEST_CASE("autosave: a failed write is reported with the file", "[coin][autosave]") {
  const std::string dir = shapetf::test::makeTempDir("autosave-fail");
  SoTFParams1D* tf = twoTrapezoids(0.3f);
  ShapeTF::SessionAutosave session(dir);
  std::string error;
  REQUIRE(session.begin(&error));
  REQUIRE(session.save(tf, nullptr, &error));
  // The autosave's name taken by a folder: the rename fails.
  std::filesystem::remove(session.autosavePath());
  std::filesystem::create_directories(session.autosavePath() + "/blocked");
  tf->getTrapezoid(1)->height = 0.9f;
  CHECK_FALSE(session.save(tf, nullptr, &error));
  CHECK(error.find("autosave.iv") != std::string::npos);
  std::filesystem::remove_all(session.autosavePath());
  tf->unref();
}
