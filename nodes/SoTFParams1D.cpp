#include <ShapeTF/nodes/SoTFParams1D.h>

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/internal/TFParamsFields.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

SO_NODE_SOURCE(SoTFParams1D);

void SoTFParams1D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams::initClass();
  SoTrapezoid::initClass();
  SO_NODE_INIT_CLASS(SoTFParams1D, SoTFParams, "SoTFParams");
}

SoTFParams1D::SoTFParams1D() { SO_NODE_CONSTRUCTOR(SoTFParams1D); }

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
  readSharedFields(tf.globalColors, tf.dataMin, tf.dataMax, tf.bitsUsed, problems);
  return tf;
}

void SoTFParams1D::setFromModel(const shapetf::TransferFunction& tf) {
  ShapeTF::internal::writeChildren<SoTrapezoid>(
      *this, tf.trapezoids, [](SoTrapezoid& node, const shapetf::Trapezoid& t) { node.setFromModel(t); });
  writeSharedFields(tf.globalColors, tf.dataMin, tf.dataMax, tf.bitsUsed);
}

int SoTFParams1D::getParametersPerPrimitive() const { return shapetf::Trapezoid::kParameterCount; }

std::vector<float> SoTFParams1D::getParameterVector() const {
  return shapetf::parameterVector(toModel());
}

bool SoTFParams1D::setParameterVector(const std::vector<float>& params, std::string* error) {
  shapetf::TransferFunction tf = toModel();
  if (!ShapeTF::internal::applyParameterVector("SoTFParams1D", tf, params, error)) return false;
  for (int i = 0; i < static_cast<int>(tf.trapezoids.size()); ++i) getTrapezoid(i)->setFromModel(tf.trapezoids[i]);
  return true;
}

std::vector<bool> SoTFParams1D::getRampFlags() const {
  std::vector<bool> ramps;
  for (int i = 0; i < getNumTrapezoids(); ++i) ramps.push_back(getTrapezoid(i)->isSimple.getValue() != FALSE);
  return ramps;
}

shapetf::TransferFunction2D SoTFParams1D::toModel2D(std::vector<std::string>* problems) const {
  return shapetf::toTransferFunction2D(toModel(problems));
}

void SoTFParams1D::setFromModel2D(const shapetf::TransferFunction2D& tf) { setFromModel(shapetf::valueAxis(tf)); }

void SoTFParams1D::setFromModel1D(const shapetf::TransferFunction& tf) { setFromModel(tf); }

std::vector<std::string> SoTFParams1D::check() const {
  std::vector<std::string> out;
  const shapetf::TransferFunction tf = toModel(&out);
  for (const auto& p : shapetf::checkColorBar(tf.globalColors)) out.push_back("SoTFParams1D.globalLUT: " + p);
  // Indices in messages are those of the trapezoids field (skipped entries counted).
  int trapezoid = 0;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    if (!ShapeTF::internal::isChild<SoTrapezoid>(trapezoids[i])) continue;
    for (const auto& v : shapetf::checkTrapezoid(tf.trapezoids[trapezoid]))
      out.push_back("SoTFParams1D.trapezoids[" + std::to_string(i) + "] " + v.field + ": " + v.message);
    ++trapezoid;
  }
  return out;
}

void SoTFParams1D::copyValuesFrom(const SoTFParams& source) {
  setFromModel(source.toModel1D());
  if (units.getValue() != source.units.getValue()) units.setValue(source.units.getValue());
}

std::string SoTFParams1D::describeKind() const { return "a 1D TF: `shapetf convert --to 2d` makes a 2D one"; }
