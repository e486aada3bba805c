#pragma once
// The behaviour of SoTransferEditor: reacting to its command fields and keys, keeping the drawing
// up to date. The kit itself only declares fields and parts and forwards to this class; reading,
// writing and the undo history of the description are in EditedDescription, what a drag does in
// EditorDragSession. Internal, not installed.

#include "EditedDescription.h"
#include "EditorDragSession.h"
#include "EditorHandles.h"
#include "EditorScreen.h"

#include <Inventor/SbViewVolume.h>
#include <Inventor/SbViewportRegion.h>

#include <ShapeTF/core/EditHistory2D.h>
#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TransferFunction.h>

#include <memory>
#include <string>

class SoField;
class SoHandleEventAction;
class SoTransferEditor;

namespace shapetf::internal {

class TransferEditorController final {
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
  const EditHistory2D& history() const { return doc_.history(); }
  /// Records an outside change of the description not yet recorded (EditedDescription).
  void flushOutsideChange() { doc_.flushOutsideChange(); }

private:
  friend class EditorDragSession;
  EditorView view() const;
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
  /// The 2D plane (tf NULL: a 1D description, the plane is removed).
  /// `backdrop`: the histogram and axis are redrawn too (else only the footprints).
  void buildPlaneView(const TransferFunction2D* tf, int selected, float profileAt, const EditorView& v, bool backdrop);
  /// Warns (once per change) when the joint histogram's fields do not fit together (it is then
  /// not drawn); called when the plane's backdrop is rebuilt, after all of them are written.
  void checkJointHistogram();

  SoTransferEditor* editor_;
  EditedDescription doc_;
  EditorDragSession drag_;
  std::unique_ptr<EditorHandles> handles_;
  Lut lut_;
  bool stale_ = true;
  bool decorStale_ = true;
  bool syncing_ = false;
  bool reading_ = false;
  int lastSelected_ = -1;
  EditorScreen screen_;
  std::string readoutShown_;
  std::string jointProblems_; // the joint histogram's problems last warned about
  bool readoutStale_ = true;
};

} // namespace shapetf::internal
