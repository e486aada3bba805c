#include "EditedDescription.h"

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/sensors/SoOneShotSensor.h>

#include <vector>

namespace shapetf::internal {

EditedDescription::EditedDescription(SoTransferEditor* editor)
    : editor_(editor), sensor_(std::make_unique<SoOneShotSensor>(&EditedDescription::outsideChangeDone, this)) {}

EditedDescription::~EditedDescription() { sensor_->unschedule(); }

SoNode* EditedDescription::node() { return description(); }

SoTFParams* EditedDescription::description() {
  SoNode* node = editor_->params.getValue();
  if (!node) return nullptr;
  if (node->isOfType(SoTFParams::getClassTypeId())) return static_cast<SoTFParams*>(node);
  if (reportedBadParams_ != node) {
    reportedBadParams_ = node;
    SoDebugError::post("SoTransferEditor",
                       "params holds an %s, not an SoTFParams1D or SoTFParams2D: nothing to draw or edit",
                       node->getTypeId().getName().getString());
  }
  return nullptr;
}

SoTFParams2D* EditedDescription::node2D() {
  SoNode* n = node();
  return n && n->isOfType(SoTFParams2D::getClassTypeId()) ? static_cast<SoTFParams2D*>(n) : nullptr;
}

int EditedDescription::units() {
  SoTFParams* d = description();
  return d ? d->units.getValue() : SoTFParams::HOUNSFIELD;
}

int EditedDescription::gradientUnits() {
  SoTFParams2D* d = node2D();
  return d ? d->gradientUnits.getValue() : SoTFParams2D::HOUNSFIELD_PER_MM;
}

SoMFNode* EditedDescription::trapezoidList() {
  SoTFParams* d = description();
  return d ? &d->trapezoids : nullptr;
}

SoSFNode* EditedDescription::globalLUTField() {
  SoTFParams* d = description();
  return d ? &d->globalLUT : nullptr;
}

SoTrapezoid* EditedDescription::trapezoidNode(int index) {
  SoTFParams* d = description();
  return d ? d->getTrapezoid(index) : nullptr;
}

bool EditedDescription::load(TransferFunction2D& raw, std::vector<std::string>& problems) {
  SoTFParams* d = description();
  if (!d) {
    raw = TransferFunction2D{};
    raw.primitives.clear();
    return false;
  }
  raw = d->toModel2D(&problems);
  return true;
}

bool EditedDescription::read2D(TransferFunction2D& raw, TransferFunction2D& repaired) {
  std::vector<std::string> problems;
  const bool found = load(raw, problems);
  repaired = raw;
  if (!found) return false;
  const bool twoD = is2D();
  for (std::size_t i = 0; i < raw.primitives.size(); ++i) {
    const auto violations = twoD ? checkTrapezoid2D(raw.primitives[i]) : checkTrapezoid(raw.primitives[i].value);
    if (violations.empty()) continue;
    repaired.primitives[i] = repairTrapezoid2D(raw.primitives[i]);
    problems.push_back("trapezoid " + std::to_string(i) + " is invalid (" + describeViolations(violations) +
                       "): drawn repaired; the first drag of it stores the repaired shape");
  }
  if (!checkColorBar(raw.globalColors).empty()) repaired.globalColors = repairColorBar(raw.globalColors);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  if (all != lastWarnings_ && !all.empty())
    SoDebugError::postWarning("SoTransferEditor", "%s", all.substr(0, all.size() - 1).c_str());
  lastWarnings_ = all;
  return true;
}

bool EditedDescription::read(TransferFunction& raw, TransferFunction& repaired) {
  TransferFunction2D raw2D, repaired2D;
  const bool found = read2D(raw2D, repaired2D);
  raw = found ? valueAxis(raw2D) : TransferFunction{};
  repaired = found ? valueAxis(repaired2D) : TransferFunction{};
  return found;
}

TransferFunction2D EditedDescription::snapshot() {
  TransferFunction2D raw;
  std::vector<std::string> ignored;
  load(raw, ignored);
  return raw;
}

void EditedDescription::ownEdit(const std::function<void()>& change) {
  if (!node()) return;
  editing_ = true;
  change();
  editing_ = false;
  takeBaseline();
}

void EditedDescription::write(const TransferFunction2D& tf) {
  ownEdit([&] { description()->setFromModel2D(tf); });
}

void EditedDescription::writeTrapezoid(int index, const Trapezoid& t) {
  ownEdit([&] {
    if (SoTrapezoid* n = trapezoidNode(index)) n->setFromModel(t);
  });
}

void EditedDescription::writePrimitive(int index, const Trapezoid2D& t) {
  SoTFParams2D* d = node2D();
  if (!d) return writeTrapezoid(index, t.value);
  ownEdit([&] {
    if (SoTrapezoid2D* n = d->getTrapezoid(index)) n->setFromModel2D(t);
  });
}

void EditedDescription::record(const TransferFunction2D& before) { history_.record(before); }

bool EditedDescription::step(bool forward) {
  flushOutsideChange();
  TransferFunction2D current = snapshot();
  if (!(forward ? history_.redo(current) : history_.undo(current))) return false;
  write(current);
  return true;
}

void EditedDescription::takeBaseline() { baseline_ = snapshot(); }

void EditedDescription::paramsChanged() {
  SoNode* now = editor_->params.getValue();
  if (now != owner_) {
    owner_ = now;
    history_.clear();
    pending_ = false;
    sensor_->unschedule();
    takeBaseline();
    return;
  }
  if (editing_ || pending_) return;
  pending_ = true;
  sensor_->schedule();
}

void EditedDescription::flushOutsideChange() {
  if (!pending_) return;
  pending_ = false;
  sensor_->unschedule();
  const TransferFunction2D before = baseline_;
  takeBaseline();
  if (!sameTransferFunction2D(before, baseline_)) history_.record(before);
}

void EditedDescription::outsideChangeDone(void* data, SoSensor*) {
  static_cast<EditedDescription*>(data)->flushOutsideChange();
}

void EditedDescription::restart() {
  owner_ = editor_->params.getValue();
  pending_ = false;
  sensor_->unschedule();
  takeBaseline();
}

} // namespace shapetf::internal
