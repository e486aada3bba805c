#include <ShapeTF/core/Trapezoid.h>

namespace shapetf {

float trapezoidAlpha(const Trapezoid& t, float p) {
  if (p < t.lowerLeft || p > t.lowerRight) return 0.0f;
  if (p < t.upperLeft) return t.height * (p - t.lowerLeft) / (t.upperLeft - t.lowerLeft);
  if (p <= t.upperRight) return t.height;
  return t.height * (t.lowerRight - p) / (t.lowerRight - t.upperRight);
}

Rgb trapezoidColor(const Trapezoid& t, float p) {
  const auto anchors = t.colorAnchors();
  if (p <= anchors.front()) return t.colors.front();
  for (int i = 1; i < Trapezoid::kColorCount; ++i) {
    if (p <= anchors[i]) {
      const float width = anchors[i] - anchors[i - 1];
      // A zero-width segment is a colour step: p equal to both anchors takes the right one.
      if (width <= 0.0f) return t.colors[i];
      return lerp(t.colors[i - 1], t.colors[i], (p - anchors[i - 1]) / width);
    }
  }
  return t.colors.back();
}

} // namespace shapetf
