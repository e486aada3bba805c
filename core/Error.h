#pragma once
/// \file
/// The one exception type of the plain C++ core. Every message names what is wrong (the file,
/// field or value) so that a user can act on it; the Coin wrappers catch it and report it
/// through SoDebugError without losing the state they had.

#include <ShapeTF/ShapeTFExport.h>

#include <stdexcept>
#include <string>

namespace shapetf {

/// An error whose message names the file, field or value at fault.
class SHAPETF_EXPORT Error : public std::runtime_error {
public:
  /// An error with `message` (what() returns it).
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace shapetf
