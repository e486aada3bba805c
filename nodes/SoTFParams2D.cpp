#include <ShapeTF/nodes/SoTFParams2D.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <sstream>

SO_NODE_SOURCE(SoTFParams2D);

namespace {

std::string format(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

} // namespace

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
  SO_NODE_DEFINE_ENUM_VALUE(Units, HOUNSFIELD);
  SO_NODE_DEFINE_ENUM_VALUE(Units, NORMALIZED);
  SO_NODE_DEFINE_ENUM_VALUE(Units, SCALAR);
  SO_NODE_SET_SF_ENUM_TYPE(units, Units);
  SO_NODE_DEFINE_ENUM_VALUE(GradientUnits, HOUNSFIELD_PER_MM);
  SO_NODE_DEFINE_ENUM_VALUE(GradientUnits, NORMALIZED_GRADIENT);
  SO_NODE_SET_SF_ENUM_TYPE(gradientUnits, GradientUnits);
  trapezoids.setNum(0);
  trapezoids.setDefault(TRUE);
}

SoTFParams2D::~SoTFParams2D() = default;

int SoTFParams2D::getNumTrapezoids() const {
  int count = 0;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    if (trapezoids[i] && trapezoids[i]->isOfType(SoTrapezoid2D::getClassTypeId())) ++count;
  }
  return count;
}

SoTrapezoid2D* SoTFParams2D::getTrapezoid(int index) const {
  if (index < 0) return nullptr;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    SoNode* n = trapezoids[i];
    if (!n || !n->isOfType(SoTrapezoid2D::getClassTypeId())) continue;
    if (index-- == 0) return static_cast<SoTrapezoid2D*>(n);
  }
  return nullptr;
}

shapetf::TransferFunction2D SoTFParams2D::toModel(std::vector<std::string>* problems) const {
  auto report = [problems](const std::string& s) {
    if (problems) problems->push_back(s);
  };
  shapetf::TransferFunction2D tf;
  for (int i = 0; i < trapezoids.getNum(); ++i) {
    SoNode* n = trapezoids[i];
    if (n && n->isOfType(SoTrapezoid2D::getClassTypeId())) {
      tf.primitives.push_back(static_cast<SoTrapezoid2D*>(n)->toModel2D());
    } else {
      report("SoTFParams2D.trapezoids[" + std::to_string(i) + "] is " +
             (n ? std::string(n->getTypeId().getName().getString()) : std::string("NULL")) +
             ", not an SoTrapezoid2D: skipped");
    }
  }
  if (SoNode* g = globalLUT.getValue()) {
    if (g->isOfType(SoGlobalLUT::getClassTypeId())) {
      tf.globalColors = static_cast<SoGlobalLUT*>(g)->toModel();
    } else {
      report(std::string("SoTFParams2D.globalLUT is ") + g->getTypeId().getName().getString() +
             ", not an SoGlobalLUT: ignored");
    }
  }
  const SbVec2f range = dataRange.getValue();
  if (std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1]) {
    tf.dataMin = range[0];
    tf.dataMax = range[1];
  } else {
    report("SoTFParams2D.dataRange " + format(range[0]) + " " + format(range[1]) +
           " is not a finite range with min < max: using -1024 3072");
  }
  const int bits = bitsUsed.getValue();
  if (bits >= 1 && bits <= 16) {
    tf.bitsUsed = bits;
  } else {
    report("SoTFParams2D.bitsUsed " + std::to_string(bits) + " is outside [1, 16]: using 12");
  }
  const SbVec2f gradient = gradientRange.getValue();
  const std::string problem = shapetf::checkGradientRange(gradient[0], gradient[1]);
  if (problem.empty()) {
    tf.gradientMin = gradient[0];
    tf.gradientMax = gradient[1];
  } else {
    report("SoTFParams2D.gradientRange: " + problem + ": using " + format(shapetf::kDefaultGradientMin) + " " +
           format(shapetf::kDefaultGradientMax));
  }
  return tf;
}

void SoTFParams2D::setFromModel(const shapetf::TransferFunction2D& tf) {
  const int count = static_cast<int>(tf.primitives.size());
  const bool inPlace = getNumTrapezoids() == count && trapezoids.getNum() == count;
  if (inPlace) {
    for (int i = 0; i < count; ++i) getTrapezoid(i)->setFromModel2D(tf.primitives[i]);
  } else {
    trapezoids.setNum(0);
    for (const auto& t : tf.primitives) {
      SoTrapezoid2D* node = new SoTrapezoid2D;
      node->setFromModel2D(t);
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
    SoNode* n = trapezoids[i];
    if (!n || !n->isOfType(SoTrapezoid2D::getClassTypeId())) continue;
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
  try {
    shapetf::setParameterVector(tf, params);
  } catch (const shapetf::Error& e) {
    if (error) *error = std::string("SoTFParams2D: ") + e.what();
    return false;
  }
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
