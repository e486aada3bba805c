#include <ShapeTF/nodes/SoPCA.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/internal/PcaFieldValues.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/sensors/SoFieldSensor.h>

#include <algorithm>
#include <cmath>
#include <memory>

SO_NODE_SOURCE(SoPCA);

using ShapeTF::internal::getFloats;
using ShapeTF::internal::setFloats;

namespace {

void makeEmptyDefault(SoMFFloat& field) {
  field.setNum(0);
  field.setDefault(TRUE);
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
  SoTFParams2D::initClass();
  SO_NODE_INIT_CLASS(SoPCA, SoNode, "Node");
}

SoPCA::SoPCA() {
  SO_NODE_CONSTRUCTOR(SoPCA);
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
  // After the defaults above: emptying the multi-value fields notifies, which is no user action.
  watchFields();
}

SoPCA::~SoPCA() = default;

void SoPCA::refuse(const std::string& message) {
  Busy busy(this);
  status.setValue(message.c_str());
  SoDebugError::postWarning("SoPCA", "%s", message.c_str());
}

std::string SoPCA::storedSetProblem() const {
  const int n = numTFs.getValue();
  const int p = numParamsPerTF.getValue();
  if (n < 0 || p < 0) return "numTFs " + std::to_string(n) + " or numParamsPerTF " + std::to_string(p) + " is negative";
  const int stride = getParametersPerPrimitive();
  if (n > 0 && (p == 0 || p % stride != 0)) {
    if (stride == 5)
      return "numParamsPerTF " + std::to_string(p) + " is not a positive multiple of 5 (five per trapezoid)";
    return "numParamsPerTF " + std::to_string(p) + " is not a positive multiple of 9 (nine per primitive" +
           (connectedDescription() ? " of the connected " + descriptionKind() + ")" : std::string(")"));
  }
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
  fittedStride_ = getParametersPerPrimitive();
  model_ = shapetf::PcaModel();
  model_.stride = fittedStride_;
  if (problem.empty()) {
    try {
      model_ = shapetf::fitPcaModel(getFloats(data), numTFs.getValue(), numParamsPerTF.getValue(),
                                    informationPercentage.getValue(), fittedStride_);
    } catch (const shapetf::Error& e) {
      model_ = shapetf::PcaModel();
      model_.stride = fittedStride_;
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

void SoPCA::watchFields() {
  for (SoField* f : std::initializer_list<SoField*>{&save, &clearAll, &remove, &rename, &applySaved, &perform, &sliders,
                                                   &informationPercentage, &data, &numTFs, &numParamsPerTF, &tfNames,
                                                   &tissueSliders, &perTissue, &primitiveTissues}) {
    auto sensor = std::make_unique<SoFieldSensor>(&SoPCA::fieldChanged, this);
    // Immediate: the action has run when the change that caused it returns, main loop or not.
    sensor->setPriority(0);
    sensor->attach(f);
    sensors_.push_back(std::move(sensor));
  }
}

void SoPCA::fieldChanged(void* data, SoSensor* sensor) {
  auto* self = static_cast<SoPCA*>(data);
  SoField* f = static_cast<SoFieldSensor*>(sensor)->getAttachedField();
  if (self->busyDepth_ > 0 || !f) return;
  self->react(f);
  markOutputsDefault(*self);
}

void SoPCA::beginBusy() {
  if (busyDepth_++ > 0) return;
  scheduledBeforeBusy_.resize(sensors_.size());
  for (std::size_t i = 0; i < sensors_.size(); ++i) scheduledBeforeBusy_[i] = sensors_[i]->isScheduled() != FALSE;
}

void SoPCA::endBusy() {
  if (--busyDepth_ > 0) return;
  // Writes made inside a sensor callback (every action runs in one) schedule the sensors of the
  // fields written, to run after that callback returns; they are the node's own, not user actions.
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    const bool before = i < scheduledBeforeBusy_.size() && scheduledBeforeBusy_[i];
    if (!before && sensors_[i]->isScheduled()) sensors_[i]->unschedule();
  }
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
