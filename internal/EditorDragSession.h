#pragma once
// What a drag of one of SoTransferEditor's draggers does: a trapezoid part moves to the valid
// position nearest to the pointer's request, a colour position slides between its neighbours,
// the scroll thumb and zoom knob set the view, a plane handle moves a 2D primitive on both axes
// (core/TrapezoidEditing2D.h). A whole drag is one undo step. Internal, not
// installed.

#include "EditorHandles.h"

#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <string>

namespace shapetf::internal {

class TransferEditorController;

class EditorDragSession final : public EditorHandleListener {
public:
  explicit EditorDragSession(TransferEditorController& controller) : controller_(controller) {}
  EditorDragSession(const EditorDragSession&) = delete;
  EditorDragSession& operator=(const EditorDragSession&) = delete;

  bool dragging() const { return dragging_; }

  void handleDragStarted(const HandleId& id) override;
  void handleDragged(const HandleId& id, const SbVec3f& delta) override;
  void handleDragFinished(const HandleId& id) override;

private:
  /// The read-out while a plane handle is dragged.
  std::string planeText(const TransferFunction2D& tf, int index);
  TransferEditorController& controller_;
  bool dragging_ = false;
  TransferFunction2D startRaw_;
  Trapezoid startTrapezoid_;
  Trapezoid2D startPrimitive_;
  float startValue_ = 0.0f;
};

} // namespace shapetf::internal
