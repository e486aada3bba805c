#include "TransferEditorController.h"
#include "EditorReadout.h"
#include "EditorScene.h"
#include <ShapeTF/core/ColorBarEditing.h>
#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SbLine.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf::internal {
namespace {

/// Sets an editor field without running the command it stands for.
template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}

void warn(const std::string& message) { SoDebugError::postWarning("SoTransferEditor", "%s", message.c_str()); }
void error(const std::string& message) { SoDebugError::post("SoTransferEditor", "%s", message.c_str()); }

AxisUnits axisUnits(int units) {
  switch (units) {
    case SoTFParams1D::NORMALIZED: return AxisUnits::Normalized;
    case SoTFParams1D::SCALAR: return AxisUnits::Scalar;
    default: return AxisUnits::Hounsfield;
  }
}

} // namespace

TransferEditorController::TransferEditorController(SoTransferEditor* editor) : editor_(editor) {
  auto* root = static_cast<SoSeparator*>(editor_->getAnyPart("handleGroup", TRUE));
  handles_ = std::make_unique<EditorHandles>(root, this);
}

TransferEditorController::~TransferEditorController() = default;

SoTFParams1D* TransferEditorController::description() {
  SoNode* node = editor_->params.getValue();
  if (!node) return nullptr;
  if (node->isOfType(SoTFParams1D::getClassTypeId())) return static_cast<SoTFParams1D*>(node);
  if (reportedBadParams_ != node) {
    reportedBadParams_ = node;
    error(std::string("params holds an ") + node->getTypeId().getName().getString() +
          ", not an SoTFParams1D: nothing to draw or edit");
  }
  return nullptr;
}

bool TransferEditorController::readModel(TransferFunction& raw, TransferFunction& repaired) {
  SoTFParams1D* desc = description();
  if (!desc) {
    raw = TransferFunction{};
    repaired = raw;
    return false;
  }
  std::vector<std::string> problems;
  raw = desc->toModel(&problems);
  repaired = raw;
  for (std::size_t i = 0; i < raw.trapezoids.size(); ++i) {
    const auto violations = checkTrapezoid(raw.trapezoids[i]);
    if (violations.empty()) continue;
    repaired.trapezoids[i] = repairTrapezoid(raw.trapezoids[i]);
    problems.push_back("trapezoid " + std::to_string(i) + " is invalid (" + describeViolations(violations) +
                       "): drawn repaired; the first drag of it stores the repaired shape");
  }
  if (!checkColorBar(raw.globalColors).empty()) repaired.globalColors = repairColorBar(raw.globalColors);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  if (all != lastWarnings_ && !all.empty()) warn(all.substr(0, all.size() - 1));
  lastWarnings_ = all;
  return true;
}

EditorView TransferEditorController::view() const {
  EditorView v;
  v.zoom = editor_->zoom.getValue();
  v.scroll = editor_->scroll.getValue();
  return repairView(v);
}

void TransferEditorController::writeModel(const TransferFunction& tf) {
  SoTFParams1D* desc = description();
  if (!desc) return;
  editing_ = true;
  desc->setFromModel(tf);
  editing_ = false;
  stale_ = true;
}

void TransferEditorController::writeTrapezoid(int index, const Trapezoid& t) {
  SoTFParams1D* desc = description();
  SoTrapezoid* node = desc ? desc->getTrapezoid(index) : nullptr;
  if (!node) return;
  editing_ = true;
  node->setFromModel(t);
  editing_ = false;
  stale_ = true;
}

void TransferEditorController::select(int index) {
  lastSelected_ = index;
  syncing_ = true;
  setIfChanged(editor_->selected, index);
  syncing_ = false;
  stale_ = true;
}

void TransferEditorController::syncSelectionFields() {
  TransferFunction raw, repaired;
  readModel(raw, repaired);
  const int sel = editor_->selected.getValue();
  syncing_ = true;
  if (sel >= 0 && sel < static_cast<int>(raw.trapezoids.size())) {
    const Trapezoid& t = raw.trapezoids[sel];
    setIfChanged(editor_->isSimple, SbBool(t.isSimple));
    setIfChanged(editor_->active, SbBool(t.active));
    setIfChanged(editor_->useGlobalColors, SbBool(t.useGlobalColors));
    SbColor colors[Trapezoid::kColorCount];
    bool same = editor_->currentTrapezoidColors.getNum() == Trapezoid::kColorCount;
    for (int i = 0; i < Trapezoid::kColorCount; ++i) {
      colors[i].setValue(t.colors[i].r, t.colors[i].g, t.colors[i].b);
      same = same && editor_->currentTrapezoidColors[i] == colors[i];
    }
    if (!same) editor_->currentTrapezoidColors.setValues(0, Trapezoid::kColorCount, colors);
  } else {
    setIfChanged(editor_->isSimple, SbBool(FALSE));
    setIfChanged(editor_->active, SbBool(FALSE));
    setIfChanged(editor_->useGlobalColors, SbBool(FALSE));
    if (editor_->currentTrapezoidColors.getNum() != 0) editor_->currentTrapezoidColors.setNum(0);
  }
  syncing_ = false;
}

void TransferEditorController::refresh() {
  stale_ = false;
  TransferFunction raw, tf;
  readModel(raw, tf);
  const int n = static_cast<int>(tf.trapezoids.size());
  if (!dragging_) handles_->rebuild(n, static_cast<int>(tf.globalColors.positions.size()));
  // Trapezoids removed elsewhere move the selection, which is not an error.
  if (editor_->selected.getValue() >= n) select(n - 1);
  const int sel = editor_->selected.getValue();
  const EditorView v = view();
  handles_->layout(tf, v, sel, static_cast<TrapezoidPart>(editor_->selectedPart.getValue()),
                   editor_->showGlobalBar.getValue() != FALSE);
  SoTFParams1D* desc = description();
  const AxisUnits units = desc ? axisUnits(desc->units.getValue()) : AxisUnits::Hounsfield;
  if (decorStale_) {
    decorStale_ = false;
    readoutStale_ = true;
    buildAxis(static_cast<SoSeparator*>(editor_->getAnyPart("axisGroup", TRUE)), tf, units, v, screen_.metrics());
    HistogramInput h;
    h.counts = editor_->histogram.getValues(0);
    h.bins = editor_->histogram.getNum();
    SbVec2f range = editor_->histogramRange.getValue();
    if (range[0] == 0.0f && range[1] == 0.0f) range.setValue(tf.dataMin, tf.dataMax);
    h.rangeMin = range[0];
    h.rangeMax = range[1];
    h.logScale = editor_->logHistogram.getValue() != FALSE;
    buildHistogram(static_cast<SoSeparator*>(editor_->getAnyPart("histogramGroup", TRUE)), h, tf, v);
  }
  sampleLut(tf, 1 << tf.bitsUsed, lut_);
  ColorBarInput bars;
  bars.tf = &tf;
  bars.lut = desc ? &lut_ : nullptr;
  bars.selected = sel;
  bars.modulateByAlpha = editor_->modulateLutByAlpha.getValue() != FALSE;
  bars.showGlobalBar = editor_->showGlobalBar.getValue() != FALSE;
  bars.pixelsPerUnit = screen_.metrics().pixelsPerUnit;
  buildColorBars(static_cast<SoSeparator*>(editor_->getAnyPart("colorBarGroup", TRUE)), bars, v);
  if (readoutStale_) {
    readoutStale_ = false;
    buildReadout(static_cast<SoSeparator*>(editor_->getAnyPart("readoutGroup", TRUE)), readoutShown_, screen_.metrics());
  }
  syncSelectionFields();
}

AxisUnits TransferEditorController::units() {
  SoTFParams1D* desc = description();
  return desc ? axisUnits(desc->units.getValue()) : AxisUnits::Hounsfield;
}

void TransferEditorController::setViewport(const SbViewportRegion& viewport) {
  if (!screen_.setPixels(viewport.getViewportSizePixels())) return;
  screen_.fitCamera(editor_->getCamera());
  stale_ = decorStale_ = true;
}

SbViewVolume TransferEditorController::viewVolume() const { return screen_.viewVolume(editor_->getCamera()); }

void TransferEditorController::showReadout(const std::string& text) {
  if (text == readoutShown_) return;
  readoutShown_ = text;
  editor_->readout.setValue(text.c_str());
  editor_->readout.setDefault(TRUE); // an output: not written to files
  buildReadout(static_cast<SoSeparator*>(editor_->getAnyPart("readoutGroup", TRUE)), readoutShown_, screen_.metrics());
}

void TransferEditorController::pointerMoved(const SbVec2f& normalized) {
  SbLine ray;
  viewVolume().projectPointToLine(normalized, ray);
  const SbVec3f world = ray.getPosition();
  const bool inside = world[0] >= 0.0f && world[0] <= 1.0f && world[1] >= 0.0f && world[1] <= layout::kCurveHeight;
  if (bool(editor_->pointerInside.getValue()) != inside) editor_->pointerInside = inside;
  editor_->pointerInside.setDefault(TRUE);
  if (!inside) return showReadout("");
  TransferFunction raw, tf;
  readModel(raw, tf);
  const float p = view().toPosition(world[0]);
  const float value = static_cast<float>(toAxisValue(tf, units(), p));
  const int n = lut_.size();
  const float alpha = n > 0 ? lut_.alpha[std::clamp(static_cast<int>(std::floor(p * n)), 0, n - 1)] : 0.0f;
  if (editor_->pointerValue.getValue() != value) editor_->pointerValue = value;
  if (editor_->pointerOpacity.getValue() != alpha) editor_->pointerOpacity = alpha;
  editor_->pointerValue.setDefault(TRUE);
  editor_->pointerOpacity.setDefault(TRUE);
  showReadout(pointerText(tf, units(), p, alpha));
}

void TransferEditorController::beginPress(SoHandleEventAction* action, const SbViewportRegion& viewport, bool cycle) {
  handles_->beginPress(action, viewVolume(), viewport, editor_->selected.getValue(), cycle);
}

void TransferEditorController::endPress() { handles_->endPress(); }

bool TransferEditorController::nudge(int entries, int heightSteps) {
  TransferFunction before, repaired;
  readModel(before, repaired);
  const int sel = editor_->selected.getValue();
  if (sel < 0 || sel >= static_cast<int>(repaired.trapezoids.size())) return false;
  const auto part = static_cast<TrapezoidPart>(editor_->selectedPart.getValue());
  const Trapezoid& start = repaired.trapezoids[sel];
  const float entry = std::ldexp(1.0f, -repaired.bitsUsed);
  const Trapezoid t = projectPart(start, part, entries * entry, heightSteps * 0.01f);
  showReadout(describePart(repaired, units(), sel, part));
  if (t == before.trapezoids[sel]) return true;
  writeTrapezoid(sel, t);
  history_.record(before);
  TransferFunction after = repaired;
  after.trapezoids[sel] = t;
  showReadout(describePart(after, units(), sel, part));
  refresh();
  return true;
}

bool TransferEditorController::cycleFocus(bool forward) {
  TransferFunction raw, tf;
  readModel(raw, tf);
  const int n = static_cast<int>(tf.trapezoids.size());
  if (n == 0) return false;
  int sel = editor_->selected.getValue();
  int part = editor_->selectedPart.getValue();
  if (sel < 0 || sel >= n) {
    sel = forward ? 0 : n - 1;
    part = forward ? -1 : kTrapezoidPartCount;
  }
  // Steps through the parts a primitive has (a ramp lacks the lower-right point and right slope).
  for (int guard = 0; guard < 2 * kTrapezoidPartCount + 2; ++guard) {
    part += forward ? 1 : -1;
    if (part >= kTrapezoidPartCount || part < 0) {
      sel = (sel + (forward ? 1 : n - 1)) % n;
      part = forward ? 0 : kTrapezoidPartCount - 1;
    }
    const auto p = static_cast<TrapezoidPart>(part);
    if (!tf.trapezoids[sel].isSimple || (p != TrapezoidPart::LowerRight && p != TrapezoidPart::RightSlope)) break;
  }
  if (sel != editor_->selected.getValue()) select(sel);
  syncing_ = true;
  if (editor_->selectedPart.getValue() != part) editor_->selectedPart = part;
  syncing_ = false;
  showReadout(describePart(tf, units(), sel, static_cast<TrapezoidPart>(part)));
  refresh();
  return true;
}

void TransferEditorController::setReading(bool reading) {
  reading_ = reading;
  stale_ = decorStale_ = true;
  if (reading) return;
  historyOwner_ = editor_->params.getValue();
  selectionWritten();
}

void TransferEditorController::fieldChanged(SoField* f) {
  SoTransferEditor& e = *editor_;
  if (reading_) return;
  if (f == &e.params) {
    stale_ = true;
    if (!editing_) decorStale_ = true;
    // The history belongs to one description: undoing into another would overwrite it.
    if (e.params.getValue() != historyOwner_) history_.clear();
    historyOwner_ = e.params.getValue();
    return;
  }
  if (syncing_) return;
  // Commands are events, not state: a touched trigger must not be written and fire again on reading.
  if (f->isOfType(SoSFTrigger::getClassTypeId())) f->setDefault(TRUE);
  if (f == &e.addTrapezoid) return addTrapezoid();
  if (f == &e.removeSelected) return removeSelected();
  if (f == &e.undo) return stepHistory(false);
  if (f == &e.redo) return stepHistory(true);
  if (f == &e.selected) return selectionWritten();
  if (f == &e.isSimple || f == &e.active || f == &e.useGlobalColors || f == &e.currentTrapezoidColors)
    return propertyWritten(f);
  if (f == &e.zoom || f == &e.scroll) return viewWritten(f);
  if (f == &e.selectedPart) {
    stale_ = true;
    return refresh();
  }
  if (f == &e.histogram || f == &e.histogramRange || f == &e.logHistogram) decorStale_ = true;
  stale_ = true;
}

void TransferEditorController::addTrapezoid() {
  SoTFParams1D* desc = description();
  if (!desc) return error("addTrapezoid: params holds no SoTFParams1D");
  TransferFunction before, repaired;
  readModel(before, repaired);
  const EditorView v = view();
  auto* node = new SoTrapezoid;
  node->setFromModel(newTrapezoidInView(v.visibleStart(), v.visibleWidth()));
  editing_ = true;
  desc->trapezoids.set1Value(desc->trapezoids.getNum(), node);
  editing_ = false;
  history_.record(before);
  select(desc->getNumTrapezoids() - 1);
  refresh();
}

void TransferEditorController::removeSelected() {
  SoTFParams1D* desc = description();
  const int sel = editor_->selected.getValue();
  const int n = desc ? desc->getNumTrapezoids() : 0;
  if (!desc || sel < 0 || sel >= n) return warn("removeSelected: no trapezoid is selected");
  TransferFunction before, repaired;
  readModel(before, repaired);
  SoTrapezoid* victim = desc->getTrapezoid(sel);
  editing_ = true;
  desc->trapezoids.deleteValues(desc->trapezoids.find(victim), 1);
  editing_ = false;
  history_.record(before);
  select(std::min(sel, n - 2));
  refresh();
}

void TransferEditorController::stepHistory(bool forward) {
  if (!description()) return error(forward ? "redo: params holds no SoTFParams1D" : "undo: params holds no SoTFParams1D");
  TransferFunction current, repaired;
  readModel(current, repaired);
  const bool done = forward ? history_.redo(current) : history_.undo(current);
  if (!done) return warn(forward ? "redo: nothing to redo" : "undo: nothing to undo");
  writeModel(current);
  const int n = static_cast<int>(current.trapezoids.size());
  if (editor_->selected.getValue() >= n) select(n - 1);
  refresh();
}

void TransferEditorController::selectionWritten() {
  TransferFunction raw, repaired;
  readModel(raw, repaired);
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
  readModel(before, repaired);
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
  history_.record(before);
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

void TransferEditorController::handleDragStarted(const HandleId& id) {
  TransferFunction repaired;
  readModel(dragStartRaw_, repaired);
  dragging_ = true;
  switch (id.kind) {
    case HandleId::Part:
      if (id.index < static_cast<int>(repaired.trapezoids.size())) {
        dragStartTrapezoid_ = repaired.trapezoids[id.index];
        syncing_ = true;
        if (editor_->selectedPart.getValue() != static_cast<int>(id.part)) editor_->selectedPart = static_cast<int>(id.part);
        syncing_ = false;
        if (editor_->selected.getValue() != id.index) select(id.index);
        showReadout(describePart(repaired, units(), id.index, id.part));
        refresh();
      }
      break;
    case HandleId::ColorPosition:
      if (id.index < static_cast<int>(repaired.globalColors.positions.size()))
        dragStartValue_ = repaired.globalColors.positions[id.index];
      break;
    case HandleId::Scroll: dragStartValue_ = view().scroll; break;
    case HandleId::Zoom: dragStartValue_ = view().zoom; break;
  }
}

void TransferEditorController::handleDragged(const HandleId& id, const SbVec3f& delta) {
  if (!dragging_) return;
  const EditorView v = view();
  TransferFunction raw, repaired;
  readModel(raw, repaired);
  switch (id.kind) {
    case HandleId::Part: {
      if (id.index >= static_cast<int>(repaired.trapezoids.size())) break;
      // The valid position nearest to the pointer's request: a blocked component slides along
      // its limit while the free one follows the pointer.
      const Trapezoid t = projectPart(dragStartTrapezoid_, id.part, delta[0] / v.zoom, delta[1] / layout::kCurveHeight);
      if (t != raw.trapezoids[id.index]) writeTrapezoid(id.index, t);
      repaired.trapezoids[id.index] = t;
      showReadout(describePart(repaired, units(), id.index, id.part));
      break;
    }
    case HandleId::ColorPosition: {
      SoTFParams1D* desc = description();
      SoNode* g = desc ? desc->globalLUT.getValue() : nullptr;
      if (!g || !g->isOfType(SoGlobalLUT::getClassTypeId())) break;
      ColorBar bar = repaired.globalColors;
      // Like the trapezoid parts: the nearest valid position, so a triangle slides up to its
      // neighbour instead of stopping short of it.
      const auto& at = bar.positions;
      const int n = static_cast<int>(at.size());
      if (id.index < 0 || id.index >= n) break;
      const float lo = id.index > 0 ? at[id.index - 1] : 0.0f, hi = id.index + 1 < n ? at[id.index + 1] : 1.0f;
      const float dx = std::isfinite(delta[0]) ? delta[0] / v.zoom : 0.0f;
      const float target = lo <= hi ? std::clamp(dragStartValue_ + dx, lo, hi) : dragStartValue_;
      if (dragColorPosition(bar, id.index, target, 0.0f) && !(bar == raw.globalColors)) {
        editing_ = true; // the whole (repaired) bar, so colours stay paired with their positions
        static_cast<SoGlobalLUT*>(g)->setFromModel(bar);
        editing_ = false;
      }
      break;
    }
    case HandleId::Scroll: {
      const float travel = (layout::kScrollTrackRight - layout::kScrollTrackLeft) * (1.0f - 1.0f / v.zoom);
      if (travel > 0.0f) editor_->scroll = std::clamp(dragStartValue_ + delta[0] / travel, 0.0f, 1.0f);
      break;
    }
    case HandleId::Zoom: {
      const float perUnit = (kMaxZoom - kMinZoom) / (layout::kZoomTrackRight - layout::kZoomTrackLeft);
      editor_->zoom = std::clamp(dragStartValue_ + delta[0] * perUnit, kMinZoom, kMaxZoom);
      break;
    }
  }
  // Places every dragger at the accepted state: a refused motion puts the dragged one back.
  refresh();
}

void TransferEditorController::handleDragFinished(const HandleId&) {
  if (!dragging_) return;
  dragging_ = false;
  TransferFunction raw, repaired;
  readModel(raw, repaired);
  if (!sameTransferFunction(dragStartRaw_, raw)) history_.record(dragStartRaw_); // a whole drag: one step
  refresh();
}

} // namespace shapetf::internal
