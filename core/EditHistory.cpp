#include <ShapeTF/core/EditHistory.h>

namespace shapetf {

void EditHistory::record(const TransferFunction& before) {
  undo_.push_back(before);
  while (undo_.size() > capacity_) undo_.pop_front();
  redo_.clear();
}

bool EditHistory::undo(TransferFunction& current) {
  if (undo_.empty()) return false;
  redo_.push_back(current);
  current = undo_.back();
  undo_.pop_back();
  return true;
}

bool EditHistory::redo(TransferFunction& current) {
  if (redo_.empty()) return false;
  undo_.push_back(current);
  current = redo_.back();
  redo_.pop_back();
  return true;
}

void EditHistory::clear() {
  undo_.clear();
  redo_.clear();
}

bool sameTransferFunction(const TransferFunction& a, const TransferFunction& b) {
  return a.trapezoids == b.trapezoids && a.globalColors == b.globalColors && a.dataMin == b.dataMin &&
         a.dataMax == b.dataMax && a.bitsUsed == b.bitsUsed;
}

} // namespace shapetf
