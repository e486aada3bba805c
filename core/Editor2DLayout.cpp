#include <ShapeTF/core/Editor2DLayout.h>

#include <algorithm>
#include <cmath>

namespace shapetf {

Footprint footprint(const Trapezoid2D& t, const EditorView& view) {
  Footprint f;
  const Trapezoid& v = t.value;
  f.outer = {view.toView(v.lowerLeft), view.toView(v.lowerRight), layout::planeY(t.gradientLowerLeft),
             layout::planeY(t.gradientLowerRight)};
  f.inner = {view.toView(v.upperLeft), view.toView(v.upperRight), layout::planeY(t.gradientUpperLeft),
             layout::planeY(t.gradientUpperRight)};
  return f;
}

float gradientBandCentre(const Trapezoid2D& t) { return 0.5f * (t.gradientUpperLeft + t.gradientUpperRight); }

TransferFunction profileAtGradient(const TransferFunction2D& tf, float q) {
  TransferFunction out = valueAxis(tf);
  for (std::size_t i = 0; i < tf.primitives.size(); ++i) out.trapezoids[i].height *= gradientShape(tf.primitives[i], q);
  return out;
}

std::vector<std::uint8_t> jointHistogramGrey(const std::vector<float>& counts, int valueBins, int gradientBins) {
  if (valueBins <= 0 || gradientBins <= 0) return {};
  const std::size_t n = static_cast<std::size_t>(valueBins) * static_cast<std::size_t>(gradientBins);
  if (counts.size() != n) return {};
  auto usable = [](float c) { return std::isfinite(c) && c > 0.0f ? c : 0.0f; };
  float peak = 0.0f;
  for (float c : counts) peak = std::max(peak, usable(c));
  if (peak <= 0.0f) return {};
  const double scale = 255.0 / std::log1p(static_cast<double>(peak));
  std::vector<std::uint8_t> grey(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double g = std::log1p(static_cast<double>(usable(counts[i]))) * scale;
    grey[i] = static_cast<std::uint8_t>(std::clamp(std::lround(g), 0L, 255L));
  }
  return grey;
}

} // namespace shapetf
