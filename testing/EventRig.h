#pragma once
/// \file
/// shapetf::EventRig: drives draggers and other event-handling nodes (SoTransferEditor, your own
/// SoDragger subclass) with synthesized mouse and keyboard events through SoHandleEventAction, with
/// no window and no GL. For tests: press, drag, release and keys on a scene graph, then assert on
/// the fields the interaction changed (docs/getting-started.md, "Testing your own dragger").
///
/// The scene needs a camera in front of the dragger (the rig does not add one), and a press must
/// land within Coin's pick radius (5 pixels) of the dragger's geometry: toPixel() gives the pixel
/// where a world point appears. Pixels count from the bottom left of the viewport, as in Coin.
/// Coin, ShapeTF::init() (or SoInteraction::init() for Coin's own draggers) must be initialized.
///
/// \code
/// shapetf::EventRig rig(root, SbViewportRegion(512, 512));
/// const SbVec2s at = rig.toPixel(SbVec3f(0, 0, 0));
/// rig.drag(at, SbVec2s(64, 0));          // press, four moves, release
/// CHECK(dragger->translation.getValue()[0] > 0.0f);
/// \endcode

#include <ShapeTF/ShapeTFExport.h>

#include <Inventor/SbLinear.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/events/SoMouseButtonEvent.h>

class SoCamera;
class SoEvent;
class SoNode;

namespace shapetf {

/// Sends synthesized events to a scene graph through SoHandleEventAction; see the file description.
class SHAPETF_EXPORT EventRig {
public:
  /// Keeps a reference to `root` (released by the destructor); the events go to it in `viewport`.
  /// Throws shapetf::Error when `root` is NULL.
  explicit EventRig(SoNode* root, const SbViewportRegion& viewport = SbViewportRegion(512, 512));
  ~EventRig();
  EventRig(const EventRig&) = delete;
  EventRig& operator=(const EventRig&) = delete;

  /// The scene graph the events go to.
  SoNode* getRoot() const { return root_; }
  /// The viewport of every event (its size decides how pixels map to the camera's view).
  const SbViewportRegion& getViewport() const { return viewport_; }
  /// Changes the viewport of the events that follow.
  void setViewport(const SbViewportRegion& viewport) { viewport_ = viewport; }

  /// The pixel (from the bottom left, rounded) where world point `world` appears through `camera`,
  /// or through the first camera in the graph when `camera` is NULL. Throws shapetf::Error when
  /// there is no camera.
  SbVec2s toPixel(const SbVec3f& world, SoCamera* camera = nullptr) const;

  /// Holds Shift (Ctrl, Alt) down for the events that follow, until set back to false.
  void setShiftDown(bool down) { shift_ = down; }
  /// As setShiftDown(), for Ctrl.
  void setCtrlDown(bool down) { ctrl_ = down; }
  /// As setShiftDown(), for Alt.
  void setAltDown(bool down) { alt_ = down; }

  /// Presses `button` at pixel `at`. Returns whether a node handled the event (a dragger grabbed).
  bool press(SbVec2s at, SoMouseButtonEvent::Button button = SoMouseButtonEvent::BUTTON1);
  /// Moves the mouse to `at` (an SoLocation2Event); returns whether a node handled it.
  bool moveTo(SbVec2s at);
  /// Releases `button` at `at`; returns whether a node handled it.
  bool release(SbVec2s at, SoMouseButtonEvent::Button button = SoMouseButtonEvent::BUTTON1);
  /// Presses at `from`, moves by `offset` pixels in `steps` equal moves (at least 1), releases at
  /// from + offset. Returns whether the press was handled.
  bool drag(SbVec2s from, SbVec2s offset, int steps = 4);
  /// Sends a key-down event for `key` at the last mouse position; returns whether it was handled.
  bool keyPress(SoKeyboardEvent::Key key);
  /// Sends a key-up event for `key`; returns whether it was handled.
  bool keyRelease(SoKeyboardEvent::Key key);

  /// Sends `event` at `at` with the rig's modifier keys; returns whether a node handled it. For
  /// event types the methods above do not cover (SoSpaceballButtonEvent, SoMotion3Event, ...).
  bool send(SoEvent& event, SbVec2s at);

private:
  SoNode* root_ = nullptr;
  SbViewportRegion viewport_;
  SbVec2s last_{0, 0};
  bool shift_ = false;
  bool ctrl_ = false;
  bool alt_ = false;
};

} // namespace shapetf
