#include <ShapeTF/nodes/IvFile.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>

#include <ShapeTF/internal/IvPreflight.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoOutput.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/fields/SoField.h>
#include <Inventor/fields/SoMFNode.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace ShapeTF {
namespace {

struct Messages {
  std::vector<std::string> errors;
  std::vector<std::string>* warnings = nullptr;
};

void collectReadError(const SoError* error, void* data) {
  static_cast<Messages*>(data)->errors.emplace_back(error->getDebugString().getString());
}

void collectDebugMessage(const SoError* error, void* data) {
  auto* messages = static_cast<Messages*>(data);
  if (messages->warnings) messages->warnings->emplace_back(error->getDebugString().getString());
}

// Installs the collecting handlers for one read and restores the previous ones afterwards.
class HandlerScope {
public:
  explicit HandlerScope(Messages* messages)
      : readCb_(SoReadError::getHandlerCallback()), readData_(SoReadError::getHandlerData()),
        debugCb_(SoDebugError::getHandlerCallback()), debugData_(SoDebugError::getHandlerData()) {
    SoReadError::setHandlerCallback(collectReadError, messages);
    SoDebugError::setHandlerCallback(collectDebugMessage, messages);
  }
  ~HandlerScope() {
    SoReadError::setHandlerCallback(readCb_, readData_);
    SoDebugError::setHandlerCallback(debugCb_, debugData_);
  }
  HandlerScope(const HandlerScope&) = delete;
  HandlerScope& operator=(const HandlerScope&) = delete;

private:
  SoErrorCB* readCb_;
  void* readData_;
  SoErrorCB* debugCb_;
  void* debugData_;
};

// Coin says "Coin read error: WHAT\n\tOccurred at line N in FILE"; users read "FILE line N: WHAT".
std::string formatReadError(const std::string& name, const std::string& coinText) {
  std::string what = coinText;
  const std::string prefix = "Coin read error: ";
  if (what.compare(0, prefix.size(), prefix) == 0) what.erase(0, prefix.size());
  std::string line;
  const size_t at = what.find("Occurred at line");
  if (at != std::string::npos) {
    std::istringstream rest(what.substr(at + 16));
    int number = 0;
    if (rest >> number) line = " line " + std::to_string(number);
    what.erase(at);
  }
  while (!what.empty() && std::isspace(static_cast<unsigned char>(what.back()))) what.pop_back();
  return name + line + ": " + what;
}

std::string joinErrors(const std::string& name, const std::vector<std::string>& errors) {
  if (errors.empty()) return name + ": holds no readable scene";
  std::string text;
  for (const auto& e : errors) text += (text.empty() ? "" : "\n") + formatReadError(name, e);
  return text;
}

SoSeparator* readFrom(SoInput& in, const std::string& name, std::string* error,
                      std::vector<std::string>* warnings) {
  Messages messages;
  messages.warnings = warnings;
  SoSeparator* root = nullptr;
  {
    HandlerScope scope(&messages);
    root = SoDB::readAll(&in);
  }
  if (!root || !messages.errors.empty()) {
    if (root) {
      root->ref();
      root->unref();
    }
    if (error) *error = joinErrors(name, messages.errors);
    return nullptr;
  }
  return root;
}

SoNode* findIn(SoNode* node, const SoType& type, std::set<SoNode*>& visited) {
  if (!node || !visited.insert(node).second) return nullptr;
  if (node->isOfType(type)) return node;
  if (node->isOfType(SoGroup::getClassTypeId())) {
    auto* group = static_cast<SoGroup*>(node);
    for (int i = 0; i < group->getNumChildren(); ++i)
      if (SoNode* hit = findIn(group->getChild(i), type, visited)) return hit;
  }
  SoFieldList fields;
  node->getFields(fields);
  for (int i = 0; i < fields.getLength(); ++i) {
    SoField* f = fields[i];
    if (f->isOfType(SoSFNode::getClassTypeId())) {
      if (SoNode* hit = findIn(static_cast<SoSFNode*>(f)->getValue(), type, visited)) return hit;
    } else if (f->isOfType(SoMFNode::getClassTypeId())) {
      auto* mf = static_cast<SoMFNode*>(f);
      for (int k = 0; k < mf->getNum(); ++k)
        if (SoNode* hit = findIn((*mf)[k], type, visited)) return hit;
    }
  }
  return nullptr;
}

} // namespace

SoSeparator* readIvFile(const std::string& path, std::string* error, std::vector<std::string>* warnings) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = path + ": cannot open: " + std::strerror(errno);
    return nullptr;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) {
    if (error) *error = path + ": cannot read: " + std::strerror(errno);
    return nullptr;
  }
  const std::string unsafe = internal::findUnsafeIvConstruct(contents.str());
  if (!unsafe.empty()) {
    if (error) *error = path + " " + unsafe;
    return nullptr;
  }
  // Coin reads the file itself, so that File nodes and textures resolve relative to its folder.
  SoInput in;
  if (!in.openFile(path.c_str(), TRUE)) {
    if (error) *error = path + ": cannot open as an .iv file";
    return nullptr;
  }
  return readFrom(in, path, error, warnings);
}

SoSeparator* readIvString(const std::string& text, const std::string& name, std::string* error,
                          std::vector<std::string>* warnings) {
  const std::string unsafe = internal::findUnsafeIvConstruct(text);
  if (!unsafe.empty()) {
    if (error) *error = name + " " + unsafe;
    return nullptr;
  }
  SoInput in;
  in.setBuffer(text.data(), text.size());
  return readFrom(in, name, error, warnings);
}

SoNode* findFirstNode(SoNode* root, const SoType& type) {
  std::set<SoNode*> visited;
  return findIn(root, type, visited);
}

std::string writeIvString(SoNode* root) {
  if (!root) return "#Inventor V2.1 ascii\n\n";
  SoOutput out;
  size_t initial = 4096;
  out.setBuffer(std::malloc(initial), initial, std::realloc);
  SoWriteAction writer(&out);
  writer.apply(root);
  void* buffer = nullptr;
  size_t size = 0;
  out.getBuffer(buffer, size);
  std::string text(static_cast<const char*>(buffer), size);
  std::free(buffer);
  return text;
}

bool writeIvFile(const std::string& path, SoNode* root, std::string* error) {
  try {
    shapetf::writeFileAtomically(path, writeIvString(root));
  } catch (const shapetf::Error& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

} // namespace ShapeTF
