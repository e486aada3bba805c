#pragma once
// A SoTransferEditor in a scene with a description and a connected SoLUT1D, driven by synthesized
// mouse events through the public shapetf::EventRig (ShapeTF/testing/EventRig.h; no window, no GL).

#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/testing/EventRig.h>

#include <Inventor/SbLinear.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/events/SoKeyboardEvent.h>

#include <memory>

class SoGlobalLUT;
class SoLUT1D;
class SoNode;
class SoSeparator;
class SoTFParams1D;
class SoTransferEditor;

namespace shapetf::test {

struct EditorRig {
  explicit EditorRig(const TransferFunction& tf);
  ~EditorRig();
  EditorRig(const EditorRig&) = delete;
  EditorRig& operator=(const EditorRig&) = delete;

  /// Pixel (from the bottom left) where world point p of the editor appears.
  SbVec2s toPixel(const SbVec3f& p) const;
  void press(SbVec2s at);
  void moveTo(SbVec2s at);
  void release(SbVec2s at);
  /// Key-down event for `key` (the editor acts on key-down), with Shift or Ctrl held as given.
  void key(SoKeyboardEvent::Key key, bool shift = false, bool ctrl = false);
  /// Press at `from`, move by `offset` pixels in `steps` equal moves, release.
  void drag(SbVec2s from, SbVec2s offset, int steps = 4);
  void dragPart(int trapezoid, TrapezoidPart part, SbVec2s offset, int steps = 4);
  /// Model of the description as stored.
  TransferFunction model() const;
  /// Editor world units per pixel (the same in x and y).
  double worldPerPixel() const;

  SbViewportRegion viewport{960, 600};
  SoSeparator* root = nullptr;
  SoTransferEditor* editor = nullptr;
  SoTFParams1D* params = nullptr;
  SoLUT1D* lut = nullptr;
  /// Reads the engine's outputs through connections: colors <- arrayColor, positions <- arrayAlpha.
  SoGlobalLUT* lutSink = nullptr;
  /// Sends the events; its viewport is set from `viewport` before each one.
  std::unique_ptr<EventRig> events;
};

/// The CT-like test description: two trapezoids far apart, a global colourbar of three colours.
TransferFunction sampleTransferFunction();

} // namespace shapetf::test
