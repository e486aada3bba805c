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
