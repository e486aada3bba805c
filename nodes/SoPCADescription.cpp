// SoPCA's access to its connected description, an SoTFParams1D (five parameters per trapezoid) or
// an SoTFParams2D (nine per primitive), kept apart from SoPCA.cpp so that the commands and the
// per-tissue code read and write either kind the same way; same class.
#include <ShapeTF/nodes/SoPCA.h>

#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

SoTFParams* SoPCA::connectedDescription() const {
  SoNode* n = params.getValue();
  return n && n->isOfType(SoTFParams::getClassTypeId()) ? static_cast<SoTFParams*>(n) : nullptr;
}

int SoPCA::getParametersPerPrimitive() const {
  if (const SoTFParams* p = connectedDescription()) return p->getParametersPerPrimitive();
  // No description to ask: a stored set that only nine-per-primitive vectors explain is 2D.
  const int p = numParamsPerTF.getValue();
  if (p > 0 && p % shapetf::Trapezoid2D::kParameterCount == 0 && p % shapetf::Trapezoid::kParameterCount != 0)
    return shapetf::Trapezoid2D::kParameterCount;
  return shapetf::Trapezoid::kParameterCount;
}

std::string SoPCA::descriptionKind() const {
  const SoTFParams* p = connectedDescription();
  return p ? p->getTypeId().getName().getString() : "SoTFParams1D";
}

std::vector<bool> SoPCA::descriptionRamps() const {
  const SoTFParams* p = connectedDescription();
  return p ? p->getRampFlags() : std::vector<bool>{};
}

bool SoPCA::readDescription(std::vector<float>& vec, std::vector<bool>& ramps, std::vector<std::string>& tissueNames,
                            std::vector<std::string>& problems) const {
  ramps = descriptionRamps();
  const SoTFParams* description = connectedDescription();
  // The messages and tissue lists keep each kind's words (trapezoids in 1D, primitives in 2D).
  if (description && description->isOfType(SoTFParams2D::getClassTypeId())) {
    const shapetf::TransferFunction2D tf = static_cast<const SoTFParams2D*>(description)->toModel(&problems);
    if (tf.primitives.empty()) problems.push_back("the description has no primitives");
    for (size_t i = 0; i < tf.primitives.size(); ++i) {
      const auto v = shapetf::checkTrapezoid2D(tf.primitives[i]);
      if (!v.empty()) problems.push_back("primitive " + std::to_string(i) + ": " + shapetf::describeViolations(v));
    }
    vec = shapetf::parameterVector(tf);
    tissueNames = shapetf::primitiveTissues(tf);
    return true;
  }
  if (description) {
    const shapetf::TransferFunction tf = description->toModel1D(&problems);
    if (tf.trapezoids.empty()) problems.push_back("the description has no trapezoids");
    for (size_t i = 0; i < tf.trapezoids.size(); ++i) {
      const auto v = shapetf::checkTrapezoid(tf.trapezoids[i]);
      if (!v.empty()) problems.push_back("trapezoid " + std::to_string(i) + ": " + shapetf::describeViolations(v));
    }
    vec = shapetf::parameterVector(tf);
    tissueNames = shapetf::trapezoidTissues(tf);
    return true;
  }
  problems.push_back(params.getValue() ? "params holds a " + std::string(params.getValue()->getTypeId().getName().getString()) +
                                             ", not an SoTFParams1D or SoTFParams2D"
                                       : "no SoTFParams1D is connected to params (nor an SoTFParams2D)");
  return false;
}

bool SoPCA::writeDescription(const std::vector<float>& vec, std::string& error) {
  if (SoTFParams* p = connectedDescription()) return p->setParameterVector(vec, &error);
  error = "no SoTFParams1D is connected to params (nor an SoTFParams2D)";
  return false;
}

void SoPCA::followStride() {
  if (fittedStride_ != getParametersPerPrimitive()) refit(true, false);
}
