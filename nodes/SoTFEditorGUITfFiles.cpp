// SoTFEditorGUI's loadTF and saveTF, for an SoTFParams1D or an SoTFParams2D in `params`.
#include <ShapeTF/nodes/SoTFEditorGUI.h>

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/internal/JoinSentences.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <Inventor/nodes/SoSeparator.h>

using ShapeTF::internal::joinSentences;

namespace {

// The gradient display units of a 2D description travel with it (1D has none).
void copyGradientUnits(int, SoTFParams1D*) {}
void copyGradientUnits(int units, SoTFParams2D* p) {
  if (units >= 0 && p->gradientUnits.getValue() != units) p->gradientUnits.setValue(units);
}
int gradientUnitsOf(const SoTFParams1D*) { return -1; }
int gradientUnitsOf(const SoTFParams2D* p) { return p->gradientUnits.getValue(); }

// The first node of `Params` in `path`'s scene, converted by toModel() (its problems in
// `problems`); false with `error` set when the file cannot be read or holds none.
template <class Params, class Model>
bool readFirstDescription(const std::string& path, Model& model, int& units, int& gradientUnits,
                          std::vector<std::string>& problems, std::string& error) {
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  if (!root) return false;
  root->ref();
  auto* loaded = static_cast<Params*>(ShapeTF::findFirstNode(root, Params::getClassTypeId()));
  if (loaded) {
    model = loaded->toModel(&problems);
    units = loaded->units.getValue();
    gradientUnits = gradientUnitsOf(loaded);
  }
  root->unref();
  if (!loaded) error = path + " holds no " + Params::getClassTypeId().getName().getString();
  return loaded != nullptr;
}

int countBroken(const shapetf::TransferFunction& tf) {
  int broken = 0;
  for (const auto& t : tf.trapezoids) broken += shapetf::isValid(t) ? 0 : 1;
  return broken;
}

int countBroken(const shapetf::TransferFunction2D& tf) {
  int broken = 0;
  for (const auto& t : tf.primitives) broken += shapetf::isValid(t) ? 0 : 1;
  return broken;
}

std::size_t primitiveCount(const shapetf::TransferFunction& tf) { return tf.trapezoids.size(); }
std::size_t primitiveCount(const shapetf::TransferFunction2D& tf) { return tf.primitives.size(); }

} // namespace

SoTFParams2D* SoTFEditorGUI::description2D() const {
  SoNode* n = params.getValue();
  return n && n->isOfType(SoTFParams2D::getClassTypeId()) ? static_cast<SoTFParams2D*>(n) : nullptr;
}

template <class Params, class Model>
void SoTFEditorGUI::loadInto(Params* p, const std::string& path) {
  Model model;
  int units = 0, gradientUnits = -1;
  std::vector<std::string> problems;
  std::string error;
  if (!readFirstDescription<Params>(path, model, units, gradientUnits, problems, error)) return report("loadTF: " + error, true);
  if (!problems.empty()) return report("loadTF: " + path + " not loaded: " + joinSentences(problems), true);
  p->setFromModel(model);
  if (p->units.getValue() != units) p->units.setValue(units);
  copyGradientUnits(gradientUnits, p);
  setModified(false);
  std::string message = "Loaded " + std::to_string(primitiveCount(model)) + " primitive(s) from " + path;
  if (const int broken = countBroken(model); broken > 0)
    message += " (" + std::to_string(broken) + " break the editing restrictions; `shapetf check` lists them)";
  report(message, false);
}

void SoTFEditorGUI::doLoadTF() {
  const std::string path = tfFile.getValue().getString();
  SoTFParams1D* p = description();
  SoTFParams2D* p2 = description2D();
  if (!p && !p2) return report("loadTF: params holds no SoTFParams1D or SoTFParams2D to load into", true);
  if (path.empty()) return report("loadTF: tfFile is empty", true);
  if (p) loadInto<SoTFParams1D, shapetf::TransferFunction>(p, path);
  else loadInto<SoTFParams2D, shapetf::TransferFunction2D>(p2, path);
}

void SoTFEditorGUI::doSaveTF() {
  const std::string path = tfFile.getValue().getString();
  SoTFParams1D* p = description();
  SoTFParams2D* p2 = description2D();
  if (!p && !p2) return report("saveTF: params holds no SoTFParams1D or SoTFParams2D to save", true);
  if (path.empty()) return report("saveTF: tfFile is empty", true);
  // A fresh copy of the values: the description's own fields are connected to this node and the
  // editor, and those connections do not belong in a TF file.
  SoNode* copy = nullptr;
  if (p) {
    auto* c = new SoTFParams1D;
    c->setFromModel(p->toModel());
    c->units.setValue(p->units.getValue());
    copy = c;
  } else {
    auto* c = new SoTFParams2D;
    c->setFromModel(p2->toModel());
    c->units.setValue(p2->units.getValue());
    c->gradientUnits.setValue(p2->gradientUnits.getValue());
    copy = c;
  }
  copy->ref();
  std::string error;
  const bool ok = ShapeTF::writeIvFile(path, copy, &error);
  copy->unref();
  if (!ok) return report("saveTF: " + error, true);
  setModified(false);
  report("Saved the TF to " + path, false);
}
