#pragma once
/// \file
/// Undo and redo of 2D transfer-function edits: EditHistory (core/EditHistory.h) over whole
/// TransferFunction2D states, so that one undo restores the value and the gradient axes of every
/// primitive together. SoTransferEditor keeps one for any description: a 1D one is recorded as its
/// lossless 2D form (toTransferFunction2D()) and written back as its value axis.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <cstddef>
#include <deque>
#include <vector>

namespace shapetf {

/// Bounded undo and redo stacks of whole 2D TF states; the rules of EditHistory.
class SHAPETF_EXPORT EditHistory2D {
public:
  /// Keeps at most `capacity` undo states (at least 1).
  explicit EditHistory2D(std::size_t capacity = 200) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// Records the state before an edit and clears the redo states.
  void record(const TransferFunction2D& before);
  /// Replaces `current` by the last recorded state and returns true; false (nothing changed) when
  /// there is nothing to undo.
  bool undo(TransferFunction2D& current);
  /// Reverses the last undo(); false when there is nothing to redo.
  bool redo(TransferFunction2D& current);
  /// Forgets every undo and redo state.
  void clear();

  /// States undo() can go back to.
  std::size_t undoCount() const { return undo_.size(); }
  /// States redo() can go forward to.
  std::size_t redoCount() const { return redo_.size(); }

private:
  std::size_t capacity_;
  std::deque<TransferFunction2D> undo_;
  std::vector<TransferFunction2D> redo_;
};

/// Whether two 2D descriptions are equal in every field of every primitive (both axes), the
/// colourbar and both ranges.
SHAPETF_EXPORT bool sameTransferFunction2D(const TransferFunction2D& a, const TransferFunction2D& b);

} // namespace shapetf
