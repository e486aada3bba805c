#include "EditorHandles.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>

// EditorHandles::layout(): placing the 1D draggers (split from EditorHandles.cpp).

namespace shapetf::internal {
namespace {

template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}

} // namespace

void EditorHandles::layout(const TransferFunction& tf, const EditorView& view, int selected, TrapezoidPart focus,
                          bool showGlobalBar) {
  const int n = std::min(trapezoidCount(), static_cast<int>(tf.trapezoids.size()));
  for (int i = 0; i < n; ++i) {
    const Trapezoid& t = tf.trapezoids[i];
    TrapezoidHandles& h = trapezoids_[i];
    const bool isSelected = i == selected;
    auto* depth = static_cast<SoTranslation*>(h.group->getChild(0));
    setIfChanged(depth->translation, SbVec3f(0, 0, isSelected ? layout::kSelectedZ : 0.0f));
    auto* color = static_cast<SoBaseColor*>(h.group->getChild(1));
    auto* style = static_cast<SoDrawStyle*>(h.group->getChild(2));
    // Inactive primitives: grey.
    SbColor c = isSelected ? SbColor(1.0f, 0.8f, 0.2f) : SbColor(0.78f, 0.84f, 0.92f);
    if (!t.active) c = isSelected ? SbColor(0.85f, 0.72f, 0.45f) : SbColor(0.66f, 0.68f, 0.72f);
    if (color->rgb.getNum() != 1 || color->rgb[0] != c) color->rgb.setValue(c);
    setIfChanged(style->lineWidth, isSelected ? 3.0f : 2.0f);
    // An inactive primitive's lines are drawn dashed by the editor's scene (EditorScene): its
    // line draggers stay pickable but invisible (a drag shows their active geometry).
    setIfChanged(style->style, static_cast<int>(t.active ? SoDrawStyle::FILLED : SoDrawStyle::INVISIBLE));
    const float y = t.height * layout::kCurveHeight;
    const SbVec3f ll(view.toView(t.lowerLeft), 0, 0), ul(view.toView(t.upperLeft), y, 0),
        ur(view.toView(t.upperRight), y, 0), lr(view.toView(t.lowerRight), 0, 0);
    auto part = [&](TrapezoidPart p) { return h.parts[static_cast<int>(p)]; };
    setIfChanged(part(TrapezoidPart::LowerLeft)->translation, ll);
    setIfChanged(part(TrapezoidPart::UpperLeft)->translation, ul);
    setIfChanged(part(TrapezoidPart::UpperRight)->translation, ur);
    setIfChanged(part(TrapezoidPart::LowerRight)->translation, lr);
    const std::pair<SbVec3f, SbVec3f> lines[3] = {{ll, ul}, {ul, ur}, {ur, lr}};
    const TrapezoidPart lineParts[3] = {TrapezoidPart::LeftSlope, TrapezoidPart::Plateau, TrapezoidPart::RightSlope};
    for (int k = 0; k < 3; ++k) {
      auto* line = static_cast<SoTFLineDragger*>(part(lineParts[k]));
      setIfChanged(line->translation, SbVec3f(0, 0, 0));
      setIfChanged(line->point0, lines[k].first);
      setIfChanged(line->point1, lines[k].second);
    }
    for (int p = 0; p < kTrapezoidPartCount; ++p) {
      const auto tp = static_cast<TrapezoidPart>(p);
      const bool x = partMovesX(t, tp), hgt = partMovesHeight(t, tp);
      const int mode = x && hgt ? SoTFDragger::PLANE : (x ? SoTFDragger::HORIZONTAL : SoTFDragger::VERTICAL);
      setIfChanged(h.parts[p]->motion, mode);
    }
    for (SoSwitch* s : h.rampHidden) setIfChanged(s->whichChild, t.isSimple ? SO_SWITCH_NONE : SO_SWITCH_ALL);
  }
  const int m = std::min(colorPositionCount(), static_cast<int>(tf.globalColors.positions.size()));
  for (int j = 0; j < m; ++j) {
    setIfChanged(triangles_[j]->translation,
                 SbVec3f(view.toView(tf.globalColors.positions[j]), layout::kBarCBottom, layout::kPointZ));
  }
  setIfChanged(triangleSwitch_->whichChild, showGlobalBar ? SO_SWITCH_ALL : SO_SWITCH_NONE);
  const float trackW = layout::kScrollTrackRight - layout::kScrollTrackLeft;
  const float thumbW = trackW / view.zoom;
  auto* thumb = static_cast<SoTFScrollBarDragger*>(scrollThumb_);
  setIfChanged(thumb->thumbSize, SbVec2f(thumbW, layout::kSliderTop - layout::kSliderBottom));
  setIfChanged(thumb->translation,
               SbVec3f(layout::kScrollTrackLeft + view.scroll * (trackW - thumbW), layout::kSliderBottom, layout::kPointZ));
  const float zoomX = layout::kZoomTrackLeft + (view.zoom - kMinZoom) / (kMaxZoom - kMinZoom) *
                                                   (layout::kZoomTrackRight - layout::kZoomTrackLeft);
  setIfChanged(zoomKnob_->translation,
               SbVec3f(zoomX, 0.5f * (layout::kSliderBottom + layout::kSliderTop), layout::kPointZ));

  // The focus outline: a square around a point, a frame along a line.
  std::vector<SbVec3f> outline;
  if (selected >= 0 && selected < n) {
    const HandleId id{HandleId::Part, selected, focus};
    SoTFDragger* d = dragger(id);
    const bool shown = !(tf.trapezoids[selected].isSimple &&
                         (focus == TrapezoidPart::LowerRight || focus == TrapezoidPart::RightSlope));
    if (d && shown) {
      const float r = 0.017f, z = layout::kSelectedZ + layout::kPointZ + 0.001f;
      SbVec3f a = grabPoint(id), b = a;
      if (d->isOfType(SoTFLineDragger::getClassTypeId())) {
        auto* line = static_cast<SoTFLineDragger*>(d);
        a = line->point0.getValue();
        b = line->point1.getValue();
      }
      const SbVec3f corners[4] = {{std::min(a[0], b[0]) - r, std::min(a[1], b[1]) - r, z},
                                  {std::max(a[0], b[0]) + r, std::min(a[1], b[1]) - r, z},
                                  {std::max(a[0], b[0]) + r, std::max(a[1], b[1]) + r, z},
                                  {std::min(a[0], b[0]) - r, std::max(a[1], b[1]) + r, z}};
      outline.assign(corners, corners + 4);
      outline.push_back(corners[0]);
    }
  }
  auto* coords = static_cast<SoCoordinate3*>(focus_->getChild(3));
  auto* lines = static_cast<SoLineSet*>(focus_->getChild(4));
  bool same = coords->point.getNum() == static_cast<int>(outline.size());
  for (std::size_t i = 0; same && i < outline.size(); ++i) same = coords->point[static_cast<int>(i)] == outline[i];
  if (!same) {
    coords->point.setValues(0, static_cast<int>(outline.size()), outline.data());
    coords->point.setNum(static_cast<int>(outline.size()));
  }
  if (lines->numVertices.getNum() != 1 || lines->numVertices[0] != static_cast<int>(outline.size()))
    lines->numVertices.setValue(static_cast<int>(outline.size()));
}

} // namespace shapetf::internal
