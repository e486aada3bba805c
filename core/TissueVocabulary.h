#pragma once
/// \file
/// The tissue names a TF command understands and their synonyms ("arteries" means "vessels"),
/// read from a small text file (iv/tissues.vocab; format in docs/semantic.md):
///
///   # comment
///   NAME = SYNONYM, SYNONYM, ...
///
/// NAME is a tissue name as stored in Trapezoid::tissue (letters, digits, '-', '_'); a synonym is
/// one or more such words. Matching ignores case and repeated spaces. A NAME may have several
/// lines (their synonyms add up). A phrase that already belongs to another tissue, or that is a
/// word of the command grammar (core/TfCommand.h), is an error naming the file and line.

#include <ShapeTF/ShapeTFExport.h>

#include <string>
#include <vector>

namespace shapetf {

/// The tissue names and synonyms TF commands understand; see the file description.
class SHAPETF_EXPORT TissueVocabulary {
public:
  /// One tissue and the words that name it.
  struct Entry {
    std::string name;                          ///< the tissue name, lower case
    std::vector<std::vector<std::string>> phrases; ///< the name itself first, then each synonym, as words
  };

  /// Parses vocabulary text; `source` names it in errors ("FILE line N: ..."). Throws shapetf::Error.
  static TissueVocabulary parse(const std::string& text, const std::string& source);
  /// Reads and parses a file. Throws shapetf::Error naming the file when it cannot be read.
  static TissueVocabulary fromFile(const std::string& path);
  /// The vocabulary shipped as iv/tissues.vocab, compiled in.
  static TissueVocabulary builtIn();
  /// The text of iv/tissues.vocab as compiled in.
  static const char* builtInText();

  /// Adds `name` (lower-cased) as a tissue of its own when no entry has it, so that commands can
  /// name tissues of a TF that the vocabulary does not list. Returns false, changing nothing, for
  /// a name that is not a valid word or is already a synonym of another tissue.
  bool addTissue(const std::string& name);

  /// The longest phrase that starts at words[pos]: returns its word count and sets `tissue` to its
  /// entry's name; 0 when none matches. `words` are lower case.
  size_t match(const std::vector<std::string>& words, size_t pos, std::string* tissue) const;

  /// Every entry, in file order.
  const std::vector<Entry>& entries() const { return entries_; }
  /// The tissue names in file order.
  std::vector<std::string> names() const;
  /// One line for messages: "vessels (vessel, blood vessels, ...), bone (bones, skull, ...)".
  std::string describe() const;

  /// Whether `word` is a word of the command grammar (and so not usable as a tissue phrase).
  static bool isGrammarWord(const std::string& word);

private:
  std::vector<Entry> entries_;
  std::string addPhrase(const std::string& name, const std::vector<std::string>& words);
};

/// Lower-case ASCII copy of `s`.
SHAPETF_EXPORT std::string toLowerAscii(const std::string& s);

} // namespace shapetf
