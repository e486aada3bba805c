// The PCA model against the thesis's hand-computed examples (5.2, Table 5.1) and its invariants.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaModel.h>

#include <algorithm>
#include <cmath>
#include <vector>

using shapetf::PcaModel;

namespace {

// Rows of a Helmert contrast matrix for n observations, scaled to squared norm n - 1: orthogonal,
// each summing to zero, so D = L * Z has covariance D D^T / (n - 1) = L L^T exactly.
std::vector<std::vector<double>> helmert(int n) {
  std::vector<std::vector<double>> rows;
  for (int k = 1; k < n; ++k) {
    std::vector<double> r(n, 0.0);
    for (int i = 0; i < k; ++i) r[i] = 1.0;
    r[k] = -k;
    const double norm = std::sqrt(k + static_cast<double>(k) * k);
    for (double& x : r) x *= std::sqrt(n - 1.0) / norm;
    rows.push_back(r);
  }
  return rows;
}

// Observations (TF after TF) mean + L z_j for the columns z_j of the first rows of helmert(n).
std::vector<float> observations(const std::vector<std::vector<double>>& l, const std::vector<double>& mean, int n) {
  const auto z = helmert(n);
  const int p = static_cast<int>(mean.size());
  std::vector<float> out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < p; ++i) {
      double x = mean[i];
      for (size_t c = 0; c < l[i].size(); ++c) x += l[i][c] * z[c][j];
      out.push_back(static_cast<float>(x));
    }
  return out;
}

std::vector<double> column(const PcaModel& m, int c) {
  return std::vector<double>(m.eigenvectors.begin() + c * m.numParams, m.eigenvectors.begin() + (c + 1) * m.numParams);
}

bool allFinite(const PcaModel& m) {
  for (const auto* v : {&m.mean, &m.dataAdjust, &m.eigenvalues, &m.eigenvectors, &m.percentages, &m.featureVector,
                        &m.finalDataMins, &m.finalDataMaxs})
    for (double x : *v)
      if (!std::isfinite(x)) return false;
  return std::isfinite(m.minHeight) && std::isfinite(m.maxHeight);
}

} // namespace

TEST_CASE("PCA: the 2x2 example of thesis 5.2 (eigenvalues 4 and 2, sign rule)", "[pca]") {
  // Cholesky factor of A = [[3, 1], [1, 3]].
  const std::vector<std::vector<double>> l = {{std::sqrt(3.0), 0.0}, {1.0 / std::sqrt(3.0), std::sqrt(8.0 / 3.0)}};
  const PcaModel m = shapetf::fitPcaModel(observations(l, {5.0, 7.0}, 3), 3, 2, 0.95);
  REQUIRE(m.eigenvalues.size() == 2);
  CHECK(m.eigenvalues[0] == Approx(4.0).epsilon(1e-6));
  CHECK(m.eigenvalues[1] == Approx(2.0).epsilon(1e-6));
  const double h = 1.0 / std::sqrt(2.0);
  // c (1, 1) with its largest component positive; c (-1, 1): a tie, decided by the later component.
  CHECK(column(m, 0)[0] == Approx(h).epsilon(1e-6));
  CHECK(column(m, 0)[1] == Approx(h).epsilon(1e-6));
  CHECK(column(m, 1)[0] == Approx(-h).epsilon(1e-6));
  CHECK(column(m, 1)[1] == Approx(h).epsilon(1e-6));
  CHECK(m.percentages[0] == Approx(100.0 * 4 / 6).epsilon(1e-6));
  CHECK(m.mean[0] == Approx(5.0).epsilon(1e-6));
  CHECK(m.mean[1] == Approx(7.0).epsilon(1e-6));
  // 66.7% < 95%: both components are kept, so Y reproduces D exactly and its rows span D's range.
  CHECK(m.numEigenvectors == 2);
}

TEST_CASE("PCA: Table 5.1, five eigenvalues, 95% keeps three", "[pca]") {
  const std::vector<double> lambda = {6.2412, 1.2318, 0.9857, 0.2396, 0.1483};
  const std::vector<double> expectedPercent = {70.55, 13.92, 11.14, 2.71, 1.68};
  const std::vector<double> p = shapetf::variancePercentages(lambda);
  for (size_t i = 0; i < p.size(); ++i) CHECK(p[i] == Approx(expectedPercent[i]).margin(0.005));
  CHECK(shapetf::componentsToKeep(p, 0.95) == 3);
  CHECK(shapetf::componentsToKeep(p, 0.9562) == 4);
  CHECK(shapetf::componentsToKeep(p, 0.70) == 1);
  CHECK(shapetf::componentsToKeep(p, 1.0) == 5);
  CHECK(shapetf::componentsToKeep(p, 0.0) == 0);
  CHECK(shapetf::componentsToKeep(p, 1.01) == 0);
  CHECK(shapetf::componentsToKeep(p, std::nan("")) == 0);

  // The same eigenvalues from data: 6 observations in 5-D, rotated by a Householder reflection
  // so that no axis is an eigenvector.
  const std::vector<double> w = {1, 2, 3, 4, 5};
  const double ww = 55.0;
  std::vector<std::vector<double>> l(5, std::vector<double>(5));
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 5; ++c) l[i][c] = ((i == c ? 1.0 : 0.0) - 2.0 * w[i] * w[c] / ww) * std::sqrt(lambda[c]);
  const PcaModel m = shapetf::fitPcaModel(observations(l, {0.1, 0.2, 0.3, 0.4, 0.5}, 6), 6, 5, 0.95);
  REQUIRE(m.eigenvalues.size() == 5);
  for (int c = 0; c < 5; ++c) {
    CHECK(m.eigenvalues[c] == Approx(lambda[c]).epsilon(1e-5));
    CHECK(m.percentages[c] == Approx(expectedPercent[c]).margin(0.005));
    // The eigenvector is the c-th reflected axis, up to the sign the rule picks.
    double dot = 0.0;
    for (int i = 0; i < 5; ++i) dot += column(m, c)[i] * ((i == c ? 1.0 : 0.0) - 2.0 * w[i] * w[c] / ww);
    CHECK(std::abs(dot) == Approx(1.0).epsilon(1e-5));
  }
  CHECK(m.numEigenvectors == 3);
  CHECK(m.featureVector.size() == 15);
  CHECK(m.finalDataMins.size() == 3);
  for (int c = 0; c < 3; ++c) CHECK(m.finalDataMins[c] < 0.0);
  for (int c = 0; c < 3; ++c) CHECK(m.finalDataMaxs[c] > 0.0);
}

TEST_CASE("PCA: each eigenvector's largest-magnitude component is positive, in any TF order", "[pca]") {
  std::vector<float> data;
  const int n = 7, p = 10;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < p; ++i) data.push_back(static_cast<float>(std::sin(1.3 * j * j + 0.7 * i * i + 0.1 * i * j) * (i + 1) * 0.01));
  const PcaModel a = shapetf::fitPcaModel(data, n, p, 1.0);
  REQUIRE(a.rank() == n - 1);
  for (size_t c = 0; c < a.eigenvalues.size(); ++c) {
    const auto u = column(a, static_cast<int>(c));
    const auto largest = std::max_element(u.begin(), u.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
    CHECK(*largest > 0.0);
  }
  // The same TFs in reverse order: the same model, signs included.
  std::vector<float> reversed;
  for (int j = n - 1; j >= 0; --j) reversed.insert(reversed.end(), data.begin() + j * p, data.begin() + (j + 1) * p);
  const PcaModel b = shapetf::fitPcaModel(reversed, n, p, 1.0);
  for (int c = 0; c < a.rank(); ++c)
    for (int i = 0; i < p; ++i) CHECK(column(b, c)[i] == Approx(column(a, c)[i]).margin(1e-9));
}

TEST_CASE("PCA: fewer TFs than parameters (SVD path) gives true eigenpairs of C", "[pca]") {
  const int n = 4, p = 15;
  std::vector<float> data;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < p; ++i) data.push_back(static_cast<float>(std::cos(0.9 * j * (i + 1)) * 0.1 + 0.3));
  const PcaModel m = shapetf::fitPcaModel(data, n, p, 1.0);
  REQUIRE(m.eigenvalues.size() == static_cast<size_t>(n));
  CHECK(m.rank() == n - 1);
  CHECK(m.eigenvalues.back() == 0.0);
  double trace = 0.0;
  std::vector<double> c(p * p, 0.0);
  for (int a = 0; a < p; ++a)
    for (int b = 0; b < p; ++b) {
      for (int j = 0; j < n; ++j) c[a * p + b] += m.dataAdjust[j * p + a] * m.dataAdjust[j * p + b];
      c[a * p + b] /= n - 1;
    }
  for (int a = 0; a < p; ++a) trace += c[a * p + a];
  double sum = 0.0;
  for (double v : m.eigenvalues) sum += v;
  CHECK(sum == Approx(trace).epsilon(1e-9));
  for (int k = 0; k < m.rank(); ++k) {
    const auto u = column(m, k);
    double norm = 0.0;
    for (int a = 0; a < p; ++a) {
      double cu = 0.0;
      for (int b = 0; b < p; ++b) cu += c[a * p + b] * u[b];
      CHECK(cu == Approx(m.eigenvalues[k] * u[a]).margin(1e-9));
      norm += u[a] * u[a];
    }
    CHECK(norm == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("PCA: degenerate sets give no components, a status and no NaN", "[pca]") {
  const PcaModel none = shapetf::fitPcaModel({}, 0, 0);
  CHECK(none.numEigenvectors == 0);
  CHECK(none.eigenvalues.empty());
  CHECK(none.status.find("0 stored TFs") != std::string::npos);

  const std::vector<float> tf = {0.1f, 0.3f, 0.15f, 0.25f, 0.5f};
  const PcaModel one = shapetf::fitPcaModel(tf, 1, 5);
  CHECK(one.numEigenvectors == 0);
  CHECK(one.status.find("at least two") != std::string::npos);
  REQUIRE(one.mean.size() == 5);
  CHECK(one.mean[4] == Approx(0.5));
  CHECK(allFinite(one));

  std::vector<float> same;
  for (int j = 0; j < 3; ++j) same.insert(same.end(), tf.begin(), tf.end());
  const PcaModel flat = shapetf::fitPcaModel(same, 3, 5);
  CHECK(flat.numEigenvectors == 0);
  CHECK(flat.eigenvalues.empty());
  CHECK(flat.percentages.empty());
  CHECK(flat.status.find("identical") != std::string::npos);
  CHECK(allFinite(flat));
  for (double d : flat.dataAdjust) CHECK(d == 0.0);

  std::vector<float> two = tf;
  two.insert(two.end(), {0.2f, 0.4f, 0.25f, 0.35f, 0.7f});
  PcaModel bad = shapetf::fitPcaModel(two, 2, 5, 1.5);
  CHECK(bad.numEigenvectors == 0);
  CHECK(bad.eigenvalues.size() == 2);
  CHECK(bad.status.find("informationPercentage") != std::string::npos);
  shapetf::selectComponents(bad, 0.5);
  CHECK(bad.numEigenvectors == 1);
  CHECK(bad.minHeight == Approx(0.5));
  CHECK(bad.maxHeight == Approx(0.7));
  CHECK(allFinite(bad));
}

TEST_CASE("PCA: malformed input throws an error naming the value", "[pca]") {
  const std::vector<float> six(6, 0.5f);
  CHECK_THROWS_WITH(shapetf::fitPcaModel(six, 2, 5), Catch::Contains("data has 6 values") && Catch::Contains("needs 10"));
  CHECK_THROWS_WITH(shapetf::fitPcaModel(six, -1, 5), Catch::Contains("negative"));
  CHECK_THROWS_WITH(shapetf::fitPcaModel(six, 6, 0), Catch::Contains("numParamsPerTF 0"));
  std::vector<float> nan(10, 0.5f);
  nan[7] = std::nanf("");
  CHECK_THROWS_WITH(shapetf::fitPcaModel(nan, 2, 5), Catch::Contains("TF 2, parameter 2") && Catch::Contains("finite"));
}
