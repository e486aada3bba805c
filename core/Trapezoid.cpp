#include <ShapeTF/core/Trapezoid.h>

namespace shapetf {

float trapezoidAlpha(const Trapezoid& t, float p) {
  if (p < t.lowerLeft || p > t.lowerRight) return 0.0f;
  if (p < t.upperLeft) return t.height * (p - t.lowerLeft) / (t.upperLeft - t.lowerLeft);
  if (p <= t.upperRight) return t.height;
  return t.height * (t.lowerRight - p) / (t.lowerRight - t.upperRight);
}

Rgb trapezoidColor(const Trapezoid& t, float p) {
  const auto a = t.colorAnchors();
  const auto& c = t.colors;
  auto between = [&](int k, float q) {
    const float width = a[k + 1] - a[k];
    return width > 0.0f ? lerp(c[k], c[k + 1], (q - a[k]) / width) : c[k];
  };
  // The pieces follow trapezoidAlpha(): a point on a zero-width slope belongs to the plateau.
  if (p < t.lowerLeft) return c[0];
  if (p > t.lowerRight) return c[5];
  if (p < a[1]) return between(0, p);
  if (p < t.upperLeft) return between(1, p);
  if (p <= t.upperRight) return between(2, p);
  if (p <= a[4]) return between(3, p);
  return between(4, p);
}

} // namespace shapetf
