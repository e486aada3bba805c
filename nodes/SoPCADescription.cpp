// SoPCA's access to its connected description, an SoTFParams1D (five parameters per trapezoid) or
// an SoTFParams2D (nine per primitive), kept apart from SoPCA.cpp so that the commands and the
// per-tissue code read and write either kind the same way; same class.
#include <ShapeTF/nodes/SoPCA.h>

#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

SoTFParams1D* SoPCA::connectedParams() const {
  SoNode* n = params.getValue();
  return n && n->isOfType(SoTFParams1D::getClassTypeId()) ? static_cast<SoTFParams1D*>(n) : nullptr;
}

SoTFParams2D* SoPCA::connectedParams2D() const {
  SoNode* n = params.getValue();
  return n && n->isOfType(SoTFParams2D::getClassTypeId()) ? static_cast<SoTFParams2D*>(n) : nullptr;
}

int SoPCA::getParametersPerPrimitive() const {
  if (connectedParams2D()) return shapetf::Trapezoid2D::kParameterCount;
  if (connectedParams()) return shapetf::Trapezoid::kParameterCount;
  // No description to ask: a stored set that only nine-per-primitive vectors explain is 2D.
  const int p = numParamsPerTF.getValue();
  if (p > 0 && p % shapetf::Trapezoid2D::kParameterCount == 0 && p % shapetf::Trapezoid::kParameterCount != 0)
    return shapetf::Trapezoid2D::kParameterCount;
  return shapetf::Trapezoid::kParameterCount;
}

std::string SoPCA::descriptionKind() const { return connectedParams2D() ? "SoTFParams2D" : "SoTFParams1D"; }

std::vector<bool> SoPCA::descriptionRamps() const {
  std::vector<bool> ramps;
  if (SoTFParams2D* p = connectedParams2D()) {
    for (int i = 0; i < p->getNumTrapezoids(); ++i) {
      ramps.push_back(p->getTrapezoid(i)->isSimple.getValue() != FALSE);
      ramps.push_back(p->getTrapezoid(i)->gradientIsSimple.getValue() != FALSE);
    }
  } else if (SoTFParams1D* p = connectedParams()) {
    for (int i = 0; i < p->getNumTrapezoids(); ++i) ramps.push_back(p->getTrapezoid(i)->isSimple.getValue() != FALSE);
  }
  return ramps;
}

bool SoPCA::readDescription(std::vector<float>& vec, std::vector<bool>& ramps, std::vector<std::string>& tissueNames,
                            std::vector<std::string>& problems) const {
  ramps = descriptionRamps();
  if (SoTFParams2D* p = connectedParams2D()) {
    const shapetf::TransferFunction2D tf = p->toModel(&problems);
    if (tf.primitives.empty()) problems.push_back("the description has no primitives");
    for (size_t i = 0; i < tf.primitives.size(); ++i) {
      const auto v = shapetf::checkTrapezoid2D(tf.primitives[i]);
      if (!v.empty()) problems.push_back("primitive " + std::to_string(i) + ": " + shapetf::describeViolations(v));
    }
    vec = shapetf::parameterVector(tf);
    tissueNames = shapetf::primitiveTissues(tf);
    return true;
  }
  if (SoTFParams1D* p = connectedParams()) {
    const shapetf::TransferFunction tf = p->toModel(&problems);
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
  if (SoTFParams2D* p = connectedParams2D()) return p->setParameterVector(vec, &error);
  if (SoTFParams1D* p = connectedParams()) return p->setParameterVector(vec, &error);
  error = "no SoTFParams1D is connected to params (nor an SoTFParams2D)";
  return false;
}

void SoPCA::followStride() {
  if (fittedStride_ != getParametersPerPrimitive()) refit(true, false);
}
