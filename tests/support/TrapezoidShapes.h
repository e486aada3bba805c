#pragma once
// The trapezoid the plain C++ tests build from its corners (thesis Figure 4.3 names them).

#include <ShapeTF/core/Rgb.h>
#include <ShapeTF/core/Trapezoid.h>

namespace shapetf::test {

/// A trapezoid with corners `lowerLeft` <= `upperLeft` <= `upperRight` <= `lowerRight`
/// (normalized data values; not checked, so tests can build invalid ones), plateau `height`, and
/// every colour anchor `color`; the other members keep Trapezoid's defaults.
inline Trapezoid makeTrapezoid(float lowerLeft, float upperLeft, float upperRight, float lowerRight, float height,
                               const Rgb& color = {1, 1, 1}) {
  Trapezoid t;
  t.lowerLeft = lowerLeft;
  t.upperLeft = upperLeft;
  t.upperRight = upperRight;
  t.lowerRight = lowerRight;
  t.height = height;
  t.colors.fill(color);
  return t;
}

} // namespace shapetf::test
