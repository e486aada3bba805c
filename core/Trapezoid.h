#pragma once
/// \file
/// The transfer-function primitive of the thesis (4.2.1): a trapezoid, or a ramp when `isSimple`.
///
/// Positions are normalized to [0,1] of the data range (p = 0 is the range's minimum, p = 1 its
/// maximum). The opacity at p, for a valid trapezoid, is:
///   - 0 for p < lowerLeft and p > lowerRight;
///   - height * (p - lowerLeft) / (upperLeft - lowerLeft) on [lowerLeft, upperLeft), a rising slope;
///   - height on [upperLeft, upperRight], the plateau (both ends included);
///   - height * (lowerRight - p) / (lowerRight - upperRight) on (upperRight, lowerRight].
/// A zero-width slope is therefore a step: with lowerLeft == upperLeft the opacity jumps from 0 to
/// height at p = lowerLeft. A ramp (isSimple) has upperRight == lowerRight == 1, so its plateau
/// runs to the right end of the range.
///
/// Colours sit at six anchors: lowerLeft, the middle of the left slope, upperLeft, upperRight, the
/// middle of the right slope and lowerRight; between anchors the colour is linear, left of the first
/// anchor it is the first colour, right of the last the last colour. At a zero-width slope (a step)
/// the point belongs to the plateau and takes the plateau's colour, as it takes its opacity.
///
/// `tissue` names what the primitive shows ("bone", "vessels"; empty when unnamed). It is a label,
/// not a parameter: the parameter vector and the opacity ignore it. Commands (core/TfCommand.h)
/// and the per-tissue PCA models (core/TissuePca.h) find primitives by it.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Rgb.h>

#include <array>
#include <string>

namespace shapetf {

struct Trapezoid {
  /// Number of entries a trapezoid adds to a parameter vector.
  static constexpr int kParameterCount = 5;
  /// Number of colour anchors.
  static constexpr int kColorCount = 6;

  float lowerLeft = 0.25f;
  float lowerRight = 0.75f;
  float upperLeft = 0.375f;
  float upperRight = 0.625f;
  float height = 1.0f;
  bool isSimple = false;
  bool active = true;
  bool useGlobalColors = false;
  std::array<Rgb, kColorCount> colors{{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}};
  std::string tissue;

  /// The anchor positions of `colors`, in order.
  std::array<float, kColorCount> colorAnchors() const {
    return {lowerLeft, 0.5f * (lowerLeft + upperLeft), upperLeft, upperRight,
            0.5f * (upperRight + lowerRight), lowerRight};
  }

  friend bool operator==(const Trapezoid& a, const Trapezoid& b) {
    return a.lowerLeft == b.lowerLeft && a.lowerRight == b.lowerRight && a.upperLeft == b.upperLeft &&
           a.upperRight == b.upperRight && a.height == b.height && a.isSimple == b.isSimple &&
           a.active == b.active && a.useGlobalColors == b.useGlobalColors && a.colors == b.colors &&
           a.tissue == b.tissue;
  }
  friend bool operator!=(const Trapezoid& a, const Trapezoid& b) { return !(a == b); }
};

/// Opacity of `t` at normalized position p, as defined above. Ignores `active`. The result is
/// only meaningful for a valid trapezoid (see checkTrapezoid()); it is never NaN for one.
SHAPETF_EXPORT float trapezoidAlpha(const Trapezoid& t, float p);

/// The trapezoid's own colour at p, interpolated between its six anchors (ignores
/// useGlobalColors: the caller decides where colours come from).
SHAPETF_EXPORT Rgb trapezoidColor(const Trapezoid& t, float p);

} // namespace shapetf
