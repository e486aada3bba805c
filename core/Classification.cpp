#include <ShapeTF/core/Classification.h>

#include <algorithm>
#include <cmath>

namespace shapetf {

Classification makeClassification(const std::vector<Rgb>& colors, const std::vector<float>& alpha, float dataMin,
                                  float dataMax) {
  Classification t;
  t.dataMin = dataMin;
  t.dataMax = dataMax;
  const std::size_t n = std::min(colors.size(), alpha.size());
  t.rgba.resize(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const float a = std::isfinite(alpha[i]) ? std::clamp(alpha[i], 0.0f, 1.0f) : 0.0f;
    t.rgba[4 * i + 0] = std::clamp(colors[i].r, 0.0f, 1.0f);
    t.rgba[4 * i + 1] = std::clamp(colors[i].g, 0.0f, 1.0f);
    t.rgba[4 * i + 2] = std::clamp(colors[i].b, 0.0f, 1.0f);
    t.rgba[4 * i + 3] = a;
  }
  return t;
}

LutIndexMap lutIndexMap(const Classification& table, const Volume& volume) {
  const double span = static_cast<double>(table.dataMax) - static_cast<double>(table.dataMin);
  if (table.empty() || !(span > 0.0) || !std::isfinite(span)) return {0.0, 0.0};
  const double n = table.size();
  return {static_cast<double>(volume.valueScale) / span * n,
          (static_cast<double>(volume.valueOffset) - static_cast<double>(table.dataMin)) / span * n};
}

Rgba classify(const Classification& table, double x) {
  const int n = table.size();
  if (n == 0) return {};
  if (!(x > 0.0)) x = 0.0; // also catches NaN
  const double fl = std::floor(x);
  int i0 = fl >= n - 1 ? n - 1 : static_cast<int>(fl);
  const int i1 = std::min(i0 + 1, n - 1);
  const float f = i0 == n - 1 ? 0.0f : static_cast<float>(x - fl);
  const float* a = &table.rgba[4 * static_cast<std::size_t>(i0)];
  const float* b = &table.rgba[4 * static_cast<std::size_t>(i1)];
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f, a[3] + (b[3] - a[3]) * f};
}

float correctOpacity(float alpha, float ratio) {
  if (alpha <= 0.0f) return 0.0f;
  if (alpha >= 1.0f) return 1.0f;
  return 1.0f - std::pow(1.0f - alpha, ratio);
}

OpacityRangeQuery::OpacityRangeQuery(const Classification& table) {
  const int n = table.size();
  prefix_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) {
    prefix_[static_cast<std::size_t>(i) + 1] = prefix_[static_cast<std::size_t>(i)] + (table.rgba[4 * static_cast<std::size_t>(i) + 3] > 0.0f ? 1 : 0);
  }
  next_.assign(static_cast<std::size_t>(n), n);
  for (int i = n - 1; i >= 0; --i) {
    const bool opaque = table.rgba[4 * static_cast<std::size_t>(i) + 3] > 0.0f;
    next_[static_cast<std::size_t>(i)] = opaque ? i : (i + 1 < n ? next_[static_cast<std::size_t>(i) + 1] : n);
  }
}

bool OpacityRangeQuery::anyOpaque(int first, int last) const {
  const int n = static_cast<int>(prefix_.size()) - 1;
  if (n <= 0) return false;
  first = std::clamp(first, 0, n - 1);
  last = std::clamp(last, 0, n - 1);
  if (last < first) return false;
  return prefix_[static_cast<std::size_t>(last) + 1] - prefix_[static_cast<std::size_t>(first)] > 0;
}

int OpacityRangeQuery::firstEntryAt(double x) const {
  const int n = static_cast<int>(prefix_.size()) - 1;
  if (n <= 0 || !(x > 0.0)) return 0;
  return x >= n - 1 ? n - 1 : static_cast<int>(std::floor(x));
}

int OpacityRangeQuery::lastEntryAt(double x) const {
  const int n = static_cast<int>(prefix_.size()) - 1;
  if (n <= 0) return 0;
  if (std::isnan(x)) return n - 1;
  if (!(x >= 0.0)) return 0;
  return x >= n - 1 ? n - 1 : static_cast<int>(std::floor(x)) + 1;
}

int OpacityRangeQuery::nextOpaque(int first) const {
  const int n = static_cast<int>(next_.size());
  if (n == 0) return 0;
  return next_[static_cast<std::size_t>(std::clamp(first, 0, n - 1))];
}

bool OpacityRangeQuery::anyOpaqueForValues(const LutIndexMap& map, double smin, double smax) const {
  double x0 = map(smin), x1 = map(smax);
  if (x0 > x1) std::swap(x0, x1);
  // Positions clamp to the table exactly as classify() does; floor(x1) + 1 is the upper
  // interpolation partner.
  return anyOpaque(firstEntryAt(x0), lastEntryAt(x1));
}

} // namespace shapetf
