#pragma once
/// \file
/// The visible window of the TF editor (thesis 4.2.3): zoom, scroll, and the data-axis ticks in
/// the units the description asks for.
///
/// Zoom z in [kMinZoom, kMaxZoom] shows 1/z of the data range; scroll s in [0,1] moves that window
/// from the left end (s = 0) to the right end (s = 1): it starts at s * (1 - 1/z). View
/// coordinate x in [0,1] spans the visible window, so a normalized position p is at
/// x = (p - start) * z and one view unit is 1/z normalized units: the same drag moves a point z
/// times less at zoom z than at zoom 1.
///
/// Axis units:
///   - Hounsfield: data values, dataMin + p * (dataMax - dataMin);
///   - Normalized: p itself, 0..1;
///   - Scalar: p * 2^bitsUsed, so entry i of the LUT is the scalar i and the range's last entry is
///     2^bitsUsed - 1 (for 12-bit CT, scalar = HU + 1024).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction.h>

#include <string>
#include <vector>

namespace shapetf {

constexpr float kMinZoom = 1.0f;  ///< Smallest zoom: the whole data range.
constexpr float kMaxZoom = 21.0f; ///< Largest zoom: 1/21 of the data range.

/// Units of the data axis (see the file description).
enum class AxisUnits {
  Hounsfield, ///< data values, dataMin .. dataMax
  Normalized, ///< normalized positions 0 .. 1
  Scalar      ///< scalars 0 .. 2^bitsUsed - 1
};

/// The visible window of the editor: zoom and scroll (see the file description).
struct EditorView {
  float zoom = 1.0f;   ///< Magnification in [kMinZoom, kMaxZoom]. Default 1.
  float scroll = 0.0f; ///< Window position in [0, 1], 0 the left end. Default 0.

  /// Normalized position at the left edge of the view.
  float visibleStart() const { return scroll * (1.0f - 1.0f / zoom); }
  /// The visible width in normalized positions (1/zoom).
  float visibleWidth() const { return 1.0f / zoom; }
  /// View x of normalized position p (outside [0,1] when p is not visible).
  float toView(float p) const { return (p - visibleStart()) * zoom; }
  /// Normalized position at view x.
  float toPosition(float x) const { return visibleStart() + x / zoom; }
};

/// Problems with zoom or scroll (not finite, outside their ranges) as sentences naming the value;
/// empty when the view is usable.
SHAPETF_EXPORT std::vector<std::string> checkView(const EditorView& view);

/// The view with zoom clamped to [kMinZoom, kMaxZoom] and scroll to [0,1] (NaN becomes the
/// default 1 or 0).
SHAPETF_EXPORT EditorView repairView(const EditorView& view);

/// Display value of normalized position p in `units`.
SHAPETF_EXPORT double toAxisValue(const TransferFunction& tf, AxisUnits units, double p);
/// Normalized position of display value v (inverse of toAxisValue).
SHAPETF_EXPORT double fromAxisValue(const TransferFunction& tf, AxisUnits units, double v);

/// One tick of the data axis.
struct AxisTick {
  float position = 0.0f; ///< normalized position of the tick
  double value = 0.0;    ///< its value in the axis units
  std::string label;     ///< its label, without needless decimals
};

/// Ticks on the visible window: a round step (1, 2 or 5 times a power of ten in the axis units)
/// giving between about 4 and `maxTicks` ticks, every multiple of the step inside the window,
/// labelled without needless decimals ("-1024" is not a multiple; "-1000", "0.25", "512").
SHAPETF_EXPORT std::vector<AxisTick> axisTicks(const TransferFunction& tf, AxisUnits units,
                                               const EditorView& view, int maxTicks = 9);

/// Short name of the units for the axis title: "HU", "normalized", "scalar".
SHAPETF_EXPORT const char* unitsName(AxisUnits units);

} // namespace shapetf
