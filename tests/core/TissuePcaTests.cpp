// Per-tissue PCA models (core/TissuePca.h) and the model constraint of TF commands
// (core/ModelConstraint.h).
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/ModelConstraint.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/TissuePca.h>
#include <ShapeTF/core/Trapezoid.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace shapetf;

namespace {

// n TFs of two trapezoids whose shapes vary independently: trapezoid 0 ("bone") moves with a,
// trapezoid 1 ("vessels") widens with b, a and b drawn independently.
std::vector<std::vector<float>> twoTissueSet(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<std::vector<float>> out;
  for (int j = 0; j < n; ++j) {
    const float a = 0.1f * u(rng);
    const float b = 0.05f * u(rng);
    out.push_back({0.50f + a, 0.80f + a, 0.60f + a, 0.70f + a, 0.9f,
                   0.30f - b, 0.40f + b, 0.33f, 0.37f, 0.2f + 2.0f * b});
  }
  return out;
}

std::vector<float> flat(const std::vector<std::vector<float>>& tfs) {
  std::vector<float> out;
  for (const auto& t : tfs) out.insert(out.end(), t.begin(), t.end());
  return out;
}

std::vector<std::string> names(int n) {
  std::vector<std::string> out;
  for (int j = 0; j < n; ++j) out.insert(out.end(), {"bone", "vessels"});
  return out;
}

} // namespace

TEST_CASE("per-tissue models: one model per name, over that tissue's parameters only", "[semantic][pca]") {
  const auto tfs = twoTissueSet(10, 1);
  const std::vector<TissueModel> models = fitTissueModels(flat(tfs), 10, 10, names(10), 0.95);
  REQUIRE(models.size() == 2);
  CHECK(models[0].tissue == "bone");
  CHECK(models[0].trapezoids == std::vector<int>{0});
  CHECK(models[1].trapezoids == std::vector<int>{1});
  // Each tissue varies along one direction: one component keeps (nearly) all of its variance.
  for (const auto& m : models) {
    CHECK(m.model.numParams == 5);
    CHECK(m.model.numEigenvectors == 1);
    CHECK(m.model.percentages[0] > 99.9);
  }
  // The global model needs two components for the same data.
  CHECK(fitPcaModel(flat(tfs), 10, 10, 0.95).numEigenvectors == 2);
}

TEST_CASE("per-tissue models: inconsistent or missing names are refused clearly", "[semantic][pca]") {
  const auto tfs = twoTissueSet(4, 2);
  std::vector<std::string> swapped = names(4);
  std::swap(swapped[6], swapped[7]); // TF 4 names its trapezoids the other way round
  CHECK_THROWS_WITH(fitTissueModels(flat(tfs), 4, 10, swapped, 0.95),
                    Catch::Contains("do not name their trapezoids consistently") &&
                        Catch::Contains("TF 4 calls trapezoid 0 \"vessels\", TF 1 \"bone\""));
  CHECK_THROWS_WITH(fitTissueModels(flat(tfs), 4, 10, std::vector<std::string>(8), 0.95),
                    Catch::Contains("name none of their trapezoids"));
  CHECK_THROWS_WITH(fitTissueModels(flat(tfs), 4, 10, names(3), 0.95), Catch::Contains("6 tissue names for 4 TFs"));
}

TEST_CASE("per-tissue models: a tissue slider moves only its own trapezoids", "[semantic][pca]") {
  const auto tfs = twoTissueSet(10, 3);
  const std::vector<TissueModel> models = fitTissueModels(flat(tfs), 10, 10, names(10), 0.95);
  std::vector<float> tf = tfs[0];
  const std::vector<float> before = tf;
  applyTissueSlider(models[1], 1.0f, {false, false}, tf);
  for (int i = 0; i < 5; ++i) CHECK(tf[i] == before[i]);
  CHECK(tf[5] != before[5]);
  CHECK(tissueSliderOf(models[1], tf) == Approx(1.0).margin(1e-4));
  Trapezoid t;
  t.lowerLeft = tf[5], t.lowerRight = tf[6], t.upperLeft = tf[7], t.upperRight = tf[8], t.height = tf[9];
  CHECK(isValid(t));
  CHECK_THROWS_WITH(applyTissueSlider(models[1], 1.5f, {false, false}, tf), Catch::Contains("outside [0, 1]"));
}

TEST_CASE("per-tissue leave-one-out beats the global model at one component on independent tissues", "[semantic][pca]") {
  const auto tfs = twoTissueSet(12, 4);
  const std::vector<std::string> tissues = {"bone", "vessels"};
  const LooReport global = leaveOneOut(tfs, {false, false}, -1024, 3072);
  const LooReport tissue = leaveOneOutPerTissue(tfs, {false, false}, tissues, -1024, 3072);
  REQUIRE(global.summary.size() > 1);
  REQUIRE(tissue.summary.size() > 1);
  // k = 0 is the mean for both.
  CHECK(tissue.summary[0].meanEdgeError == Approx(global.summary[0].meanEdgeError));
  // One component per tissue is two directions in all: far better than one global direction.
  CHECK(tissue.summary[1].meanEdgeError < 0.2 * global.summary[1].meanEdgeError);
  CHECK_THROWS_WITH(leaveOneOutPerTissue(tfs, {false, false}, {"bone", ""}, -1024, 3072),
                    Catch::Contains("trapezoid 1 has no tissue name"));
}

TEST_CASE("model constraint: the result lies in the model's subspace and slider box", "[semantic][pca]") {
  const auto tfs = twoTissueSet(10, 5);
  const PcaModel m = fitPcaModel(flat(tfs), 10, 10, 0.95);
  REQUIRE(m.numEigenvectors == 2);
  // A model output stays where it is.
  const PcaOutput out = pcaOutput(m, {0.3f, 0.6f}, {false, false});
  const ModelConstraint same = constrainToModel(m, out.parameters, {false, false});
  CHECK(same.distanceBefore < 1e-6);
  CHECK(same.moved < 1e-5);
  CHECK(same.sliders[0] == Approx(0.3).margin(1e-5));
  // A TF moved off the model comes back onto it, with the distance it had measured.
  std::vector<float> off = out.parameters;
  off[7] -= 0.01f; // the vessel plateau's left point: no expert TF moves it
  const ModelConstraint c = constrainToModel(m, off, {false, false});
  CHECK(c.distanceBefore == Approx(0.01).margin(1e-4));
  CHECK(c.distanceAfter < 1e-6);
  CHECK(c.moved == Approx(0.01).margin(1e-4));
  CHECK(distanceToModelSubspace(m, c.parameters) < 1e-6);
  // Far outside the slider box: coefficients are limited and said to be.
  std::vector<float> far = out.parameters;
  far[0] += 0.3f, far[1] += 0.3f, far[2] += 0.3f, far[3] += 0.3f;
  const ModelConstraint limited = constrainToModel(m, far, {false, false});
  CHECK_FALSE(limited.adjustments.empty());
  for (float s : limited.sliders) CHECK((s >= 0.0f && s <= 1.0f));
  CHECK_THROWS_WITH(constrainToModel(fitPcaModel({}, 0, 0), off, {false, false}), Catch::Contains("keeps no components"));
}
