// SoPCA's commands: the triggers and the output TF (the actions documented in SoPCA.h under
// "Slider and action fields"), kept apart from SoPCA.cpp, which fits the model and keeps the
// fields; same class. Each runs from the field sensor of the field that changed (react()).
#include <ShapeTF/nodes/SoPCA.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/internal/PcaFieldValues.h>

#include <algorithm>
#include <string>
#include <vector>

using ShapeTF::internal::getFloats;
using ShapeTF::internal::joinSentences;
using ShapeTF::internal::setFloats;

void SoPCA::react(const SoField* f) {
  // A description of the other dimension connected since the last fit: refit with its stride first.
  if (f != &data && f != &numTFs && f != &numParamsPerTF && f != &tfNames) followStride();
  if (f == &save) doSave();
  else if (f == &clearAll) doClearAll();
  else if (f == &remove) doRemove();
  else if (f == &rename) doRename();
  else if (f == &applySaved) doApplySaved();
  else if (f == &perform) writeOutput();
  else if (f == &sliders) {
    if (model_.numEigenvectors > 0) writeOutput();
  } else if (f == &informationPercentage) reselect();
  else if (f == &data || f == &numTFs || f == &numParamsPerTF || f == &tfNames) refit(true, false);
  else if (f == &tissueSliders) writeTissueOutput();
  else if (f == &perTissue || f == &primitiveTissues) refitTissues(true);
}

void SoPCA::doSave() {
  std::vector<float> vec;
  std::vector<bool> ramps;
  std::vector<std::string> names;
  std::vector<std::string> problems;
  if (!readDescription(vec, ramps, names, problems)) {
    refuse("save refused: " + joinSentences(problems));
    return;
  }
  if (!problems.empty()) {
    refuse("save refused: the connected description is not valid (" + joinSentences(problems) + ")");
    return;
  }
  const std::string setProblem = storedSetProblem();
  if (!setProblem.empty()) {
    refuse("save refused: the stored set is unusable (" + setProblem + ")");
    return;
  }
  const int stride = getParametersPerPrimitive();
  const int n = numTFs.getValue();
  const int count = static_cast<int>(vec.size());
  if (n > 0 && count != numParamsPerTF.getValue()) {
    if (stride == 5) {
      refuse("save refused: the description has " + std::to_string(count) + " parameters (" +
             std::to_string(count / 5) + " trapezoids), the stored TFs have " +
             std::to_string(numParamsPerTF.getValue()));
    } else {
      refuse("save refused: the connected SoTFParams2D has " + std::to_string(count) + " parameters (" +
             std::to_string(count / stride) + " primitives x 9), numParamsPerTF of the stored TFs is " +
             std::to_string(numParamsPerTF.getValue()));
    }
    return;
  }
  for (int j = 0; j < n; ++j) {
    if (std::equal(vec.begin(), vec.end(), data.getValues(j * count))) {
      refuse("save refused: an identical TF is stored as \"" + std::string(tfNames[j].getString()) + "\"");
      return;
    }
  }
  std::string name;
  for (int k = 1;; ++k) {
    name = "TF " + std::to_string(k);
    if (tfNames.find(SbString(name.c_str())) < 0) break;
  }
  {
    Busy busy(this);
    appendTissuesOf(names, n, count / stride);
    data.setValues(n * count, count, vec.data());
    tfNames.set1Value(n, SbString(name.c_str()));
    numParamsPerTF.setValue(count);
    numTFs.setValue(n + 1);
  }
  refit(false, false);
  Busy busy(this);
  status.setValue(("saved \"" + name + "\"; " + model_.status).c_str());
}

void SoPCA::doClearAll() {
  {
    Busy busy(this);
    data.setNum(0);
    tfNames.setNum(0);
    primitiveTissues.setNum(0);
    numTFs.setValue(0);
    numParamsPerTF.setValue(0);
  }
  refit(false, false);
}

void SoPCA::doRemove() {
  const int i = selected.getValue();
  const int n = numTFs.getValue();
  const std::string problem = storedSetProblem();
  if (!problem.empty()) return refuse("remove refused: the stored set is unusable (" + problem + ")");
  if (i < 0 || i >= n)
    return refuse("remove refused: selected " + std::to_string(i) + " is not a stored TF (0.." + std::to_string(n - 1) + ")");
  const std::string name = tfNames[i].getString();
  {
    Busy busy(this);
    const int p = numParamsPerTF.getValue();
    removeTissuesOf(i, n, p / getParametersPerPrimitive());
    data.deleteValues(i * p, p);
    tfNames.deleteValues(i, 1);
    numTFs.setValue(n - 1);
    if (n - 1 == 0) numParamsPerTF.setValue(0);
  }
  refit(false, false);
  Busy busy(this);
  status.setValue(("removed \"" + name + "\"; " + model_.status).c_str());
}

void SoPCA::doRename() {
  const int i = selected.getValue();
  const int n = numTFs.getValue();
  const std::string name = newName.getValue().getString();
  if (i < 0 || i >= n || tfNames.getNum() != n)
    return refuse("rename refused: selected " + std::to_string(i) + " is not a stored TF");
  if (name.empty()) return refuse("rename refused: newName is empty");
  const int used = tfNames.find(SbString(name.c_str()));
  if (used >= 0 && used != i) return refuse("rename refused: \"" + name + "\" is already the name of TF " + std::to_string(used));
  Busy busy(this);
  const std::string old = tfNames[i].getString();
  tfNames.set1Value(i, SbString(name.c_str()));
  status.setValue(("renamed \"" + old + "\" to \"" + name + "\"").c_str());
}

void SoPCA::doApplySaved() {
  const int i = selected.getValue();
  const std::vector<float> tf = getStoredTF(i);
  if (tf.empty()) return refuse("applySaved refused: selected " + std::to_string(i) + " is not a usable stored TF");
  std::string error;
  Busy busy(this);
  if (!writeDescription(tf, error)) return refuse("applySaved refused: " + error);
  status.setValue(("applied \"" + std::string(tfNames[i].getString()) + "\"").c_str());
}

void SoPCA::writeOutput() {
  if (!connectedDescription())
    return refuse("output not written: no SoTFParams1D is connected to params (nor an SoTFParams2D)");
  const std::vector<bool> ramps = descriptionRamps();
  shapetf::PcaOutput out;
  try {
    out = shapetf::pcaOutput(model_, getFloats(sliders), ramps);
  } catch (const shapetf::Error& e) {
    return refuse(std::string("output not written: ") + e.what());
  }
  Busy busy(this);
  std::string error;
  if (!writeDescription(out.parameters, error)) return refuse("output not written: " + error);
  setFloats(finalDataAdjust, out.coefficients);
  std::string text = "output written";
  if (!out.adjustments.empty()) text += " (" + joinSentences(out.adjustments) + ")";
  status.setValue(text.c_str());
}
