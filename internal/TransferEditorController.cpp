#include "TransferEditorController.h"
#include "EditorFieldWrites.h"
#include "EditorAxis.h"
#include "EditorPlaneScene.h"
#include "EditorReadout.h"
#include "EditorScene.h"
#include "EditorTissueLabels.h"
#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>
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

AxisUnits axisUnits(int units) {
  switch (units) {
    case SoTFParams1D::NORMALIZED: return AxisUnits::Normalized;
    case SoTFParams1D::SCALAR: return AxisUnits::Scalar;
    default: return AxisUnits::Hounsfield;
  }
}

} // namespace

TransferEditorController::TransferEditorController(SoTransferEditor* editor)
    : editor_(editor), doc_(editor), drag_(*this) {
  auto* root = static_cast<SoSeparator*>(editor_->getAnyPart("handleGroup", TRUE));
  handles_ = std::make_unique<EditorHandles>(root, &drag_);
}

TransferEditorController::~TransferEditorController() = default;

EditorView TransferEditorController::view() const {
  EditorView v;
  v.zoom = editor_->zoom.getValue();
  v.scroll = editor_->scroll.getValue();
  return repairView(v);
}

void TransferEditorController::writeTrapezoid(int index, const Trapezoid& t) {
  doc_.writeTrapezoid(index, t);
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
  doc_.read(raw, repaired);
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
  TransferFunction2D raw2D, tf2D;
  doc_.read2D(raw2D, tf2D);
  const bool twoD = doc_.is2D();
  const TransferFunction tf = valueAxis(tf2D);
  const int n = static_cast<int>(tf.trapezoids.size());
  if (screen_.setTop(twoD ? layout::kView2DTop : layout::kViewTop)) {
    screen_.fitCamera(editor_->getCamera());
    decorStale_ = true;
  }
  if (!drag_.dragging())
    handles_->rebuild(n, static_cast<int>(tf.globalColors.positions.size()), twoD ? n : 0);
  // Trapezoids removed elsewhere move the selection, which is not an error.
  if (editor_->selected.getValue() >= n) select(n - 1);
  const int sel = editor_->selected.getValue();
  const EditorView v = view();
  handles_->layout(tf, v, sel, static_cast<TrapezoidPart>(editor_->selectedPart.getValue()),
                   editor_->showGlobalBar.getValue() != FALSE);
  if (twoD) handles_->layoutPlane(tf2D, v, sel);
  SoNode* desc = doc_.node();
  const AxisUnits units = this->units();
  // A 2D description: the 1D view's curve and LUT bar show the profile at the selected band.
  const float profileAt = twoD && sel >= 0 && sel < n ? gradientBandCentre(tf2D.primitives[sel]) : 0.0f;
  const bool decorWasStale = decorStale_;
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
  sampleLut(twoD ? profileAtGradient(tf2D, profileAt) : tf, 1 << tf.bitsUsed, lut_);
  buildPlaneView(twoD ? &tf2D : nullptr, sel, profileAt, v, decorWasStale);
  ColorBarInput bars;
  bars.tf = &tf;
  bars.lut = desc ? &lut_ : nullptr;
  bars.selected = sel;
  bars.modulateByAlpha = editor_->modulateLutByAlpha.getValue() != FALSE;
  bars.showGlobalBar = editor_->showGlobalBar.getValue() != FALSE;
  bars.pixelsPerUnit = screen_.metrics().pixelsPerUnit;
  buildColorBars(static_cast<SoSeparator*>(editor_->getAnyPart("colorBarGroup", TRUE)), bars, v);
  buildTissueLabels(static_cast<SoSeparator*>(editor_->getAnyPart("tissueLabelGroup", TRUE)), tf, v, sel,
                    screen_.metrics());
  if (readoutStale_) {
    readoutStale_ = false;
    buildReadout(static_cast<SoSeparator*>(editor_->getAnyPart("readoutGroup", TRUE)), readoutShown_, screen_.metrics());
  }
  syncSelectionFields();
}

AxisUnits TransferEditorController::units() { return axisUnits(doc_.units()); }

void TransferEditorController::buildPlaneView(const TransferFunction2D* tf, int selected, float profileAt,
                                              const EditorView& v, bool backdrop) {
  auto* group = static_cast<SoSeparator*>(editor_->getAnyPart("planeGroup", TRUE));
  if (!tf) {
    if (group->getNumChildren() > 0) group->removeAllChildren();
    return;
  }
  if (group->getNumChildren() != 2) {
    group->removeAllChildren();
    group->addChild(new SoSeparator); // the backdrop: histogram, frame, axis (rebuilt with the decor)
    group->addChild(new SoSeparator); // the footprints (every refresh)
    backdrop = true;
  }
  PlaneInput in;
  in.tf = tf;
  const SoMFFloat& h = editor_->jointHistogram;
  in.counts.assign(h.getValues(0), h.getValues(0) + h.getNum());
  const SbVec2i32 size = editor_->jointSize.getValue();
  in.valueBins = size[0];
  in.gradientBins = size[1];
  SbVec2f vr = editor_->jointValueRange.getValue(), gr = editor_->jointGradientRange.getValue();
  if (vr[0] == 0.0f && vr[1] == 0.0f) vr.setValue(tf->dataMin, tf->dataMax);
  if (gr[0] == 0.0f && gr[1] == 0.0f) gr.setValue(tf->gradientMin, tf->gradientMax);
  in.valueMin = vr[0];
  in.valueMax = vr[1];
  in.gradientMin = gr[0];
  in.gradientMax = gr[1];
  in.selected = selected;
  in.profileAt = selected >= 0 ? profileAt : -1.0f;
  in.normalizedGradient = doc_.gradientUnits() == SoTFParams2D::NORMALIZED_GRADIENT;
  if (backdrop) checkJointHistogram();
  if (backdrop) buildPlaneBackdrop(static_cast<SoSeparator*>(group->getChild(0)), in, v, screen_.metrics());
  buildPlaneFootprints(static_cast<SoSeparator*>(group->getChild(1)), in, v, screen_.metrics());
}

void TransferEditorController::checkJointHistogram() {
  const SbVec2i32 size = editor_->jointSize.getValue();
  const int n = editor_->jointHistogram.getNum();
  std::string problems;
  if (!(n == 0 && size[0] == 0 && size[1] == 0) &&
      (size[0] <= 0 || size[1] <= 0 || static_cast<long long>(size[0]) * size[1] != n))
    problems += "jointHistogram has " + std::to_string(n) + " counts but jointSize is " + std::to_string(size[0]) +
                " x " + std::to_string(size[1]) + ": no joint histogram is drawn\n";
  for (SoSFVec2f* f : {&editor_->jointValueRange, &editor_->jointGradientRange}) {
    const SbVec2f r = f->getValue();
    if (r[0] == 0.0f && r[1] == 0.0f) continue;
    if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] < r[1])) {
      char text[64];
      std::snprintf(text, sizeof text, " %g %g", r[0], r[1]);
      problems += std::string(f == &editor_->jointValueRange ? "jointValueRange" : "jointGradientRange") + text +
                  " is not a range with min < max: no joint histogram is drawn\n";
    }
  }
  // Once per change of the problems, not at every redraw.
  if (problems != jointProblems_ && !problems.empty()) warn(problems.substr(0, problems.size() - 1));
  jointProblems_ = problems;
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
  const bool inX = world[0] >= 0.0f && world[0] <= 1.0f;
  const bool inCurve = inX && world[1] >= 0.0f && world[1] <= layout::kCurveHeight;
  const bool inPlane = inX && world[1] >= layout::kPlaneBottom && world[1] <= layout::kPlaneTop && doc_.is2D();
  const bool inside = inCurve || inPlane;
  if (bool(editor_->pointerInside.getValue()) != inside) editor_->pointerInside = inside;
  editor_->pointerInside.setDefault(TRUE);
  if (!inside) return showReadout("");
  TransferFunction2D raw, tf2D;
  doc_.read2D(raw, tf2D);
  const TransferFunction tf = valueAxis(tf2D);
  const float p = view().toPosition(world[0]);
  const float value = static_cast<float>(toAxisValue(tf, units(), p));
  const int n = lut_.size();
  const int entry = n > 0 ? std::clamp(static_cast<int>(std::floor(p * n)), 0, n - 1) : 0;
  float alpha = n > 0 ? lut_.alpha[entry] : 0.0f;
  std::string gradientText;
  if (inPlane) {
    // The 2D opacity at the LUT entry's value and the pointer's gradient (alpha = max, as SoLUT2D).
    const float q = layout::planeQ(world[1]);
    alpha = 0.0f;
    for (const Trapezoid2D& t : tf2D.primitives)
      if (t.value.active) alpha = std::max(alpha, trapezoid2DAlpha(t, n > 0 ? float(entry) / n : p, q));
    char text[48];
    if (doc_.gradientUnits() == SoTFParams2D::NORMALIZED_GRADIENT)
      std::snprintf(text, sizeof text, ", gradient %.3f", q);
    else
      std::snprintf(text, sizeof text, ", gradient %.0f HU/mm", tf2D.toGradientValue(q));
    gradientText = text;
  }
  if (editor_->pointerValue.getValue() != value) editor_->pointerValue = value;
  if (editor_->pointerOpacity.getValue() != alpha) editor_->pointerOpacity = alpha;
  editor_->pointerValue.setDefault(TRUE);
  editor_->pointerOpacity.setDefault(TRUE);
  showReadout(pointerText(tf, units(), p, alpha) + gradientText);
}

void TransferEditorController::beginPress(SoHandleEventAction* action, const SbViewportRegion& viewport, bool cycle) {
  handles_->beginPress(action, viewVolume(), viewport, editor_->selected.getValue(), cycle);
}

void TransferEditorController::endPress() { handles_->endPress(); }

bool TransferEditorController::nudge(int entries, int heightSteps) {
  doc_.flushOutsideChange();
  TransferFunction before, repaired;
  doc_.read(before, repaired);
  const TransferFunction2D snapshot = doc_.snapshot();
  const int sel = editor_->selected.getValue();
  if (sel < 0 || sel >= static_cast<int>(repaired.trapezoids.size())) return false;
  const auto part = static_cast<TrapezoidPart>(editor_->selectedPart.getValue());
  const Trapezoid& start = repaired.trapezoids[sel];
  const float entry = std::ldexp(1.0f, -repaired.bitsUsed);
  const Trapezoid t = projectPart(start, part, entries * entry, heightSteps * 0.01f);
  showReadout(describePart(repaired, units(), sel, part));
  if (t == before.trapezoids[sel]) return true;
  writeTrapezoid(sel, t);
  doc_.record(snapshot);
  TransferFunction after = repaired;
  after.trapezoids[sel] = t;
  showReadout(describePart(after, units(), sel, part));
  refresh();
  return true;
}

bool TransferEditorController::cycleFocus(bool forward) {
  TransferFunction raw, tf;
  doc_.read(raw, tf);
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
  doc_.restart();
  selectionWritten();
}

void TransferEditorController::fieldChanged(SoField* f) {
  SoTransferEditor& e = *editor_;
  if (reading_) return;
  if (f == &e.params) {
    stale_ = true;
    if (!doc_.editing()) decorStale_ = true;
    doc_.paramsChanged();
    return;
  }
  if (syncing_) return;
  // Commands are events, not state: a touched trigger must not be written and fire again on reading.
  if (f->isOfType(SoSFTrigger::getClassTypeId())) f->setDefault(TRUE);
  // An outside change of the description made before this edit stays an undo step of its own.
  doc_.flushOutsideChange();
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
  // Checked when next drawn (checkJointHistogram()): an engine writes these fields one by one.
  if (f == &e.jointHistogram || f == &e.jointSize || f == &e.jointValueRange || f == &e.jointGradientRange)
    decorStale_ = true;
  stale_ = true;
}

} // namespace shapetf::internal
