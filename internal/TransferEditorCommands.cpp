// SoTransferEditor's command fields (addTrapezoid, removeSelected, undo, redo) and the writes of
// its selection, property and view fields (split from TransferEditorController.cpp).
#include "EditorFieldWrites.h"
#include "TransferEditorController.h"

#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/fields/SoMFNode.h>

#include <algorithm>
#include <string>

namespace shapetf::internal {

void TransferEditorController::addTrapezoid() {
  SoMFNode* list = doc_.trapezoidList();
  if (!list) return error("addTrapezoid: params holds no SoTFParams1D or SoTFParams2D");
  const TransferFunction2D before = doc_.snapshot();
  const EditorView v = view();
  // A 2D description gets a primitive over the whole gradient range (its 1D trapezoid).
  SoTrapezoid* node = doc_.is2D() ? new SoTrapezoid2D : new SoTrapezoid;
  node->setFromModel(newTrapezoidInView(v.visibleStart(), v.visibleWidth()));
  doc_.ownEdit([&] { list->set1Value(list->getNum(), node); });
  doc_.record(before);
  select(static_cast<int>(before.primitives.size()));
  refresh();
}

void TransferEditorController::removeSelected() {
  SoMFNode* list = doc_.trapezoidList();
  const TransferFunction2D before = doc_.snapshot();
  const int sel = editor_->selected.getValue();
  const int n = list ? static_cast<int>(before.primitives.size()) : 0;
  if (!list || sel < 0 || sel >= n) return warn("removeSelected: no trapezoid is selected");
  SoTrapezoid* victim = doc_.trapezoidNode(sel);
  doc_.ownEdit([&] { list->deleteValues(list->find(victim), 1); });
  doc_.record(before);
  select(std::min(sel, n - 2));
  refresh();
}

void TransferEditorController::stepHistory(bool forward) {
  if (!doc_.node())
    return error(forward ? "redo: params holds no SoTFParams1D or SoTFParams2D"
                         : "undo: params holds no SoTFParams1D or SoTFParams2D");
  if (!doc_.step(forward)) return warn(forward ? "redo: nothing to redo" : "undo: nothing to undo");
  stale_ = decorStale_ = true;
  const int n = static_cast<int>(doc_.snapshot().primitives.size());
  if (editor_->selected.getValue() >= n) select(n - 1);
  refresh();
}

void TransferEditorController::selectionWritten() {
  TransferFunction raw, repaired;
  doc_.read(raw, repaired);
  const int n = static_cast<int>(raw.trapezoids.size());
  const int wanted = editor_->selected.getValue();
  if (wanted < -1 || wanted >= n) {
    error("selected " + std::to_string(wanted) + " is out of range: the description has " + std::to_string(n) +
          " trapezoid(s), use 0.." + std::to_string(n - 1) + " or -1 for none; keeping " +
          std::to_string(lastSelected_));
    select(lastSelected_ < n ? lastSelected_ : -1);
  } else {
    lastSelected_ = wanted;
  }
  refresh();
}

void TransferEditorController::propertyWritten(SoField* f) {
  SoTransferEditor& e = *editor_;
  TransferFunction before, repaired;
  doc_.read(before, repaired);
  const TransferFunction2D snapshot = doc_.snapshot();
  const int sel = e.selected.getValue();
  if (sel < 0 || sel >= static_cast<int>(before.trapezoids.size())) {
    SbName name;
    e.getFieldName(f, name);
    warn(std::string("no trapezoid is selected: the write to ") + name.getString() + " is ignored");
    syncSelectionFields();
    return;
  }
  Trapezoid t = repaired.trapezoids[sel];
  if (f == &e.isSimple) {
    const bool want = e.isSimple.getValue() != FALSE;
    if (want != t.isSimple) t = want ? toRamp(t) : fromRamp(t);
  } else if (f == &e.active) {
    t.active = e.active.getValue() != FALSE;
  } else if (f == &e.useGlobalColors) {
    t.useGlobalColors = e.useGlobalColors.getValue() != FALSE;
  } else {
    if (e.currentTrapezoidColors.getNum() != Trapezoid::kColorCount) {
      warn("currentTrapezoidColors needs " + std::to_string(Trapezoid::kColorCount) + " colours, got " +
           std::to_string(e.currentTrapezoidColors.getNum()) + ": ignored");
      syncSelectionFields();
      return;
    }
    for (int i = 0; i < Trapezoid::kColorCount; ++i) {
      const SbColor& c = e.currentTrapezoidColors[i];
      t.colors[i] = {c[0], c[1], c[2]};
    }
  }
  if (t == before.trapezoids[sel]) return;
  writeTrapezoid(sel, t);
  doc_.record(snapshot);
  refresh();
}

void TransferEditorController::viewWritten(SoField* f) {
  EditorView v;
  v.zoom = editor_->zoom.getValue();
  v.scroll = editor_->scroll.getValue();
  const auto problems = checkView(v);
  if (!problems.empty()) {
    const EditorView fixed = repairView(v);
    warn((f == &editor_->zoom ? problems.front() : problems.back()) + ": clamped");
    syncing_ = true;
    setIfChanged(editor_->zoom, fixed.zoom);
    setIfChanged(editor_->scroll, fixed.scroll);
    syncing_ = false;
  }
  decorStale_ = true;
  refresh();
}

} // namespace shapetf::internal
