#include "EditorHandles.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/draggers/SoTFTriangleDragger.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>

namespace shapetf::internal {
namespace {

constexpr float kClipMargin = 0.012f; // a handle at the window edge stays whole

void addClipPlanes(SoSeparator* sep) {
  auto* left = new SoClipPlane;
  left->plane = SbPlane(SbVec3f(1, 0, 0), -kClipMargin);
  auto* right = new SoClipPlane;
  right->plane = SbPlane(SbVec3f(-1, 0, 0), -1.0f - kClipMargin);
  sep->addChild(left);
  sep->addChild(right);
}

template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}

} // namespace

EditorHandles::EditorHandles(SoSeparator* root, EditorHandleListener* listener) : root_(root), listener_(listener) {
  root_->removeAllChildren();
  trapezoidRoot_ = new SoSeparator;
  triangleRoot_ = new SoSeparator;
  triangleSwitch_ = new SoSwitch;
  triangleSwitch_->whichChild = SO_SWITCH_ALL;
  addClipPlanes(triangleRoot_);
  triangleRoot_->addChild(triangleSwitch_);
  root_->addChild(trapezoidRoot_);
  root_->addChild(triangleRoot_);
  auto* sliders = new SoSeparator;
  auto* sliderColor = new SoBaseColor;
  sliderColor->rgb.setValue(0.55f, 0.75f, 1.0f);
  sliders->addChild(sliderColor);
  scrollThumb_ = new SoTFScrollBarDragger;
  zoomKnob_ = new SoTFPointDragger;
  zoomKnob_->motion = SoTFDragger::HORIZONTAL;
  sliders->addChild(scrollThumb_);
  sliders->addChild(zoomKnob_);
  root_->addChild(sliders);
  bind(scrollThumb_, {HandleId::Scroll, 0, TrapezoidPart::LowerLeft});
  bind(zoomKnob_, {HandleId::Zoom, 0, TrapezoidPart::LowerLeft});
}

EditorHandles::~EditorHandles() = default;

void EditorHandles::bind(SoTFDragger* dragger, const HandleId& id) {
  bindings_.push_back(std::make_unique<Binding>(Binding{this, id}));
  Binding* b = bindings_.back().get();
  dragger->addStartCallback(&EditorHandles::startCB, b);
  dragger->addMotionCallback(&EditorHandles::motionCB, b);
  dragger->addFinishCallback(&EditorHandles::finishCB, b);
}

void EditorHandles::startCB(void* data, SoDragger*) {
  auto* b = static_cast<Binding*>(data);
  b->owner->listener_->handleDragStarted(b->id);
}

void EditorHandles::motionCB(void* data, SoDragger* d) {
  auto* b = static_cast<Binding*>(data);
  b->owner->listener_->handleDragged(b->id, static_cast<SoTFDragger*>(d)->getDragDelta());
}

void EditorHandles::finishCB(void* data, SoDragger*) {
  auto* b = static_cast<Binding*>(data);
  b->owner->listener_->handleDragFinished(b->id);
}

EditorHandles::TrapezoidHandles EditorHandles::makeTrapezoid(int index) {
  TrapezoidHandles h;
  h.group = new SoSeparator;
  h.group->addChild(new SoTranslation); // depth offset of the selected primitive
  h.group->addChild(new SoBaseColor);
  h.group->addChild(new SoDrawStyle);
  h.parts.resize(kTrapezoidPartCount);
  auto part = [&](TrapezoidPart p) -> SoTFDragger*& { return h.parts[static_cast<int>(p)]; };
  part(TrapezoidPart::LeftSlope) = new SoTFLineDragger;
  part(TrapezoidPart::Plateau) = new SoTFLineDragger;
  part(TrapezoidPart::RightSlope) = new SoTFLineDragger;
  part(TrapezoidPart::LowerLeft) = new SoTFPointDragger;
  part(TrapezoidPart::UpperLeft) = new SoTFPointDragger;
  part(TrapezoidPart::UpperRight) = new SoTFPointDragger;
  part(TrapezoidPart::LowerRight) = new SoTFPointDragger;
  h.group->addChild(part(TrapezoidPart::LeftSlope));
  h.group->addChild(part(TrapezoidPart::Plateau));
  h.rampHidden[0] = new SoSwitch;
  h.rampHidden[0]->addChild(part(TrapezoidPart::RightSlope));
  h.group->addChild(h.rampHidden[0]);
  auto* points = new SoSeparator;
  auto* lift = new SoTranslation;
  lift->translation.setValue(0.0f, 0.0f, layout::kPointZ);
  points->addChild(lift);
  points->addChild(part(TrapezoidPart::LowerLeft));
  points->addChild(part(TrapezoidPart::UpperLeft));
  points->addChild(part(TrapezoidPart::UpperRight));
  h.rampHidden[1] = new SoSwitch;
  h.rampHidden[1]->addChild(part(TrapezoidPart::LowerRight));
  points->addChild(h.rampHidden[1]);
  h.group->addChild(points);
  for (int p = 0; p < kTrapezoidPartCount; ++p) {
    bind(h.parts[p], {HandleId::Part, index, static_cast<TrapezoidPart>(p)});
  }
  return h;
}

void EditorHandles::rebuild(int trapezoids, int colorPositions) {
  if (trapezoids == trapezoidCount() && colorPositions == colorPositionCount()) return;
  // Bindings of the scroll thumb and zoom knob (the first two) stay; the others go with their draggers.
  bindings_.resize(2);
  trapezoidRoot_->removeAllChildren();
  trapezoids_.clear();
  addClipPlanes(trapezoidRoot_);
  for (int i = 0; i < trapezoids; ++i) {
    trapezoids_.push_back(makeTrapezoid(i));
    trapezoidRoot_->addChild(trapezoids_.back().group);
  }
  triangleSwitch_->removeAllChildren();
  triangles_.clear();
  for (int j = 0; j < colorPositions; ++j) {
    auto* t = new SoTFTriangleDragger;
    triangles_.push_back(t);
    triangleSwitch_->addChild(t);
    bind(t, {HandleId::ColorPosition, j, TrapezoidPart::LowerLeft});
  }
}

void EditorHandles::layout(const TransferFunction& tf, const EditorView& view, int selected, bool showGlobalBar) {
  const int n = std::min(trapezoidCount(), static_cast<int>(tf.trapezoids.size()));
  for (int i = 0; i < n; ++i) {
    const Trapezoid& t = tf.trapezoids[i];
    TrapezoidHandles& h = trapezoids_[i];
    const bool isSelected = i == selected;
    auto* depth = static_cast<SoTranslation*>(h.group->getChild(0));
    setIfChanged(depth->translation, SbVec3f(0, 0, isSelected ? layout::kSelectedZ : 0.0f));
    auto* color = static_cast<SoBaseColor*>(h.group->getChild(1));
    auto* style = static_cast<SoDrawStyle*>(h.group->getChild(2));
    SbColor c = isSelected ? SbColor(1.0f, 0.8f, 0.2f) : SbColor(0.78f, 0.84f, 0.92f);
    if (!t.active) c = isSelected ? SbColor(0.62f, 0.52f, 0.3f) : SbColor(0.42f, 0.44f, 0.48f);
    if (color->rgb.getNum() != 1 || color->rgb[0] != c) color->rgb.setValue(c);
    setIfChanged(style->lineWidth, isSelected ? 3.0f : 2.0f);
    setIfChanged(style->linePattern, static_cast<unsigned short>(t.active ? 0xffff : 0x0f0f));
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
}

SoTFDragger* EditorHandles::dragger(const HandleId& id) const {
  switch (id.kind) {
    case HandleId::Part:
      if (id.index < 0 || id.index >= trapezoidCount()) return nullptr;
      return trapezoids_[id.index].parts[static_cast<int>(id.part)];
    case HandleId::ColorPosition:
      return id.index >= 0 && id.index < colorPositionCount() ? triangles_[id.index] : nullptr;
    case HandleId::Scroll: return scrollThumb_;
    case HandleId::Zoom: return zoomKnob_;
  }
  return nullptr;
}

SbVec3f EditorHandles::grabPoint(const HandleId& id) const {
  SoTFDragger* d = dragger(id);
  if (!d) return SbVec3f(0, 0, 0);
  const SbVec3f t = d->translation.getValue();
  if (d->isOfType(SoTFLineDragger::getClassTypeId())) {
    auto* line = static_cast<SoTFLineDragger*>(d);
    return t + 0.5f * (line->point0.getValue() + line->point1.getValue());
  }
  if (id.kind == HandleId::ColorPosition) return t + SbVec3f(0, -0.6f * layout::kTriangleDepth, 0);
  if (id.kind == HandleId::Scroll) {
    const SbVec2f s = static_cast<SoTFScrollBarDragger*>(d)->thumbSize.getValue();
    return t + SbVec3f(0.5f * s[0], 0.5f * s[1], 0);
  }
  return t;
}

} // namespace shapetf::internal
