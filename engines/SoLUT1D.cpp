#include <ShapeTF/engines/SoLUT1D.h>

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/errors/SoDebugError.h>

#include <algorithm>
#include <vector>

SO_ENGINE_SOURCE(SoLUT1D);

void SoLUT1D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_ENGINE_INIT_CLASS(SoLUT1D, SoEngine, "Engine");
}

SoLUT1D::SoLUT1D() {
  SO_ENGINE_CONSTRUCTOR(SoLUT1D);
  SO_ENGINE_ADD_INPUT(params, (nullptr));
  SO_ENGINE_ADD_INPUT(bitsUsed, (12));
  SO_ENGINE_ADD_OUTPUT(arrayColor, SoMFColor);
  SO_ENGINE_ADD_OUTPUT(arrayAlpha, SoMFFloat);
}

SoLUT1D::~SoLUT1D() = default;

void SoLUT1D::inputChanged(SoField*) { lutStale_ = true; }

const shapetf::Lut& SoLUT1D::getLut() {
  if (lutStale_) computeLut();
  return lut_;
}

void SoLUT1D::warnOnce(const std::string& key, const std::string& message) {
  currentWarnings_ += key + '\n';
  if (lastWarnings_.find(key + '\n') == std::string::npos) {
    SoDebugError::postWarning("SoLUT1D", "%s", message.c_str());
  }
}

void SoLUT1D::computeLut() {
  lutStale_ = false;
  currentWarnings_.clear();
  int bits = bitsUsed.getValue();
  if (bits < 1 || bits > 16) {
    const int clamped = std::clamp(bits, 1, 16);
    warnOnce("bits" + std::to_string(bits), "bitsUsed " + std::to_string(bits) +
                                                " is outside [1, 16]: using " + std::to_string(clamped));
    bits = clamped;
  }
  const int entries = 1 << bits;

  SoNode* node = params.getValue();
  shapetf::TransferFunction tf;
  if (node && node->isOfType(SoTFParams1D::getClassTypeId())) {
    std::vector<std::string> problems;
    tf = static_cast<SoTFParams1D*>(node)->toModel(&problems);
    for (const auto& p : problems) warnOnce(p, p);
    for (size_t i = 0; i < tf.trapezoids.size(); ++i) {
      const auto violations = shapetf::checkTrapezoid(tf.trapezoids[i]);
      if (violations.empty()) continue;
      const std::string text = "trapezoid " + std::to_string(i) + " is invalid (" +
                               shapetf::describeViolations(violations) + "): repaired for the LUT";
      warnOnce(text, text);
    }
  } else if (node) {
    const std::string text = std::string("params holds a ") + node->getTypeId().getName().getString() +
                             ", not an SoTFParams1D: the LUT is black and transparent";
    warnOnce(text, text);
  }
  lastWarnings_ = currentWarnings_;
  shapetf::sampleLut(tf, entries, lut_);
}

void SoLUT1D::evaluate() {
  if (lutStale_) computeLut();
  const int n = lut_.size();
  // shapetf::Rgb is three packed floats, which SoMFColor takes as an rgb[][3] array.
  static_assert(sizeof(shapetf::Rgb) == 3 * sizeof(float), "Rgb must be three packed floats");
  const auto* rgb = reinterpret_cast<const float(*)[3]>(lut_.colors.data());
  SO_ENGINE_OUTPUT(arrayColor, SoMFColor, setNum(n));
  SO_ENGINE_OUTPUT(arrayColor, SoMFColor, setValues(0, n, rgb));
  SO_ENGINE_OUTPUT(arrayAlpha, SoMFFloat, setNum(n));
  SO_ENGINE_OUTPUT(arrayAlpha, SoMFFloat, setValues(0, n, lut_.alpha.data()));
}
