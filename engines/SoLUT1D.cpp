#include <ShapeTF/engines/SoLUT1D.h>

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/internal/LutEngineSupport.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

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
  ShapeTF::internal::warnOnce("SoLUT1D", lastWarnings_, currentWarnings_, key, message);
}

void SoLUT1D::computeLut() {
  lutStale_ = false;
  currentWarnings_.clear();
  const auto warn = [this](const std::string& key, const std::string& message) { warnOnce(key, message); };
  const int entries = 1 << ShapeTF::internal::clampBitsUsed(bitsUsed.getValue(), warn);
  const auto tf = ShapeTF::internal::describedModel<SoTFParams1D>(
      params.getValue(), "trapezoid", &shapetf::TransferFunction::trapezoids,
      [](const shapetf::Trapezoid& t) { return shapetf::checkTrapezoid(t); }, warn);
  lastWarnings_ = currentWarnings_;
  shapetf::sampleLut(tf, entries, lut_);
}

void SoLUT1D::evaluate() {
  if (lutStale_) computeLut();
  ShapeTF::internal::writeLutOutputs(arrayColor, arrayAlpha, lut_.size(), lut_.colors.data(), lut_.alpha.data());
}
