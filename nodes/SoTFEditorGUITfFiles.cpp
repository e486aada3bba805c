// SoTFEditorGUI's loadTF and saveTF, for the description in `params` (either kind of SoTFParams).
#include <ShapeTF/nodes/SoTFEditorGUI.h>

#include <ShapeTF/internal/JoinSentences.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams.h>

#include <Inventor/nodes/SoSeparator.h>

using ShapeTF::internal::joinSentences;

namespace {

// The first description of `type` in `path`'s scene, referenced (unref it); NULL with `error` set
// when the file cannot be read or holds none. Unlike SoTFParams::readFile() it does not refuse
// primitives that break the editing restrictions: the editor shows and repairs them.
SoTFParams* readFirstDescription(const std::string& path, SoType type, std::string& error) {
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  if (!root) return nullptr;
  root->ref();
  auto* loaded = static_cast<SoTFParams*>(ShapeTF::findFirstNode(root, type));
  if (loaded) loaded->ref();
  root->unref();
  if (!loaded) error = path + " holds no " + type.getName().getString();
  return loaded;
}

} // namespace

void SoTFEditorGUI::doLoadTF() {
  const std::string path = tfFile.getValue().getString();
  SoTFParams* p = description();
  if (!p) return report("loadTF: params holds no SoTFParams1D or SoTFParams2D to load into", true);
  if (path.empty()) return report("loadTF: tfFile is empty", true);
  std::string error;
  SoTFParams* loaded = readFirstDescription(path, p->getTypeId(), error);
  if (!loaded) return report("loadTF: " + error, true);
  std::vector<std::string> problems;
  loaded->toModel2D(&problems);
  if (!problems.empty()) {
    loaded->unref();
    return report("loadTF: " + path + " not loaded: " + joinSentences(problems), true);
  }
  p->copyValuesFrom(*loaded);
  const int count = loaded->getNumTrapezoids();
  const int broken = loaded->getNumInvalidPrimitives();
  loaded->unref();
  setModified(false);
  std::string message = "Loaded " + std::to_string(count) + " primitive(s) from " + path;
  if (broken > 0)
    message += " (" + std::to_string(broken) + " break the editing restrictions; `shapetf check` lists them)";
  report(message, false);
}

void SoTFEditorGUI::doSaveTF() {
  const std::string path = tfFile.getValue().getString();
  SoTFParams* p = description();
  if (!p) return report("saveTF: params holds no SoTFParams1D or SoTFParams2D to save", true);
  if (path.empty()) return report("saveTF: tfFile is empty", true);
  // A fresh node with the values: the description's own fields are connected to this node and the
  // editor, and those connections do not belong in a TF file.
  auto* copy = static_cast<SoTFParams*>(p->getTypeId().createInstance());
  copy->ref();
  copy->copyValuesFrom(*p);
  std::string error;
  const bool ok = ShapeTF::writeIvFile(path, copy, &error);
  copy->unref();
  if (!ok) return report("saveTF: " + error, true);
  setModified(false);
  report("Saved the TF to " + path, false);
}
