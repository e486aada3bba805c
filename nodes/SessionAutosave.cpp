#include <ShapeTF/nodes/SessionAutosave.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams.h>

#include <Inventor/nodes/SoSeparator.h>

#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace ShapeTF {

SessionAutosave::SessionAutosave(std::string directory) : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  recovery_ = std::filesystem::exists(directory_ + "/running.lock", ec) && std::filesystem::exists(autosavePath(), ec);
}

bool SessionAutosave::readRecovery(SoTFParams** tf, SoPCA** pca, std::string* error) const {
  if (tf) *tf = nullptr;
  if (pca) *pca = nullptr;
  SoSeparator* root = readIvFile(autosavePath(), error);
  if (!root) return false;
  root->ref();
  if (tf) {
    *tf = static_cast<SoTFParams*>(findFirstNode(root, SoTFParams::getClassTypeId()));
    if (*tf) (*tf)->ref();
  }
  if (pca) {
    *pca = static_cast<SoPCA*>(findFirstNode(root, SoPCA::getClassTypeId()));
    if (*pca) (*pca)->ref();
  }
  root->unref();
  return true;
}

bool SessionAutosave::begin(std::string* error) {
  try {
    shapetf::writeFileAtomically(directory_ + "/running.lock", std::to_string(::getpid()) + "\n");
  } catch (const shapetf::Error& e) {
    if (error) *error = e.what();
    return false;
  }
  running_ = true;
  return true;
}

bool SessionAutosave::save(SoTFParams* tf, SoPCA* pca, std::string* error) {
  SoSeparator* root = new SoSeparator;
  root->ref();
  if (tf) root->addChild(tf);
  if (pca) root->addChild(pca);
  const std::string text = writeIvString(root);
  root->unref();
  if (text == lastText_) return true;
  try {
    shapetf::writeFileAtomically(autosavePath(), text);
  } catch (const shapetf::Error& e) {
    if (error) *error = e.what();
    return false;
  }
  lastText_ = text;
  return true;
}

void SessionAutosave::finish() {
  std::error_code ec;
  std::filesystem::remove(autosavePath(), ec);
  std::filesystem::remove(directory_ + "/running.lock", ec);
  running_ = false;
  recovery_ = false;
}

} // namespace ShapeTF
