#pragma once
// The description SoTransferEditor edits (the SoTFParams1D in its `params` field) and the undo
// history of it. The editor's own edits go through write*() and record(); a change anybody else
// makes to the description (an SoTFCommand running "sharpen the vessels", an SoPCA slider, a
// script) is noticed through the params field and becomes one undo step of its own, so that one
// undo restores the whole TF as it was before a command. Internal, not installed.

#include <ShapeTF/core/EditHistory.h>
#include <ShapeTF/core/TransferFunction.h>

#include <functional>
#include <memory>
#include <string>

class SoOneShotSensor;
class SoSensor;
class SoTFParams1D;
class SoTransferEditor;

namespace shapetf::internal {

class EditedDescription {
public:
  explicit EditedDescription(SoTransferEditor* editor);
  ~EditedDescription();
  EditedDescription(const EditedDescription&) = delete;
  EditedDescription& operator=(const EditedDescription&) = delete;

  /// params as an SoTFParams1D, or NULL (another node type is reported once per node).
  SoTFParams1D* node();
  /// The description as stored (raw) and with invalid trapezoids repaired (drawn, dragged);
  /// problems are posted as one warning each time they change. False (both empty) without one.
  bool read(TransferFunction& raw, TransferFunction& repaired);

  /// The editor's own writes: not taken for outside changes.
  void write(const TransferFunction& tf);
  void writeTrapezoid(int index, const Trapezoid& t);
  /// Any other own change of the description's nodes (adding or removing a trapezoid, the colour bar).
  void ownEdit(const std::function<void(SoTFParams1D&)>& change);
  bool editing() const { return editing_; }

  /// One undo step of the editor: the description was `before` until the own edit just made.
  void record(const TransferFunction& before);
  /// Undo (forward false) or redo: writes the state and returns it in `current`; false when
  /// there is nothing to step to.
  bool step(bool forward, TransferFunction& current);
  const EditHistory& history() const { return history_; }

  /// The editor's params field notified: another description (the history is cleared: undoing
  /// into it would overwrite it with another TF), or a change of this one by somebody else,
  /// recorded as one undo step once the change is complete (on the delay queue, so that a
  /// command writing several trapezoids is one step) or before the editor's next own edit.
  void paramsChanged();
  /// Records a pending outside change now (called before each own edit and undo step).
  void flushOutsideChange();
  /// After reading a file: the description read is the state before any change.
  void restart();

private:
  static void outsideChangeDone(void* data, SoSensor* sensor);
  /// The stored state the next outside change is measured against.
  void takeBaseline();

  SoTransferEditor* editor_;
  EditHistory history_;
  std::unique_ptr<SoOneShotSensor> sensor_;
  TransferFunction baseline_;
  bool pending_ = false;
  bool editing_ = false;
  std::string lastWarnings_;
  const void* reportedBadParams_ = nullptr;
  const void* owner_ = nullptr;
};

} // namespace shapetf::internal
