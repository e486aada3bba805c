#include <ShapeTF/core/TfCommand.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shapetf {
namespace {

struct VerbWord {
  const char* word;
  TfVerb verb;
};

// "make" and "shift" take their verb from a comparative or a direction; they are marked here by
// the verb they would have without one and resolved in parseTfCommand().
const VerbWord kVerbs[] = {{"show", TfVerb::Show},       {"hide", TfVerb::Hide},       {"sharpen", TfVerb::Sharpen},
                           {"soften", TfVerb::Soften},   {"widen", TfVerb::Widen},     {"narrow", TfVerb::Narrow},
                           {"reset", TfVerb::Reset},     {"restore", TfVerb::Reset}};

bool isNumber(const std::string& w) {
  size_t i = 0;
  size_t digits = 0;
  while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i, ++digits;
  if (digits == 0) return false;
  if (i < w.size() && w[i] == '.') {
    ++i;
    size_t fraction = 0;
    while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i, ++fraction;
    if (fraction == 0) return false;
  }
  return i == w.size();
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    while (!word.empty() && (word.back() == ',' || word.back() == '.' || word.back() == '!' || word.back() == '?'))
      word.pop_back();
    if (word.empty()) return;
    // A number glued to its unit ("50hu", "20%") is two tokens.
    size_t n = 0;
    while (n < word.size() && (isDigit(word[n]) || word[n] == '.')) ++n;
    if (n > 0 && n < word.size() && isNumber(word.substr(0, n))) {
      out.push_back(word.substr(0, n));
      out.push_back(word.substr(n));
    } else {
      out.push_back(word);
    }
    word.clear();
  };
  for (char c : toLowerAscii(text)) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') flush();
    else word += c;
  }
  flush();
  return out;
}

std::string formatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

enum class Comparative { None, MoreOpaque, LessOpaque, Sharper, Softer, Wider, Narrower };

class Parser {
public:
  Parser(std::vector<std::string> words, const TissueVocabulary& vocabulary)
      : w_(std::move(words)), vocabulary_(vocabulary) {}

  TfParseResult run();

private:
  bool at(size_t i, const char* word) const { return i < w_.size() && w_[i] == word; }
  size_t matchAmount(size_t i, TfAmount* amount, std::string* problem) const;
  size_t matchComparative(size_t i, Comparative* c) const;
  size_t matchTarget(size_t i, bool* all, std::string* tissue) const;
  TfParseResult fail(const std::string& why) {
    TfParseResult r;
    r.error = why;
    r.unknownWords = unknown_;
    return r;
  }

  std::vector<std::string> w_;
  const TissueVocabulary& vocabulary_;
  std::vector<std::string> unknown_;
};

size_t Parser::matchAmount(size_t i, TfAmount* amount, std::string* problem) const {
  if (at(i, "slightly")) return amount->kind = TfAmountKind::Slightly, 1;
  if (at(i, "much")) return amount->kind = TfAmountKind::Much, 1;
  if (at(i, "a") && (at(i + 1, "little") || at(i + 1, "bit"))) return amount->kind = TfAmountKind::ALittle, 2;
  if (at(i, "a") && at(i + 1, "lot")) return amount->kind = TfAmountKind::Much, 2;
  if (i >= w_.size() || !isNumber(w_[i])) return 0;
  amount->value = std::strtod(w_[i].c_str(), nullptr);
  if (at(i + 1, "%") || at(i + 1, "percent")) {
    amount->kind = TfAmountKind::Percent;
    if (!(amount->value > 0.0 && amount->value <= 100.0))
      *problem = "the percentage " + w_[i] + "% is outside (0, 100]";
    return 2;
  }
  if (at(i + 1, "hu")) {
    amount->kind = TfAmountKind::DataUnits;
    if (!(amount->value > 0.0 && std::isfinite(amount->value))) *problem = "the amount " + w_[i] + " HU is not positive";
    return 2;
  }
  *problem = "the number " + w_[i] + " needs a unit (% or HU)";
  return 1;
}

size_t Parser::matchComparative(size_t i, Comparative* c) const {
  if (at(i, "more") || at(i, "less")) {
    const bool more = at(i, "more");
    if (at(i + 1, "opaque")) return *c = more ? Comparative::MoreOpaque : Comparative::LessOpaque, 2;
    if (at(i + 1, "transparent")) return *c = more ? Comparative::LessOpaque : Comparative::MoreOpaque, 2;
    return 0;
  }
  if (at(i, "sharper")) return *c = Comparative::Sharper, 1;
  if (at(i, "softer")) return *c = Comparative::Softer, 1;
  if (at(i, "wider")) return *c = Comparative::Wider, 1;
  if (at(i, "narrower")) return *c = Comparative::Narrower, 1;
  return 0;
}

size_t Parser::matchTarget(size_t i, bool* all, std::string* tissue) const {
  const size_t start = i;
  if (at(i, "the")) ++i;
  if (at(i, "everything") && i == start) return *all = true, 1;
  if (at(i, "all")) {
    *all = true;
    if (at(i + 1, "tissues")) return i + 2 - start;
    if (at(i + 1, "the") && at(i + 2, "tissues")) return i + 3 - start;
    return i + 1 - start;
  }
  const size_t n = vocabulary_.match(w_, i, tissue);
  return n > 0 ? i + n - start : 0;
}

TfParseResult Parser::run() {
  size_t i = 0;
  size_t end = w_.size();
  if (at(i, "please")) ++i;
  if (at(i, "try") && at(i + 1, "to")) i += 2;
  if (end > i && w_[end - 1] == "please") --end;
  if (i >= end) return fail("the command is empty");
  // An amount word may come before the verb ("slightly sharpen the vessels").
  TfAmount leading;
  std::string leadingProblem;
  const size_t leadingWords = isNumber(w_[i]) ? 0 : matchAmount(i, &leading, &leadingProblem);
  i += leadingWords;
  if (i >= end) return fail("the command has no verb");
  const std::string verbWord = w_[i];
  bool isMake = verbWord == "make";
  bool isShift = verbWord == "shift" || verbWord == "move";
  TfVerb verb = TfVerb::Show;
  bool known = isMake || isShift;
  for (const auto& v : kVerbs)
    if (verbWord == v.word) verb = v.verb, known = true;
  if (!known) {
    unknown_.push_back(verbWord);
    return fail("\"" + verbWord + "\" is not a verb of the grammar");
  }
  ++i;
  std::vector<std::string> problems;
  bool haveTarget = false, haveAmount = leadingWords > 0, haveComparative = false, haveDirection = false;
  bool all = false, up = false;
  std::string tissue;
  TfAmount amount = leading;
  Comparative comparative = Comparative::None;
  auto once = [&](bool& flag, const char* what) {
    if (flag) problems.push_back(std::string("two ") + what);
    flag = true;
  };
  while (i < end) {
    TfAmount a;
    std::string problem;
    Comparative c = Comparative::None;
    bool targetAll = false;
    std::string targetTissue;
    size_t n = 0;
    if (at(i, "by")) {
      n = matchAmount(i + 1, &a, &problem);
      if (n == 0) {
        problems.push_back("\"by\" is not followed by an amount");
        n = 0;
        i += 1;
        continue;
      }
      n += 1;
    } else {
      n = matchAmount(i, &a, &problem);
    }
    if (n > 0) {
      once(haveAmount, "amounts");
      amount = a;
      if (!problem.empty()) problems.push_back(problem);
    } else if ((n = matchComparative(i, &c)) > 0) {
      once(haveComparative, "comparatives (more/less opaque, sharper, ...)");
      comparative = c;
    } else if (at(i, "up") || at(i, "down")) {
      n = 1;
      once(haveDirection, "directions");
      up = at(i, "up");
    } else if ((n = matchTarget(i, &targetAll, &targetTissue)) > 0) {
      if (haveTarget) problems.push_back("two tissues (one command changes one tissue or all)");
      haveTarget = true;
      all = targetAll;
      tissue = targetTissue;
    } else if (at(i, "the") && i + 1 < end && !at(i + 1, "the")) {
      n = 1; // "the" before a word that is no tissue: that word is reported, not "the"
    } else {
      unknown_.push_back(w_[i]);
      n = 1;
    }
    i += n;
  }
  if (!unknown_.empty()) {
    std::string list;
    for (const auto& u : unknown_) list += (list.empty() ? "\"" : ", \"") + u + "\"";
    problems.insert(problems.begin(), "not understood: " + list);
  }
  // Verb-specific slots.
  if (isMake) {
    if (!haveComparative) problems.push_back("\"make\" needs more/less opaque, more/less transparent, sharper, softer, wider or narrower");
    else {
      const TfVerb map[] = {TfVerb::Show, TfVerb::MoreOpaque, TfVerb::LessOpaque, TfVerb::Sharpen,
                            TfVerb::Soften, TfVerb::Widen, TfVerb::Narrow};
      verb = map[static_cast<int>(comparative)];
    }
  } else if (haveComparative) {
    problems.push_back("\"" + verbWord + "\" takes no comparative (use \"make ... more opaque\")");
  }
  if (isShift) {
    if (!haveDirection) problems.push_back("\"" + verbWord + "\" needs a direction, up or down");
    verb = up ? TfVerb::ShiftUp : TfVerb::ShiftDown;
  } else if (haveDirection) {
    problems.push_back("\"" + verbWord + "\" takes no direction (up/down are for shift)");
  }
  if (verb == TfVerb::Reset && !haveTarget) haveTarget = all = true;
  if (!haveTarget) problems.push_back("no tissue named (a tissue of the vocabulary, or \"all\")");
  if (haveAmount) {
    if (verb == TfVerb::Show || verb == TfVerb::Hide || verb == TfVerb::Reset)
      problems.push_back(std::string("\"") + tfVerbName(verb) + "\" takes no amount");
    else if ((verb == TfVerb::MoreOpaque || verb == TfVerb::LessOpaque) && amount.kind == TfAmountKind::DataUnits)
      problems.push_back("an opacity change takes a word or a percentage, not HU");
    else if ((verb == TfVerb::ShiftUp || verb == TfVerb::ShiftDown) && amount.kind == TfAmountKind::Percent)
      problems.push_back("a shift takes a word or an amount in HU, not a percentage");
  }
  if (!problems.empty()) {
    std::string why;
    for (const auto& p : problems) why += (why.empty() ? "" : "; ") + p;
    return fail(why);
  }
  TfParseResult r;
  r.ok = true;
  r.command.verb = verb;
  r.command.allTissues = all;
  r.command.tissue = all ? std::string() : tissue;
  r.command.amount = amount;
  return r;
}

} // namespace

const char* tfVerbName(TfVerb verb) {
  switch (verb) {
  case TfVerb::Show: return "show";
  case TfVerb::Hide: return "hide";
  case TfVerb::MoreOpaque: return "more opaque";
  case TfVerb::LessOpaque: return "less opaque";
  case TfVerb::Sharpen: return "sharpen";
  case TfVerb::Soften: return "soften";
  case TfVerb::Widen: return "widen";
  case TfVerb::Narrow: return "narrow";
  case TfVerb::ShiftUp: return "shift up";
  case TfVerb::ShiftDown: return "shift down";
  case TfVerb::Reset: return "reset";
  }
  return "?";
}

TfParseResult parseTfCommand(const std::string& text, const TissueVocabulary& vocabulary) {
  return Parser(tokenize(text), vocabulary).run();
}

std::string describeTfCommand(const TfCommand& c) {
  std::string out = tfVerbName(c.verb);
  out += " ";
  out += c.allTissues ? "all" : c.tissue;
  switch (c.amount.kind) {
  case TfAmountKind::Default: break;
  case TfAmountKind::Slightly: out += " slightly"; break;
  case TfAmountKind::ALittle: out += " a little"; break;
  case TfAmountKind::Much: out += " much"; break;
  case TfAmountKind::Percent: out += " by " + formatNumber(c.amount.value) + "%"; break;
  case TfAmountKind::DataUnits: out += " by " + formatNumber(c.amount.value) + " HU"; break;
  }
  return out;
}

std::string describeTfGrammar(const TissueVocabulary& vocabulary) {
  return "verbs: show, hide, make ... more/less opaque (or transparent), sharpen, soften, widen, narrow, "
         "shift up/down, reset; amounts: slightly, a little, much, N%, N HU; tissues: " +
         vocabulary.describe() + ", all";
}

} // namespace shapetf
