#pragma once
/// \file
/// Undo and redo of transfer-function edits: a bounded stack of whole TransferFunction states
/// (a description is a few hundred bytes, so states are cheaper and safer than inverse commands).
///
/// The editor calls record(before) once before each edit (a whole drag counts as one edit);
/// undo(current) hands back the state before the last edit and keeps `current` for redo(); a new
/// record() clears the redo states. At most `capacity` undo states are kept; the oldest go first.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction.h>

#include <cstddef>
#include <deque>
#include <vector>

namespace shapetf {

/// Bounded undo and redo stacks of whole TF states; see the file description.
class SHAPETF_EXPORT EditHistory {
public:
  /// Keeps at most `capacity` undo states (at least 1).
  explicit EditHistory(std::size_t capacity = 200) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// Records the state before an edit and clears the redo states.
  void record(const TransferFunction& before);
  /// Replaces `current` by the last recorded state and returns true; false (nothing changed) when
  /// there is nothing to undo.
  bool undo(TransferFunction& current);
  /// Reverses the last undo(); false when there is nothing to redo.
  bool redo(TransferFunction& current);
  /// Forgets every undo and redo state.
  void clear();

  /// States undo() can go back to.
  std::size_t undoCount() const { return undo_.size(); }
  /// States redo() can go forward to.
  std::size_t redoCount() const { return redo_.size(); }

private:
  std::size_t capacity_;
  std::deque<TransferFunction> undo_;
  std::vector<TransferFunction> redo_;
};

/// Whether two descriptions are equal in every trapezoid field, colourbar entry and range (used
/// to skip recording edits that changed nothing).
SHAPETF_EXPORT bool sameTransferFunction(const TransferFunction& a, const TransferFunction& b);

} // namespace shapetf
