#include <ShapeTF/core/EditorView.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf {

std::vector<std::string> checkView(const EditorView& view) {
  std::vector<std::string> problems;
  if (!std::isfinite(view.zoom) || view.zoom < kMinZoom || view.zoom > kMaxZoom) {
    problems.push_back("zoom " + std::to_string(view.zoom) + " is outside [1, 21]");
  }
  if (!std::isfinite(view.scroll) || view.scroll < 0.0f || view.scroll > 1.0f) {
    problems.push_back("scroll " + std::to_string(view.scroll) + " is outside [0, 1]");
  }
  return problems;
}

EditorView repairView(const EditorView& view) {
  EditorView v;
  v.zoom = std::isfinite(view.zoom) ? std::clamp(view.zoom, kMinZoom, kMaxZoom) : 1.0f;
  v.scroll = std::isfinite(view.scroll) ? std::clamp(view.scroll, 0.0f, 1.0f) : 0.0f;
  return v;
}

double toAxisValue(const TransferFunction& tf, AxisUnits units, double p) {
  switch (units) {
    case AxisUnits::Hounsfield: return tf.dataMin + p * (double(tf.dataMax) - tf.dataMin);
    case AxisUnits::Normalized: return p;
    case AxisUnits::Scalar: return p * std::ldexp(1.0, tf.bitsUsed);
  }
  return p;
}

double fromAxisValue(const TransferFunction& tf, AxisUnits units, double v) {
  switch (units) {
    case AxisUnits::Hounsfield: return (v - tf.dataMin) / (double(tf.dataMax) - tf.dataMin);
    case AxisUnits::Normalized: return v;
    case AxisUnits::Scalar: return v / std::ldexp(1.0, tf.bitsUsed);
  }
  return v;
}

namespace {

double roundStep(double span, int maxTicks) {
  const double raw = span / std::max(1, maxTicks - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10.0 * magnitude;
}

std::string formatValue(double value, double step) {
  int decimals = 0;
  if (step < 1.0) decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::fabs(value) < step * 1e-6) value = 0.0; // no "-0"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

} // namespace

std::vector<AxisTick> axisTicks(const TransferFunction& tf, AxisUnits units, const EditorView& view,
                                int maxTicks) {
  std::vector<AxisTick> ticks;
  const double a = toAxisValue(tf, units, view.visibleStart());
  const double b = toAxisValue(tf, units, view.visibleStart() + view.visibleWidth());
  const double lo = std::min(a, b), hi = std::max(a, b);
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = roundStep(hi - lo, maxTicks);
  const double eps = step * 1e-6;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
    AxisTick tick;
    tick.value = k * step;
    tick.position = static_cast<float>(fromAxisValue(tf, units, tick.value));
    tick.label = formatValue(tick.value, step);
    ticks.push_back(tick);
  }
  return ticks;
}

const char* unitsName(AxisUnits units) {
  switch (units) {
    case AxisUnits::Hounsfield: return "HU";
    case AxisUnits::Normalized: return "normalized";
    case AxisUnits::Scalar: return "scalar";
  }
  return "";
}

} // namespace shapetf
