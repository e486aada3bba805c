#include <ShapeTF/core/LeaveOneOut.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaModel.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/Trapezoid.h>

#include <algorithm>
#include <cmath>

namespace shapetf {

LooReport leaveOneOut(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps, double dataMin,
                      double dataMax) {
  const int n = static_cast<int>(tfs.size());
  if (n < 3) {
    throw Error("leave-one-out needs at least three TFs (two to train on), got " + std::to_string(n));
  }
  const size_t p = tfs[0].size();
  for (int i = 1; i < n; ++i) {
    if (tfs[i].size() != p) {
      throw Error("TF " + std::to_string(i + 1) + " has " + std::to_string(tfs[i].size()) + " parameters, TF 1 has " +
                  std::to_string(p));
    }
  }
  for (int i = 0; i < n; ++i) {
    for (size_t e = 0; e < p; ++e) {
      if (!std::isfinite(tfs[i][e])) {
        throw Error("TF " + std::to_string(i + 1) + " parameter " + std::to_string(e) + " is not a finite number");
      }
    }
  }
  if (ramps.size() * Trapezoid::kParameterCount != p) {
    throw Error("leave-one-out: " + std::to_string(ramps.size()) + " trapezoid flags for " + std::to_string(p) +
                " parameters");
  }
  if (!(std::isfinite(dataMin) && std::isfinite(dataMax) && dataMin < dataMax)) {
    throw Error("leave-one-out: data range [" + std::to_string(dataMin) + ", " + std::to_string(dataMax) +
                "] is not finite with min < max");
  }
  const double span = dataMax - dataMin;
  LooReport report;
  for (int held = 0; held < n; ++held) {
    std::vector<float> training;
    training.reserve((n - 1) * p);
    for (int j = 0; j < n; ++j)
      if (j != held) training.insert(training.end(), tfs[j].begin(), tfs[j].end());
    const PcaModel model = fitPcaModel(training, n - 1, static_cast<int>(p), 1.0);
    LooFold fold;
    fold.heldOut = held;
    fold.rank = model.rank();
    const std::vector<double> all = projectOntoModel(model, tfs[held], fold.rank);
    for (int k = 0; k <= fold.rank; ++k) {
      const std::vector<double> v(all.begin(), all.begin() + k);
      const std::vector<float> rebuilt = reconstructFromCoefficients(model, v, ramps);
      LooError e;
      e.components = k;
      for (size_t i = 0; i < p; ++i) {
        const double diff = std::abs(static_cast<double>(rebuilt[i]) - tfs[held][i]);
        if (i % Trapezoid::kParameterCount == 4) e.heightError = std::max(e.heightError, diff);
        else e.edgeError = std::max(e.edgeError, diff * span);
      }
      fold.errors.push_back(e);
    }
    report.folds.push_back(std::move(fold));
  }
  int largest = 0;
  for (const auto& f : report.folds) largest = std::max(largest, f.rank);
  for (int k = 0; k <= largest; ++k) {
    LooSummaryRow row;
    row.components = k;
    for (const auto& f : report.folds) {
      if (f.rank < k) continue;
      const LooError& e = f.errors[k];
      ++row.folds;
      row.meanEdgeError += e.edgeError;
      row.meanHeightError += e.heightError;
      row.maxEdgeError = std::max(row.maxEdgeError, e.edgeError);
      row.maxHeightError = std::max(row.maxHeightError, e.heightError);
    }
    if (row.folds > 0) {
      row.meanEdgeError /= row.folds;
      row.meanHeightError /= row.folds;
    }
    report.summary.push_back(row);
  }
  return report;
}

} // namespace shapetf
