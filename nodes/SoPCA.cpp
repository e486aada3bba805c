#include <ShapeTF/nodes/SoPCA.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/misc/SoNotification.h>

#include <algorithm>
#include <cmath>
#include <sstream>

SO_NODE_SOURCE(SoPCA);

namespace {

void setFloats(SoMFFloat& field, const std::vector<double>& values) {
  std::vector<float> f(values.begin(), values.end());
  field.setNum(static_cast<int>(f.size()));
  if (!f.empty()) field.setValues(0, static_cast<int>(f.size()), f.data());
}

void setFloats(SoMFFloat& field, const std::vector<float>& values) {
  field.setNum(static_cast<int>(values.size()));
  if (!values.empty()) field.setValues(0, static_cast<int>(values.size()), values.data());
}

std::vector<float> getFloats(const SoMFFloat& field) {
  const float* v = field.getValues(0);
  return std::vector<float>(v, v + field.getNum());
}

void makeEmptyDefault(SoMFFloat& field) {
  field.setNum(0);
  field.setDefault(TRUE);
}

std::string joinSentences(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

void markOutputsDefault(SoPCA& n) {
  // A default field is not written (as SoLoadRaw does with its outputs): files keep the inputs,
  // and reading refits the rest from `data`.
  for (SoField* f : std::initializer_list<SoField*>{
             &n.percentages, &n.numEigenvectors, &n.minHeight, &n.maxHeight, &n.mean, &n.dataAdjust, &n.eigenvalues, &n.eigenvectors,
             &n.featureVector, &n.finalDataMins, &n.finalDataMaxs, &n.finalDataAdjust, &n.status, &n.tissues, &n.tissuePercentages,
             &n.tissueStatus}) {
    f->setDefault(TRUE);
  }
}

} // namespace

void SoPCA::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams1D::initClass();
  SO_NODE_INIT_CLASS(SoPCA, SoNode, "Node");
}

SoPCA::SoPCA() {
  SO_NODE_CONSTRUCTOR(SoPCA);
  Busy busy(this); // emptying the multi-value fields below notifies; that is no user action
  SO_NODE_ADD_FIELD(params, (nullptr));
  SO_NODE_ADD_FIELD(numTFs, (0));
  SO_NODE_ADD_FIELD(numParamsPerTF, (0));
  SO_NODE_ADD_FIELD(informationPercentage, (0.95f));
  SO_NODE_ADD_FIELD(percentages, (0.0f));
  SO_NODE_ADD_FIELD(numEigenvectors, (0));
  SO_NODE_ADD_FIELD(data, (0.0f));
  SO_NODE_ADD_FIELD(minHeight, (0.0f));
  SO_NODE_ADD_FIELD(maxHeight, (1.0f));
  SO_NODE_ADD_FIELD(mean, (0.0f));
  SO_NODE_ADD_FIELD(dataAdjust, (0.0f));
  SO_NODE_ADD_FIELD(eigenvalues, (0.0f));
  SO_NODE_ADD_FIELD(eigenvectors, (0.0f));
  SO_NODE_ADD_FIELD(featureVector, (0.0f));
  SO_NODE_ADD_FIELD(finalDataMins, (0.0f));
  SO_NODE_ADD_FIELD(finalDataMaxs, (0.0f));
  SO_NODE_ADD_FIELD(finalDataAdjust, (0.0f));
  SO_NODE_ADD_FIELD(tfNames, (""));
  SO_NODE_ADD_FIELD(sliders, (0.0f));
  SO_NODE_ADD_FIELD(save, ());
  SO_NODE_ADD_FIELD(clearAll, ());
  SO_NODE_ADD_FIELD(remove, ());
  SO_NODE_ADD_FIELD(rename, ());
  SO_NODE_ADD_FIELD(applySaved, ());
  SO_NODE_ADD_FIELD(perform, ());
  SO_NODE_ADD_FIELD(selected, (0));
  SO_NODE_ADD_FIELD(newName, (""));
  SO_NODE_ADD_FIELD(status, (""));
  SO_NODE_ADD_FIELD(primitiveTissues, (""));
  SO_NODE_ADD_FIELD(perTissue, (FALSE));
  SO_NODE_ADD_FIELD(tissues, (""));
  SO_NODE_ADD_FIELD(tissuePercentages, (0.0f));
  SO_NODE_ADD_FIELD(tissueSliders, (0.0f));
  SO_NODE_ADD_FIELD(tissueStatus, (""));
  for (SoMFFloat* f : {&percentages, &data, &mean, &dataAdjust, &eigenvalues, &eigenvectors, &featureVector,
                       &finalDataMins, &finalDataMaxs, &finalDataAdjust, &sliders, &tissuePercentages,
                       &tissueSliders}) {
    makeEmptyDefault(*f);
  }
  for (SoMFString* f : {&tfNames, &primitiveTissues, &tissues}) {
    f->setNum(0);
    f->setDefault(TRUE);
  }
}

SoPCA::~SoPCA() = default;

SoTFParams1D* SoPCA::connectedParams() const {
  SoNode* n = params.getValue();
  return n && n->isOfType(SoTFParams1D::getClassTypeId()) ? static_cast<SoTFParams1D*>(n) : nullptr;
}

void SoPCA::refuse(const std::string& message) {
  Busy busy(this);
  status.setValue(message.c_str());
  SoDebugError::postWarning("SoPCA", "%s", message.c_str());
}

std::string SoPCA::storedSetProblem() const {
  const int n = numTFs.getValue();
  const int p = numParamsPerTF.getValue();
  if (n < 0 || p < 0) return "numTFs " + std::to_string(n) + " or numParamsPerTF " + std::to_string(p) + " is negative";
  if (n > 0 && (p == 0 || p % 5 != 0))
    return "numParamsPerTF " + std::to_string(p) + " is not a positive multiple of 5 (five per trapezoid)";
  if (static_cast<long>(data.getNum()) != static_cast<long>(n) * p)
    return "data has " + std::to_string(data.getNum()) + " values, numTFs " + std::to_string(n) +
           " x numParamsPerTF " + std::to_string(p) + " needs " + std::to_string(static_cast<long>(n) * p);
  if (tfNames.getNum() != n)
    return "tfNames has " + std::to_string(tfNames.getNum()) + " names for " + std::to_string(n) + " TFs";
  for (int i = 0; i < data.getNum(); ++i)
    if (!std::isfinite(data[i]))
      return "data[" + std::to_string(i) + "] (TF " + std::to_string(i / p + 1) + ", parameter " +
             std::to_string(i % p) + ") is not a finite number";
  return {};
}

std::vector<float> SoPCA::getStoredTF(int index) const {
  const int p = numParamsPerTF.getValue();
  if (index < 0 || index >= numTFs.getValue() || !storedSetProblem().empty()) return {};
  const float* v = data.getValues(index * p);
  return std::vector<float>(v, v + p);
}

void SoPCA::writeModelFields() {
  Busy busy(this);
  const shapetf::PcaModel& m = model_;
  setFloats(mean, m.mean);
  setFloats(dataAdjust, m.dataAdjust);
  setFloats(eigenvalues, m.eigenvalues);
  setFloats(eigenvectors, m.eigenvectors);
  setFloats(percentages, m.percentages);
  minHeight.setValue(static_cast<float>(m.minHeight));
  maxHeight.setValue(static_cast<float>(m.maxHeight));
  numEigenvectors.setValue(m.numEigenvectors);
  setFloats(featureVector, m.featureVector);
  setFloats(finalDataMins, m.finalDataMins);
  setFloats(finalDataMaxs, m.finalDataMaxs);
}

void SoPCA::writeCoefficients() {
  Busy busy(this);
  std::vector<double> v;
  const std::vector<float> s = getFloats(sliders);
  if (static_cast<int>(s.size()) == model_.numEigenvectors) {
    for (int j = 0; j < model_.numEigenvectors; ++j) {
      v.push_back(model_.finalDataMins[j] + s[j] * (model_.finalDataMaxs[j] - model_.finalDataMins[j]));
    }
  }
  setFloats(finalDataAdjust, v);
}

void SoPCA::refit(bool keepSliders, bool warnOnProblem) {
  Busy busy(this);
  const std::string problem = storedSetProblem();
  model_ = shapetf::PcaModel();
  if (problem.empty()) {
    try {
      model_ = shapetf::fitPcaModel(getFloats(data), numTFs.getValue(), numParamsPerTF.getValue(),
                                    informationPercentage.getValue());
    } catch (const shapetf::Error& e) {
      model_ = shapetf::PcaModel();
      model_.status = e.what();
    }
  } else {
    model_.status = "stored set unusable, no model: " + problem;
    if (warnOnProblem) SoDebugError::postWarning("SoPCA", "%s", model_.status.c_str());
  }
  writeModelFields();
  const std::vector<float> current = getFloats(sliders);
  const bool fits = keepSliders && static_cast<int>(current.size()) == model_.numEigenvectors &&
                    std::all_of(current.begin(), current.end(), [](float s) { return s >= 0.0f && s <= 1.0f; });
  if (!fits) setFloats(sliders, shapetf::meanSliders(model_));
  writeCoefficients();
  status.setValue(model_.status.c_str());
  refitTissues(keepSliders);
}

void SoPCA::reselect() {
  Busy busy(this);
  if (model_.numTFs != numTFs.getValue() || !storedSetProblem().empty()) {
    refit(false, false);
    return;
  }
  shapetf::selectComponents(model_, informationPercentage.getValue());
  writeModelFields();
  setFloats(sliders, shapetf::meanSliders(model_));
  writeCoefficients();
  status.setValue(model_.status.c_str());
  refitTissues(false);
}

void SoPCA::doSave() {
  SoTFParams1D* p = connectedParams();
  if (!p) {
    refuse(params.getValue() ? "save refused: params holds a " +
                                   std::string(params.getValue()->getTypeId().getName().getString()) +
                                   ", not an SoTFParams1D"
                             : "save refused: no SoTFParams1D is connected to params");
    return;
  }
  std::vector<std::string> problems;
  const shapetf::TransferFunction tf = p->toModel(&problems);
  if (tf.trapezoids.empty()) problems.push_back("the description has no trapezoids");
  for (size_t i = 0; i < tf.trapezoids.size(); ++i) {
    const auto v = shapetf::checkTrapezoid(tf.trapezoids[i]);
    if (!v.empty()) problems.push_back("trapezoid " + std::to_string(i) + ": " + shapetf::describeViolations(v));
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
  const std::vector<float> vec = shapetf::parameterVector(tf);
  const int n = numTFs.getValue();
  const int count = static_cast<int>(vec.size());
  if (n > 0 && count != numParamsPerTF.getValue()) {
    refuse("save refused: the description has " + std::to_string(count) + " parameters (" +
           std::to_string(tf.trapezoids.size()) + " trapezoids), the stored TFs have " +
           std::to_string(numParamsPerTF.getValue()));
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
    appendTissuesOf(tf, n, count / 5);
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
    removeTissuesOf(i, n, p / 5);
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
  SoTFParams1D* p = connectedParams();
  if (!p) return refuse("applySaved refused: no SoTFParams1D is connected to params");
  std::string error;
  Busy busy(this);
  if (!p->setParameterVector(tf, &error)) return refuse("applySaved refused: " + error);
  status.setValue(("applied \"" + std::string(tfNames[i].getString()) + "\"").c_str());
}

void SoPCA::writeOutput() {
  SoTFParams1D* p = connectedParams();
  if (!p) return refuse("output not written: no SoTFParams1D is connected to params");
  std::vector<bool> ramps;
  for (int i = 0; i < p->getNumTrapezoids(); ++i) ramps.push_back(p->getTrapezoid(i)->isSimple.getValue() != FALSE);
  shapetf::PcaOutput out;
  try {
    out = shapetf::pcaOutput(model_, getFloats(sliders), ramps);
  } catch (const shapetf::Error& e) {
    return refuse(std::string("output not written: ") + e.what());
  }
  Busy busy(this);
  std::string error;
  if (!p->setParameterVector(out.parameters, &error)) return refuse("output not written: " + error);
  setFloats(finalDataAdjust, out.coefficients);
  std::string text = "output written";
  if (!out.adjustments.empty()) text += " (" + joinSentences(out.adjustments) + ")";
  status.setValue(text.c_str());
}

void SoPCA::notify(SoNotList* list) {
  // Read the changed field first: passing the notification on to a single auditor (a node whose
  // SoSFNode field holds this one) appends that auditor's field to the same list.
  const SoField* f = list ? list->getLastField() : nullptr;
  SoNode::notify(list);
  if (busy_ || !f) return;
  react(f);
  markOutputsDefault(*this);
}

void SoPCA::react(const SoField* f) {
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

SbBool SoPCA::readInstance(SoInput* in, unsigned short flags) {
  SbBool ok = FALSE;
  {
    Busy busy(this);
    ok = SoNode::readInstance(in, flags);
  }
  refit(true, true);
  markOutputsDefault(*this);
  return ok;
}

void SoPCA::writeInstance(SoOutput* out) {
  markOutputsDefault(*this);
  SoNode::writeInstance(out);
}

void SoPCA::copyContents(const SoFieldContainer* from, SbBool copyConnections) {
  {
    Busy busy(this);
    SoNode::copyContents(from, copyConnections);
  }
  refit(true, false);
  markOutputsDefault(*this);
}
