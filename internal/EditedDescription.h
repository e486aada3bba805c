#pragma once
// The description SoTransferEditor edits (the SoTFParams1D or SoTFParams2D in its `params`
// field) and the undo history of it. The editor's own edits go through write*() and record(); a
// change anybody else makes to the description (an SoTFCommand running "sharpen the vessels", an
// SoPCA slider, a script) is noticed through the params field and becomes one undo step of its
// own, so that one undo restores the whole TF as it was before a command. States are kept as
// TransferFunction2D for either kind (a 1D description as its lossless 2D form), so an undo
// restores both axes of a 2D one. Internal, not installed.

#include <ShapeTF/core/EditHistory2D.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <functional>
#include <memory>
#include <string>

class SoMFNode;
class SoNode;
class SoOneShotSensor;
class SoSensor;
class SoSFNode;
class SoTFParams;
class SoTFParams2D;
class SoTransferEditor;
class SoTrapezoid;

namespace shapetf::internal {

class EditedDescription {
public:
  explicit EditedDescription(SoTransferEditor* editor);
  ~EditedDescription();
  EditedDescription(const EditedDescription&) = delete;
  EditedDescription& operator=(const EditedDescription&) = delete;

  /// params as an SoTFParams1D or SoTFParams2D, or NULL (another node type is reported once per node).
  SoNode* node();
  /// node() as the description's base, which answers for either kind.
  SoTFParams* description();
  /// node() when it is a 2D description, else NULL.
  SoTFParams2D* node2D();
  bool is2D() { return node2D() != nullptr; }
  /// The description's `units` (SoTFParams1D::Units and SoTFParams2D::Units share their values).
  int units();
  /// SoTFParams2D::gradientUnits, HOUNSFIELD_PER_MM without a 2D description.
  int gradientUnits();
  /// The description's trapezoids and globalLUT fields (NULL without a description).
  SoMFNode* trapezoidList();
  SoSFNode* globalLUTField();
  /// The index-th SoTrapezoid (an SoTrapezoid2D in a 2D description), NULL when out of range.
  SoTrapezoid* trapezoidNode(int index);

  /// The value axis as stored (raw) and with invalid trapezoids repaired (drawn, dragged);
  /// problems are posted as one warning each time they change. False (both empty) without one.
  bool read(TransferFunction& raw, TransferFunction& repaired);
  /// Both axes: a 1D description as its 2D form (every primitive over the whole gradient range).
  bool read2D(TransferFunction2D& raw, TransferFunction2D& repaired);
  /// The stored state (raw), the form record() takes.
  TransferFunction2D snapshot();

  /// The editor's own writes: not taken for outside changes. A 1D description takes the value axis.
  void write(const TransferFunction2D& tf);
  void writeTrapezoid(int index, const Trapezoid& t);
  void writePrimitive(int index, const Trapezoid2D& t);
  /// Any other own change of the description's nodes (adding or removing a trapezoid, the colour bar).
  void ownEdit(const std::function<void()>& change);
  bool editing() const { return editing_; }

  /// One undo step of the editor: the description was `before` until the own edit just made.
  void record(const TransferFunction2D& before);
  /// Undo (forward false) or redo: writes the state; false when there is nothing to step to.
  bool step(bool forward);
  const EditHistory2D& history() const { return history_; }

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
  /// raw as stored, without repairs or warnings.
  bool load(TransferFunction2D& raw, std::vector<std::string>& problems);

  SoTransferEditor* editor_;
  EditHistory2D history_;
  std::unique_ptr<SoOneShotSensor> sensor_;
  TransferFunction2D baseline_;
  bool pending_ = false;
  bool editing_ = false;
  std::string lastWarnings_;
  const void* reportedBadParams_ = nullptr;
  const void* owner_ = nullptr;
};

} // namespace shapetf::internal
