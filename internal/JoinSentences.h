#pragma once
// Problem lists as one status line: the nodes report several problems of a file or field at once.
#include <string>
#include <vector>

namespace ShapeTF::internal {

/// "a; b; c" (empty for no parts).
inline std::string joinSentences(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

} // namespace ShapeTF::internal
