#pragma once
// The behaviour of SoTransferEditor: reacting to its command fields and draggers, editing the
// description in place, keeping the drawing up to date. The kit itself only declares fields and
// parts and forwards to this class. Internal, not installed.

#include "EditorHandles.h"
#include "EditorScene.h"
#include "EditorScreen.h"

#include <Inventor/SbViewVolume.h>
#include <Inventor/SbViewportRegion.h>

#include <ShapeTF/core/EditHistory.h>
#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TransferFunction.h>

#include <memory>
#include <string>

class SoField;
class SoHandleEventAction;
class SoTFParams1D;
class SoTransferEditor;

namespace shapetf::internal {

class TransferEditorController final : public EditorHandleListener {
public:
  explicit TransferEditorController(SoTransferEditor* editor);
  TransferEditorController(const TransferEditorController&) = delete;
  TransferEditorController& operator=(const TransferEditorController&) = delete;
  ~TransferEditorController();

  /// A field of the kit changed (called synchronously by its sensors).
  void fieldChanged(SoField* field);
  void refreshIfStale() {
    if (stale_) refresh();
  }
  void refresh();
  /// While a file is read, field changes only mark the drawing stale; afterwards the selection is
  /// checked like a written one.
  void setReading(bool reading);

  EditorHandles& handles() { return *handles_; }
  const EditorHandles& handles() const { return *handles_; }

  /// The viewport the editor is drawn in or gets events in (from the action's state): labels are
  /// laid out in its pixels and the camera is fitted to it so that nothing is cropped.
  void setViewport(const SbViewportRegion& viewport);
  /// The camera's view volume for the current viewport (as Coin's ADJUST_CAMERA mapping makes it).
  SbViewVolume viewVolume() const;

  /// Pointer moved over the editor (normalized position in the viewport): updates the read-outs.
  void pointerMoved(const SbVec2f& normalized);
  /// A press in `viewport` (the editor's region of the window): chooses the dragger that takes
  /// it (EditorHandles::beginPress); endPress() after.
  void beginPress(SoHandleEventAction* action, const SbViewportRegion& viewport, bool cycle);
  void endPress();
  /// Keyboard: moves the selected part by `entries` LUT entries and the height by `heightSteps`
  /// hundredths (one undo step); true when a part is selected (even if it could not move).
  bool nudge(int entries, int heightSteps);
  /// Keyboard: selects the next (previous) part, on to the next (previous) primitive after the
  /// last (first); true when there is a primitive.
  bool cycleFocus(bool forward);
  const EditHistory& history() const { return history_; }

  void handleDragStarted(const HandleId& id) override;
  void handleDragged(const HandleId& id, const SbVec3f& delta) override;
  void handleDragFinished(const HandleId& id) override;

private:
  /// params as an SoTFParams1D, or NULL (reporting another type once per node).
  SoTFParams1D* description();
  /// The description as stored (raw) and with invalid trapezoids repaired (drawn, dragged).
  bool readModel(TransferFunction& raw, TransferFunction& repaired);
  EditorView view() const;
  void writeModel(const TransferFunction& tf);
  void writeTrapezoid(int index, const Trapezoid& t);
  void select(int index);
  void syncSelectionFields();

  void addTrapezoid();
  void removeSelected();
  void stepHistory(bool forward);
  void selectionWritten();
  void propertyWritten(SoField* field);
  void viewWritten(SoField* field);
  /// Shows `text` as the read-out (drawn and in the readout field).
  void showReadout(const std::string& text);
  AxisUnits units();

  SoTransferEditor* editor_;
  std::unique_ptr<EditorHandles> handles_;
  EditHistory history_;
  Lut lut_;
  bool stale_ = true;
  bool decorStale_ = true;
  bool syncing_ = false;
  bool editing_ = false;
  bool dragging_ = false;
  bool reading_ = false;
  int lastSelected_ = -1;
  TransferFunction dragStartRaw_;
  Trapezoid dragStartTrapezoid_;
  float dragStartValue_ = 0.0f;
  std::string lastWarnings_;
  EditorScreen screen_;
  std::string readoutShown_;
  bool readoutStale_ = true;
  const void* reportedBadParams_ = nullptr;
  const void* historyOwner_ = nullptr;
};

} // namespace shapetf::internal
