#pragma once
// A SoTransferEditor editing an SoTFParams2D, driven by synthesized mouse events through the
// public shapetf::EventRig (no window, no GL): the 2D plane's handles and the 1D view below it.

#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TrapezoidEditing2D.h>
#include <ShapeTF/testing/EventRig.h>

#include <Inventor/SbLinear.h>
#include <Inventor/SbViewportRegion.h>

#include <memory>

class SoSeparator;
class SoTFParams2D;
class SoTransferEditor;

namespace shapetf::test {

struct EditorRig2D {
  explicit EditorRig2D(const TransferFunction2D& tf);
  ~EditorRig2D();
  EditorRig2D(const EditorRig2D&) = delete;
  EditorRig2D& operator=(const EditorRig2D&) = delete;

  /// Pixel (from the bottom left) where world point p of the editor appears.
  SbVec2s toPixel(const SbVec3f& p) const;
  /// Press at `from`, move by `offset` pixels in `steps` equal moves, release.
  void drag(SbVec2s from, SbVec2s offset, int steps = 4);
  /// Drags plane handle `h` of primitive `index` (select it first for edges and corners).
  void dragPlane(int index, const PlaneHandle& h, SbVec2s offset, int steps = 4);
  void dragPart(int index, TrapezoidPart part, SbVec2s offset, int steps = 4);
  /// Moves the pointer (no button) to world point p.
  void hover(const SbVec3f& p);
  /// The description as stored.
  TransferFunction2D model() const;
  /// Editor world units per pixel (the same in x and y).
  double worldPerPixel() const;

  SbViewportRegion viewport{960, 600};
  SoSeparator* root = nullptr;
  SoTransferEditor* editor = nullptr;
  SoTFParams2D* params = nullptr;
  std::unique_ptr<EventRig> events;
};

/// Two primitives apart on both axes: A (red) value 0.1 .. 0.4 at gradients 0.1 .. 0.7, B (blue)
/// value 0.55 .. 0.85 at low gradients 0 .. 0.45; a three-colour global colourbar.
TransferFunction2D sampleTransferFunction2D();

} // namespace shapetf::test
