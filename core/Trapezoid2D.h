#pragma once
/// \file
/// The primitive of a 2D transfer function (value x gradient magnitude, issue 16; thesis 8.3):
/// the 1D trapezoid of core/Trapezoid.h over the value axis times a second trapezoid over the
/// gradient-magnitude axis.
///
/// Positions on the value axis are normalized to the data range, positions on the gradient axis
/// to the gradient range (q = 0 is TransferFunction2D::gradientMin, q = 1 gradientMax). The
/// gradient trapezoid has no height and no colours of its own: its shape s(q) is
/// trapezoidAlpha() of a trapezoid with those four positions and height 1 (gradientShape()), so
/// that a zero-width slope is a step and the plateau includes both ends, exactly as in 1D.
///
///   opacity(p, q) = trapezoidAlpha(value, p) * s(q)      (= height * value shape * gradient shape)
///   colour(p, q)  = trapezoidColor(value, p)             (colours as in 1D, along the value axis)
///
/// The default gradient trapezoid covers the whole range with steps at both ends
/// (0, 0, 1, 1): s(q) = 1 for every q in [0, 1], so such a primitive behaves exactly like its 1D
/// trapezoid. Ramps are allowed on either axis: value.isSimple as in 1D, gradientIsSimple puts
/// gradientUpperRight = gradientLowerRight = 1 (a band open towards high gradients, for
/// boundaries). A band open towards low gradients (vessel interiors) is an ordinary trapezoid
/// with gradientLowerLeft = gradientUpperLeft = 0.
///
/// Restrictions (thesis 4.2.1) hold on each axis: the value trapezoid as in core/TrapezoidValidity.h,
/// and 0 <= gradientLowerLeft <= gradientUpperLeft <= gradientUpperRight <= gradientLowerRight <= 1,
/// all finite, for a gradient ramp gradientUpperRight = gradientLowerRight = 1.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <vector>

namespace shapetf {

/// A 2D primitive: the 1D trapezoid over the value axis times a trapezoid over the gradient axis.
struct Trapezoid2D {
  /// Number of entries a 2D primitive adds to a parameter vector: the 1D five, then the four
  /// gradient positions (see TransferFunction2D.h for the order).
  static constexpr int kParameterCount = Trapezoid::kParameterCount + 4;

  /// The value axis: positions, height, colours, flags and tissue name as in 1D.
  Trapezoid value;
  /// The gradient axis, normalized to the gradient range. Default: the whole range.
  float gradientLowerLeft = 0.0f;
  float gradientLowerRight = 1.0f; ///< See gradientLowerLeft.
  float gradientUpperLeft = 0.0f;  ///< See gradientLowerLeft.
  float gradientUpperRight = 1.0f; ///< See gradientLowerLeft.
  /// A ramp on the gradient axis: gradientUpperRight and gradientLowerRight sit at 1.
  bool gradientIsSimple = false;

  /// Equal when both axes and the flags are equal.
  friend bool operator==(const Trapezoid2D& a, const Trapezoid2D& b) {
    return a.value == b.value && a.gradientLowerLeft == b.gradientLowerLeft &&
           a.gradientLowerRight == b.gradientLowerRight && a.gradientUpperLeft == b.gradientUpperLeft &&
           a.gradientUpperRight == b.gradientUpperRight && a.gradientIsSimple == b.gradientIsSimple;
  }
  /// Not operator==.
  friend bool operator!=(const Trapezoid2D& a, const Trapezoid2D& b) { return !(a == b); }
};

/// A 2D primitive with `value` as its value axis and the full gradient range.
SHAPETF_EXPORT Trapezoid2D fullGradientRange(const Trapezoid& value);

/// The gradient axis as a 1D trapezoid of height 1 (white, untitled), so that the 1D validity,
/// repair and editing functions apply to it unchanged.
SHAPETF_EXPORT Trapezoid gradientTrapezoid(const Trapezoid2D& t);

/// Writes the four positions and the ramp flag of `g` into t's gradient axis (g's height,
/// colours and flags other than isSimple are ignored).
SHAPETF_EXPORT void setGradientTrapezoid(Trapezoid2D& t, const Trapezoid& g);

/// s(q): the gradient shape at normalized gradient q, in [0, 1] for a valid primitive.
SHAPETF_EXPORT float gradientShape(const Trapezoid2D& t, float q);

/// Opacity at (p, q) as defined above. Ignores `value.active`.
SHAPETF_EXPORT float trapezoid2DAlpha(const Trapezoid2D& t, float p, float q);

/// Whether s(q) = 1 on all of [0, 1] (gradientLowerLeft = gradientUpperLeft = 0 and
/// gradientUpperRight = gradientLowerRight = 1): the primitive is its 1D trapezoid.
SHAPETF_EXPORT bool coversFullGradientRange(const Trapezoid2D& t);

/// Every broken restriction of both axes: the value axis with the 1D field names (lowerLeft, ...,
/// height), then the gradient axis with the fields named gradientLowerLeft, gradientUpperLeft,
/// gradientUpperRight, gradientLowerRight and messages naming those fields. Empty when valid.
SHAPETF_EXPORT std::vector<Violation> checkTrapezoid2D(const Trapezoid2D& t);

/// True when checkTrapezoid2D() finds no violation.
inline bool isValid(const Trapezoid2D& t) { return checkTrapezoid2D(t).empty(); }

/// Each axis repaired as repairTrapezoid() does (the nearest valid positions); unchanged when valid.
SHAPETF_EXPORT Trapezoid2D repairTrapezoid2D(const Trapezoid2D& t);

} // namespace shapetf
