#pragma once
/// \file
/// English commands on a transfer function's tissues ("sharpen the vessels", "shift bone up
/// 50 HU"): the parsed form and a hand-written parser. What each command does to the parameters
/// is in core/TfCommandEffect.h.
///
/// Grammar (words are matched case-insensitively; ',', '.', '!' and '?' at a word's end are
/// dropped; "50hu" and "50%" split into a number and a unit):
/// \code
///   command     = [ "please" ] [ "try" "to" ] [ word-amount ] verb { slot } [ "please" ]
///   word-amount = "slightly" | "a" "little" | "a" "bit" | "much" | "a" "lot"
///   verb        = "show" | "hide" | "make" | "sharpen" | "soften" | "widen" | "narrow"
///               | "shift" | "move" | "reset" | "restore"
///   slot        = target | amount | "by" amount | comparative | direction    (each at most once)
///   target      = [ "the" ] ( tissue | "all" [ [ "the" ] "tissues" ] | "everything" )
///   tissue      = a name or synonym of the vocabulary (core/TissueVocabulary.h), longest match
///   amount      = word-amount | number ( "%" | "percent" ) | number "hu"
///   number      = digits [ "." digits ]
///   comparative = ( "more" | "less" ) ( "opaque" | "transparent" )
///               | "sharper" | "softer" | "wider" | "narrower"
///   direction   = "up" | "down"
/// \endcode
/// Which slots each verb takes:
///   - show, hide, reset/restore: a target (reset without one means all); no amount.
///   - make: a target and a comparative (more opaque = less transparent, sharper = sharpen, ...).
///   - sharpen, soften, widen, narrow: a target; an optional word or percentage or HU amount.
///   - shift/move: a target, a direction, an optional word or HU amount (no percentage).
///   - more/less opaque: an optional word or percentage amount (no HU).
/// Percentages lie in (0, 100], HU amounts are positive; "hu" means the data units of
/// SoTFParams1D::dataRange (HU for CT).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TissueVocabulary.h>

#include <string>
#include <vector>

namespace shapetf {

enum class TfVerb { Show, Hide, MoreOpaque, LessOpaque, Sharpen, Soften, Widen, Narrow, ShiftUp, ShiftDown, Reset };

enum class TfAmountKind { Default, Slightly, ALittle, Much, Percent, DataUnits };

struct TfAmount {
  TfAmountKind kind = TfAmountKind::Default;
  double value = 0.0; ///< the number for Percent and DataUnits
};

struct TfCommand {
  TfVerb verb = TfVerb::Show;
  bool allTissues = false;
  std::string tissue; ///< the vocabulary name (empty with allTissues)
  TfAmount amount;
};

struct TfParseResult {
  bool ok = false;
  TfCommand command;
  std::string error;                     ///< why it was not understood (empty when ok)
  std::vector<std::string> unknownWords; ///< words that fit no slot, in order
};

/// Parses `text` with `vocabulary` (see the grammar above). Never throws; a command that does not
/// follow the grammar gives ok == false and an `error` naming the words or slots at fault.
SHAPETF_EXPORT TfParseResult parseTfCommand(const std::string& text, const TissueVocabulary& vocabulary);

/// The command in canonical words, e.g. "sharpen vessels (default amount)", "shift bone up 50 HU".
SHAPETF_EXPORT std::string describeTfCommand(const TfCommand& command);

/// A line for messages listing what the parser understands, including the vocabulary's tissues.
SHAPETF_EXPORT std::string describeTfGrammar(const TissueVocabulary& vocabulary);

/// Name of a verb as in describeTfCommand(): "show", "more opaque", "shift up", ...
SHAPETF_EXPORT const char* tfVerbName(TfVerb verb);

} // namespace shapetf
