#pragma once
// Text of SoTransferEditor's read-out (the line at the top right and its `readout` field): values
// in the axis units, the dragged part's positions and height. Internal, not installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TrapezoidEditing.h>

#include <string>

namespace shapetf::internal {

/// Normalized position p as the axis shows it: "-120 HU", "0.250", "904" (scalars).
std::string axisValueText(const TransferFunction& tf, AxisUnits units, double p);

/// "plateau of #1: -80 HU .. 40 HU, height 0.62": the part's positions (a point's one, a line's
/// two ends) and, for parts that set it, the height. Empty for an index out of range.
std::string describePart(const TransferFunction& tf, AxisUnits units, int index, TrapezoidPart part);

/// "-120 HU, opacity 0.35": the value and the opacity under the pointer.
std::string pointerText(const TransferFunction& tf, AxisUnits units, double p, float opacity);

} // namespace shapetf::internal
