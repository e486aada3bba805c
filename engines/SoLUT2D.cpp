#include <ShapeTF/engines/SoLUT2D.h>

#include <ShapeTF/internal/LutEngineSupport.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <algorithm>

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
  ShapeTF::internal::warnOnce("SoLUT2D", lastWarnings_, currentWarnings_, key, message);
}

void SoLUT2D::computeLut() {
  lutStale_ = false;
  currentWarnings_.clear();
  const auto warn = [this](const std::string& key, const std::string& message) { warnOnce(key, message); };
  const int n = 1 << ShapeTF::internal::clampBitsUsed(bitsUsed.getValue(), warn);
  int m = gradientEntries.getValue();
  if (m < 1 || m > shapetf::kMaxGradientEntries) {
    const int clamped = std::clamp(m, 1, shapetf::kMaxGradientEntries);
    warn("entries" + std::to_string(m), "gradientEntries " + std::to_string(m) + " is outside [1, " +
                                            std::to_string(shapetf::kMaxGradientEntries) + "]: using " +
                                            std::to_string(clamped));
    m = clamped;
  }
  if (static_cast<long long>(n) * m > shapetf::kMaxLut2DEntries) {
    const int lowered = shapetf::kMaxLut2DEntries / n;
    warn("limit" + std::to_string(m) + "x" + std::to_string(n),
         std::to_string(n) + " x " + std::to_string(m) + " entries exceed the limit of " +
             std::to_string(shapetf::kMaxLut2DEntries) + ": using " + std::to_string(lowered) + " gradient entries");
    m = lowered;
  }
  const auto tf = ShapeTF::internal::describedModel<SoTFParams2D>(
      params.getValue(), "primitive", &shapetf::TransferFunction2D::primitives,
      [](const shapetf::Trapezoid2D& t) { return shapetf::checkTrapezoid2D(t); }, warn);
  lastWarnings_ = currentWarnings_;
  shapetf::sampleLut2D(tf, n, m, lut_);
}

void SoLUT2D::evaluate() {
  if (lutStale_) computeLut();
  ShapeTF::internal::writeLutOutputs(arrayColor, arrayAlpha, lut_.size(), lut_.colors.data(), lut_.alpha.data());
}
