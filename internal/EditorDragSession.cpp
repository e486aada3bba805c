#include "EditorDragSession.h"
#include "EditorPlaneScene.h"
#include "EditorReadout.h"
#include "TransferEditorController.h"

#include <ShapeTF/core/ColorBarEditing.h>
#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/core/TrapezoidEditing2D.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <algorithm>
#include <cmath>

namespace shapetf::internal {

std::string EditorDragSession::planeText(const TransferFunction2D& tf, int index) {
  TransferEditorController& c = controller_;
  const AxisUnits u = c.units();
  return describePrimitive2D(tf, index, u == AxisUnits::Normalized, u == AxisUnits::Scalar,
                             c.doc_.gradientUnits() == SoTFParams2D::NORMALIZED_GRADIENT);
}

void EditorDragSession::handleDragStarted(const HandleId& id) {
  TransferEditorController& c = controller_;
  SoTransferEditor* editor = c.editor_;
  c.doc_.flushOutsideChange(); // a change made before the press is a step of its own
  TransferFunction2D repaired2D;
  c.doc_.read2D(startRaw_, repaired2D);
  const TransferFunction repaired = valueAxis(repaired2D);
  dragging_ = true;
  switch (id.kind) {
    case HandleId::Part:
      if (id.index < static_cast<int>(repaired.trapezoids.size())) {
        startTrapezoid_ = repaired.trapezoids[id.index];
        c.syncing_ = true;
        if (editor->selectedPart.getValue() != static_cast<int>(id.part)) editor->selectedPart = static_cast<int>(id.part);
        c.syncing_ = false;
        if (editor->selected.getValue() != id.index) c.select(id.index);
        c.showReadout(describePart(repaired, c.units(), id.index, id.part));
        c.refresh();
      }
      break;
    case HandleId::ColorPosition:
      if (id.index < static_cast<int>(repaired.globalColors.positions.size()))
        startValue_ = repaired.globalColors.positions[id.index];
      break;
    case HandleId::Scroll: startValue_ = c.view().scroll; break;
    case HandleId::Zoom: startValue_ = c.view().zoom; break;
    case HandleId::Plane:
      if (id.index < static_cast<int>(repaired2D.primitives.size())) {
        startPrimitive_ = repaired2D.primitives[id.index];
        if (editor->selected.getValue() != id.index) c.select(id.index);
        c.showReadout(planeText(repaired2D, id.index));
        c.refresh();
      }
      break;
  }
}

void EditorDragSession::handleDragged(const HandleId& id, const SbVec3f& delta) {
  if (!dragging_) return;
  TransferEditorController& c = controller_;
  SoTransferEditor* editor = c.editor_;
  const EditorView v = c.view();
  TransferFunction raw, repaired;
  c.doc_.read(raw, repaired);
  switch (id.kind) {
    case HandleId::Plane: {
      TransferFunction2D raw2D, repaired2D;
      c.doc_.read2D(raw2D, repaired2D);
      if (id.index >= static_cast<int>(repaired2D.primitives.size())) break;
      const float dp = delta[0] / v.zoom, dq = delta[1] / (layout::kPlaneTop - layout::kPlaneBottom);
      const Trapezoid2D t = projectPlaneHandle(startPrimitive_, planeHandle(id.plane), dp, dq);
      if (t != raw2D.primitives[id.index]) {
        c.doc_.writePrimitive(id.index, t);
        c.stale_ = true;
      }
      repaired2D.primitives[id.index] = t;
      c.showReadout(planeText(repaired2D, id.index));
      break;
    }
    case HandleId::Part: {
      if (id.index >= static_cast<int>(repaired.trapezoids.size())) break;
      // The valid position nearest to the pointer's request: a blocked component slides along
      // its limit while the free one follows the pointer.
      const Trapezoid t = projectPart(startTrapezoid_, id.part, delta[0] / v.zoom, delta[1] / layout::kCurveHeight);
      if (t != raw.trapezoids[id.index]) c.writeTrapezoid(id.index, t);
      repaired.trapezoids[id.index] = t;
      c.showReadout(describePart(repaired, c.units(), id.index, id.part));
      break;
    }
    case HandleId::ColorPosition: {
      SoSFNode* field = c.doc_.globalLUTField();
      SoNode* g = field ? field->getValue() : nullptr;
      if (!g || !g->isOfType(SoGlobalLUT::getClassTypeId())) break;
      ColorBar bar = repaired.globalColors;
      // Like the trapezoid parts: the nearest valid position, so a triangle slides up to its
      // neighbour instead of stopping short of it.
      const auto& at = bar.positions;
      const int n = static_cast<int>(at.size());
      if (id.index < 0 || id.index >= n) break;
      const float lo = id.index > 0 ? at[id.index - 1] : 0.0f, hi = id.index + 1 < n ? at[id.index + 1] : 1.0f;
      const float dx = std::isfinite(delta[0]) ? delta[0] / v.zoom : 0.0f;
      const float target = lo <= hi ? std::clamp(startValue_ + dx, lo, hi) : startValue_;
      if (dragColorPosition(bar, id.index, target, 0.0f) && !(bar == raw.globalColors)) {
        // The whole (repaired) bar, so colours stay paired with their positions.
        c.doc_.ownEdit([&] { static_cast<SoGlobalLUT*>(g)->setFromModel(bar); });
        c.stale_ = true;
      }
      break;
    }
    case HandleId::Scroll: {
      const float travel = (layout::kScrollTrackRight - layout::kScrollTrackLeft) * (1.0f - 1.0f / v.zoom);
      if (travel > 0.0f) editor->scroll = std::clamp(startValue_ + delta[0] / travel, 0.0f, 1.0f);
      break;
    }
    case HandleId::Zoom: {
      const float perUnit = (kMaxZoom - kMinZoom) / (layout::kZoomTrackRight - layout::kZoomTrackLeft);
      editor->zoom = std::clamp(startValue_ + delta[0] * perUnit, kMinZoom, kMaxZoom);
      break;
    }
  }
  // Places every dragger at the accepted state: a refused motion puts the dragged one back.
  c.refresh();
}

void EditorDragSession::handleDragFinished(const HandleId&) {
  if (!dragging_) return;
  dragging_ = false;
  TransferEditorController& c = controller_;
  if (!sameTransferFunction2D(startRaw_, c.doc_.snapshot())) c.doc_.record(startRaw_); // a whole drag: one step
  c.refresh();
}

} // namespace shapetf::internal
