#pragma once
// Builders of SoTransferEditor's non-interactive geometry (axis, histogram, colourbars): each
// replaces the children of one separator from plain values. Internal, not installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TransferFunction.h>

#include <vector>

class SoSeparator;

namespace shapetf::internal {

/// How the editor's world maps to the viewport's pixels (labels are placed in pixels).
struct ScreenMetrics {
  float pixelsPerUnit = 694.0f; ///< pixels per world unit (the same in x and y)
  float visibleLeft = -0.1f, visibleRight = 1.04f, visibleBottom = -0.32f, visibleTop = 0.56f; ///< world
};

/// Font size for a label: `nominal` scaled by the pixels per unit, kept in [minimum, maximum].
float labelFont(const ScreenMetrics& m, float nominal, float minimum, float maximum);
/// A conservative estimate of a label's width in pixels (DejaVu Sans, `font` pixels).
float labelWidth(const std::string& text, float font);

/// Data axis with round ticks and labels in `units`, the opacity scale on the left, the zoom
/// read-out and the units name, sized for `screen` so that no two labels overlap: as many ticks
/// as their labels leave room for, fonts that shrink with the viewport.
void buildAxis(SoSeparator* root, const TransferFunction& tf, AxisUnits units, const EditorView& view,
               const ScreenMetrics& screen);

/// The read-out line, right-aligned at the top right of the curve area, its font fitted so that
/// it keeps clear of the "opacity" title. Empty text: nothing.
void buildReadout(SoSeparator* root, const std::string& text, const ScreenMetrics& screen);

/// Inactive trapezoids (they are not in the LUT's curve): a light translucent fill and a dashed
/// 1-pixel outline (6 pixels on, 4 off, drawn as segments: GL line stipple is not reliable),
/// grey, amber-grey for the selected one. Their draggers' own lines are not drawn.
void buildInactiveShapes(SoSeparator* root, const TransferFunction& tf, const EditorView& view, int selected,
                         float pixelsPerUnit);

struct HistogramInput {
  const float* counts = nullptr;
  int bins = 0;
  float rangeMin = 0.0f, rangeMax = 0.0f; ///< data units of the first bin's left and last bin's right edge
  bool logScale = false;
};

/// Grey bars behind the curves, the tallest bin at full curve height (log(1 + count) when
/// logScale). Nothing when there are no bins or the range is empty.
void buildHistogram(SoSeparator* root, const HistogramInput& histogram, const TransferFunction& tf,
                    const EditorView& view);

struct ColorBarInput {
  const TransferFunction* tf = nullptr;
  const Lut* lut = nullptr;
  int selected = -1;      ///< trapezoid under bar A; -1 for none
  bool modulateByAlpha = true;
  bool showGlobalBar = true;
  float pixelsPerUnit = 694.0f; ///< for the inactive outlines' dashes
};

/// Colourbars A (the selected primitive's colours over its base), B (the LUT, times alpha when
/// modulateByAlpha) and C (the global colourbar, when showGlobalBar), sampled at the visible
/// window's columns. Each bar has a dark frame so that black entries stay readable.
void buildColorBars(SoSeparator* root, const ColorBarInput& input, const EditorView& view);

/// Colour of bar B at normalized position p: LUT entry floor(p * N) (clamped to the table),
/// times its alpha when modulateByAlpha.
Rgb lutBarColor(const Lut& lut, float p, bool modulateByAlpha);

} // namespace shapetf::internal
