#include <ShapeTF/engines/SoLUT2D.h>

#include <ShapeTF/nodes/SoTFParams2D.h>

#include <Inventor/errors/SoDebugError.h>

#include <algorithm>
#include <vector>

SO_ENGINE_SOURCE(SoLUT2D);

void SoLUT2D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_ENGINE_INIT_CLASS(SoLUT2D, SoEngine, "Engine");
}

SoLUT2D::SoLUT2D() {
  SO_ENGINE_CONSTRUCTOR(SoLUT2D);
  SO_ENGINE_ADD_INPUT(params, (nullptr));
  SO_ENGINE_ADD_INPUT(bitsUsed, (12));
  SO_ENGINE_ADD_INPUT(gradientEntries, (shapetf::kDefaultGradientEntries));
  SO_ENGINE_ADD_OUTPUT(arrayColor, SoMFColor);
  SO_ENGINE_ADD_OUTPUT(arrayAlpha, SoMFFloat);
}

SoLUT2D::~SoLUT2D() = default;

void SoLUT2D::inputChanged(SoField*) { lutStale_ = true; }

const shapetf::Lut2D& SoLUT2D::getLut() {
  if (lutStale_) computeLut();
  return lut_;
}

void SoLUT2D::warnOnce(const std::string& key, const std::string& message) {
  currentWarnings_ += key + '\n';
  if (lastWarnings_.find(key + '\n') == std::string::npos) {
    SoDebugError::postWarning("SoLUT2D", "%s", message.c_str());
  }
}

void SoLUT2D::computeLut() {
  lutStale_ = false;
  currentWarnings_.clear();
  int bits = bitsUsed.getValue();
  if (bits < 1 || bits > 16) {
    const int clamped = std::clamp(bits, 1, 16);
    warnOnce("bits" + std::to_string(bits), "bitsUsed " + std::to_string(bits) +
                                                " is outside [1, 16]: using " + std::to_string(clamped));
    bits = clamped;
  }
  const int n = 1 << bits;
  int m = gradientEntries.getValue();
  if (m < 1 || m > shapetf::kMaxGradientEntries) {
    const int clamped = std::clamp(m, 1, shapetf::kMaxGradientEntries);
    warnOnce("entries" + std::to_string(m), "gradientEntries " + std::to_string(m) + " is outside [1, " +
                                                 std::to_string(shapetf::kMaxGradientEntries) + "]: using " +
                                                 std::to_string(clamped));
    m = clamped;
  }
  if (static_cast<long long>(n) * m > shapetf::kMaxLut2DEntries) {
    const int lowered = shapetf::kMaxLut2DEntries / n;
    warnOnce("limit" + std::to_string(m) + "x" + std::to_string(n),
             std::to_string(n) + " x " + std::to_string(m) + " entries exceed the limit of " +
                 std::to_string(shapetf::kMaxLut2DEntries) + ": using " + std::to_string(lowered) +
                 " gradient entries");
    m = lowered;
  }

  SoNode* node = params.getValue();
  shapetf::TransferFunction2D tf;
  if (node && node->isOfType(SoTFParams2D::getClassTypeId())) {
    std::vector<std::string> problems;
    tf = static_cast<SoTFParams2D*>(node)->toModel(&problems);
    for (const auto& p : problems) warnOnce(p, p);
    for (size_t i = 0; i < tf.primitives.size(); ++i) {
      const auto violations = shapetf::checkTrapezoid2D(tf.primitives[i]);
      if (violations.empty()) continue;
      const std::string text = "primitive " + std::to_string(i) + " is invalid (" +
                               shapetf::describeViolations(violations) + "): repaired for the LUT";
      warnOnce(text, text);
    }
  } else if (node) {
    const std::string text = std::string("params holds a ") + node->getTypeId().getName().getString() +
                             ", not an SoTFParams2D: the LUT is black and transparent";
    warnOnce(text, text);
  }
  lastWarnings_ = currentWarnings_;
  shapetf::sampleLut2D(tf, n, m, lut_);
}

void SoLUT2D::evaluate() {
  if (lutStale_) computeLut();
  const int count = lut_.size();
  static_assert(sizeof(shapetf::Rgb) == 3 * sizeof(float), "Rgb must be three packed floats");
  const auto* rgb = reinterpret_cast<const float(*)[3]>(lut_.colors.data());
  SO_ENGINE_OUTPUT(arrayColor, SoMFColor, setNum(count));
  SO_ENGINE_OUTPUT(arrayColor, SoMFColor, setValues(0, count, rgb));
  SO_ENGINE_OUTPUT(arrayAlpha, SoMFFloat, setNum(count));
  SO_ENGINE_OUTPUT(arrayAlpha, SoMFFloat, setValues(0, count, lut_.alpha.data()));
}
