#include "EditorHandles.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/draggers/SoTFTriangleDragger.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoPickedPoint.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoEvent.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoPickStyle.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <cmath>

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
  // Outline of the part the keyboard moves (Tab, arrows): drawn, never picked.
  focus_ = new SoSeparator;
  auto* unpickable = new SoPickStyle;
  unpickable->style = SoPickStyle::UNPICKABLE;
  auto* focusColor = new SoBaseColor;
  focusColor->rgb.setValue(1.0f, 1.0f, 1.0f);
  auto* focusStyle = new SoDrawStyle;
  focusStyle->lineWidth = 1.0f;
  focus_->addChild(unpickable);
  focus_->addChild(focusColor);
  focus_->addChild(focusStyle);
  focus_->addChild(new SoCoordinate3);
  focus_->addChild(new SoLineSet);
  auto* clipped = new SoSeparator; // clipped to the visible window like the handles
  addClipPlanes(clipped);
  clipped->addChild(focus_);
  root_->addChild(clipped);
  plane_ = std::make_unique<EditorPlaneHandles>(root_);
  bind(scrollThumb_, {HandleId::Scroll, 0, TrapezoidPart::LowerLeft});
  bind(zoomKnob_, {HandleId::Zoom, 0, TrapezoidPart::LowerLeft});
}

EditorHandles::~EditorHandles() = default;

void EditorHandles::bind(SoTFDragger* dragger, const HandleId& id) {
  bindings_.push_back(std::make_unique<Binding>(Binding{this, id, dragger}));
  Binding* b = bindings_.back().get();
  dragger->setPressChooser(&EditorHandles::choosePressCB, b);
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
  points->addChild(new SoDrawStyle); // points are drawn also for an inactive (invisible-lined) primitive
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

void EditorHandles::rebuild(int trapezoids, int colorPositions, int planePrimitives) {
  if (trapezoids == trapezoidCount() && colorPositions == colorPositionCount() &&
      planePrimitives == plane_->primitiveCount())
    return;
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
  plane_->rebuild(planePrimitives);
  for (int i = 0; i < planePrimitives; ++i)
    for (int k = 0; k < kPlaneHandleCount; ++k) bind(plane_->dragger(i, k), {HandleId::Plane, i, TrapezoidPart::LowerLeft, k});
}

void EditorHandles::layoutPlane(const TransferFunction2D& tf, const EditorView& view, int selected) {
  plane_->layout(tf, view, selected);
}

const EditorHandles::Binding* EditorHandles::bindingOf(const SoTFDragger* d) const {
  for (const auto& b : bindings_)
    if (b->dragger == d) return b.get();
  return nullptr;
}

PressCandidate EditorHandles::measure(const HandleId& id, const SbViewVolume& volume, const SbVec2f& pointer,
                                      const SbVec2f& size) const {
  auto toPixels = [&](const SbVec3f& world) {
    SbVec3f screen;
    volume.projectToScreen(world, screen);
    return SbVec2f(screen[0] * size[0], screen[1] * size[1]);
  };
  PressCandidate c;
  c.id = id;
  SoTFDragger* d = dragger(id);
  if (id.kind == HandleId::ColorPosition || id.kind == HandleId::Scroll) {
    c.rank = 2; // areas: picked only where the pointer is inside them
    c.distance = 0.0f;
  } else if (d->isOfType(SoTFLineDragger::getClassTypeId())) {
    auto* line = static_cast<SoTFLineDragger*>(d);
    const SbVec3f t = d->translation.getValue();
    const SbVec2f a = toPixels(t + line->point0.getValue()), b = toPixels(t + line->point1.getValue());
    const SbVec2f ab = b - a;
    const float len2 = ab.dot(ab);
    const float u = len2 > 0.0f ? std::clamp((pointer - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
    c.rank = 1;
    c.distance = (a + u * ab - pointer).length();
  } else {
    c.rank = 0;
    c.distance = (toPixels(grabPoint(id)) - pointer).length();
  }
  return c;
}

void EditorHandles::beginPress(SoHandleEventAction* action, const SbViewVolume& volume,
                               const SbViewportRegion& viewport, int selected, bool cycle) {
  pressing_ = true;
  chosen_ = nullptr;
  chosenPoint_ = nullptr;
  candidates_.clear();
  const SbVec2s sizePx = viewport.getViewportSizePixels();
  const SbVec2f size(sizePx[0], sizePx[1]);
  const SbVec2f normalized = action->getEvent()->getNormalizedPosition(viewport);
  const SbVec2f pointer(normalized[0] * size[0], normalized[1] * size[1]);
  // Every dragger of this editor that Coin's pick (within its pick radius) finds under the pointer.
  std::vector<std::pair<const Binding*, const SoPickedPoint*>> hits;
  const SoPickedPointList& picked = action->getPickedPointList();
  for (int i = 0; i < picked.getLength(); ++i) {
    const auto* path = static_cast<const SoFullPath*>(picked[i]->getPath());
    for (int k = path->getLength() - 1; k >= 0; --k) {
      SoNode* node = path->getNode(k);
      if (!node->isOfType(SoTFDragger::getClassTypeId())) continue;
      const Binding* b = bindingOf(static_cast<SoTFDragger*>(node));
      if (b && std::none_of(hits.begin(), hits.end(), [&](const auto& h) { return h.first == b; }))
        hits.emplace_back(b, picked[i]);
      break;
    }
  }
  if (hits.empty()) return;
  std::vector<std::pair<PressCandidate, std::size_t>> ranked;
  for (std::size_t i = 0; i < hits.size(); ++i) ranked.emplace_back(measure(hits[i].first->id, volume, pointer, size), i);
  auto better = [&](const std::pair<PressCandidate, std::size_t>& x, const std::pair<PressCandidate, std::size_t>& y) {
    const PressCandidate &a = x.first, &b = y.first;
    if (std::fabs(a.distance - b.distance) > 0.5f) return a.distance < b.distance;
    if (a.rank != b.rank) return a.rank < b.rank;
    const bool aSel = a.id.kind == HandleId::Part && a.id.index == selected;
    const bool bSel = b.id.kind == HandleId::Part && b.id.index == selected;
    if (aSel != bSel) return aSel;
    return x.second < y.second;
  };
  // Insertion order keeps the comparison's half-pixel tolerance from breaking a sort's contract.
  std::vector<std::pair<PressCandidate, std::size_t>> sorted;
  for (const auto& r : ranked) {
    auto at = sorted.begin();
    while (at != sorted.end() && !better(r, *at)) ++at;
    sorted.insert(at, r);
  }
  std::vector<HandleId> ids;
  for (const auto& r : sorted) {
    candidates_.push_back(r.first);
    ids.push_back(r.first.id);
  }
  std::size_t choice = 0;
  // The same handles as at the last press (the order may differ: the press selects a trapezoid).
  const bool same = ids.size() == lastCandidates_.size() &&
                    std::all_of(ids.begin(), ids.end(), [&](const HandleId& id) {
                      return std::find(lastCandidates_.begin(), lastCandidates_.end(), id) != lastCandidates_.end();
                    });
  if (cycle && same && (pointer - lastPress_).length() <= 3.0f) {
    const HandleId previous = lastCandidates_[lastChoice_];
    choice = (std::find(ids.begin(), ids.end(), previous) - ids.begin() + 1) % ids.size();
  }
  lastPress_ = pointer;
  lastCandidates_ = ids;
  lastChoice_ = choice;
  if (choice != 0) std::rotate(candidates_.begin(), candidates_.begin() + choice, candidates_.end());
  chosen_ = hits[sorted[choice].second].first->dragger;
  chosenPoint_ = hits[sorted[choice].second].second;
}

void EditorHandles::endPress() {
  pressing_ = false;
  chosen_ = nullptr;
  chosenPoint_ = nullptr;
}

const SoPickedPoint* EditorHandles::choosePressCB(void* data, SoTFDragger* d, SoHandleEventAction* action) {
  auto* b = static_cast<Binding*>(data);
  EditorHandles* self = b->owner;
  if (!self->pressing_) return action->getPickedPoint();
  return d == self->chosen_ ? self->chosenPoint_ : nullptr;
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
    case HandleId::Plane: return plane_->dragger(id.index, id.plane);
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
