#include "EditedDescription.h"

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/sensors/SoOneShotSensor.h>

#include <vector>

namespace shapetf::internal {

EditedDescription::EditedDescription(SoTransferEditor* editor)
    : editor_(editor), sensor_(std::make_unique<SoOneShotSensor>(&EditedDescription::outsideChangeDone, this)) {}

EditedDescription::~EditedDescription() { sensor_->unschedule(); }

SoTFParams1D* EditedDescription::node() {
  SoNode* node = editor_->params.getValue();
  if (!node) return nullptr;
  if (node->isOfType(SoTFParams1D::getClassTypeId())) return static_cast<SoTFParams1D*>(node);
  if (reportedBadParams_ != node) {
    reportedBadParams_ = node;
    SoDebugError::post("SoTransferEditor", "params holds an %s, not an SoTFParams1D: nothing to draw or edit",
                       node->getTypeId().getName().getString());
  }
  return nullptr;
}

bool EditedDescription::read(TransferFunction& raw, TransferFunction& repaired) {
  SoTFParams1D* desc = node();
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
  if (all != lastWarnings_ && !all.empty())
    SoDebugError::postWarning("SoTransferEditor", "%s", all.substr(0, all.size() - 1).c_str());
  lastWarnings_ = all;
  return true;
}

void EditedDescription::ownEdit(const std::function<void(SoTFParams1D&)>& change) {
  SoTFParams1D* desc = node();
  if (!desc) return;
  editing_ = true;
  change(*desc);
  editing_ = false;
  takeBaseline();
}

void EditedDescription::write(const TransferFunction& tf) {
  ownEdit([&](SoTFParams1D& desc) { desc.setFromModel(tf); });
}

void EditedDescription::writeTrapezoid(int index, const Trapezoid& t) {
  ownEdit([&](SoTFParams1D& desc) {
    if (SoTrapezoid* node = desc.getTrapezoid(index)) node->setFromModel(t);
  });
}

void EditedDescription::record(const TransferFunction& before) { history_.record(before); }

bool EditedDescription::step(bool forward, TransferFunction& current) {
  flushOutsideChange();
  TransferFunction repaired;
  read(current, repaired);
  if (!(forward ? history_.redo(current) : history_.undo(current))) return false;
  write(current);
  return true;
}

void EditedDescription::takeBaseline() {
  TransferFunction repaired;
  read(baseline_, repaired);
}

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
  const TransferFunction before = baseline_;
  takeBaseline();
  if (!sameTransferFunction(before, baseline_)) history_.record(before);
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
