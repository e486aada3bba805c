#include <ShapeTF/core/Classification2D.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace shapetf {

Classification2D makeClassification2D(const std::vector<Rgb>& colors, const std::vector<float>& alpha, int valueEntries,
                                      int gradientEntries, float dataMin, float dataMax, float gradientMin, float gradientMax) {
  Classification2D t;
  t.dataMin = dataMin;
  t.dataMax = dataMax;
  t.gradientMin = gradientMin;
  t.gradientMax = gradientMax;
  if (valueEntries < 1 || gradientEntries < 1) return t;
  const std::size_t n = static_cast<std::size_t>(valueEntries) * static_cast<std::size_t>(gradientEntries);
  if (colors.size() != n || alpha.size() != n) return t;
  Classification flat = makeClassification(colors, alpha, dataMin, dataMax);
  t.rgba = std::move(flat.rgba);
  t.valueEntries = valueEntries;
  t.gradientEntries = gradientEntries;
  return t;
}

double gradientPosition(const Classification2D& t, double magnitude) {
  const double span = static_cast<double>(t.gradientMax) - static_cast<double>(t.gradientMin);
  if (!(span > 0.0) || !std::isfinite(span)) return 0.0;
  return (magnitude - t.gradientMin) / span * t.gradientEntries - 0.5;
}

Rgba classify2D(const Classification2D& t, double x, double magnitude) {
  const int n = t.valueEntries, m = t.gradientEntries;
  if (t.empty() || n < 1 || m < 1) return {};
  // Value axis exactly as classify() (core/Classification.h).
  if (!(x > 0.0)) x = 0.0;
  const double fx = std::floor(x);
  const int v0 = fx >= n - 1 ? n - 1 : static_cast<int>(fx);
  const int v1 = std::min(v0 + 1, n - 1);
  const float wx = v0 == n - 1 ? 0.0f : static_cast<float>(x - fx);
  // Gradient axis: rows at bin centres, clamped to the first and last row.
  double y = gradientPosition(t, magnitude);
  if (!(y > 0.0)) y = 0.0; // also NaN
  const double fy = std::floor(y);
  const int g0 = fy >= m - 1 ? m - 1 : static_cast<int>(fy);
  const int g1 = std::min(g0 + 1, m - 1);
  const float wy = g0 == m - 1 ? 0.0f : static_cast<float>(y - fy);
  auto entry = [&](int v, int g) { return &t.rgba[4 * (static_cast<std::size_t>(g) * n + v)]; };
  const float* a = entry(v0, g0);
  const float* b = entry(v1, g0);
  const float* c = entry(v0, g1);
  const float* d = entry(v1, g1);
  float out[4];
  for (int k = 0; k < 4; ++k) {
    const float lo = a[k] + (b[k] - a[k]) * wx;
    const float hi = c[k] + (d[k] - c[k]) * wx;
    out[k] = lo + (hi - lo) * wy;
  }
  return {out[0], out[1], out[2], out[3]};
}

Classification valueEnvelope(const Classification2D& t) {
  Classification e;
  e.dataMin = t.dataMin;
  e.dataMax = t.dataMax;
  if (t.empty()) return e;
  const int n = t.valueEntries, m = t.gradientEntries;
  e.rgba.assign(4 * static_cast<std::size_t>(n), 0.0f);
  for (int v = 0; v < n; ++v) {
    double weighted[3] = {0, 0, 0}, plain[3] = {0, 0, 0}, weight = 0.0;
    float top = 0.0f;
    for (int g = 0; g < m; ++g) {
      const float* p = &t.rgba[4 * (static_cast<std::size_t>(g) * n + v)];
      for (int k = 0; k < 3; ++k) {
        weighted[k] += static_cast<double>(p[k]) * p[3];
        plain[k] += p[k];
      }
      weight += p[3];
      top = std::max(top, p[3]);
    }
    float* out = &e.rgba[4 * static_cast<std::size_t>(v)];
    for (int k = 0; k < 3; ++k)
      out[k] = static_cast<float>(weight > 0.0 ? weighted[k] / weight : plain[k] / m);
    out[3] = top;
  }
  return e;
}

} // namespace shapetf
