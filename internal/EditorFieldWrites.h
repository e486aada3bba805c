#pragma once
// Small helpers of SoTransferEditor's controller sources: quiet field writes and its messages.
// Internal, not installed.

#include <Inventor/errors/SoDebugError.h>

#include <string>

namespace shapetf::internal {

/// Sets an editor field without running the command it stands for.
template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}

inline void warn(const std::string& message) { SoDebugError::postWarning("SoTransferEditor", "%s", message.c_str()); }
inline void error(const std::string& message) { SoDebugError::post("SoTransferEditor", "%s", message.c_str()); }

} // namespace shapetf::internal
