#include <ShapeTF/core/LeaveOneOut.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaModel.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/Trapezoid.h>
#include <ShapeTF/core/Trapezoid2D.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

LooReport run(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps, double dataMin,
              double dataMax, int stride, double gradientSpan) {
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
  const size_t flags = static_cast<size_t>(rampFlagsPerPrimitive(stride));
  if (p % static_cast<size_t>(stride) != 0 || ramps.size() * static_cast<size_t>(stride) != p * flags) {
    if (stride == Trapezoid::kParameterCount) {
      throw Error("leave-one-out: " + std::to_string(ramps.size()) + " trapezoid flags for " + std::to_string(p) +
                  " parameters");
    }
    throw Error("leave-one-out (2D): " + std::to_string(ramps.size()) + " ramp flags for " + std::to_string(p) +
                " parameters (9 per primitive, 2 flags each: isSimple, gradientIsSimple)");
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
    const PcaModel model = fitPcaModel(training, n - 1, static_cast<int>(p), 1.0, stride);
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
        const size_t entry = i % static_cast<size_t>(stride);
        if (entry == 4) e.heightError = std::max(e.heightError, diff);
        else if (entry < 4) e.edgeError = std::max(e.edgeError, diff * span);
        else e.gradientError = std::max(e.gradientError, diff * gradientSpan);
      }
      fold.errors.push_back(e);
    }
    report.folds.push_back(std::move(fold));
  }
  report.summary = summarizeFolds(report.folds);
  return report;
}

} // namespace

std::vector<LooSummaryRow> summarizeFolds(const std::vector<LooFold>& folds) {
  int largest = 0;
  for (const auto& f : folds) largest = std::max(largest, f.rank);
  std::vector<LooSummaryRow> summary;
  for (int k = 0; k <= largest; ++k) {
    LooSummaryRow row;
    row.components = k;
    for (const auto& f : folds) {
      if (f.rank < k) continue;
      const LooError& e = f.errors[static_cast<size_t>(k)];
      ++row.folds;
      row.meanEdgeError += e.edgeError;
      row.meanHeightError += e.heightError;
      row.meanGradientError += e.gradientError;
      row.maxEdgeError = std::max(row.maxEdgeError, e.edgeError);
      row.maxHeightError = std::max(row.maxHeightError, e.heightError);
      row.maxGradientError = std::max(row.maxGradientError, e.gradientError);
    }
    if (row.folds > 0) {
      row.meanEdgeError /= row.folds;
      row.meanHeightError /= row.folds;
      row.meanGradientError /= row.folds;
    }
    summary.push_back(row);
  }
  return summary;
}

LooReport leaveOneOut(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps, double dataMin,
                      double dataMax) {
  return run(tfs, ramps, dataMin, dataMax, Trapezoid::kParameterCount, 0.0);
}

LooReport leaveOneOut2D(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps, double dataMin,
                        double dataMax, double gradientMin, double gradientMax) {
  if (!(std::isfinite(gradientMin) && std::isfinite(gradientMax) && gradientMin < gradientMax)) {
    throw Error("leave-one-out: gradient range [" + std::to_string(gradientMin) + ", " + std::to_string(gradientMax) +
                "] is not finite with min < max");
  }
  return run(tfs, ramps, dataMin, dataMax, Trapezoid2D::kParameterCount, gradientMax - gradientMin);
}

} // namespace shapetf
