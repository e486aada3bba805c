#include <ShapeTF/nodes/SoTFParams1D.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <cmath>

SO_NODE_SOURCE(SoTFParams1D);

void SoTFParams1D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTrapezoid::initClass();
  SoGlobalLUT::initClass();
  SO_NODE_INIT_CLASS(SoTFParams1D, SoNode, "Node");
}

SoTFParams1D::SoTFParams1D() {
  SO_NODE_CONSTRUCTOR(SoTFParams1D);
  const shapetf::TransferFunction d;
  SO_NODE_ADD_FIELD(trapezoids, (nullptr));
  SO_NODE_ADD_FIELD(globalLUT, (nullptr));
  SO_NODE_ADD_FIELD(dataRange, (SbVec2f(d.dataMin, d.dataMax)));
  SO_NODE_ADD_FIELD(bitsUsed, (d.bitsUsed));
  SO_NODE_ADD_FIELD(units, (HOUNSFIELD));
  SO_NODE_DEFINE_ENUM_VALUE(Units, HOUNSFIELD);
  SO_NODE_DEFINE_ENUM_VALUE(Units, NORMALIZED);
  SO_NODE_DEFINE_ENUM_VALUE(Units, SCALAR);
  SO_NODE_SET_SF_ENUM_TYPE(units, Units);
  trapezoids.setNum(0);
  trapezoids.setDefault(TRUE);
}

SoTFParams1D::~SoTFParams1D() = default;

int SoTFParams1D::getNumTrapezoids() const {
  int count = 0;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    if (trapezoids[i] && trapezoids[i]->isOfType(SoTrapezoid::getClassTypeId())) ++count;
  }
  return count;
}

SoTrapezoid* SoTFParams1D::getTrapezoid(int index) const {
  if (index < 0) return nullptr;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    SoNode* n = trapezoids[i];
    if (!n || !n->isOfType(SoTrapezoid::getClassTypeId())) continue;
    if (index-- == 0) return static_cast<SoTrapezoid*>(n);
  }
  return nullptr;
}

shapetf::TransferFunction SoTFParams1D::toModel(std::vector<std::string>* problems) const {
  auto report = [problems](const std::string& s) {
    if (problems) problems->push_back(s);
  };
  shapetf::TransferFunction tf;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    SoNode* n = trapezoids[i];
    if (n && n->isOfType(SoTrapezoid::getClassTypeId())) {
      tf.trapezoids.push_back(static_cast<SoTrapezoid*>(n)->toModel());
    } else {
      report("SoTFParams1D.trapezoids[" + std::to_string(i) + "] is " +
             (n ? std::string(n->getTypeId().getName().getString()) : std::string("NULL")) +
             ", not an SoTrapezoid: skipped");
    }
  }
  if (SoNode* g = globalLUT.getValue()) {
    if (g->isOfType(SoGlobalLUT::getClassTypeId())) {
      tf.globalColors = static_cast<SoGlobalLUT*>(g)->toModel();
    } else {
      report(std::string("SoTFParams1D.globalLUT is ") + g->getTypeId().getName().getString() +
             ", not an SoGlobalLUT: ignored");
    }
  }
  const SbVec2f range = dataRange.getValue();
  if (std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1]) {
    tf.dataMin = range[0];
    tf.dataMax = range[1];
  } else {
    report("SoTFParams1D.dataRange (" + std::to_string(range[0]) + ", " + std::to_string(range[1]) +
           ") is not a finite range with min < max: using -1024 3072");
  }
  const int bits = bitsUsed.getValue();
  if (bits >= 1 && bits <= 16) {
    tf.bitsUsed = bits;
  } else {
    report("SoTFParams1D.bitsUsed " + std::to_string(bits) + " is outside [1, 16]: using 12");
  }
  return tf;
}

void SoTFParams1D::setFromModel(const shapetf::TransferFunction& tf) {
  const int count = static_cast<int>(tf.trapezoids.size());
  const bool inPlace = getNumTrapezoids() == count && trapezoids.getNum() == count;
  if (inPlace) {
    for (int i = 0; i < count; ++i) getTrapezoid(i)->setFromModel(tf.trapezoids[i]);
  } else {
    trapezoids.setNum(0);
    for (const auto& t : tf.trapezoids) {
      SoTrapezoid* node = new SoTrapezoid;
      node->setFromModel(t);
      trapezoids.set1Value(trapezoids.getNum(), node);
    }
  }
  if (tf.globalColors.positions.empty() && tf.globalColors.colors.empty()) {
    if (globalLUT.getValue()) globalLUT.setValue(nullptr);
  } else {
    SoNode* g = globalLUT.getValue();
    if (!g || !g->isOfType(SoGlobalLUT::getClassTypeId())) {
      g = new SoGlobalLUT;
      globalLUT.setValue(g);
    }
    static_cast<SoGlobalLUT*>(g)->setFromModel(tf.globalColors);
  }
  if (dataRange.getValue() != SbVec2f(tf.dataMin, tf.dataMax)) dataRange.setValue(tf.dataMin, tf.dataMax);
  if (bitsUsed.getValue() != tf.bitsUsed) bitsUsed.setValue(tf.bitsUsed);
}

std::vector<float> SoTFParams1D::getParameterVector() const {
  return shapetf::parameterVector(toModel());
}

bool SoTFParams1D::setParameterVector(const std::vector<float>& params, std::string* error) {
  shapetf::TransferFunction tf = toModel();
  try {
    shapetf::setParameterVector(tf, params);
  } catch (const shapetf::Error& e) {
    if (error) *error = std::string("SoTFParams1D: ") + e.what();
    return false;
  }
  for (int i = 0; i < static_cast<int>(tf.trapezoids.size()); ++i) getTrapezoid(i)->setFromModel(tf.trapezoids[i]);
  return true;
}
