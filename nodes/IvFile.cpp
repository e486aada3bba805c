#include <ShapeTF/nodes/IvFile.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>

#include <ShapeTF/internal/IvPreflight.h>
#include <ShapeTF/internal/SceneFileSniffer.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoOutput.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/fields/SoField.h>
#include <Inventor/fields/SoMFNode.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/lists/SbStringList.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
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
std::string formatReadError(const std::string& name, const std::string& coinText, int lineOffset) {
  std::string what = coinText;
  const std::string prefix = "Coin read error: ";
  if (what.compare(0, prefix.size(), prefix) == 0) what.erase(0, prefix.size());
  std::string line;
  const size_t at = what.find("Occurred at line");
  if (at != std::string::npos) {
    std::istringstream rest(what.substr(at + 16));
    int number = 0;
    if (rest >> number) line = " line " + std::to_string(std::max(1, number - lineOffset));
    what.erase(at);
  }
  while (!what.empty() && std::isspace(static_cast<unsigned char>(what.back()))) what.pop_back();
  return name + line + ": " + what;
}

std::string joinErrors(const std::string& name, const std::vector<std::string>& errors, int lineOffset) {
  if (errors.empty()) return name + ": holds no readable scene";
  std::string text;
  for (const auto& e : errors) text += (text.empty() ? "" : "\n") + formatReadError(name, e, lineOffset);
  return text;
}

SoSeparator* readFrom(SoInput& in, const std::string& name, std::string* error,
                      std::vector<std::string>* warnings, int lineOffset = 0) {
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
    if (error) *error = joinErrors(name, messages.errors, lineOffset);
    return nullptr;
  }
  return root;
}

// Larger scene files than this are refused before reading (ShapeTF's own are kilobytes).
constexpr std::size_t kMaxSceneBytes = std::size_t(256) << 20;
// How deep File / VRMLInline nodes may name further files.
constexpr int kMaxFileDepth = 16;
constexpr const char* kHeader = "#Inventor V2.1 ascii\n";

bool readWholeFile(const std::string& path, std::string* bytes, std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    *error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) {
    *error = path + ": cannot read: " + std::strerror(errno);
    return false;
  }
  *bytes = contents.str();
  if (bytes->size() > kMaxSceneBytes) {
    *error = path + ": " + std::to_string(bytes->size() >> 20) + " MiB, more than a scene file ShapeTF reads (" +
             std::to_string(kMaxSceneBytes >> 20) + " MiB)";
    return false;
  }
  return true;
}

// Where Coin may find a file that a File or VRMLInline node names: the folder of the file that
// names it, SoInput's directory list, the working directory; with and without the name's folders.
// Every candidate that exists is checked, so the order Coin tries them in does not matter.
std::vector<std::string> candidatesFor(std::string name, const std::string& folder) {
  if (name.compare(0, 7, "file://") == 0) name.erase(0, 7);
  std::vector<std::string> out;
  namespace fs = std::filesystem;
  const fs::path p(name);
  if (p.is_absolute()) return {name};
  std::vector<std::string> folders;
  if (!folder.empty()) folders.push_back(folder);
  const SbStringList& dirs = SoInput::getDirectories();
  for (int i = 0; i < dirs.getLength(); ++i) folders.emplace_back(dirs[i]->getString());
  folders.emplace_back(".");
  for (const auto& f : folders) {
    out.push_back((fs::path(f) / p).string());
    if (p.has_parent_path()) out.push_back((fs::path(f) / p.filename()).string());
  }
  return out;
}

// Checks one scene (a file's bytes, or a memory buffer when `memory`) before Coin reads it: the
// format from the first bytes, the token preflight, and each file it makes Coin read. On success
// `text` is the (inflated) Inventor text and `addedHeader` says whether a header line was put in
// front (memory buffers may omit it; Coin takes a headerless buffer starting "MM" for 3D Studio).
std::string checkScene(const std::string& bytes, const std::string& name, const std::string& folder, bool memory,
                       std::vector<std::string>& chain, std::string* text, bool* addedHeader) {
  using Sniffer = internal::SceneFileSniffer;
  const Sniffer::Verdict verdict = Sniffer::sniff(bytes, memory ? std::string() : name);
  const std::string refusal = Sniffer::refusal(verdict);
  if (!refusal.empty()) return name + ": " + refusal;
  if (verdict.kind == Sniffer::Kind::NO_HEADER && !memory)
    return name + ": not an Inventor file (its first line is not \"#Inventor V2.1 ascii\")";
  if (verdict.gzipped) {
    bool complete = false;
    if (!Sniffer::inflate(bytes, kMaxSceneBytes, text, &complete))
      return name + (complete || text->size() < kMaxSceneBytes ? ": a damaged gzip file"
                                                              : ": inflates to more than a scene file ShapeTF reads");
  } else {
    *text = bytes;
  }
  const internal::IvPreflight pre = internal::preflightIv(*text);
  if (!pre.refusal.empty()) return name + " " + pre.refusal;
  for (const auto& ref : pre.references) {
    for (const auto& candidate : candidatesFor(ref.name, folder)) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(candidate, ec)) continue;
      const std::string where = name + " line " + std::to_string(ref.line) + ": " + ref.nodeType + " \"" + ref.name + "\"";
      const std::string canonical = std::filesystem::weakly_canonical(candidate, ec).string();
      if (std::find(chain.begin(), chain.end(), canonical) != chain.end())
        return where + " names a file that is already being read (a cycle)";
      if (static_cast<int>(chain.size()) >= kMaxFileDepth)
        return where + ": files name files more than " + std::to_string(kMaxFileDepth) + " deep";
      std::string sub, error, subText;
      bool subHeader = false;
      if (!readWholeFile(candidate, &sub, &error)) return where + ": " + error;
      chain.push_back(canonical);
      error = checkScene(sub, candidate, std::filesystem::path(candidate).parent_path().string(), false, chain,
                         &subText, &subHeader);
      chain.pop_back();
      if (!error.empty()) return where + ": " + error;
    }
  }
  *addedHeader = false;
  if (verdict.kind == Sniffer::Kind::NO_HEADER) {
    text->insert(0, kHeader);
    *addedHeader = true;
  }
  return {};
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

bool checkIvFile(const std::string& path, std::string* error) {
  std::string bytes, message, text;
  bool addedHeader = false;
  if (!readWholeFile(path, &bytes, &message)) {
    if (error) *error = message;
    return false;
  }
  std::error_code ec;
  std::vector<std::string> chain{std::filesystem::weakly_canonical(path, ec).string()};
  message = checkScene(bytes, path, std::filesystem::path(path).parent_path().string(), false, chain, &text,
                       &addedHeader);
  if (!message.empty()) {
    if (error) *error = message;
    return false;
  }
  return true;
}

SoSeparator* readIvFile(const std::string& path, std::string* error, std::vector<std::string>* warnings) {
  if (!checkIvFile(path, error)) return nullptr;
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
  std::string checked;
  bool addedHeader = false;
  std::vector<std::string> chain;
  const std::string refusal = checkScene(text, name, std::string(), true, chain, &checked, &addedHeader);
  if (!refusal.empty()) {
    if (error) *error = refusal;
    return nullptr;
  }
  SoInput in;
  in.setBuffer(checked.data(), checked.size());
  return readFrom(in, name, error, warnings, addedHeader ? 1 : 0);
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

extern "C" int shapetf_check_iv_file(const char* path, char* error, int errorSize) {
  std::string message;
  const bool ok = path && ShapeTF::checkIvFile(path, &message);
  if (!ok && error && errorSize > 0) {
    if (!path) message = "no file name given";
    std::snprintf(error, static_cast<size_t>(errorSize), "%s", message.c_str());
  }
  return ok ? 1 : 0;
}

extern "C" int shapetf_read_iv_file_into(const char* path, void* sfNodeField, char* error, int errorSize) {
  std::string message;
  SoSeparator* root = (path && sfNodeField) ? ShapeTF::readIvFile(path, &message) : nullptr;
  if (!root) {
    if (!path || !sfNodeField) message = "no file name or field given";
    if (error && errorSize > 0) std::snprintf(error, static_cast<size_t>(errorSize), "%s", message.c_str());
    return 0;
  }
  static_cast<SoSFNode*>(sfNodeField)->setValue(root);
  return 1;
}
