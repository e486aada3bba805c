#pragma once
// Conversions between SoPCA's multi-value fields and std::vector, shared by nodes/SoPCA.cpp and
// nodes/SoPCACommands.cpp. Internal.

#include <ShapeTF/internal/JoinSentences.h>
#include <Inventor/fields/SoMFFloat.h>

#include <string>
#include <vector>

namespace ShapeTF::internal {

inline void setFloats(SoMFFloat& field, const std::vector<float>& values) {
  field.setNum(static_cast<int>(values.size()));
  if (!values.empty()) field.setValues(0, static_cast<int>(values.size()), values.data());
}

inline void setFloats(SoMFFloat& field, const std::vector<double>& values) {
  setFloats(field, std::vector<float>(values.begin(), values.end()));
}

inline std::vector<float> getFloats(const SoMFFloat& field) {
  const float* v = field.getValues(0);
  return std::vector<float>(v, v + field.getNum());
}

} // namespace ShapeTF::internal
