#include <ShapeTF/nodes/SoTFParams.h>

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/internal/JoinSentences.h>
#include <ShapeTF/internal/TFParamsFields.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>

SO_NODE_ABSTRACT_SOURCE(SoTFParams);

void SoTFParams::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoGlobalLUT::initClass();
  SO_NODE_INIT_ABSTRACT_CLASS(SoTFParams, SoNode, "Node");
}

SoTFParams::SoTFParams() {
  SO_NODE_CONSTRUCTOR(SoTFParams);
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

SoTFParams::~SoTFParams() = default;

shapetf::TransferFunction SoTFParams::toModel1D(std::vector<std::string>* problems) const {
  return shapetf::valueAxis(toModel2D(problems));
}

int SoTFParams::getNumGradientRestricted() const {
  int count = 0;
  for (const auto& p : toModel2D().primitives) {
    const bool whole = p.gradientLowerLeft == 0.0f && p.gradientUpperLeft == 0.0f && p.gradientUpperRight == 1.0f &&
                       p.gradientLowerRight == 1.0f;
    count += whole ? 0 : 1;
  }
  return count;
}

int SoTFParams::getNumInvalidPrimitives() const {
  int count = 0;
  for (const auto& p : toModel2D().primitives) count += shapetf::isValid(p) ? 0 : 1;
  return count;
}

SoTFParams* SoTFParams::readFile(const std::string& path, SoType type, std::string* error) {
  auto fail = [error](const std::string& message) -> SoTFParams* {
    if (error) *error = message;
    return nullptr;
  };
  if (!type.isDerivedFrom(getClassTypeId()))
    return fail(path + ": " + type.getName().getString() + " is not a kind of SoTFParams");
  std::string readError;
  SoSeparator* root = ShapeTF::readIvFile(path, &readError);
  if (!root) return fail(readError);
  root->ref();
  SoNode* found = ShapeTF::findFirstNode(root, type);
  if (!found) {
    std::string other;
    if (auto* o = static_cast<SoTFParams*>(ShapeTF::findFirstNode(root, getClassTypeId())))
      other = std::string(" (it holds an ") + o->getTypeId().getName().getString() + ", " + o->describeKind() + ")";
    root->unref();
    return fail(path + ": holds no " + type.getName().getString() + " node" + other);
  }
  auto* params = static_cast<SoTFParams*>(found);
  const std::vector<std::string> problems = params->check();
  if (!problems.empty()) {
    root->unref();
    return fail(path + ": " + ShapeTF::internal::joinSentences(problems));
  }
  params->ref();
  root->unref();
  return params;
}

bool SoTFParams::loadFile(const std::string& path, std::string* error) {
  SoTFParams* read = readFile(path, getTypeId(), error);
  if (!read) return false;
  copyValuesFrom(*read);
  read->unref();
  return true;
}

void SoTFParams::readSharedFields(shapetf::ColorBar& colors, float& dataMin, float& dataMax, int& bits,
                                  std::vector<std::string>* problems) const {
  using ShapeTF::internal::formatNumber;
  const std::string name = getTypeId().getName().getString();
  const auto report = [problems](const std::string& s) {
    if (problems) problems->push_back(s);
  };
  if (SoNode* g = globalLUT.getValue()) {
    if (g->isOfType(SoGlobalLUT::getClassTypeId())) {
      colors = static_cast<SoGlobalLUT*>(g)->toModel();
    } else {
      report(name + ".globalLUT is " + g->getTypeId().getName().getString() + ", not an SoGlobalLUT: ignored");
    }
  }
  const SbVec2f range = dataRange.getValue();
  if (std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1]) {
    dataMin = range[0];
    dataMax = range[1];
  } else {
    report(name + ".dataRange " + formatNumber(range[0]) + " " + formatNumber(range[1]) +
           " is not a finite range with min < max: using " + formatNumber(dataMin) + " " + formatNumber(dataMax));
  }
  const int b = bitsUsed.getValue();
  if (b >= 1 && b <= 16) {
    bits = b;
  } else {
    report(name + ".bitsUsed " + std::to_string(b) + " is outside [1, 16]: using " + std::to_string(bits));
  }
}

void SoTFParams::writeSharedFields(const shapetf::ColorBar& colors, float dataMin, float dataMax, int bits) {
  if (colors.positions.empty() && colors.colors.empty()) {
    if (globalLUT.getValue()) globalLUT.setValue(nullptr);
  } else {
    SoNode* g = globalLUT.getValue();
    if (!g || !g->isOfType(SoGlobalLUT::getClassTypeId())) {
      g = new SoGlobalLUT;
      globalLUT.setValue(g);
    }
    static_cast<SoGlobalLUT*>(g)->setFromModel(colors);
  }
  if (dataRange.getValue() != SbVec2f(dataMin, dataMax)) dataRange.setValue(dataMin, dataMax);
  if (bitsUsed.getValue() != bits) bitsUsed.setValue(bits);
}
