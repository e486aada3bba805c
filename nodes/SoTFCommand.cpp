#include <ShapeTF/nodes/SoTFCommand.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/ModelConstraint.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/TfCommand.h>
#include <ShapeTF/core/TfCommandEffect.h>
#include <ShapeTF/core/TissueVocabulary.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/sensors/SoFieldSensor.h>

#include <cstdio>

SO_NODE_SOURCE(SoTFCommand);

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::vector<bool> rampsOf(const shapetf::TransferFunction& tf) {
  std::vector<bool> out;
  for (const auto& t : tf.trapezoids) out.push_back(t.isSimple);
  return out;
}

} // namespace

void SoTFCommand::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams1D::initClass();
  SoPCA::initClass();
  SO_NODE_INIT_CLASS(SoTFCommand, SoNode, "Node");
}

SoTFCommand::SoTFCommand() {
  SO_NODE_CONSTRUCTOR(SoTFCommand);
  SO_NODE_ADD_FIELD(params, (nullptr));
  SO_NODE_ADD_FIELD(command, (""));
  SO_NODE_ADD_FIELD(pca, (nullptr));
  SO_NODE_ADD_FIELD(constrain, (FALSE));
  SO_NODE_ADD_FIELD(vocabulary, (""));
  SO_NODE_ADD_FIELD(status, (""));
  SO_NODE_ADD_FIELD(accepted, (FALSE));
  SO_NODE_ADD_FIELD(unconstrainedDistance, (0.0f));
  SO_NODE_ADD_FIELD(constrainedDistance, (0.0f));
  SO_NODE_ADD_FIELD(constraintMove, (0.0f));
  sensor_ = std::make_unique<SoFieldSensor>(&SoTFCommand::commandChanged, this);
  sensor_->attach(&command);
}

SoTFCommand::~SoTFCommand() {
  sensor_->detach();
  if (snapshotOf_) snapshotOf_->unref();
}

void SoTFCommand::commandChanged(void* data, SoSensor*) {
  auto* self = static_cast<SoTFCommand*>(data);
  const std::string text = self->command.getValue().getString();
  if (!text.empty()) self->apply(text);
}

void SoTFCommand::finish(bool ok, const std::string& message) {
  if (accepted.getValue() != (ok ? TRUE : FALSE)) accepted.setValue(ok ? TRUE : FALSE);
  status.setValue(message.c_str());
}

bool SoTFCommand::apply(const std::string& text) {
  unconstrainedDistance.setValue(0.0f);
  constrainedDistance.setValue(0.0f);
  constraintMove.setValue(0.0f);
  SoNode* node = params.getValue();
  if (!node || !node->isOfType(SoTFParams1D::getClassTypeId())) {
    finish(false, "\"" + text + "\" not applied: " +
                      (node ? std::string("params holds a ") + node->getTypeId().getName().getString() + ", not an SoTFParams1D"
                            : std::string("no SoTFParams1D is connected to params")));
    return false;
  }
  auto* description = static_cast<SoTFParams1D*>(node);
  shapetf::TissueVocabulary words;
  try {
    const std::string path = vocabulary.getValue().getString();
    words = path.empty() ? shapetf::TissueVocabulary::builtIn() : shapetf::TissueVocabulary::fromFile(path);
  } catch (const shapetf::Error& e) {
    finish(false, "\"" + text + "\" not applied: vocabulary " + e.what());
    return false;
  }
  const shapetf::TransferFunction tf = description->toModel();
  for (const auto& name : shapetf::tissueNames(tf)) words.addTissue(name);
  const shapetf::TfParseResult parsed = shapetf::parseTfCommand(text, words);
  if (!parsed.ok) {
    finish(false, "\"" + text + "\" changed nothing: " + parsed.error + ". Understood are " +
                      shapetf::describeTfGrammar(words));
    return false;
  }
  if (snapshotOf_ != node) {
    if (snapshotOf_) snapshotOf_->unref();
    snapshotOf_ = node;
    snapshotOf_->ref();
    snapshot_ = tf;
  }
  SoPCA* model = pca.getValue() && pca.getValue()->isOfType(SoPCA::getClassTypeId()) ? static_cast<SoPCA*>(pca.getValue()) : nullptr;
  const shapetf::PcaModel* m = model && model->getModel().numEigenvectors > 0 ? &model->getModel() : nullptr;
  if (m && m->numParams != static_cast<int>(tf.trapezoids.size()) * shapetf::Trapezoid::kParameterCount) {
    finish(false, "\"" + text + "\" not applied: the SoPCA model has " + std::to_string(m->numParams) +
                      " parameters, the description " + std::to_string(tf.trapezoids.size() * 5));
    return false;
  }
  if (constrain.getValue() && !m) {
    finish(false, "\"" + text + "\" not applied: constrain is on but pca holds no model with components" +
                      (model ? " (" + std::string(model->status.getValue().getString()) + ")" : std::string()));
    return false;
  }
  shapetf::TransferFunction target = snapshot_;
  std::string resetNote;
  if (m && parsed.command.verb == shapetf::TfVerb::Reset) {
    target = tf;
    std::vector<std::string> adjustments;
    const std::vector<float> meanParams = shapetf::reconstructFromCoefficients(*m, {}, rampsOf(tf), &adjustments);
    shapetf::setParameterVector(target, meanParams);
    for (auto& t : target.trapezoids) t.active = true;
    resetNote = " (to the model mean)";
  }
  shapetf::TfCommandResult result = shapetf::applyTfCommand(tf, parsed.command, &target);
  if (!result.ok) {
    finish(false, "\"" + text + "\" changed nothing: " + result.message + ". Understood are " +
                      shapetf::describeTfGrammar(words));
    return false;
  }
  std::string message = result.message + resetNote;
  if (constrain.getValue()) {
    try {
      const shapetf::ModelConstraint c =
          shapetf::constrainToModel(*m, shapetf::parameterVector(result.tf), rampsOf(result.tf));
      shapetf::setParameterVector(result.tf, c.parameters);
      unconstrainedDistance.setValue(static_cast<float>(c.distanceBefore));
      constrainedDistance.setValue(static_cast<float>(c.distanceAfter));
      constraintMove.setValue(static_cast<float>(c.moved));
      message += "; constrained to the model: distance to its subspace " + number(c.distanceBefore) + " -> " +
                 number(c.distanceAfter) + ", moved " + number(c.moved);
      for (const auto& a : c.adjustments) message += "; " + a;
    } catch (const shapetf::Error& e) {
      finish(false, "\"" + text + "\" not applied: " + e.what());
      return false;
    }
  }
  description->setFromModel(result.tf);
  finish(true, message);
  return true;
}

SbBool SoTFCommand::readInstance(SoInput* in, unsigned short flags) {
  const SbBool ok = SoNode::readInstance(in, flags);
  sensor_->unschedule(); // a command stored in a file is not run again on reading
  return ok;
}

void SoTFCommand::copyContents(const SoFieldContainer* from, SbBool copyConnections) {
  SoNode::copyContents(from, copyConnections);
  sensor_->unschedule();
}
