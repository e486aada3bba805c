#pragma once
/// \file
/// Reading and writing .iv files with errors a user can act on. Coin reports read errors through
/// a global handler; these functions install their own for the duration of the call (and put the
/// previous one back), so every message names the file and, where Coin gives it, the line.

#include <ShapeTF/ShapeTFExport.h>

#include <string>
#include <vector>

class SoNode;
class SoSeparator;
class SoType;

namespace ShapeTF {

/// Reads a whole .iv file. Returns the root (reference count 0, as SoDB::readAll) or NULL with
/// `error` set ("FILE: cannot open ...", "FILE line N: Unknown field ..."). Coin's warnings while
/// reading (for example a type-mismatched field connection) go to `warnings` when given.
SHAPETF_EXPORT SoSeparator* readIvFile(const std::string& path, std::string* error,
                                       std::vector<std::string>* warnings = nullptr);

/// Reads .iv text from memory, with `name` standing for the file in messages.
SHAPETF_EXPORT SoSeparator* readIvString(const std::string& text, const std::string& name, std::string* error,
                                         std::vector<std::string>* warnings = nullptr);

/// The first node of `type` (or derived) under `root`, searching fields' nodes too; NULL if none.
SHAPETF_EXPORT SoNode* findFirstNode(SoNode* root, const SoType& type);

/// `root` as .iv ASCII text.
SHAPETF_EXPORT std::string writeIvString(SoNode* root);

/// Writes `root` to `path` through shapetf::writeFileAtomically(): a failed write leaves the old
/// file intact. Returns false with `error` set on failure.
SHAPETF_EXPORT bool writeIvFile(const std::string& path, SoNode* root, std::string* error);

} // namespace ShapeTF
