#pragma once
// A token-level look at .iv text before Coin reads it, for inputs that crash Coin 4.0.0's reader
// instead of failing cleanly. Internal: used by nodes/IvFile.cpp only.
//
// Known case: a `USE X` inside an engine while X itself is still being read (an ancestor block),
// e.g. `DEF P VRMLGroup { children SelectOne { type MFNode input USE P } }`. Coin rejects the
// engine as a node value, unreferences it, and the engine's reference takes X to zero while the
// reader still holds it: a use after free. Found by tests/fuzz/FuzzIv.cpp.

#include <string>

namespace ShapeTF::internal {

/// Empty when the text can go to Coin's reader; otherwise "line N: why" for the first refusal.
std::string findUnsafeIvConstruct(const std::string& text);

} // namespace ShapeTF::internal
