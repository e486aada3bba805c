#include <ShapeTF/core/JointHistogram.h>

#include <ShapeTF/core/Error.h>

#include <cmath>
#include <string>

namespace shapetf {
namespace {

void checkRange(const char* what, float lo, float hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw Error(std::string("joint histogram: the ") + what + " range " + std::to_string(lo) + " " + std::to_string(hi) +
                " is not finite with lo < hi");
}

// Bin of x in [lo, hi] with `bins` bins, -1 outside; the last bin takes hi.
inline int binOf(double x, double lo, double hi, int bins) {
  if (!(x >= lo) || !(x <= hi)) return -1;
  const int b = static_cast<int>((x - lo) / (hi - lo) * bins);
  return b >= bins ? bins - 1 : b;
}

} // namespace

Histogram computeGradientHistogram(const Volume& gradient, int bins) {
  // One ulp above the largest magnitude: computeHistogram() compares in double, where the float
  // maxValue may round below the largest voxel's magnitude.
  const float hi = gradient.maxValue > 0.0f ? std::nextafter(gradient.maxValue, 2.0f * gradient.maxValue) : 1.0f;
  return computeHistogram(gradient, bins, 0.0f, hi);
}

JointHistogram computeJointHistogram(const Volume& values, const Volume& gradient, int valueBins, int gradientBins,
                                     float valueLo, float valueHi, float gradientLo, float gradientHi) {
  for (int bins : {valueBins, gradientBins}) {
    if (bins < 1 || bins > 4096)
      throw Error("joint histogram: " + std::to_string(bins) + " bins is outside [1, 4096]");
  }
  checkRange("value", valueLo, valueHi);
  checkRange("gradient", gradientLo, gradientHi);
  if (values.dims != gradient.dims || values.voxels.size() != gradient.voxels.size())
    throw Error("joint histogram: the value volume (" + std::to_string(values.dims[0]) + "x" + std::to_string(values.dims[1]) +
                "x" + std::to_string(values.dims[2]) + ") and the gradient volume (" + std::to_string(gradient.dims[0]) + "x" +
                std::to_string(gradient.dims[1]) + "x" + std::to_string(gradient.dims[2]) + ") differ in size");
  JointHistogram h;
  h.valueBins = valueBins;
  h.gradientBins = gradientBins;
  h.valueLo = valueLo;
  h.valueHi = valueHi;
  h.gradientLo = gradientLo;
  h.gradientHi = gradientHi;
  h.counts.assign(static_cast<std::size_t>(valueBins) * gradientBins, 0.0f);
  for (std::size_t i = 0; i < values.voxels.size(); ++i) {
    // Float arithmetic as Volume::valueAt() and the volumes' minValue/maxValue, so the extremes
    // fall inside default ranges.
    const float value = values.valueOffset + values.valueScale * static_cast<float>(values.voxels[i]);
    const float magnitude = gradient.valueOffset + gradient.valueScale * static_cast<float>(gradient.voxels[i]);
    const int v = binOf(value, valueLo, valueHi, valueBins);
    const int g = binOf(magnitude, gradientLo, gradientHi, gradientBins);
    if (v < 0 || g < 0) {
      ++h.outside;
      continue;
    }
    h.counts[static_cast<std::size_t>(g) * valueBins + v] += 1.0f;
  }
  return h;
}

JointHistogram computeJointHistogram(const Volume& values, const Volume& gradient, int valueBins, int gradientBins) {
  const float vlo = values.minValue, vhi = values.maxValue > values.minValue ? values.maxValue : values.minValue + 1.0f;
  const float ghi = gradient.maxValue > 0.0f ? gradient.maxValue : 1.0f;
  return computeJointHistogram(values, gradient, valueBins, gradientBins, vlo, vhi, 0.0f, ghi);
}

} // namespace shapetf
