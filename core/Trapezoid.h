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

/// One primitive as a plain value; see the file description for the opacity and colour it
/// defines. The type does not enforce validity (core/TrapezoidValidity.h checks and repairs).
struct Trapezoid {
  /// Number of entries a trapezoid adds to a parameter vector.
  static constexpr int kParameterCount = 5;
  /// Number of colour anchors.
  static constexpr int kColorCount = 6;

  /// Where the rising slope starts (opacity 0), normalized position in [0, 1]. Default 0.25.
  float lowerLeft = 0.25f;
  /// Where the falling slope ends (opacity 0), in [upperRight, 1]. Default 0.75.
  float lowerRight = 0.75f;
  /// Where the plateau starts, in [lowerLeft, upperRight]. Default 0.375.
  float upperLeft = 0.375f;
  /// Where the plateau ends, in [upperLeft, lowerRight]. Default 0.625.
  float upperRight = 0.625f;
  /// Opacity of the plateau, in [0, 1] (the LUT's opacity per unit distance). Default 1.
  float height = 1.0f;
  /// A ramp: valid only with upperRight == lowerRight == 1. Default false.
  bool isSimple = false;
  /// Inactive primitives do not enter the LUT (trapezoidAlpha() ignores the flag). Default true.
  bool active = true;
  /// Take the colour from the transfer function's global colourbar instead of `colors`. Default
  /// false.
  bool useGlobalColors = false;
  /// Colours at the six anchors of colorAnchors(), in that order, components in [0, 1]. Default six
  /// times white.
  std::array<Rgb, kColorCount> colors{{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}};
  /// What the primitive shows ("bone"; a label, see the file description). Default "" (unnamed).
  std::string tissue;

  /// The anchor positions of `colors`, in order: lowerLeft, (lowerLeft + upperLeft) / 2,
  /// upperLeft, upperRight, (upperRight + lowerRight) / 2, lowerRight.
  std::array<float, kColorCount> colorAnchors() const {
    return {lowerLeft, 0.5f * (lowerLeft + upperLeft), upperLeft, upperRight,
            0.5f * (upperRight + lowerRight), lowerRight};
  }

  /// Every member equal, the tissue name included (exact float comparison).
  friend bool operator==(const Trapezoid& a, const Trapezoid& b) {
    return a.lowerLeft == b.lowerLeft && a.lowerRight == b.lowerRight && a.upperLeft == b.upperLeft &&
           a.upperRight == b.upperRight && a.height == b.height && a.isSimple == b.isSimple &&
           a.active == b.active && a.useGlobalColors == b.useGlobalColors && a.colors == b.colors &&
           a.tissue == b.tissue;
  }
  /// Not operator==.
  friend bool operator!=(const Trapezoid& a, const Trapezoid& b) { return !(a == b); }
};

/// Opacity of `t` at normalized position p, as defined above. Ignores `active`. The result is
/// only meaningful for a valid trapezoid (see checkTrapezoid()); for one it is never NaN when p
/// is not (a NaN p gives NaN).
SHAPETF_EXPORT float trapezoidAlpha(const Trapezoid& t, float p);

/// The trapezoid's own colour at p, interpolated between its six anchors as defined above (ignores
/// useGlobalColors and `active`: the caller decides where colours come from).
SHAPETF_EXPORT Rgb trapezoidColor(const Trapezoid& t, float p);

} // namespace shapetf
