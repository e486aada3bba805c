#include <ShapeTF/core/TissueVocabulary.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace shapetf {
namespace {

const char kBuiltIn[] =
#include "tissues.vocab.h"
    ;

// Every word that the command parser (core/TfCommand.cpp) reads as grammar; a tissue phrase
// made of one of them would make a command ambiguous.
const char* const kGrammarWords[] = {
    "show", "hide", "make", "sharpen", "soften", "widen", "narrow", "shift", "move", "reset", "restore", "more",
    "less", "opaque", "transparent", "sharper", "softer", "wider", "narrower", "up", "down", "by", "the", "all",
    "everything", "tissues", "slightly", "a", "little", "bit", "much", "lot", "percent", "%", "hu", "please",
    "try", "to"};

bool isWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
}

bool isWord(const std::string& w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), isWordChar);
}

std::vector<std::string> splitWords(const std::string& phrase) {
  std::istringstream in(phrase);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

} // namespace

std::string toLowerAscii(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

bool TissueVocabulary::isGrammarWord(const std::string& word) {
  return std::find_if(std::begin(kGrammarWords), std::end(kGrammarWords),
                      [&](const char* g) { return word == g; }) != std::end(kGrammarWords);
}

// Adds one phrase to tissue `name`; returns why it cannot be added (empty on success).
std::string TissueVocabulary::addPhrase(const std::string& name, const std::vector<std::string>& words) {
  if (words.empty()) return "an empty synonym";
  for (const auto& w : words)
    if (!isWord(w)) return "\"" + w + "\" is not a word of letters, digits, '-' or '_'";
  if (words.size() == 1 && isGrammarWord(words[0])) return "\"" + words[0] + "\" is a word of the command grammar";
  for (const auto& e : entries_) {
    for (const auto& p : e.phrases) {
      if (p != words) continue;
      if (e.name == name) return {}; // repeated: harmless
      return "\"" + joinWords(words) + "\" already means \"" + e.name + "\"";
    }
  }
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
  if (it == entries_.end()) {
    entries_.push_back({name, {{name}}});
    it = entries_.end() - 1;
  }
  if (words != std::vector<std::string>{name}) it->phrases.push_back(words);
  return {};
}

TissueVocabulary TissueVocabulary::parse(const std::string& text, const std::string& source) {
  TissueVocabulary v;
  std::istringstream in(text);
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    auto fail = [&](const std::string& why) {
      throw Error(source + " line " + std::to_string(lineNumber) + ": " + why);
    };
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(toLowerAscii(line));
    if (line.empty()) continue;
    const size_t eq = line.find('=');
    const std::string name = trim(line.substr(0, eq));
    if (!isWord(name)) fail("tissue name \"" + name + "\" is not one word of letters, digits, '-' or '_'");
    if (isGrammarWord(name)) fail("tissue name \"" + name + "\" is a word of the command grammar");
    // The name itself is a phrase of its entry.
    if (const std::string why = v.addPhrase(name, {name}); !why.empty()) fail(why);
    if (eq == std::string::npos) continue;
    std::istringstream list(line.substr(eq + 1));
    for (std::string item; std::getline(list, item, ',');) {
      if (const std::string why = v.addPhrase(name, splitWords(item)); !why.empty()) fail(why);
    }
  }
  return v;
}

TissueVocabulary TissueVocabulary::fromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

const char* TissueVocabulary::builtInText() { return kBuiltIn; }

TissueVocabulary TissueVocabulary::builtIn() { return parse(kBuiltIn, "iv/tissues.vocab (built in)"); }

bool TissueVocabulary::addTissue(const std::string& rawName) {
  const std::string name = toLowerAscii(rawName);
  if (!isWord(name) || isGrammarWord(name)) return false;
  return addPhrase(name, {name}).empty();
}

size_t TissueVocabulary::match(const std::vector<std::string>& words, size_t pos, std::string* tissue) const {
  size_t best = 0;
  for (const auto& e : entries_) {
    for (const auto& p : e.phrases) {
      if (p.size() <= best || pos + p.size() > words.size()) continue;
      if (std::equal(p.begin(), p.end(), words.begin() + static_cast<long>(pos))) {
        best = p.size();
        if (tissue) *tissue = e.name;
      }
    }
  }
  return best;
}

std::vector<std::string> TissueVocabulary::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

std::string TissueVocabulary::describe() const {
  std::string out;
  for (const auto& e : entries_) {
    out += (out.empty() ? "" : ", ") + e.name;
    std::string synonyms;
    for (size_t i = 1; i < e.phrases.size(); ++i) synonyms += (i > 1 ? ", " : "") + joinWords(e.phrases[i]);
    if (!synonyms.empty()) out += " (" + synonyms + ")";
  }
  return out;
}

} // namespace shapetf
