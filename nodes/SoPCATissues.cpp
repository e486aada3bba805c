// SoPCA's per-tissue models (the fields documented in SoPCA.h under "Per-tissue models"), kept
// apart from SoPCA.cpp so that each source stays readable; same class.
#include <ShapeTF/nodes/SoPCA.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaOutput.h>

#include <Inventor/errors/SoDebugError.h>

#include <algorithm>

namespace {

std::vector<float> floatsOf(const SoMFFloat& field) {
  const float* v = field.getValues(0);
  return std::vector<float>(v, v + field.getNum());
}

void setFloatList(SoMFFloat& field, const std::vector<float>& values) {
  field.setNum(static_cast<int>(values.size()));
  if (!values.empty()) field.setValues(0, static_cast<int>(values.size()), values.data());
}

} // namespace

const shapetf::TissueModel* SoPCA::getTissueModel(int index) const {
  if (index < 0 || index >= static_cast<int>(sliderTissues_.size())) return nullptr;
  return &tissueModels_[static_cast<size_t>(sliderTissues_[static_cast<size_t>(index)])];
}

void SoPCA::appendTissuesOf(const std::vector<std::string>& names, int storedBefore, int trapezoidCount) {
  const bool anyNamed = std::any_of(names.begin(), names.end(), [](const std::string& s) { return !s.empty(); });
  if (!anyNamed && primitiveTissues.getNum() == 0) return; // unnamed TFs keep the list empty
  // Older TFs saved before names were kept (or read from a file without them) get "".
  if (primitiveTissues.getNum() != storedBefore * trapezoidCount) {
    primitiveTissues.setNum(0);
    for (int i = 0; i < storedBefore * trapezoidCount; ++i) primitiveTissues.set1Value(i, SbString(""));
  }
  for (const auto& n : names) primitiveTissues.set1Value(primitiveTissues.getNum(), SbString(n.c_str()));
}

void SoPCA::removeTissuesOf(int index, int storedBefore, int trapezoidCount) {
  if (primitiveTissues.getNum() == storedBefore * trapezoidCount && trapezoidCount > 0)
    primitiveTissues.deleteValues(index * trapezoidCount, trapezoidCount);
  else
    primitiveTissues.setNum(0);
}

void SoPCA::refitTissues(bool keepSliders) {
  Busy busy(this);
  tissueModels_.clear();
  sliderTissues_.clear();
  std::vector<std::string> names;
  std::vector<float> percentagesOfFirst;
  std::vector<float> meanPositions;
  std::string text;
  if (perTissue.getValue()) {
    const int n = numTFs.getValue();
    const std::string problem = storedSetProblem();
    if (!problem.empty()) {
      text = "no tissue models: the stored set is unusable (" + problem + ")";
    } else if (n < 2) {
      text = "no tissue models: " + std::to_string(n) + " stored TF" + (n == 1 ? "" : "s") + ", at least two are needed";
    } else if (primitiveTissues.getNum() == 0) {
      text = "per-tissue models refused: the stored TFs name none of their trapezoids (primitiveTissues is empty)";
    } else {
      std::vector<std::string> tissueList;
      for (int i = 0; i < primitiveTissues.getNum(); ++i) tissueList.push_back(primitiveTissues[i].getString());
      try {
        const float* d = data.getValues(0);
        tissueModels_ = shapetf::fitTissueModels(std::vector<float>(d, d + data.getNum()), n, numParamsPerTF.getValue(),
                                                 tissueList, informationPercentage.getValue(), fittedStride_);
      } catch (const shapetf::Error& e) {
        text = e.what();
      }
    }
    for (size_t t = 0; t < tissueModels_.size(); ++t) {
      const shapetf::TissueModel& m = tissueModels_[t];
      text += (text.empty() ? "" : "; ") + m.tissue + ": ";
      if (m.model.numEigenvectors > 0) {
        sliderTissues_.push_back(static_cast<int>(t));
        names.push_back(m.tissue);
        percentagesOfFirst.push_back(static_cast<float>(m.model.percentages[0]));
        meanPositions.push_back(shapetf::meanSliders(m.model)[0]);
        text += m.model.status;
      } else {
        text += m.model.status + ", no slider";
      }
    }
  }
  tissues.setNum(static_cast<int>(names.size()));
  for (size_t i = 0; i < names.size(); ++i) tissues.set1Value(static_cast<int>(i), SbString(names[i].c_str()));
  setFloatList(tissuePercentages, percentagesOfFirst);
  const std::vector<float> current = floatsOf(tissueSliders);
  const bool fits = keepSliders && current.size() == meanPositions.size() &&
                    std::all_of(current.begin(), current.end(), [](float s) { return s >= 0.0f && s <= 1.0f; });
  if (!fits) setFloatList(tissueSliders, meanPositions);
  appliedTissueSliders_ = floatsOf(tissueSliders);
  tissueStatus.setValue(text.c_str());
}

void SoPCA::writeTissueOutput() {
  Busy busy(this);
  auto refuseTissue = [this](const std::string& message) {
    tissueStatus.setValue(message.c_str());
    SoDebugError::postWarning("SoPCA", "%s", message.c_str());
  };
  const std::vector<float> s = floatsOf(tissueSliders);
  if (!perTissue.getValue()) return refuseTissue("tissueSliders not applied: perTissue is off");
  if (s.size() != sliderTissues_.size())
    return refuseTissue("tissueSliders not applied: " + std::to_string(s.size()) + " values for " +
                        std::to_string(sliderTissues_.size()) + " tissues with a model");
  for (size_t i = 0; i < s.size(); ++i)
    if (!(s[i] >= 0.0f && s[i] <= 1.0f))
      return refuseTissue("tissueSliders not applied: tissueSliders[" + std::to_string(i) + "] " + std::to_string(s[i]) +
                          " is outside [0, 1]");
  std::vector<float> vec;
  std::vector<bool> ramps;
  std::vector<std::string> names;
  std::vector<std::string> problems;
  if (!readDescription(vec, ramps, names, problems))
    return refuseTissue("tissueSliders not applied: no SoTFParams1D is connected to params (nor an SoTFParams2D)");
  if (static_cast<int>(vec.size()) != numParamsPerTF.getValue())
    return refuseTissue("tissueSliders not applied: the description has " + std::to_string(vec.size()) +
                        " parameters, the stored TFs " + std::to_string(numParamsPerTF.getValue()));
  std::vector<std::string> adjustments;
  std::string moved;
  try {
    for (size_t i = 0; i < s.size(); ++i) {
      if (appliedTissueSliders_.size() == s.size() && appliedTissueSliders_[i] == s[i]) continue;
      const shapetf::TissueModel& m = tissueModels_[static_cast<size_t>(sliderTissues_[i])];
      shapetf::applyTissueSlider(m, s[i], ramps, vec, &adjustments);
      moved += (moved.empty() ? "" : ", ") + m.tissue;
    }
  } catch (const shapetf::Error& e) {
    return refuseTissue(std::string("tissueSliders not applied: ") + e.what());
  }
  std::string error;
  if (!writeDescription(vec, error)) return refuseTissue("tissueSliders not applied: " + error);
  appliedTissueSliders_ = s;
  std::string text = moved.empty() ? "tissue sliders unchanged" : "moved " + moved;
  for (const auto& a : adjustments) text += "; " + a;
  tissueStatus.setValue(text.c_str());
}
