#include <ShapeTF/internal/LutEngineSupport.h>

#include <Inventor/engines/SoSubEngine.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>

#include <algorithm>

namespace ShapeTF::internal {

void warnOnce(const char* engine, const std::string& lastKeys, std::string& currentKeys, const std::string& key,
              const std::string& message) {
  currentKeys += key + '\n';
  if (lastKeys.find(key + '\n') == std::string::npos) SoDebugError::postWarning(engine, "%s", message.c_str());
}

int clampBitsUsed(int bits, const LutWarn& warn) {
  if (bits >= 1 && bits <= 16) return bits;
  const int clamped = std::clamp(bits, 1, 16);
  warn("bits" + std::to_string(bits),
       "bitsUsed " + std::to_string(bits) + " is outside [1, 16]: using " + std::to_string(clamped));
  return clamped;
}

void writeLutOutputs(SoEngineOutput& colorOutput, SoEngineOutput& alphaOutput, int count, const shapetf::Rgb* colors,
                     const float* alpha) {
  // shapetf::Rgb is three packed floats, which SoMFColor takes as an rgb[][3] array.
  static_assert(sizeof(shapetf::Rgb) == 3 * sizeof(float), "Rgb must be three packed floats");
  const auto* rgb = reinterpret_cast<const float(*)[3]>(colors);
  SO_ENGINE_OUTPUT(colorOutput, SoMFColor, setNum(count));
  SO_ENGINE_OUTPUT(colorOutput, SoMFColor, setValues(0, count, rgb));
  SO_ENGINE_OUTPUT(alphaOutput, SoMFFloat, setNum(count));
  SO_ENGINE_OUTPUT(alphaOutput, SoMFFloat, setValues(0, count, alpha));
}

} // namespace ShapeTF::internal
