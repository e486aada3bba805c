#pragma once
// Builders of SoTransferEditor's axis (ticks, labels, opacity scale, colourbar names, zoom
// read-out, slider tracks) and its read-out line, laid out in pixels so that no labels overlap.
// Internal, not installed.

#include "EditorSceneNodes.h"

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TransferFunction.h>

#include <string>

class SoSeparator;

namespace shapetf::internal {

/// Data axis with round ticks and labels in `units`, the opacity scale on the left, the zoom
/// read-out and the units name, sized for `screen` so that no two labels overlap: as many ticks
/// as their labels leave room for, fonts that shrink with the viewport.
void buildAxis(SoSeparator* root, const TransferFunction& tf, AxisUnits units, const EditorView& view,
               const ScreenMetrics& screen);

/// The read-out line, right-aligned at the top right of the curve area, its font fitted so that
/// it keeps clear of the "opacity" title. Empty text: nothing.
void buildReadout(SoSeparator* root, const std::string& text, const ScreenMetrics& screen);

} // namespace shapetf::internal
