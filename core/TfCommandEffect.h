#pragma once
/// \file
/// What a parsed TF command (core/TfCommand.h) does to the trapezoids of its tissue: a fixed,
/// documented change of the parameters, the same on every data set.
///
/// Amounts: a relative amount f is 0.10 for "slightly", 0.20 for "a little", 0.25 with no amount,
/// 0.50 for "much" and N/100 for "N%". An HU amount d is in data units (SoTFParams1D::dataRange),
/// i.e. d / (dataMax - dataMin) in normalized positions; shifts without an HU amount move 10, 20,
/// 50 or 100 HU for slightly, a little, none, much.
///
/// Per trapezoid t of the tissue (positions normalized, h = height; a ramp keeps upperRight =
/// lowerRight = 1 and its right points never move):
///   - show / hide: active = TRUE / FALSE.
///   - more opaque: h' = h + f (1 - h) (the transparency 1 - h shrinks by f); less opaque:
///     h' = h (1 - f). Neither leaves [0, 1].
///   - sharpen / soften: each slope's width w = upperLeft - lowerLeft (and lowerRight - upperRight)
///     becomes w (1 - f) / w (1 + f), or w - d / w + d for an HU amount; the plateau stays and the
///     lower points move. Softening stops at 0 and 1, sharpening at zero width (a step).
///   - widen / narrow: the four points scale about the window's centre (lowerLeft + lowerRight) / 2
///     (a ramp: about 1) by s = 1 + f / 1 - f, or so that the window lowerRight - lowerLeft grows
///     or shrinks by d. Widening stops where the window reaches 0 or 1 (s is reduced).
///   - shift up / down: every point (a ramp: its left points) moves by +d / -d, stopping where a
///     point reaches 0 or 1.
///   - reset: the trapezoid becomes the one at the same index of the reset target (the stored TF or
///     the PCA mean, chosen by the caller).
/// Every stop at a limit is named in TfCommandResult::notes, so nothing is clamped unseen; the
/// result always keeps the thesis restrictions (core/TrapezoidValidity.h).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TfCommand.h>
#include <ShapeTF/core/TransferFunction.h>

#include <string>
#include <vector>

namespace shapetf {

/// What applying a TF command gave.
struct TfCommandResult {
  bool ok = false;                  ///< true when the command was applied
  TransferFunction tf;              ///< the changed TF (a copy of the input when !ok)
  std::vector<int> changed;         ///< indices of the trapezoids the command addressed
  std::vector<std::string> notes;   ///< limits reached, "already shown", ...
  std::string message;              ///< one line: what was done, or why nothing was
};

/// The relative amount f of the table above (Percent: value / 100); 0 for DataUnits.
SHAPETF_EXPORT double relativeAmount(const TfAmount& amount);
/// The HU amount of a shift without an HU value (10, 20, 50, 100); the value for DataUnits.
SHAPETF_EXPORT double shiftAmount(const TfAmount& amount);

/// Applies `command` to a copy of `tf`. `resetTarget` is used by reset only: it must have as many
/// trapezoids as `tf` (else ok == false and the message says so); NULL refuses reset. A tissue
/// that no trapezoid of `tf` carries gives ok == false, a message naming the TF's tissues and no
/// change. Never throws.
SHAPETF_EXPORT TfCommandResult applyTfCommand(const TransferFunction& tf, const TfCommand& command,
                                              const TransferFunction* resetTarget);

} // namespace shapetf
