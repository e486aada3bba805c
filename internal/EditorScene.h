#pragma once
// Builders of SoTransferEditor's non-interactive geometry (axis, histogram, colourbars): each
// replaces the children of one separator from plain values. Internal, not installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TransferFunction.h>

#include <vector>

class SoSeparator;

namespace shapetf::internal {

/// Data axis with round ticks and labels in `units`, the opacity scale on the left, the zoom
/// read-out and the units name.
void buildAxis(SoSeparator* root, const TransferFunction& tf, AxisUnits units, const EditorView& view);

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
};

/// Colourbars A (the selected primitive's colours over its base), B (the LUT, times alpha when
/// modulateByAlpha) and C (the global colourbar, when showGlobalBar), sampled at the visible
/// window's columns. Each bar has a dark frame so that black entries stay readable.
void buildColorBars(SoSeparator* root, const ColorBarInput& input, const EditorView& view);

/// Colour of bar B at normalized position p: LUT entry floor(p * N) (clamped to the table),
/// times its alpha when modulateByAlpha.
Rgb lutBarColor(const Lut& lut, float p, bool modulateByAlpha);

} // namespace shapetf::internal
