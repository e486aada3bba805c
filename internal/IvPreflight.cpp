#include <ShapeTF/internal/IvPreflight.h>

#include <Inventor/SbName.h>
#include <Inventor/SoType.h>
#include <Inventor/engines/SoEngine.h>

#include <cctype>
#include <vector>

namespace ShapeTF::internal {
namespace {

struct Block {
  std::string typeName;
  std::string defName;
  bool isEngine = false;
};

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
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == '"') {
        ++pos_;
        while (pos_ < text_.size() && text_[pos_] != '"') {
          if (text_[pos_] == '\\') ++pos_;
          else if (text_[pos_] == '\n') ++line_;
          ++pos_;
        }
        ++pos_;
        return "\"\"";
      } else if (std::string("{}[],=.;").find(c) != std::string::npos) {
        ++pos_;
        return std::string(1, c);
      } else {
        const size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
               std::string("{}[],=.;\"#").find(text_[pos_]) == std::string::npos)
          ++pos_;
        return text_.substr(start, pos_ - start);
      }
    }
    return {};
  }

  int line() const { return line_; }

private:
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1;
};

bool isEngineType(const std::string& name) {
  SoType type = SoType::fromName(SbName(name.c_str()));
  if (type == SoType::badType() && name.compare(0, 2, "So") != 0) type = SoType::fromName(SbName(("So" + name).c_str()));
  return type != SoType::badType() && type.isDerivedFrom(SoEngine::getClassTypeId());
}

} // namespace

std::string findUnsafeIvConstruct(const std::string& text) {
  Tokenizer tokens(text);
  std::vector<Block> open;
  // The last three tokens: "DEF name Type {" names the block that "{" opens.
  std::string t1, t2, t3;
  for (std::string token = tokens.next(); !token.empty(); token = tokens.next()) {
    if (token == "{") {
      Block b;
      b.typeName = t1;
      if (t3 == "DEF") b.defName = t2;
      b.isEngine = isEngineType(t1);
      open.push_back(b);
    } else if (token == "}") {
      if (!open.empty()) open.pop_back();
    } else if (t1 == "USE") {
      bool insideEngine = false;
      for (auto it = open.rbegin(); it != open.rend(); ++it) {
        if (it->defName == token && insideEngine) {
          return "line " + std::to_string(tokens.line()) + ": USE " + token +
                 " inside an engine while " + token +
                 " is still being read (a reference cycle that Coin 4.0.0 cannot read safely)";
        }
        insideEngine = insideEngine || it->isEngine;
      }
    }
    t3 = t2;
    t2 = t1;
    t1 = token;
  }
  return {};
}

} // namespace ShapeTF::internal
