#include <ShapeTF/core/PcaModel.h>

#include <ShapeTF/core/Error.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace shapetf {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;
using Vector = Eigen::VectorXd;

constexpr double kZeroEigenvalue = 1e-10; // relative to the largest eigenvalue
constexpr double kSignTie = 1e-6;         // relative to the largest component magnitude

std::string formatPercent(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", v);
  return buffer;
}

// The sign convention of the header: the largest-magnitude component positive, ties broken
// toward the highest index.
void fixSign(double* vector, int size) {
  double largest = 0.0;
  for (int i = 0; i < size; ++i) largest = std::max(largest, std::abs(vector[i]));
  if (largest == 0.0) return;
  int decider = 0;
  for (int i = 0; i < size; ++i)
    if (std::abs(vector[i]) >= largest * (1.0 - kSignTie)) decider = i;
  if (vector[decider] < 0.0)
    for (int i = 0; i < size; ++i) vector[i] = -vector[i];
}

void computeEigenpairs(PcaModel& m) {
  const int p = m.numParams;
  const int n = m.numTFs;
  const Eigen::Map<const Matrix> d(m.dataAdjust.data(), p, n);
  Vector values;
  Matrix vectors;
  if (n >= p) {
    const Matrix c = (d * d.transpose()) / static_cast<double>(n - 1);
    Eigen::SelfAdjointEigenSolver<Matrix> solver(c);
    if (solver.info() != Eigen::Success) throw Error("PCA: the eigensolver did not converge");
    values = solver.eigenvalues().reverse();
    vectors = solver.eigenvectors().rowwise().reverse();
  } else {
    Eigen::BDCSVD<Matrix> svd(d, Eigen::ComputeThinU);
    values = svd.singularValues().array().square() / static_cast<double>(n - 1);
    vectors = svd.matrixU();
  }
  const int r = static_cast<int>(values.size());
  const double largest = r > 0 ? std::max(values(0), 0.0) : 0.0;
  if (!(largest > 0.0) || !std::isfinite(largest)) return;
  m.eigenvalues.resize(r);
  m.eigenvectors.resize(static_cast<size_t>(r) * p);
  std::vector<bool> constant(static_cast<size_t>(p));
  for (int i = 0; i < p; ++i) constant[static_cast<size_t>(i)] = (d.row(i).array() == 0.0).all();
  for (int c = 0; c < r; ++c) {
    const double v = values(c);
    m.eigenvalues[c] = (v > kZeroEigenvalue * largest) ? v : 0.0;
    double* out = &m.eigenvectors[static_cast<size_t>(c) * p];
    // A constant parameter has an exactly zero row in D: its components are solver noise (about
    // 1e-17), which would move an entry at exactly 0 (a gradient band from 0) below 0.
    for (int i = 0; i < p; ++i) out[i] = constant[static_cast<size_t>(i)] ? 0.0 : vectors(i, c);
    fixSign(out, p);
  }
  m.percentages = variancePercentages(m.eigenvalues);
}

} // namespace

int PcaModel::rank() const {
  return static_cast<int>(std::count_if(eigenvalues.begin(), eigenvalues.end(), [](double v) { return v > 0.0; }));
}

std::vector<double> variancePercentages(const std::vector<double>& eigenvalues) {
  double sum = 0.0;
  for (double v : eigenvalues) sum += v;
  std::vector<double> out(eigenvalues.size(), 0.0);
  if (!(sum > 0.0) || !std::isfinite(sum)) return out;
  for (size_t i = 0; i < eigenvalues.size(); ++i) out[i] = eigenvalues[i] / sum * 100.0;
  return out;
}

int componentsToKeep(const std::vector<double>& percentages, double informationPercentage) {
  if (!(informationPercentage > 0.0 && informationPercentage <= 1.0)) return 0;
  const double goal = informationPercentage * 100.0 - 1e-9;
  double cumulated = 0.0;
  for (size_t k = 0; k < percentages.size(); ++k) {
    if (!(percentages[k] > 0.0)) break;
    cumulated += percentages[k];
    if (cumulated >= goal) return static_cast<int>(k + 1);
  }
  // Only reached when rounding keeps the sum below the goal: every non-zero component is needed.
  return static_cast<int>(std::count_if(percentages.begin(), percentages.end(), [](double v) { return v > 0.0; }));
}

PcaModel fitPcaModel(const std::vector<float>& data, int numTFs, int numParams, double informationPercentage,
                     int stride) {
  if (stride != 5 && stride != 9) {
    throw Error("PCA: " + std::to_string(stride) +
                " parameters per primitive is neither 5 (a 1D TF) nor 9 (a 2D TF)");
  }
  if (numTFs < 0 || numParams < 0) {
    throw Error("PCA: numTFs " + std::to_string(numTFs) + " and numParamsPerTF " + std::to_string(numParams) +
                " must not be negative");
  }
  if (numTFs > 0 && numParams == 0) {
    throw Error("PCA: " + std::to_string(numTFs) + " TFs with numParamsPerTF 0");
  }
  const size_t expected = static_cast<size_t>(numTFs) * static_cast<size_t>(numParams);
  if (data.size() != expected) {
    throw Error("PCA: data has " + std::to_string(data.size()) + " values, numTFs " + std::to_string(numTFs) +
                " x numParamsPerTF " + std::to_string(numParams) + " needs " + std::to_string(expected));
  }
  for (size_t e = 0; e < data.size(); ++e) {
    if (!std::isfinite(data[e])) {
      throw Error("PCA: data[" + std::to_string(e) + "] (TF " + std::to_string(e / numParams + 1) + ", parameter " +
                  std::to_string(e % numParams) + ") is not a finite number");
    }
  }
  PcaModel m;
  m.numTFs = numTFs;
  m.numParams = numParams;
  m.stride = stride;
  m.data.assign(data.begin(), data.end());
  if (numTFs > 0 && numParams % stride == 0) {
    m.minHeight = m.maxHeight = m.data[4];
    for (size_t e = 4; e < m.data.size(); e += static_cast<size_t>(stride)) {
      m.minHeight = std::min(m.minHeight, m.data[e]);
      m.maxHeight = std::max(m.maxHeight, m.data[e]);
    }
  }
  if (numTFs > 0) {
    m.mean.assign(numParams, 0.0);
    for (int i = 0; i < numParams; ++i) {
      double sum = 0.0;
      double lo = m.data[i];
      double hi = lo;
      for (int j = 0; j < numTFs; ++j) {
        const double x = m.data[static_cast<size_t>(j) * numParams + i];
        sum += x;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      // A constant parameter (the fixed bone ramp of Table 7.2) gets its exact value as mean, so
      // that its row of D is exactly zero and adds no rounding-noise eigenvalue.
      m.mean[i] = lo == hi ? lo : sum / numTFs;
    }
    m.dataAdjust.resize(m.data.size());
    for (size_t e = 0; e < m.data.size(); ++e) m.dataAdjust[e] = m.data[e] - m.mean[e % numParams];
  }
  if (numTFs >= 2) computeEigenpairs(m);
  selectComponents(m, informationPercentage);
  return m;
}

void selectComponents(PcaModel& m, double informationPercentage) {
  m.informationPercentage = informationPercentage;
  m.featureVector.clear();
  m.finalDataMins.clear();
  m.finalDataMaxs.clear();
  m.numEigenvectors = 0;
  if (m.numTFs < 2) {
    m.status = "no model: " + std::to_string(m.numTFs) + " stored TF" + (m.numTFs == 1 ? "" : "s") +
               ", at least two are needed";
    return;
  }
  if (m.eigenvalues.empty()) {
    m.status = "no model: the " + std::to_string(m.numTFs) + " stored TFs are identical (zero variance)";
    return;
  }
  if (!(informationPercentage > 0.0 && informationPercentage <= 1.0)) {
    m.status = "no components kept: informationPercentage " + std::to_string(informationPercentage) +
               " is outside (0, 1]";
    return;
  }
  const int p = m.numParams;
  const int n = m.numTFs;
  const int k = componentsToKeep(m.percentages, informationPercentage);
  m.numEigenvectors = k;
  m.featureVector.assign(m.eigenvectors.begin(), m.eigenvectors.begin() + static_cast<long>(k) * p);
  m.finalDataMins.assign(k, 0.0);
  m.finalDataMaxs.assign(k, 0.0);
  const Eigen::Map<const Matrix> P(m.featureVector.data(), p, k);
  const Eigen::Map<const Matrix> D(m.dataAdjust.data(), p, n);
  const Matrix Y = P.transpose() * D;
  double kept = 0.0;
  for (int c = 0; c < k; ++c) {
    m.finalDataMins[c] = Y.row(c).minCoeff();
    m.finalDataMaxs[c] = Y.row(c).maxCoeff();
    kept += m.percentages[c];
  }
  m.status = std::to_string(k) + " of " + std::to_string(m.rank()) + " components keep " + formatPercent(kept) +
             "% of the variance (goal " + formatPercent(informationPercentage * 100.0) + "%)";
}

} // namespace shapetf
