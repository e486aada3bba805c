#include <ShapeTF/core/EditHistory2D.h>

namespace shapetf {

void EditHistory2D::record(const TransferFunction2D& before) {
  undo_.push_back(before);
  while (undo_.size() > capacity_) undo_.pop_front();
  redo_.clear();
}

bool EditHistory2D::undo(TransferFunction2D& current) {
  if (undo_.empty()) return false;
  redo_.push_back(current);
  current = undo_.back();
  undo_.pop_back();
  return true;
}

bool EditHistory2D::redo(TransferFunction2D& current) {
  if (redo_.empty()) return false;
  undo_.push_back(current);
  current = redo_.back();
  redo_.pop_back();
  return true;
}

void EditHistory2D::clear() {
  undo_.clear();
  redo_.clear();
}

bool sameTransferFunction2D(const TransferFunction2D& a, const TransferFunction2D& b) {
  return a.primitives == b.primitives && a.globalColors == b.globalColors && a.dataMin == b.dataMin &&
         a.dataMax == b.dataMax && a.bitsUsed == b.bitsUsed && a.gradientMin == b.gradientMin &&
         a.gradientMax == b.gradientMax;
}

} // namespace shapetf
