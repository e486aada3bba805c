#pragma once
/// \file
/// The editing rules of a 2D primitive in the editor's plane (issue 16): which handle moves which
/// positions, and the restrictions of thesis 4.2.1 on each axis (core/TrapezoidEditing.h).
///
/// Handles of the selected primitive in the plane (value p along x, gradient q along y):
///   - a value edge: the vertical line at one of lowerLeft, upperLeft, upperRight, lowerRight; it
///     moves that value position alone, as the 1D point of the same name moves horizontally;
///   - a gradient edge: the horizontal line at one of gradientLowerLeft ... gradientLowerRight;
///     it moves that gradient position alone;
///   - a corner: a point where a value edge meets the gradient edge of the same rectangle (outer:
///     a lower value point with a lower gradient point, inner: an upper one with an upper one); it
///     moves both positions at once;
///   - the body: a point at the centre of the inner rectangle; it moves the whole primitive on
///     both axes (the Plateau motion of each axis, heights unchanged).
/// Every motion goes through projectPart() on each axis separately (the gradient axis as the
/// height-1 trapezoid gradientTrapezoid()), so the result is the valid position nearest to the
/// request: a blocked axis slides along its limit while the other follows the pointer, and both
/// axes of a valid primitive stay valid. Heights never change in the plane (the 1D view edits
/// them). A gradient ramp (gradientIsSimple) keeps its right gradient points at 1, as a value ramp
/// does in 1D.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/Trapezoid2D.h>

#include <string>

namespace shapetf {

/// What a plane handle grabs: an edge, a corner or the body (see the file description).
enum class PlaneHandleKind { ValueEdge, GradientEdge, Corner, Body };

/// A handle of a primitive in the plane. `valueEdge` and `gradientEdge` are one of
/// TrapezoidPart::LowerLeft, UpperLeft, UpperRight, LowerRight (Plateau for the body); a value
/// edge ignores gradientEdge, a gradient edge ignores valueEdge.
struct PlaneHandle {
  PlaneHandleKind kind = PlaneHandleKind::Body; ///< what it grabs
  TrapezoidPart valueEdge = TrapezoidPart::Plateau;    ///< the value position it moves
  TrapezoidPart gradientEdge = TrapezoidPart::Plateau; ///< the gradient position it moves
  /// Equal when the kind and the positions it moves are equal.
  friend bool operator==(const PlaneHandle& a, const PlaneHandle& b) {
    return a.kind == b.kind && a.valueEdge == b.valueEdge && a.gradientEdge == b.gradientEdge;
  }
};

/// Number of plane handles of one primitive: 4 value edges, 4 gradient edges, 8 corners, the body.
constexpr int kPlaneHandleCount = 17;

/// Plane handle number i in [0, kPlaneHandleCount): the value edges (lowerLeft, upperLeft,
/// upperRight, lowerRight), the gradient edges in the same order, the outer corners (lowerLeft
/// with gradientLowerLeft, lowerRight with gradientLowerLeft, lowerLeft with gradientLowerRight,
/// lowerRight with gradientLowerRight), the inner corners (upperLeft / upperRight with
/// gradientUpperLeft / gradientUpperRight in the same order), the body. Out of range: the body.
SHAPETF_EXPORT PlaneHandle planeHandle(int i);

/// Index of `h` in planeHandle()'s order; -1 for a combination that is no handle (e.g. a corner
/// of a lower value edge with an upper gradient edge).
SHAPETF_EXPORT int planeHandleIndex(const PlaneHandle& h);

/// Name for messages, e.g. "gradient edge gradientUpperLeft", "corner upperRight/gradientUpperLeft".
SHAPETF_EXPORT std::string planeHandleName(const PlaneHandle& h);

/// Whether `h` of `t` moves along the value axis / the gradient axis at all (a ramp's right
/// points do not move on that axis).
SHAPETF_EXPORT bool planeHandleMovesValue(const Trapezoid2D& t, const PlaneHandle& h);
SHAPETF_EXPORT bool planeHandleMovesGradient(const Trapezoid2D& t, const PlaneHandle& h); ///< See planeHandleMovesValue().

/// The valid primitive nearest to moving `h` of `start` by dp (normalized value) and dq
/// (normalized gradient): projectPart() on each axis, heights unchanged. Non-finite motions count
/// as 0. Valid whenever `start` is valid on both axes; an axis that is invalid stays as it is.
SHAPETF_EXPORT Trapezoid2D projectPlaneHandle(const Trapezoid2D& start, const PlaneHandle& h, float dp, float dq);

/// Moves part `part` of the gradient axis of `start` by dq, as projectPart() moves the value
/// axis (LowerLeft ... LowerRight one position, LeftSlope / RightSlope both positions of that
/// slope, Plateau the whole band); the value axis stays. Used by the keyboard in the plane.
SHAPETF_EXPORT Trapezoid2D projectGradientPart(const Trapezoid2D& start, TrapezoidPart part, float dq);

} // namespace shapetf
