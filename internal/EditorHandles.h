#pragma once
// The draggers of SoTransferEditor (thesis Figure 4.7): seven per trapezoid (four edge points,
// three lines), a triangle per global colour position, the scroll-bar thumb and the zoom knob.
// EditorHandles creates them, places them from plain values and forwards their drag callbacks to a
// listener (the editor), which decides what a motion does. Internal, not installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TransferFunction.h>

#include <Inventor/SbLinear.h>

#include <memory>
#include <vector>

class SoDragger;
class SoSeparator;
class SoSwitch;
class SoTFDragger;

namespace shapetf::internal {

struct HandleId {
  enum Kind { Part, ColorPosition, Scroll, Zoom };
  Kind kind = Part;
  int index = -1; ///< trapezoid or colour position
  TrapezoidPart part = TrapezoidPart::LowerLeft;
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

  /// Recreates the draggers when the counts differ from the current ones (never during a drag).
  void rebuild(int trapezoids, int colorPositions);
  int trapezoidCount() const { return static_cast<int>(trapezoids_.size()); }
  int colorPositionCount() const { return static_cast<int>(triangles_.size()); }

  /// Places every dragger for `tf` (trapezoids already repaired) and colours the trapezoids.
  void layout(const TransferFunction& tf, const EditorView& view, int selected, bool showGlobalBar);

  SoTFDragger* dragger(const HandleId& id) const;
  /// Where a press grabs the dragger `id`, in editor world units (a point's centre, a line's
  /// middle, a triangle's centre, the thumb's centre, the knob).
  SbVec3f grabPoint(const HandleId& id) const;

private:
  struct Binding {
    EditorHandles* owner;
    HandleId id;
  };
  struct TrapezoidHandles {
    SoSeparator* group = nullptr;
    std::vector<SoTFDragger*> parts; // indexed by TrapezoidPart
    SoSwitch* rampHidden[2] = {nullptr, nullptr};
  };
  static void startCB(void* data, SoDragger* dragger);
  static void motionCB(void* data, SoDragger* dragger);
  static void finishCB(void* data, SoDragger* dragger);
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
  std::vector<std::unique_ptr<Binding>> bindings_;
};

} // namespace shapetf::internal
