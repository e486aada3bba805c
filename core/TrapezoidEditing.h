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
/// out of the plateau's base projection, upperLeft <= upperRight).
///
/// Two ways to keep them during a drag:
///   - projectPart() (what the editor does): the target is the valid position nearest to the
///     requested one along the part's free axes. Every restriction on a part's motion is a bound
///     on dx alone or on dh alone, so the valid motions form a rectangle
///     [dxMin, dxMax] x [dhMin, dhMax] (partLimits()) and the nearest valid motion is the request
///     clamped to it: a point slides along the limit it meets, a forbidden component never blocks
///     an allowed one (a point at height 1 dragged right and up still moves right).
///   - dragPart() (the thesis's original rule): a proposal that breaks a restriction is refused
///     as a whole and the last valid state stays.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid.h>

namespace shapetf {

/// The draggable parts of a trapezoid (thesis Figure 4.7); their motion is in the file description.
enum class TrapezoidPart {
  LowerLeft,  ///< the lower left point (lowerLeft)
  UpperLeft,  ///< the upper left point (upperLeft and the height)
  UpperRight, ///< the upper right point (upperRight and the height)
  LowerRight, ///< the lower right point (lowerRight)
  LeftSlope,  ///< the left slope (lowerLeft and upperLeft together)
  RightSlope, ///< the right slope (upperRight and lowerRight together)
  Plateau     ///< the plateau (all four positions, and the height)
};

/// Number of TrapezoidPart values.
constexpr int kTrapezoidPartCount = 7;

/// Name of a part, e.g. "upperLeft", "plateau" (for messages).
SHAPETF_EXPORT const char* partName(TrapezoidPart part);

/// Whether `part` of `t` moves horizontally (a ramp's right points and slope are fixed
/// horizontally; LowerRight and RightSlope of a ramp do not move at all).
SHAPETF_EXPORT bool partMovesX(const Trapezoid& t, TrapezoidPart part);
/// Whether `part` of `t` changes the height (the upper points and the plateau).
SHAPETF_EXPORT bool partMovesHeight(const Trapezoid& t, TrapezoidPart part);

/// The unconstrained result of moving `part` of `start` by (dx, dh), following the motion rules
/// above; may be invalid.
SHAPETF_EXPORT Trapezoid movePart(const Trapezoid& start, TrapezoidPart part, float dx, float dh);

/// The refusal rule, for one motion event of a drag that began at `start` and has moved (dx, dh)
/// in total: `current` becomes movePart(start, ...) when that is valid and returns true;
/// otherwise `current` (the last valid state) is kept and the result is false.
SHAPETF_EXPORT bool dragPart(Trapezoid& current, const Trapezoid& start, TrapezoidPart part, float dx, float dh);

/// The motions (dx, dh) of `part` that keep a valid `start` valid: dx in [dxMin, dxMax], dh in
/// [dhMin, dhMax], each range containing 0. An axis the part does not move along has the range
/// [0, 0]. For an invalid `start` the ranges may be empty (min > max).
struct PartLimits {
  float dxMin = 0.0f; ///< smallest valid dx (<= 0)
  float dxMax = 0.0f; ///< largest valid dx (>= 0)
  float dhMin = 0.0f; ///< smallest valid dh (<= 0)
  float dhMax = 0.0f; ///< largest valid dh (>= 0)
};
/// The limits of the motions of `part` of `start` (see PartLimits).
SHAPETF_EXPORT PartLimits partLimits(const Trapezoid& start, TrapezoidPart part);

/// The valid trapezoid nearest to movePart(start, part, dx, dh) among the motions of `part`:
/// movePart() with dx and dh clamped to partLimits() (non-finite dx or dh count as 0). The
/// result is valid whenever `start` is; for an invalid `start` it is `start` itself.
SHAPETF_EXPORT Trapezoid projectPart(const Trapezoid& start, TrapezoidPart part, float dx, float dh);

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
