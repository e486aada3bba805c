#pragma once
// Builders of SoTransferEditor's curve-area geometry (histogram, colourbars, the resulting curve,
// inactive primitives): each replaces the children of one separator from plain values. The axis
// and read-out are in EditorAxis.h, the tissue names in EditorTissueLabels.h. Internal, not
// installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TransferFunction.h>

#include "EditorSceneNodes.h"

#include <vector>

class SoSeparator;

namespace shapetf::internal {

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
