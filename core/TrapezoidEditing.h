#pragma once
/// \file
/// The editing rules of the TF editor (thesis 4.2.1, Figure 4.7) as plain functions: which part of a
/// trapezoid moves how, and the restrictions a drag must keep.
///
/// Parts and their motion (dx in normalized positions, dh in opacity):
///   - LowerLeft, LowerRight: x only (dh ignored);
///   - UpperLeft, UpperRight: x and the height of the whole plateau;
///   - LeftSlope, RightSlope: both points of that slope by dx (dh ignored);
///   - Plateau: the whole trapezoid by dx, the height by dh.
/// A ramp (isSimple) keeps upperRight == lowerRight == 1: UpperRight only changes the height,
/// LowerRight and RightSlope do not move, Plateau moves only the two left points horizontally.
///
/// Restrictions: the result must be valid in the sense of checkTrapezoid() (nothing leaves [0,1],
/// height in [0,1], lowerLeft <= upperLeft and upperRight <= lowerRight so the lower points stay
/// out of the plateau's base projection, upperLeft <= upperRight). dragPart() accepts a proposal
/// only when it keeps all of them; otherwise the last valid state stays (the thesis's "last valid
/// position is restored"), there is no clamping to the limit.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid.h>

namespace shapetf {

enum class TrapezoidPart { LowerLeft, UpperLeft, UpperRight, LowerRight, LeftSlope, RightSlope, Plateau };

constexpr int kTrapezoidPartCount = 7;

/// Name of a part, e.g. "upperLeft", "plateau" (for messages).
SHAPETF_EXPORT const char* partName(TrapezoidPart part);

/// Whether `part` of `t` can move at all, and in which directions (a ramp's right points and
/// slope are fixed horizontally; LowerRight and RightSlope of a ramp do not move).
SHAPETF_EXPORT bool partMovesX(const Trapezoid& t, TrapezoidPart part);
SHAPETF_EXPORT bool partMovesHeight(const Trapezoid& t, TrapezoidPart part);

/// The unconstrained result of moving `part` of `start` by (dx, dh), following the motion rules
/// above; may be invalid.
SHAPETF_EXPORT Trapezoid movePart(const Trapezoid& start, TrapezoidPart part, float dx, float dh);

/// One motion event of a drag that began at `start` and has moved (dx, dh) in total: `current`
/// becomes movePart(start, ...) when that is valid and returns true; otherwise `current` (the last
/// valid state) is kept and the result is false.
SHAPETF_EXPORT bool dragPart(Trapezoid& current, const Trapezoid& start, TrapezoidPart part, float dx, float dh);

/// A ramp made from `t` (thesis 4.2.1 "isSimple"): the two left points stay, the two right points
/// move to the end of the range (1).
SHAPETF_EXPORT Trapezoid toRamp(const Trapezoid& t);

/// A trapezoid made from ramp `t`: the left points stay, lowerRight stays at 1, and upperRight
/// moves left by the width of the left slope (not below upperLeft), so the right slope mirrors the
/// left one.
SHAPETF_EXPORT Trapezoid fromRamp(const Trapezoid& t);

/// Share of the visible width a new trapezoid's base covers (its plateau covers half of that).
constexpr float kNewTrapezoidWidthShare = 0.4f;
/// Height of a new trapezoid.
constexpr float kNewTrapezoidHeight = 0.75f;

/// A new trapezoid centred in the visible range [visibleStart, visibleStart + visibleWidth], its
/// base kNewTrapezoidWidthShare of the visible width, its plateau half of its base, white.
SHAPETF_EXPORT Trapezoid newTrapezoidInView(float visibleStart, float visibleWidth);

} // namespace shapetf
