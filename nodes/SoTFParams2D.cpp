#include <ShapeTF/nodes/SoTFParams2D.h>

#include <ShapeTF/internal/TFParamsFields.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

SO_NODE_SOURCE(SoTFParams2D);

void SoTFParams2D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams::initClass();
  SoTrapezoid2D::initClass();
  SO_NODE_INIT_CLASS(SoTFParams2D, SoTFParams, "SoTFParams");
}

SoTFParams2D::SoTFParams2D() {
  SO_NODE_CONSTRUCTOR(SoTFParams2D);
  const shapetf::TransferFunction2D d;
  SO_NODE_ADD_FIELD(gradientRange, (SbVec2f(d.gradientMin, d.gradientMax)));
  SO_NODE_ADD_FIELD(gradientUnits, (HOUNSFIELD_PER_MM));
  SO_NODE_DEFINE_ENUM_VALUE(GradientUnits, HOUNSFIELD_PER_MM);
  SO_NODE_DEFINE_ENUM_VALUE(GradientUnits, NORMALIZED_GRADIENT);
  SO_NODE_SET_SF_ENUM_TYPE(gradientUnits, GradientUnits);
}

SoTFParams2D::~SoTFParams2D() = default;

int SoTFParams2D::getNumTrapezoids() const { return ShapeTF::internal::countChildren<SoTrapezoid2D>(*this); }

SoTrapezoid2D* SoTFParams2D::getTrapezoid(int index) const {
  return ShapeTF::internal::childAt<SoTrapezoid2D>(*this, index);
}

shapetf::TransferFunction2D SoTFParams2D::toModel(std::vector<std::string>* problems) const {
  const auto report = [problems](const std::string& s) {
    if (problems) problems->push_back(s);
  };
  shapetf::TransferFunction2D tf;
  ShapeTF::internal::readChildren<SoTrapezoid2D>(
      *this, "SoTFParams2D", tf.primitives, [](const SoTrapezoid2D& t) { return t.toModel2D(); }, report);
  readSharedFields(tf.globalColors, tf.dataMin, tf.dataMax, tf.bitsUsed, problems);
  const SbVec2f gradient = gradientRange.getValue();
  const std::string problem = shapetf::checkGradientRange(gradient[0], gradient[1]);
  if (problem.empty()) {
    tf.gradientMin = gradient[0];
    tf.gradientMax = gradient[1];
  } else {
    using ShapeTF::internal::formatNumber;
    report("SoTFParams2D.gradientRange: " + problem + ": using " + formatNumber(shapetf::kDefaultGradientMin) + " " +
           formatNumber(shapetf::kDefaultGradientMax));
  }
  return tf;
}

void SoTFParams2D::setFromModel(const shapetf::TransferFunction2D& tf) {
  ShapeTF::internal::writeChildren<SoTrapezoid2D>(
      *this, tf.primitives, [](SoTrapezoid2D& node, const shapetf::Trapezoid2D& t) { node.setFromModel2D(t); });
  writeSharedFields(tf.globalColors, tf.dataMin, tf.dataMax, tf.bitsUsed);
  if (gradientRange.getValue() != SbVec2f(tf.gradientMin, tf.gradientMax)) {
    gradientRange.setValue(tf.gradientMin, tf.gradientMax);
  }
}

std::vector<std::string> SoTFParams2D::check() const {
  std::vector<std::string> out;
  const shapetf::TransferFunction2D tf = toModel(&out);
  for (const auto& p : shapetf::checkColorBar(tf.globalColors)) out.push_back("SoTFParams2D.globalLUT: " + p);
  // Indices in messages are those of the trapezoids field (skipped entries counted).
  int primitive = 0;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    if (!ShapeTF::internal::isChild<SoTrapezoid2D>(trapezoids[i])) continue;
    for (const auto& v : shapetf::checkTrapezoid2D(tf.primitives[primitive])) {
      out.push_back("SoTFParams2D.trapezoids[" + std::to_string(i) + "] " + v.field + ": " + v.message);
    }
    ++primitive;
  }
  return out;
}

std::vector<float> SoTFParams2D::getParameterVector() const { return shapetf::parameterVector(toModel()); }

bool SoTFParams2D::setParameterVector(const std::vector<float>& params, std::string* error) {
  shapetf::TransferFunction2D tf = toModel();
  if (!ShapeTF::internal::applyParameterVector("SoTFParams2D", tf, params, error)) return false;
  for (int i = 0; i < static_cast<int>(tf.primitives.size()); ++i) getTrapezoid(i)->setFromModel2D(tf.primitives[i]);
  return true;
}

std::vector<bool> SoTFParams2D::getRampFlags() const {
  std::vector<bool> ramps;
  for (int i = 0; i < getNumTrapezoids(); ++i) {
    ramps.push_back(getTrapezoid(i)->isSimple.getValue() != FALSE);
    ramps.push_back(getTrapezoid(i)->gradientIsSimple.getValue() != FALSE);
  }
  return ramps;
}

int SoTFParams2D::getParametersPerPrimitive() const { return shapetf::Trapezoid2D::kParameterCount; }

shapetf::TransferFunction2D SoTFParams2D::toModel2D(std::vector<std::string>* problems) const {
  return toModel(problems);
}

void SoTFParams2D::setFromModel2D(const shapetf::TransferFunction2D& tf) { setFromModel(tf); }

void SoTFParams2D::setFromModel1D(const shapetf::TransferFunction& tf) {
  const shapetf::TransferFunction2D own = toModel(); // its gradient range, checked
  setFromModel(shapetf::toTransferFunction2D(tf, own.gradientMin, own.gradientMax));
}

void SoTFParams2D::copyValuesFrom(const SoTFParams& source) {
  if (source.isOfType(getClassTypeId())) {
    const auto& other = static_cast<const SoTFParams2D&>(source);
    setFromModel(other.toModel());
    if (gradientUnits.getValue() != other.gradientUnits.getValue()) gradientUnits.setValue(other.gradientUnits.getValue());
  } else {
    setFromModel1D(source.toModel1D());
  }
  if (units.getValue() != source.units.getValue()) units.setValue(source.units.getValue());
}

SoTFParams2D* SoTFParams2D::readFile(const std::string& path, std::string* error) {
  return static_cast<SoTFParams2D*>(SoTFParams::readFile(path, getClassTypeId(), error));
}

std::string SoTFParams2D::describeKind() const { return "a 2D TF"; }
