#pragma once
/// \file
/// A linear RGB colour with components in [0,1], the colour type of the plain C++ core.

namespace shapetf {

/// A linear RGB colour, components in [0,1].
struct Rgb {
  float r = 0.0f; ///< red
  float g = 0.0f; ///< green
  float b = 0.0f; ///< blue


  /// Equal in every component (exact comparison).
  friend bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
  /// Not operator==.
  friend bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }
};

/// Linear interpolation: t = 0 gives a, t = 1 gives b (t is not clamped).
inline Rgb lerp(const Rgb& a, const Rgb& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

} // namespace shapetf
