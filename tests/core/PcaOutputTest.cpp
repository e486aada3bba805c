// The output TF t = M + P v (heights limited, trapezoids repaired) and the leave-one-out validation.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LeaveOneOut.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/Trapezoid.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <cmath>
#include <vector>

namespace {

// One trapezoid per TF, moving along a line: [ll, lr, ul, ur, h] = base + a * dir.
std::vector<float> lineTF(double a) {
  const double base[5] = {0.30, 0.50, 0.35, 0.45, 0.50};
  const double dir[5] = {0.05, 0.05, 0.05, 0.05, 0.20};
  std::vector<float> t(5);
  for (int i = 0; i < 5; ++i) t[i] = static_cast<float>(base[i] + a * dir[i]);
  return t;
}

std::vector<float> concat(const std::vector<std::vector<float>>& tfs) {
  std::vector<float> out;
  for (const auto& t : tfs) out.insert(out.end(), t.begin(), t.end());
  return out;
}

shapetf::Trapezoid asTrapezoid(const std::vector<float>& t, size_t k = 0, bool ramp = false) {
  shapetf::Trapezoid z;
  z.lowerLeft = t[5 * k];
  z.lowerRight = t[5 * k + 1];
  z.upperLeft = t[5 * k + 2];
  z.upperRight = t[5 * k + 3];
  z.height = t[5 * k + 4];
  z.isSimple = ramp;
  return z;
}

} // namespace

TEST_CASE("PCA output: sliders 0 and 1 reach the extreme TFs of a one-dimensional set", "[pca]") {
  const auto data = concat({lineTF(-1.0), lineTF(0.0), lineTF(0.5), lineTF(1.0)});
  const shapetf::PcaModel m = shapetf::fitPcaModel(data, 4, 5, 0.95);
  REQUIRE(m.numEigenvectors == 1);
  REQUIRE(m.rank() == 1);
  // The largest direction component is the height (0.2), so the eigenvector points to a = +1.
  const auto low = shapetf::pcaOutput(m, {0.0f}, {false});
  const auto high = shapetf::pcaOutput(m, {1.0f}, {false});
  const auto expectLow = lineTF(-1.0);
  const auto expectHigh = lineTF(1.0);
  for (int i = 0; i < 5; ++i) {
    CHECK(low.parameters[i] == Approx(expectLow[i]).margin(1e-6));
    CHECK(high.parameters[i] == Approx(expectHigh[i]).margin(1e-6));
  }
  CHECK(low.adjustments.empty());
  CHECK(low.coefficients[0] == Approx(m.finalDataMins[0]));
  // The mean's projection (v = 0) gives the mean TF back.
  const auto sliders = shapetf::meanSliders(m);
  const auto atMean = shapetf::pcaOutput(m, sliders, {false});
  for (int i = 0; i < 5; ++i) CHECK(atMean.parameters[i] == Approx(m.mean[i]).margin(1e-6));
  CHECK(atMean.coefficients[0] == Approx(0.0).margin(1e-6));
}

TEST_CASE("PCA output: heights are limited to the stored range and positions repaired, both reported", "[pca]") {
  // Two trapezoids; the second's points cross over along the first component.
  std::vector<std::vector<float>> tfs;
  for (double a : {-1.0, 1.0, 0.2}) {
    tfs.push_back({0.2f, 0.6f, 0.3f, 0.5f, static_cast<float>(0.5 + 0.3 * a),
                   static_cast<float>(0.50 + 0.1 * a), static_cast<float>(0.62 - 0.1 * a), 0.55f, 0.57f, 0.9f});
  }
  shapetf::PcaModel m = shapetf::fitPcaModel(concat(tfs), 3, 10, 0.999);
  REQUIRE(m.numEigenvectors >= 1);
  CHECK(m.minHeight == Approx(0.2));
  CHECK(m.maxHeight == Approx(0.9));
  std::vector<float> sliders(m.numEigenvectors, 0.0f);
  for (float s : {0.0f, 1.0f}) {
    sliders[0] = s;
    const auto out = shapetf::pcaOutput(m, sliders, {false, false});
    for (size_t k = 0; k < 2; ++k) {
      CHECK(shapetf::isValid(asTrapezoid(out.parameters, k)));
      CHECK(out.parameters[5 * k + 4] >= m.minHeight - 1e-6);
      CHECK(out.parameters[5 * k + 4] <= m.maxHeight + 1e-6);
    }
  }
  // Pushed beyond the stored extremes by a hand-made model: the clamp and the repair are named.
  m.finalDataMins[0] *= 3.0;
  m.finalDataMaxs[0] *= 3.0;
  bool limited = false, repaired = false;
  for (float s : {0.0f, 1.0f}) {
    sliders[0] = s;
    const auto out = shapetf::pcaOutput(m, sliders, {false, false});
    for (const auto& a : out.adjustments) {
      limited |= a.find("limited to") != std::string::npos;
      repaired |= a.find("repaired") != std::string::npos;
    }
    for (size_t k = 0; k < 2; ++k) CHECK(shapetf::isValid(asTrapezoid(out.parameters, k)));
  }
  CHECK(limited);
  CHECK(repaired);
}

TEST_CASE("PCA output: bad sliders and shapes are refused with the value named", "[pca]") {
  const auto data = concat({lineTF(-1.0), lineTF(0.0), lineTF(1.0)});
  const shapetf::PcaModel m = shapetf::fitPcaModel(data, 3, 5, 0.95);
  REQUIRE(m.numEigenvectors == 1);
  CHECK_THROWS_WITH(shapetf::pcaOutput(m, {1.5f}, {false}), Catch::Contains("sliders[0] = 1.5 is outside [0, 1]"));
  CHECK_THROWS_WITH(shapetf::pcaOutput(m, {std::nanf("")}, {false}), Catch::Contains("outside [0, 1]"));
  CHECK_THROWS_WITH(shapetf::pcaOutput(m, {0.5f, 0.5f}, {false}), Catch::Contains("2 slider values"));
  CHECK_THROWS_WITH(shapetf::pcaOutput(m, {0.5f}, {false, true}), Catch::Contains("2 trapezoids"));
  const shapetf::PcaModel empty = shapetf::fitPcaModel(lineTF(0.0), 1, 5);
  CHECK_THROWS_WITH(shapetf::pcaOutput(empty, {}, {false}), Catch::Contains("no components"));
  CHECK(shapetf::meanSliders(empty).empty());
}

TEST_CASE("Leave-one-out: a set on a line is reconstructed exactly from one component", "[pca]") {
  std::vector<std::vector<float>> tfs;
  for (double a : {-1.0, -0.4, 0.1, 0.6, 1.0}) tfs.push_back(lineTF(a));
  const auto report = shapetf::leaveOneOut(tfs, {false}, -1024.0, 3072.0);
  REQUIRE(report.folds.size() == 5);
  for (const auto& fold : report.folds) {
    REQUIRE(fold.rank == 1);
    REQUIRE(fold.errors.size() == 2);
    CHECK(fold.errors[1].edgeError == Approx(0.0).margin(1e-3));
  }
  // Inside the training range the height comes back exactly; the two extremes are limited to the
  // heights the other TFs span (0.42 for a = -1, 0.62 for a = 1): no extrapolation of heights.
  for (int i = 1; i <= 3; ++i) CHECK(report.folds[i].errors[1].heightError == Approx(0.0).margin(1e-6));
  CHECK(report.folds[0].errors[1].heightError == Approx(0.42 - 0.30).epsilon(1e-5));
  CHECK(report.folds[4].errors[1].heightError == Approx(0.70 - 0.62).epsilon(1e-5));
  // k = 0 is the mean of the other four: for TF 0 (a = -1) they average a = 0.325, so the edge
  // error is 1.325 * 0.05 * 4096 HU and the height error 1.325 * 0.2.
  CHECK(report.folds[0].errors[0].edgeError == Approx(1.325 * 0.05 * 4096).epsilon(1e-5));
  CHECK(report.folds[0].errors[0].heightError == Approx(1.325 * 0.2).epsilon(1e-5));
  REQUIRE(report.summary.size() == 2);
  CHECK(report.summary[1].folds == 5);
  CHECK(report.summary[1].maxEdgeError < 1e-3);
  CHECK(report.summary[0].maxEdgeError == Approx(report.folds[0].errors[0].edgeError));
}

TEST_CASE("Leave-one-out: too few or mismatched TFs are refused", "[pca]") {
  CHECK_THROWS_WITH(shapetf::leaveOneOut({lineTF(0), lineTF(1)}, {false}, 0, 1), Catch::Contains("at least three"));
  auto shortTF = lineTF(0.5);
  shortTF.pop_back();
  CHECK_THROWS_WITH(shapetf::leaveOneOut({lineTF(0), lineTF(1), shortTF}, {false}, 0, 1),
                    Catch::Contains("TF 3 has 4 parameters"));
  auto nanTF = lineTF(0.5);
  nanTF[2] = std::nanf("");
  CHECK_THROWS_WITH(shapetf::leaveOneOut({lineTF(0), lineTF(1), nanTF}, {false}, 0, 1),
                    Catch::Contains("TF 3 parameter 2"));
  CHECK_THROWS_WITH(shapetf::leaveOneOut({lineTF(0), lineTF(1), lineTF(2)}, {false}, 1, 1), Catch::Contains("data range"));
}
