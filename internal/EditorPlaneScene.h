#pragma once
// Builder of SoTransferEditor's 2D plane drawing (issue 16; layout in core/Editor2DLayout.h): the
// joint histogram as a log-grey image, a frame, the gradient axis with its ticks and unit, each
// primitive's footprint (outer rectangle thin, inner rectangle thicker; amber for the selected
// one, grey-blue for others, grey for inactive ones), and a dashed line at the gradient position
// where the 1D view's profile is taken. Internal, not installed.

#include "EditorSceneNodes.h"

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <vector>

class SoSeparator;

namespace shapetf::internal {

struct PlaneInput {
  const TransferFunction2D* tf = nullptr;
  std::vector<float> counts; ///< joint histogram, index g * valueBins + v
  int valueBins = 0, gradientBins = 0;
  float valueMin = 0.0f, valueMax = 0.0f;       ///< data units of the histogram's value edges
  float gradientMin = 0.0f, gradientMax = 0.0f; ///< HU/mm of its gradient edges
  int selected = -1;
  float profileAt = -1.0f;          ///< gradient position of the 1D profile; < 0: none
  bool normalizedGradient = false;  ///< gradient labels 0..1 instead of HU/mm
};

/// Replace the children of `root` by the plane's histogram, frame and gradient axis / by the
/// footprints and the profile line; nothing when input.tf is NULL.
void buildPlaneBackdrop(SoSeparator* root, const PlaneInput& input, const EditorView& view, const ScreenMetrics& metrics);
void buildPlaneFootprints(SoSeparator* root, const PlaneInput& input, const EditorView& view,
                          const ScreenMetrics& metrics);

/// Read-out text of primitive `index` of `tf`: its value edges and gradient edges in the units
/// given (e.g. "vessels: 123 .. 226 HU, gradient 0 .. 400 HU/mm").
std::string describePrimitive2D(const TransferFunction2D& tf, int index, bool normalizedValue, bool scalarValue,
                                bool normalizedGradient);

} // namespace shapetf::internal
