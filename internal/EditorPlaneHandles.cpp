#include "EditorPlaneHandles.h"

#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>

namespace shapetf::internal {
namespace {

template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}

float edgeX(const Footprint& f, TrapezoidPart p) {
  switch (p) {
    case TrapezoidPart::LowerLeft: return f.outer.x0;
    case TrapezoidPart::UpperLeft: return f.inner.x0;
    case TrapezoidPart::UpperRight: return f.inner.x1;
    case TrapezoidPart::LowerRight: return f.outer.x1;
    default: return 0.5f * (f.inner.x0 + f.inner.x1);
  }
}

float edgeY(const Footprint& f, TrapezoidPart p) {
  switch (p) {
    case TrapezoidPart::LowerLeft: return f.outer.y0;
    case TrapezoidPart::UpperLeft: return f.inner.y0;
    case TrapezoidPart::UpperRight: return f.inner.y1;
    case TrapezoidPart::LowerRight: return f.outer.y1;
    default: return 0.5f * (f.inner.y0 + f.inner.y1);
  }
}

bool isOuter(TrapezoidPart p) { return p == TrapezoidPart::LowerLeft || p == TrapezoidPart::LowerRight; }

} // namespace

EditorPlaneHandles::EditorPlaneHandles(SoSeparator* root) : root_(new SoSeparator) { root->addChild(root_); }

EditorPlaneHandles::PrimitiveHandles EditorPlaneHandles::make() {
  PrimitiveHandles h;
  h.group = new SoSeparator;
  h.group->addChild(new SoTranslation); // depth offset of the selected primitive
  h.group->addChild(new SoBaseColor);
  h.group->addChild(new SoDrawStyle);
  h.selectedOnly = new SoSwitch;
  h.handles.resize(kPlaneHandleCount);
  for (int i = 0; i < kPlaneHandleCount; ++i) {
    const PlaneHandle ph = planeHandle(i);
    const bool line = ph.kind == PlaneHandleKind::ValueEdge || ph.kind == PlaneHandleKind::GradientEdge;
    SoTFDragger* d = line ? static_cast<SoTFDragger*>(new SoTFLineDragger) : new SoTFPointDragger;
    h.handles[i] = d;
    if (ph.kind == PlaneHandleKind::Body) continue;
    h.selectedOnly->addChild(d);
  }
  h.group->addChild(h.selectedOnly);
  auto* lift = new SoTranslation; // the body point above the edges
  lift->translation.setValue(0.0f, 0.0f, layout::kPointZ);
  h.group->addChild(lift);
  h.group->addChild(h.handles[kPlaneHandleCount - 1]);
  return h;
}

void EditorPlaneHandles::rebuild(int primitives) {
  // Always anew: the caller rebinds every dragger (old bindings are gone).
  root_->removeAllChildren();
  primitives_.clear();
  if (primitives <= 0) return;
  // Clipped to the visible value window like the 1D handles.
  auto* left = new SoClipPlane;
  left->plane = SbPlane(SbVec3f(1, 0, 0), -0.012f);
  auto* right = new SoClipPlane;
  right->plane = SbPlane(SbVec3f(-1, 0, 0), -1.012f);
  root_->addChild(left);
  root_->addChild(right);
  for (int i = 0; i < primitives; ++i) {
    primitives_.push_back(make());
    root_->addChild(primitives_.back().group);
  }
}

void EditorPlaneHandles::layout(const TransferFunction2D& tf, const EditorView& view, int selected) {
  const int n = std::min(primitiveCount(), static_cast<int>(tf.primitives.size()));
  for (int i = 0; i < n; ++i) {
    const Trapezoid2D& t = tf.primitives[i];
    PrimitiveHandles& h = primitives_[i];
    const bool isSelected = i == selected;
    setIfChanged(static_cast<SoTranslation*>(h.group->getChild(0))->translation,
                 SbVec3f(0, 0, isSelected ? layout::kSelectedZ : 0.0f));
    SbColor c = isSelected ? SbColor(1.0f, 0.8f, 0.2f) : SbColor(0.78f, 0.84f, 0.92f);
    if (!t.value.active) c = isSelected ? SbColor(0.85f, 0.72f, 0.45f) : SbColor(0.66f, 0.68f, 0.72f);
    auto* color = static_cast<SoBaseColor*>(h.group->getChild(1));
    if (color->rgb.getNum() != 1 || color->rgb[0] != c) color->rgb.setValue(c);
    setIfChanged(static_cast<SoDrawStyle*>(h.group->getChild(2))->lineWidth, isSelected ? 2.0f : 1.0f);
    setIfChanged(h.selectedOnly->whichChild, isSelected ? SO_SWITCH_ALL : SO_SWITCH_NONE);
    const Footprint f = footprint(t, view);
    for (int k = 0; k < kPlaneHandleCount; ++k) {
      const PlaneHandle ph = planeHandle(k);
      SoTFDragger* d = h.handles[k];
      const bool moveP = planeHandleMovesValue(t, ph), moveQ = planeHandleMovesGradient(t, ph);
      const int mode = moveP && moveQ ? SoTFDragger::PLANE : (moveQ ? SoTFDragger::VERTICAL : SoTFDragger::HORIZONTAL);
      setIfChanged(d->motion, mode);
      if (ph.kind == PlaneHandleKind::ValueEdge || ph.kind == PlaneHandleKind::GradientEdge) {
        auto* line = static_cast<SoTFLineDragger*>(d);
        SbVec3f a, b;
        if (ph.kind == PlaneHandleKind::ValueEdge) {
          const float x = edgeX(f, ph.valueEdge);
          const PlaneRect& r = isOuter(ph.valueEdge) ? f.outer : f.inner;
          a.setValue(x, r.y0, 0);
          b.setValue(x, r.y1, 0);
        } else {
          const float y = edgeY(f, ph.gradientEdge);
          const PlaneRect& r = isOuter(ph.gradientEdge) ? f.outer : f.inner;
          a.setValue(r.x0, y, 0);
          b.setValue(r.x1, y, 0);
        }
        setIfChanged(line->translation, SbVec3f(0, 0, 0));
        setIfChanged(line->point0, a);
        setIfChanged(line->point1, b);
      } else {
        const float z = ph.kind == PlaneHandleKind::Corner ? layout::kPointZ : 0.0f;
        setIfChanged(d->translation, SbVec3f(edgeX(f, ph.valueEdge), edgeY(f, ph.gradientEdge), z));
      }
    }
  }
}

SoTFDragger* EditorPlaneHandles::dragger(int index, int handle) const {
  if (index < 0 || index >= primitiveCount() || handle < 0 || handle >= kPlaneHandleCount) return nullptr;
  return primitives_[index].handles[handle];
}

} // namespace shapetf::internal
