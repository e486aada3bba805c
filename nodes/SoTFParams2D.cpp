#include <ShapeTF/nodes/SoTFParams2D.h>

#include <ShapeTF/internal/TFParamsFields.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

SO_NODE_SOURCE(SoTFParams2D);

void SoTFParams2D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTrapezoid2D::initClass();
  SoGlobalLUT::initClass();
  SO_NODE_INIT_CLASS(SoTFParams2D, SoNode, "Node");
}

SoTFParams2D::SoTFParams2D() {
  SO_NODE_CONSTRUCTOR(SoTFParams2D);
  const shapetf::TransferFunction2D d;
  SO_NODE_ADD_FIELD(trapezoids, (nullptr));
  SO_NODE_ADD_FIELD(globalLUT, (nullptr));
  SO_NODE_ADD_FIELD(dataRange, (SbVec2f(d.dataMin, d.dataMax)));
  SO_NODE_ADD_FIELD(bitsUsed, (d.bitsUsed));
  SO_NODE_ADD_FIELD(units, (HOUNSFIELD));
  SO_NODE_ADD_FIELD(gradientRange, (SbVec2f(d.gradientMin, d.gradientMax)));
  SO_NODE_ADD_FIELD(gradientUnits, (HOUNSFIELD_PER_MM));
  ShapeTF::internal::defineUnitsEnum(*this);
  SO_NODE_DEFINE_ENUM_VALUE(GradientUnits, HOUNSFIELD_PER_MM);
  SO_NODE_DEFINE_ENUM_VALUE(GradientUnits, NORMALIZED_GRADIENT);
  SO_NODE_SET_SF_ENUM_TYPE(gradientUnits, GradientUnits);
  trapezoids.setNum(0);
  trapezoids.setDefault(TRUE);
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
  ShapeTF::internal::readSharedFields(*this, "SoTFParams2D", tf, report);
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
  ShapeTF::internal::writeSharedFields(*this, tf);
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

SoTFParams2D* SoTFParams2D::readFile(const std::string& path, std::string* error) {
  auto fail = [error](const std::string& message) -> SoTFParams2D* {
    if (error) *error = message;
    return nullptr;
  };
  std::string readError;
  SoSeparator* root = ShapeTF::readIvFile(path, &readError);
  if (!root) return fail(readError);
  root->ref();
  SoNode* found = ShapeTF::findFirstNode(root, SoTFParams2D::getClassTypeId());
  if (!found) {
    const bool oneD = ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()) != nullptr;
    root->unref();
    return fail(path + ": holds no SoTFParams2D node" +
                (oneD ? std::string(" (it holds an SoTFParams1D, a 1D TF: `shapetf convert --to 2d` makes a 2D one)")
                      : std::string()));
  }
  auto* params = static_cast<SoTFParams2D*>(found);
  const std::vector<std::string> problems = params->check();
  if (!problems.empty()) {
    root->unref();
    std::string message = path + ": ";
    for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : "") + problems[i];
    return fail(message);
  }
  params->ref();
  root->unref();
  return params;
}

bool SoTFParams2D::loadFile(const std::string& path, std::string* error) {
  SoTFParams2D* read = readFile(path, error);
  if (!read) return false;
  setFromModel(read->toModel());
  units.setValue(read->units.getValue());
  gradientUnits.setValue(read->gradientUnits.getValue());
  read->unref();
  return true;
}
