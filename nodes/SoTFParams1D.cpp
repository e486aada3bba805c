#include <ShapeTF/nodes/SoTFParams1D.h>

#include <ShapeTF/internal/TFParamsFields.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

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
  ShapeTF::internal::defineUnitsEnum(*this);
  trapezoids.setNum(0);
  trapezoids.setDefault(TRUE);
}

SoTFParams1D::~SoTFParams1D() = default;

int SoTFParams1D::getNumTrapezoids() const { return ShapeTF::internal::countChildren<SoTrapezoid>(*this); }

SoTrapezoid* SoTFParams1D::getTrapezoid(int index) const {
  return ShapeTF::internal::childAt<SoTrapezoid>(*this, index);
}

shapetf::TransferFunction SoTFParams1D::toModel(std::vector<std::string>* problems) const {
  const auto report = [problems](const std::string& s) {
    if (problems) problems->push_back(s);
  };
  shapetf::TransferFunction tf;
  ShapeTF::internal::readChildren<SoTrapezoid>(
      *this, "SoTFParams1D", tf.trapezoids, [](const SoTrapezoid& t) { return t.toModel(); }, report);
  ShapeTF::internal::readSharedFields(*this, "SoTFParams1D", tf, report);
  return tf;
}

void SoTFParams1D::setFromModel(const shapetf::TransferFunction& tf) {
  ShapeTF::internal::writeChildren<SoTrapezoid>(
      *this, tf.trapezoids, [](SoTrapezoid& node, const shapetf::Trapezoid& t) { node.setFromModel(t); });
  ShapeTF::internal::writeSharedFields(*this, tf);
}

std::vector<float> SoTFParams1D::getParameterVector() const {
  return shapetf::parameterVector(toModel());
}

bool SoTFParams1D::setParameterVector(const std::vector<float>& params, std::string* error) {
  shapetf::TransferFunction tf = toModel();
  if (!ShapeTF::internal::applyParameterVector("SoTFParams1D", tf, params, error)) return false;
  for (int i = 0; i < static_cast<int>(tf.trapezoids.size()); ++i) getTrapezoid(i)->setFromModel(tf.trapezoids[i]);
  return true;
}
