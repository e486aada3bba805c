#pragma once
// A token-level look at .iv text before Coin reads it, for inputs that crash or hang Coin 4.0.0's
// reader instead of failing cleanly. Internal: used by nodes/IvFile.cpp only.
//
// Known cases:
// - A `USE X` inside an engine while X itself is still being read (an ancestor block),
//   e.g. `DEF P VRMLGroup { children SelectOne { type MFNode input USE P } }`. Coin rejects the
//   engine as a node value, unreferences it, and the engine's reference takes X to zero while the
//   reader still holds it: a use after free. Found by tests/fuzz/FuzzIv.cpp.
// - Blocks nested thousands deep: Coin's reader recurses once per level and overflows the stack
//   (a segmentation fault at about 20,000 levels with an 8 MB stack, far fewer under ASan).
// - File and VRMLInline nodes: Coin reads the files they name while reading the scene, with the
//   same SoDB::read that takes a 3D Studio file to its looping importer. Their names are returned
//   so that the caller checks those files as well; a name set by a field connection cannot be
//   checked and is refused.

#include <string>
#include <vector>

namespace ShapeTF::internal {

/// The deepest nesting of { } blocks that is read.
constexpr int kMaxIvNesting = 1000;

struct IvReference {
  int line = 0;
  std::string nodeType; ///< "File", "VRMLInline"
  std::string name;     ///< the file name as written
};

struct IvPreflight {
  /// Empty when the text can go to Coin's reader; otherwise "line N: why" for the first refusal.
  std::string refusal;
  /// The files File and VRMLInline nodes name, to be checked before Coin reads them.
  std::vector<IvReference> references;
};

IvPreflight preflightIv(const std::string& text);

} // namespace ShapeTF::internal
