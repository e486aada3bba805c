#include <ShapeTF/core/TissuePca.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/Trapezoid.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

// The ramp flags of `trapezoids` (flagsPer flags per primitive, core/PcaOutput.h).
std::vector<bool> subRamps(const std::vector<bool>& ramps, const std::vector<int>& trapezoids, int flagsPer) {
  std::vector<bool> out;
  for (int i : trapezoids)
    for (int f = 0; f < flagsPer; ++f) out.push_back(ramps.at(static_cast<size_t>(i) * flagsPer + f));
  return out;
}

} // namespace

std::vector<TissueModel> fitTissueModels(const std::vector<float>& data, int numTFs, int numParams,
                                         const std::vector<std::string>& tissues, double informationPercentage,
                                         int stride) {
  const int kP = stride;
  if (stride != 5 && stride != 9)
    throw Error("per-tissue models: " + std::to_string(stride) + " parameters per primitive is neither 5 (1D) nor 9 (2D)");
  if (numTFs <= 0 || numParams <= 0 || numParams % kP != 0)
    throw Error("per-tissue models: " + std::to_string(numTFs) + " TFs of " + std::to_string(numParams) +
                " parameters (a positive multiple of " + std::to_string(kP) + " is needed)");
  const int count = numParams / kP;
  if (data.size() != static_cast<size_t>(numTFs) * numParams)
    throw Error("per-tissue models: data has " + std::to_string(data.size()) + " values, " + std::to_string(numTFs) +
                " x " + std::to_string(numParams) + " needed");
  if (tissues.size() != static_cast<size_t>(numTFs) * count)
    throw Error("per-tissue models: " + std::to_string(tissues.size()) + " tissue names for " + std::to_string(numTFs) +
                " TFs of " + std::to_string(count) + " trapezoids (" + std::to_string(numTFs * count) + " needed)");
  for (int j = 1; j < numTFs; ++j) {
    for (int i = 0; i < count; ++i) {
      const std::string& first = tissues[static_cast<size_t>(i)];
      const std::string& here = tissues[static_cast<size_t>(j) * count + i];
      if (here != first)
        throw Error("per-tissue models refused: the stored TFs do not name their trapezoids consistently (TF " +
                    std::to_string(j + 1) + " calls trapezoid " + std::to_string(i) + " \"" + here + "\", TF 1 \"" +
                    first + "\")");
    }
  }
  std::vector<TissueModel> out;
  for (int i = 0; i < count; ++i) {
    const std::string& name = tissues[static_cast<size_t>(i)];
    if (name.empty()) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const TissueModel& m) { return m.tissue == name; });
    if (it == out.end()) {
      out.push_back({name, {}, {}});
      it = out.end() - 1;
    }
    it->trapezoids.push_back(i);
  }
  if (out.empty()) throw Error("per-tissue models refused: the stored TFs name none of their trapezoids");
  for (auto& m : out) {
    const int p = static_cast<int>(m.trapezoids.size()) * kP;
    std::vector<float> sub;
    sub.reserve(static_cast<size_t>(numTFs) * p);
    for (int j = 0; j < numTFs; ++j) {
      const std::vector<float> tf(data.begin() + static_cast<long>(j) * numParams,
                                  data.begin() + static_cast<long>(j + 1) * numParams);
      const std::vector<float> part = tissueParameters(tf, m.trapezoids, kP);
      sub.insert(sub.end(), part.begin(), part.end());
    }
    m.model = fitPcaModel(sub, numTFs, p, informationPercentage, kP);
  }
  return out;
}

std::vector<float> tissueParameters(const std::vector<float>& tf, const std::vector<int>& trapezoids, int stride) {
  const int kP = stride;
  if (kP <= 0) throw Error("tissue parameters: stride " + std::to_string(stride) + " is not positive");
  std::vector<float> out;
  for (int i : trapezoids) {
    if (i < 0 || static_cast<size_t>(i + 1) * kP > tf.size())
      throw Error("tissue parameters: trapezoid " + std::to_string(i) + " is not in a TF of " + std::to_string(tf.size()) +
                  " parameters");
    out.insert(out.end(), tf.begin() + static_cast<long>(i) * kP, tf.begin() + static_cast<long>(i + 1) * kP);
  }
  return out;
}

double tissueSliderOf(const TissueModel& m, const std::vector<float>& tf) {
  if (m.model.numEigenvectors <= 0) return 0.0;
  const double v = projectOntoModel(m.model, tissueParameters(tf, m.trapezoids, m.model.stride), 1)[0];
  const double lo = m.model.finalDataMins[0];
  const double hi = m.model.finalDataMaxs[0];
  return hi > lo ? (v - lo) / (hi - lo) : 0.0;
}

void applyTissueSlider(const TissueModel& m, float s, const std::vector<bool>& ramps, std::vector<float>& tf,
                       std::vector<std::string>* adjustments) {
  if (m.model.numEigenvectors <= 0) throw Error("tissue \"" + m.tissue + "\" has no model component (" + m.model.status + ")");
  if (!(s >= 0.0f && s <= 1.0f)) throw Error("tissue slider for \"" + m.tissue + "\" " + std::to_string(s) + " is outside [0, 1]");
  const int kP = m.model.stride;
  const int flagsPer = rampFlagsPerPrimitive(kP);
  if (ramps.size() * kP != tf.size() * flagsPer)
    throw Error("tissue slider: " + std::to_string(ramps.size()) + " ramp flags for a TF of " + std::to_string(tf.size()) +
                " parameters");
  std::vector<float> sliders = meanSliders(m.model);
  sliders[0] = s;
  const PcaOutput o = pcaOutput(m.model, sliders, subRamps(ramps, m.trapezoids, flagsPer));
  for (size_t k = 0; k < m.trapezoids.size(); ++k)
    std::copy(o.parameters.begin() + static_cast<long>(k) * kP, o.parameters.begin() + static_cast<long>(k + 1) * kP,
              tf.begin() + static_cast<long>(m.trapezoids[k]) * kP);
  if (adjustments)
    for (const auto& a : o.adjustments) adjustments->push_back(m.tissue + " " + a);
}

namespace {

// Per-tissue leave-one-out; gradientMin < gradientMax selects the 2D form (9 per primitive).
LooReport perTissue(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                    const std::vector<std::string>& tissues, double dataMin, double dataMax, bool twoD,
                    double gradientMin, double gradientMax) {
  const int flagsPer = twoD ? 2 : 1;
  const int kP = twoD ? 9 : 5;
  if (tissues.size() * flagsPer != ramps.size())
    throw Error("per-tissue leave-one-out: " + std::to_string(tissues.size()) + " tissue names for " +
                std::to_string(ramps.size() / flagsPer) + (twoD ? " primitives" : " trapezoids"));
  std::vector<std::string> order;
  for (size_t i = 0; i < tissues.size(); ++i) {
    if (tissues[i].empty())
      throw Error("per-tissue leave-one-out: trapezoid " + std::to_string(i) + " has no tissue name");
    if (std::find(order.begin(), order.end(), tissues[i]) == order.end()) order.push_back(tissues[i]);
  }
  // One leave-one-out per tissue over its own parameters; the folds combine by the largest error.
  std::vector<LooReport> parts;
  for (const auto& name : order) {
    std::vector<int> own;
    for (size_t i = 0; i < tissues.size(); ++i)
      if (tissues[i] == name) own.push_back(static_cast<int>(i));
    std::vector<std::vector<float>> sub;
    for (const auto& tf : tfs) sub.push_back(tissueParameters(tf, own, kP));
    parts.push_back(twoD ? leaveOneOut2D(sub, subRamps(ramps, own, flagsPer), dataMin, dataMax, gradientMin, gradientMax)
                         : leaveOneOut(sub, subRamps(ramps, own, flagsPer), dataMin, dataMax));
  }
  LooReport report;
  for (size_t f = 0; f < tfs.size(); ++f) {
    LooFold fold;
    fold.heldOut = static_cast<int>(f);
    for (const auto& part : parts) fold.rank = std::max(fold.rank, part.folds[f].rank);
    for (int k = 0; k <= fold.rank; ++k) {
      LooError e;
      e.components = k;
      for (const auto& part : parts) {
        const LooFold& pf = part.folds[f];
        const LooError& pe = pf.errors[static_cast<size_t>(std::min(k, pf.rank))];
        e.edgeError = std::max(e.edgeError, pe.edgeError);
        e.heightError = std::max(e.heightError, pe.heightError);
        e.gradientError = std::max(e.gradientError, pe.gradientError);
      }
      fold.errors.push_back(e);
    }
    report.folds.push_back(std::move(fold));
  }
  report.summary = summarizeFolds(report.folds);
  return report;
}

} // namespace

LooReport leaveOneOutPerTissue(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                               const std::vector<std::string>& tissues, double dataMin, double dataMax) {
  return perTissue(tfs, ramps, tissues, dataMin, dataMax, false, 0.0, 1.0);
}

LooReport leaveOneOutPerTissue2D(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                                 const std::vector<std::string>& tissues, double dataMin, double dataMax,
                                 double gradientMin, double gradientMax) {
  return perTissue(tfs, ramps, tissues, dataMin, dataMax, true, gradientMin, gradientMax);
}

} // namespace shapetf
