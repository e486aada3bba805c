#pragma once
// The viewport SoTransferEditor is drawn in, and its camera fitted to it: the whole layout
// rectangle (core/EditorLayout.h) stays visible at any aspect, and the pixels per world unit that
// the labels are sized by. Internal, not installed.

#include "EditorSceneNodes.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/SbLinear.h>
#include <Inventor/SbViewVolume.h>

class SoOrthographicCamera;

namespace shapetf::internal {

class EditorScreen {
public:
  /// Records the viewport's size; true when it changed (then fitCamera() is due).
  bool setPixels(const SbVec2s& pixels);
  SbVec2s pixels() const { return pixels_; }
  /// The top of the layout rectangle: layout::kViewTop (1D) or layout::kView2DTop (with the 2D
  /// plane); true when it changed (then fitCamera() is due).
  bool setTop(float top);
  /// Centres the camera on the layout rectangle and sets its height so that the rectangle fits (Coin's ADJUST_CAMERA shows
  /// height x height*aspect, and for aspect < 1 scales that by 1/aspect) and updates metrics().
  void fitCamera(SoOrthographicCamera* camera);
  /// The camera's view volume in this viewport, as Coin's ADJUST_CAMERA mapping makes it.
  SbViewVolume viewVolume(SoOrthographicCamera* camera) const;
  const ScreenMetrics& metrics() const { return metrics_; }

private:
  SbVec2s pixels_{960, 600}; // until the first action says otherwise
  float top_ = layout::kViewTop;
  ScreenMetrics metrics_;
};

} // namespace shapetf::internal
