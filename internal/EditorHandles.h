#pragma once
// The draggers of SoTransferEditor (thesis Figure 4.7): seven per trapezoid (four edge points,
// three lines), a triangle per global colour position, the scroll-bar thumb and the zoom knob,
// and with a 2D description those of the plane (EditorPlaneHandles).
// EditorHandles creates them, places them from plain values and forwards their drag callbacks to a
// listener (the editor), which decides what a motion does. Internal, not installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include "EditorPlaneHandles.h"

#include <Inventor/SbLinear.h>

#include <memory>
#include <vector>

class SoDragger;
class SoHandleEventAction;
class SoPickedPoint;
class SbViewVolume;
class SbViewportRegion;
class SoSeparator;
class SoSwitch;
class SoTFDragger;

namespace shapetf::internal {

struct HandleId {
  enum Kind { Part, ColorPosition, Scroll, Zoom, Plane };
  Kind kind = Part;
  int index = -1; ///< trapezoid or colour position
  TrapezoidPart part = TrapezoidPart::LowerLeft;
  int plane = 0; ///< for Plane: the handle number in planeHandle() order
  friend bool operator==(const HandleId& a, const HandleId& b) {
    return a.kind == b.kind && a.index == b.index && (a.kind != Part || a.part == b.part) &&
           (a.kind != Plane || a.plane == b.plane);
  }
};

/// A dragger under the pointer at a press: its distance from the pointer in pixels (to a point's
/// centre, to a line's segment, 0 inside an area) and its rank (0 point, 1 line, 2 area).
struct PressCandidate {
  HandleId id;
  float distance = 0.0f;
  int rank = 0;
};

class EditorHandleListener {
public:
  virtual void handleDragStarted(const HandleId& id) = 0;
  /// `delta`: pointer offset from the press, editor world units, masked by the dragger's motion.
  virtual void handleDragged(const HandleId& id, const SbVec3f& delta) = 0;
  virtual void handleDragFinished(const HandleId& id) = 0;

protected:
  ~EditorHandleListener() = default;
};

class EditorHandles {
public:
  EditorHandles(SoSeparator* root, EditorHandleListener* listener);
  EditorHandles(const EditorHandles&) = delete;
  EditorHandles& operator=(const EditorHandles&) = delete;
  ~EditorHandles();

  /// Recreates the draggers when the counts differ from the current ones (never during a drag);
  /// `planePrimitives` primitives get plane handles (0 for a 1D description).
  void rebuild(int trapezoids, int colorPositions, int planePrimitives = 0);
  int trapezoidCount() const { return static_cast<int>(trapezoids_.size()); }
  int colorPositionCount() const { return static_cast<int>(triangles_.size()); }

  /// Places every dragger for `tf` (trapezoids already repaired) and colours the trapezoids;
  /// `focus` (the keyboard's part of the selected trapezoid) gets an outline.
  void layout(const TransferFunction& tf, const EditorView& view, int selected, TrapezoidPart focus,
              bool showGlobalBar);
  /// Places the plane's draggers for `tf` (repaired); nothing without plane handles.
  void layoutPlane(const TransferFunction2D& tf, const EditorView& view, int selected);

  /// Decides, for the press `action` carries, which dragger takes it: of the draggers Coin picks
  /// within its pick radius, the nearest to the pointer (in pixels of `viewport`, positions
  /// projected with `volume`); at equal distance (within half a pixel) points before lines before
  /// areas, then the selected trapezoid's before others. With `cycle` (Shift held) and a press
  /// within 3 pixels of the previous one, the candidate after the previously chosen one is taken.
  /// Until endPress() only that dragger starts on the press.
  void beginPress(SoHandleEventAction* action, const SbViewVolume& volume, const SbViewportRegion& viewport,
                  int selected, bool cycle);
  void endPress();
  /// The candidates of the last press, best first (for tests and messages).
  const std::vector<PressCandidate>& pressCandidates() const { return candidates_; }

  SoTFDragger* dragger(const HandleId& id) const;
  /// Where a press grabs the dragger `id`, in editor world units (a point's centre, a line's
  /// middle, a triangle's centre, the thumb's centre, the knob).
  SbVec3f grabPoint(const HandleId& id) const;

private:
  struct Binding {
    EditorHandles* owner;
    HandleId id;
    SoTFDragger* dragger;
  };
  struct TrapezoidHandles {
    SoSeparator* group = nullptr;
    std::vector<SoTFDragger*> parts; // indexed by TrapezoidPart
    SoSwitch* rampHidden[2] = {nullptr, nullptr};
  };
  static void startCB(void* data, SoDragger* dragger);
  static void motionCB(void* data, SoDragger* dragger);
  static void finishCB(void* data, SoDragger* dragger);
  static const SoPickedPoint* choosePressCB(void* data, SoTFDragger* dragger, SoHandleEventAction* action);
  const Binding* bindingOf(const SoTFDragger* dragger) const;
  PressCandidate measure(const HandleId& id, const SbViewVolume& volume, const SbVec2f& pointer,
                         const SbVec2f& size) const;
  void bind(SoTFDragger* dragger, const HandleId& id);
  TrapezoidHandles makeTrapezoid(int index);

  SoSeparator* root_;
  SoSeparator* trapezoidRoot_;
  SoSeparator* triangleRoot_;
  SoSwitch* triangleSwitch_;
  EditorHandleListener* listener_;
  std::vector<TrapezoidHandles> trapezoids_;
  std::vector<SoTFDragger*> triangles_;
  SoTFDragger* scrollThumb_ = nullptr;
  SoTFDragger* zoomKnob_ = nullptr;
  std::unique_ptr<EditorPlaneHandles> plane_;
  std::vector<std::unique_ptr<Binding>> bindings_;
  SoSeparator* focus_ = nullptr;
  // The press being handled: the chosen dragger and the picked point that starts it.
  bool pressing_ = false;
  SoTFDragger* chosen_ = nullptr;
  const SoPickedPoint* chosenPoint_ = nullptr;
  std::vector<PressCandidate> candidates_;
  SbVec2f lastPress_{-1000.0f, -1000.0f};
  std::vector<HandleId> lastCandidates_;
  std::size_t lastChoice_ = 0;
};

} // namespace shapetf::internal
