#include "EditorScreen.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoOrthographicCamera.h>

#include <algorithm>

namespace shapetf::internal {

bool EditorScreen::setPixels(const SbVec2s& pixels) {
  if (pixels == pixels_ || pixels[0] <= 0 || pixels[1] <= 0) return false;
  pixels_ = pixels;
  return true;
}

bool EditorScreen::setTop(float top) {
  if (top == top_) return false;
  top_ = top;
  return true;
}

void EditorScreen::fitCamera(SoOrthographicCamera* camera) {
  namespace L = layout;
  const float w = L::kViewRight - L::kViewLeft, h = top_ - L::kViewBottom;
  const SbVec3f centreAt(0.5f * (L::kViewLeft + L::kViewRight), 0.5f * (L::kViewBottom + top_), 5.0f);
  if (camera->position.getValue() != centreAt) camera->position = centreAt;
  const float aspect = static_cast<float>(pixels_[0]) / pixels_[1];
  const float height = aspect >= 1.0f ? std::max(h, w / aspect) : std::max(w, h * aspect);
  if (camera->height.getValue() != height) camera->height = height;
  const SbViewVolume vv = viewVolume(camera);
  const SbVec3f centre = camera->position.getValue();
  metrics_.pixelsPerUnit = static_cast<float>(pixels_[1]) / vv.getHeight();
  metrics_.visibleLeft = centre[0] - 0.5f * vv.getWidth();
  metrics_.visibleRight = centre[0] + 0.5f * vv.getWidth();
  metrics_.visibleBottom = centre[1] - 0.5f * vv.getHeight();
  metrics_.visibleTop = centre[1] + 0.5f * vv.getHeight();
}

SbViewVolume EditorScreen::viewVolume(SoOrthographicCamera* camera) const {
  const float aspect = static_cast<float>(pixels_[0]) / pixels_[1];
  SbViewVolume vv = camera->getViewVolume(aspect);
  if (aspect < 1.0f) vv.scale(1.0f / aspect);
  return vv;
}

} // namespace shapetf::internal
