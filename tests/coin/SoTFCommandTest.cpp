// Named tissues in files (SoTrapezoid.tissue) and the command node SoTFCommand.
#include <catch2/catch.hpp>

#include "CtaTraining.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ModelConstraint.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFCommand.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/SoDB.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using shapetf::test::loadCta;
using shapetf::test::saveCtas;

namespace {

void processSensors() { SoDB::getSensorManager()->processDelayQueue(FALSE); }

// A command node on CTA_1, both referenced; release() unrefs them.
struct Rig {
  SoTFParams1D* tf = loadCta(1);
  SoTFCommand* node = new SoTFCommand;
  Rig() {
    node->ref();
    node->params.setValue(tf);
  }
  ~Rig() {
    node->unref();
    tf->unref();
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
  void send(const std::string& text) {
    node->command.setValue(text.c_str());
    processSensors();
  }
  std::string status() const { return node->status.getValue().getString(); }
};

SoPCA* trainedOnCta() {
  auto* pca = new SoPCA;
  pca->ref();
  saveCtas(*pca, 1, 12);
  return pca;
}

} // namespace

TEST_CASE("SoTrapezoid.tissue: empty by default, read from the CTA files, round trip", "[coin][semantic]") {
  SoTrapezoid* t = new SoTrapezoid;
  t->ref();
  CHECK(t->tissue.getValue() == "");
  CHECK(t->toModel().tissue.empty());
  t->unref();
  SoTFParams1D* tf = loadCta(3);
  CHECK(tf->getTrapezoid(0)->tissue.getValue() == "bone");
  CHECK(tf->getTrapezoid(1)->tissue.getValue() == "vessels");
  CHECK(tf->toModel().trapezoids[1].tissue == "vessels");
  CHECK(tf->getParameterVector().size() == 10); // the name is no parameter
  std::string error;
  SoSeparator* copy = ShapeTF::readIvString(ShapeTF::writeIvString(tf), "round-trip.iv", &error);
  INFO(error);
  REQUIRE(copy);
  copy->ref();
  auto* again = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(copy, SoTFParams1D::getClassTypeId()));
  REQUIRE(again);
  CHECK(again->toModel().trapezoids == tf->toModel().trapezoids);
  copy->unref();
  tf->unref();
  // A file without the field (written before it existed) reads as unnamed.
  SoSeparator* old = ShapeTF::readIvString("#Inventor V2.1 ascii\nSoTFParams1D { trapezoids [ SoTrapezoid { height 0.5 } ] }\n",
                                           "old.iv", &error);
  REQUIRE(old);
  old->ref();
  auto* p = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(old, SoTFParams1D::getClassTypeId()));
  CHECK(p->getTrapezoid(0)->tissue.getValue() == "");
  CHECK(p->getTrapezoid(0)->tissue.isDefault());
  old->unref();
}

TEST_CASE("SoTFCommand: defaults as documented, the command runs from the delay queue", "[coin][semantic]") {
  Rig rig;
  CHECK(rig.node->command.getValue() == "");
  CHECK(rig.node->pca.getValue() == nullptr);
  CHECK(rig.node->constrain.getValue() == FALSE);
  CHECK(rig.node->vocabulary.getValue() == "");
  CHECK(rig.node->accepted.getValue() == FALSE);
  CHECK(rig.node->constraintMove.getValue() == 0.0f);
  const float before = rig.tf->getTrapezoid(1)->height.getValue();
  rig.node->command.setValue("make the vessels more opaque");
  CHECK(rig.tf->getTrapezoid(1)->height.getValue() == before); // not inside notify
  processSensors();
  CHECK(rig.tf->getTrapezoid(1)->height.getValue() == Approx(before + 0.25 * (1 - before)));
  CHECK(rig.node->accepted.getValue() == TRUE);
  CHECK_THAT(rig.status(), Catch::Contains("more opaque vessels"));
  rig.send("make the vessels more opaque"); // the same text again is a second step
  CHECK(rig.tf->getTrapezoid(1)->height.getValue() > before + 0.25 * (1 - before) + 0.1);
  rig.send("reset");
  CHECK(rig.tf->getTrapezoid(1)->height.getValue() == before);
}

TEST_CASE("SoTFCommand: each verb changes only its tissue and keeps the restrictions", "[coin][semantic]") {
  const char* commands[] = {"show the bone", "hide the skull", "make the arteries more opaque", "make bone less opaque",
                            "sharpen the vessels", "soften the contrast much", "widen the aneurysm 20%",
                            "narrow the vessels slightly", "shift bone up 50 HU", "shift the vessels down a little",
                            "reset the vessels"};
  for (const char* c : commands) {
    Rig rig;
    const shapetf::TransferFunction before = rig.tf->toModel();
    const bool bone = std::string(c).find("bone") != std::string::npos || std::string(c).find("skull") != std::string::npos;
    rig.send(c);
    INFO(c << ": " << rig.status());
    CHECK(rig.node->accepted.getValue() == TRUE);
    const shapetf::TransferFunction after = rig.tf->toModel();
    for (const auto& t : after.trapezoids) CHECK(shapetf::isValid(t));
    CHECK(after.trapezoids[bone ? 1 : 0] == before.trapezoids[bone ? 1 : 0]);
  }
}

TEST_CASE("SoTFCommand: 100 random malformed commands change nothing and list the vocabulary", "[coin][semantic]") {
  Rig rig;
  rig.send("sharpen the vessels"); // a state that is not the file's
  const shapetf::TransferFunction start = rig.tf->toModel();
  const std::vector<std::string> words = {"sharpen", "make", "the", "vessels", "bone", "more", "less", "up", "by",
                                          "50", "hu", "%", "slightly", "brain", "opaque", "xyzzy", "liver", "-",
                                          "shift", "all", "200%", "twice", "arteries"};
  std::mt19937 rng(100);
  int refused = 0;
  for (int i = 0; i < 400 && refused < 100; ++i) {
    std::string text;
    const int n = 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < n; ++k) text += (k ? " " : "") + words[rng() % words.size()];
    rig.send(text);
    if (rig.node->accepted.getValue()) {
      // A random string that happens to be a command: start again from the same state.
      rig.tf->setFromModel(start);
      continue;
    }
    ++refused;
    INFO(text << " -> " << rig.status());
    CHECK_THAT(rig.status(), Catch::Contains("changed nothing"));
    CHECK_THAT(rig.status(), Catch::Contains("aneurysm")); // the vocabulary is listed
    CHECK(rig.tf->toModel().trapezoids == start.trapezoids);
  }
  CHECK(refused == 100);
  rig.send("make the brain more transparent"); // known word, tissue not in this TF
  CHECK(rig.node->accepted.getValue() == FALSE);
  CHECK_THAT(rig.status(), Catch::Contains("its tissues: bone, vessels"));
}

TEST_CASE("SoTFCommand: constrain projects onto the PCA model, reset goes to its mean", "[coin][semantic][pca]") {
  SoPCA* pca = trainedOnCta();
  REQUIRE(pca->numEigenvectors.getValue() == 1);
  Rig rig;
  rig.node->pca.setValue(pca);
  rig.send("sharpen the vessels much");
  const std::vector<float> unconstrained = rig.tf->getParameterVector();
  CHECK(rig.node->unconstrainedDistance.getValue() == 0.0f); // constrain off
  rig.send("reset");
  std::vector<float> mean(pca->mean.getValues(0), pca->mean.getValues(0) + pca->mean.getNum());
  const std::vector<float> atMean = rig.tf->getParameterVector();
  for (size_t i = 0; i < mean.size(); ++i) CHECK(atMean[i] == Approx(std::max(mean[i], i % 5 == 4 ? 0.113f : -1.0f)));
  rig.node->constrain.setValue(TRUE);
  rig.send("sharpen the vessels much");
  INFO(rig.status());
  REQUIRE(rig.node->accepted.getValue() == TRUE);
  CHECK(rig.node->unconstrainedDistance.getValue() > 0.001f);
  CHECK(rig.node->constrainedDistance.getValue() < 1e-5f);
  CHECK(rig.node->constraintMove.getValue() > 0.0f);
  CHECK_THAT(rig.status(), Catch::Contains("constrained to the model"));
  CHECK(shapetf::distanceToModelSubspace(pca->getModel(), rig.tf->getParameterVector()) < 1e-5);
  for (const auto& t : rig.tf->toModel().trapezoids) CHECK(shapetf::isValid(t));
  // Without a model, constrain refuses and changes nothing.
  rig.node->pca.setValue(nullptr);
  const std::vector<float> before = rig.tf->getParameterVector();
  rig.send("sharpen the vessels");
  CHECK(rig.node->accepted.getValue() == FALSE);
  CHECK_THAT(rig.status(), Catch::Contains("constrain is on but pca holds no model"));
  CHECK(rig.tf->getParameterVector() == before);
  (void)unconstrained;
  pca->unref();
}

TEST_CASE("SoTFCommand: reading a file runs no command, a vocabulary file extends the words", "[coin][semantic]") {
  const std::string dir = shapetf::test::makeTempDir("tf-command");
  {
    std::FILE* f = std::fopen((dir + "/my.vocab").c_str(), "w");
    REQUIRE(f);
    std::fputs("vessels = plumbing\nbone = bone\n", f);
    std::fclose(f);
  }
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(
      "#Inventor V2.1 ascii\nDEF P SoTFParams1D { trapezoids [ SoTrapezoid { height 0.5 tissue \"vessels\" } ] }\n"
      "SoTFCommand { params USE P command \"hide the vessels\" vocabulary \"" + dir + "/my.vocab\" }\n",
      "command.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  processSensors();
  auto* p = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  auto* node = static_cast<SoTFCommand*>(ShapeTF::findFirstNode(root, SoTFCommand::getClassTypeId()));
  REQUIRE(node);
  CHECK(p->getTrapezoid(0)->active.getValue() == TRUE);
  node->command.setValue("make the plumbing less opaque");
  processSensors();
  CHECK(p->getTrapezoid(0)->height.getValue() == Approx(0.375));
  node->command.setValue("make the arteries less opaque"); // not in this vocabulary
  processSensors();
  CHECK(node->accepted.getValue() == FALSE);
  node->vocabulary.setValue((dir + "/missing.vocab").c_str());
  node->command.setValue("hide the vessels");
  processSensors();
  CHECK_THAT(node->status.getValue().getString(), Catch::Contains("missing.vocab: cannot be read"));
  root->unref();
}
