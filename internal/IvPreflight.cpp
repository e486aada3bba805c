#include <ShapeTF/internal/IvPreflight.h>

#include <Inventor/SbName.h>
#include <Inventor/SoType.h>
#include <Inventor/engines/SoEngine.h>
#include <Inventor/nodes/SoFile.h>
#include <Inventor/VRMLnodes/SoVRMLInline.h>

#include <cctype>
#include <vector>

namespace ShapeTF::internal {
namespace {

struct Block {
  std::string typeName;
  std::string defName;
  bool isEngine = false;
  bool readsFile = false; // File, VRMLInline (or derived): Coin reads the named file at once
};

// Coin's reader separates names at any control byte, NUL included (found by the fuzzer:
// `USE P\0\0...` is `USE P` to Coin), so every byte up to 0x20, and DEL, separates tokens here.
bool isBlank(char c) { return static_cast<unsigned char>(c) <= 0x20 || c == 0x7f; }

// The part of a name Coin compares: DEF and USE names read as identifiers (letters, digits, '_'),
// so `USE P!` finds `DEF P`. Comparing these prefixes refuses at worst a file that would read.
std::string identifierPrefix(const std::string& name) {
  size_t n = 0;
  while (n < name.size() && (std::isalnum(static_cast<unsigned char>(name[n])) || name[n] == '_')) ++n;
  return name.substr(0, n);
}

class Tokenizer {
public:
  explicit Tokenizer(const std::string& text) : text_(text) {}

  // The next token: a word, or one of { } [ ] , = . ; empty at the end. Strings and comments
  // are skipped whole, so that braces inside them do not count.
  std::string next() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (isBlank(c)) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == '"') {
        ++pos_;
        string_.clear();
        while (pos_ < text_.size() && text_[pos_] != '"') {
          if (text_[pos_] == '\\') ++pos_;
          else if (text_[pos_] == '\n') ++line_;
          if (pos_ < text_.size()) string_ += text_[pos_];
          ++pos_;
        }
        ++pos_;
        return "\"\"";
      } else if (std::string("{}[],=.;").find(c) != std::string::npos) {
        ++pos_;
        return std::string(1, c);
      } else {
        const size_t start = pos_;
        wordStart_ = start;
        while (pos_ < text_.size() && !isBlank(text_[pos_]) &&
               std::string("{}[],=.;\"#").find(text_[pos_]) == std::string::npos)
          ++pos_;
        return text_.substr(start, pos_ - start);
      }
    }
    return {};
  }

  int line() const { return line_; }
  /// The text from the start of the last word token up to whitespace or one of `stops`: an
  /// unquoted string as Coin reads it (`model.3ds`, which the tokens split at the dot).
  std::string rawWord(const char* stops) const {
    size_t end = wordStart_;
    while (end < text_.size() && !isBlank(text_[end]) &&
           std::string(stops).find(text_[end]) == std::string::npos)
      ++end;
    return text_.substr(wordStart_, end - wordStart_);
  }
  /// The contents of the last string token (escapes resolved).
  const std::string& lastString() const { return string_; }

private:
  const std::string& text_;
  size_t pos_ = 0;
  size_t wordStart_ = 0;
  int line_ = 1;
  std::string string_;
};

SoType typeNamed(const std::string& name) {
  SoType type = SoType::fromName(SbName(name.c_str()));
  if (type == SoType::badType() && name.compare(0, 2, "So") != 0) type = SoType::fromName(SbName(("So" + name).c_str()));
  return type;
}

bool isOfType(const SoType& type, const SoType& base) { return type != SoType::badType() && type.isDerivedFrom(base); }

} // namespace

IvPreflight preflightIv(const std::string& text) {
  IvPreflight result;
  auto refuse = [&](int line, const std::string& why) {
    result.refusal = "line " + std::to_string(line) + ": " + why;
    return result;
  };
  Tokenizer tokens(text);
  std::vector<Block> open;
  // The last three tokens: "DEF name Type {" names the block that "{" opens.
  std::string t1, t2, t3;
  for (std::string token = tokens.next(); !token.empty(); token = tokens.next()) {
    if (token == "{") {
      Block b;
      b.typeName = t1;
      if (t3 == "DEF") b.defName = t2;
      const SoType type = typeNamed(t1);
      b.isEngine = isOfType(type, SoEngine::getClassTypeId());
      b.readsFile = isOfType(type, SoFile::getClassTypeId()) || isOfType(type, SoVRMLInline::getClassTypeId());
      open.push_back(b);
      if (static_cast<int>(open.size()) > kMaxIvNesting)
        return refuse(tokens.line(), "blocks nested more than " + std::to_string(kMaxIvNesting) +
                                         " deep (Coin's reader would overflow the stack)");
    } else if (token == "}") {
      if (!open.empty()) open.pop_back();
    } else if (t1 == "USE") {
      bool insideEngine = false;
      for (auto it = open.rbegin(); it != open.rend(); ++it) {
        if (!it->defName.empty() && insideEngine && identifierPrefix(it->defName) == identifierPrefix(token) &&
            !identifierPrefix(token).empty()) {
          const std::string name = identifierPrefix(token);
          return refuse(tokens.line(), "USE " + name + " inside an engine while " + name +
                                           " is still being read (a reference cycle that Coin 4.0.0 cannot read safely)");
        }
        insideEngine = insideEngine || it->isEngine;
      }
    } else if (!open.empty() && open.back().readsFile) {
      // Directly in a File or VRMLInline block: every string may name a file Coin reads now.
      // Inventor strings need no quotes: `File { name other.iv }` names a file too.
      const bool word = std::string("{}[],=.;").find(token[0]) == std::string::npos;
      if (token == "\"\"" && !tokens.lastString().empty())
        result.references.push_back({tokens.line(), open.back().typeName, tokens.lastString()});
      else if (word && token != "\"\"" && (t1 == "name" || t1 == "url" || t1 == "[" || t1 == ",")) {
        // Both readings of where an unquoted name ends; a name that is no file is skipped later.
        result.references.push_back({tokens.line(), open.back().typeName, tokens.rawWord("")});
        result.references.push_back({tokens.line(), open.back().typeName, tokens.rawWord("{}[],")});
      }
      if (token == "=")
        return refuse(tokens.line(), open.back().typeName +
                                         " node with a connected field: the file it would read cannot be checked first");
    }
    t3 = t2;
    t2 = t1;
    t1 = token;
  }
  return result;
}

} // namespace ShapeTF::internal
