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
///   target      = [ "the" ] ( tissue | "all" [ [ "the" ] "tissues" ] ) | "everything"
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
/// SoTFParams1D::dataRange (HU for CT). A number without a unit, a second target, amount,
/// comparative or direction, and a slot the verb does not take are errors.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TissueVocabulary.h>

#include <string>
#include <vector>

namespace shapetf {

/// What a command does; "make ... sharper" and the like resolve to the plain verbs.
enum class TfVerb {
  Show,       ///< "show": the target's primitives become active.
  Hide,       ///< "hide": the target's primitives become inactive.
  MoreOpaque, ///< "make ... more opaque" (or "less transparent"): higher plateaus.
  LessOpaque, ///< "make ... less opaque" (or "more transparent"): lower plateaus.
  Sharpen,    ///< "sharpen" or "make ... sharper": steeper slopes.
  Soften,     ///< "soften" or "make ... softer": shallower slopes.
  Widen,      ///< "widen" or "make ... wider": a wider primitive.
  Narrow,     ///< "narrow" or "make ... narrower": a narrower primitive.
  ShiftUp,    ///< "shift/move ... up": towards higher data values.
  ShiftDown,  ///< "shift/move ... down": towards lower data values.
  Reset       ///< "reset" or "restore": back to the reference (core/TfCommandEffect.h).
};

/// How much a command changes; the sizes of the word amounts are in core/TfCommandEffect.h.
enum class TfAmountKind {
  Default,  ///< No amount given.
  Slightly, ///< "slightly".
  ALittle,  ///< "a little" or "a bit".
  Much,     ///< "much" or "a lot".
  Percent,  ///< "N%" or "N percent", N in (0, 100].
  DataUnits ///< "N hu", N > 0, in the data units of the TF's data range.
};

/// The amount of a command.
struct TfAmount {
  TfAmountKind kind = TfAmountKind::Default; ///< Which kind of amount; default Default.
  double value = 0.0; ///< The number for Percent and DataUnits (0 for the other kinds).
};

/// A parsed command: verb, target and amount.
struct TfCommand {
  TfVerb verb = TfVerb::Show; ///< What to do. Default Show.
  bool allTissues = false;    ///< The target is every primitive ("all", "everything"). Default false.
  std::string tissue; ///< the vocabulary name (empty with allTissues)
  TfAmount amount;    ///< How much; Default kind when none was given.
};

/// What parseTfCommand() made of a text.
struct TfParseResult {
  bool ok = false;                       ///< True when the text follows the grammar; `command` is then set.
  TfCommand command;                     ///< The command (default-constructed when not ok).
  std::string error;                     ///< why it was not understood (empty when ok)
  std::vector<std::string> unknownWords; ///< words that fit no slot, in order
};

/// Parses `text` with `vocabulary` (see the grammar above). Never throws; a command that does not
/// follow the grammar gives ok == false and an `error` naming the words or slots at fault, all
/// problems joined by "; " (e.g. "not understood: \"purple\"; no tissue named (a tissue of the
/// vocabulary, or \"all\")"). "reset" without a target means all tissues.
SHAPETF_EXPORT TfParseResult parseTfCommand(const std::string& text, const TissueVocabulary& vocabulary);

/// The command in canonical words: the verb's tfVerbName(), the tissue or "all", then the amount
/// ("slightly", "a little", "much", "by 20%", "by 50 HU"; nothing for Default), e.g.
/// "sharpen vessels", "shift up bone by 50 HU".
SHAPETF_EXPORT std::string describeTfCommand(const TfCommand& command);

/// A line for messages listing what the parser understands: "verbs: ...; amounts: ...; tissues: "
/// followed by the vocabulary's names (TissueVocabulary::describe()) and "all".
SHAPETF_EXPORT std::string describeTfGrammar(const TissueVocabulary& vocabulary);

/// Name of a verb as in describeTfCommand(): "show", "more opaque", "shift up", ...
SHAPETF_EXPORT const char* tfVerbName(TfVerb verb);

} // namespace shapetf
