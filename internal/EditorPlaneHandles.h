#pragma once
// The draggers of SoTransferEditor's 2D plane (core/TrapezoidEditing2D.h): per primitive the
// body point at the centre of its inner rectangle (a press on it selects the primitive and drags
// it on both axes), and for the selected primitive only the four value edges and the four
// gradient edges (lines) and the eight corners (points). EditorHandles binds them like its own
// draggers, so a press chooses among all of them by distance. Internal, not installed.

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidEditing2D.h>

#include <vector>

class SoSeparator;
class SoSwitch;
class SoTFDragger;

namespace shapetf::internal {

class EditorPlaneHandles {
public:
  /// Adds its own separator under `root`.
  explicit EditorPlaneHandles(SoSeparator* root);
  EditorPlaneHandles(const EditorPlaneHandles&) = delete;
  EditorPlaneHandles& operator=(const EditorPlaneHandles&) = delete;

  /// Recreates the draggers for `primitives` primitives (0: none, a 1D description), always anew.
  void rebuild(int primitives);
  int primitiveCount() const { return static_cast<int>(primitives_.size()); }
  /// Places the draggers for `tf` (already repaired) in `view`; only the selected primitive's
  /// edges and corners are shown (and pickable); colours as the 1D handles.
  void layout(const TransferFunction2D& tf, const EditorView& view, int selected);
  /// Dragger number `handle` (planeHandle() order) of primitive `index`, NULL when there is none.
  SoTFDragger* dragger(int index, int handle) const;

private:
  struct PrimitiveHandles {
    SoSeparator* group = nullptr;
    SoSwitch* selectedOnly = nullptr;
    std::vector<SoTFDragger*> handles; // planeHandle() order
  };
  PrimitiveHandles make();

  SoSeparator* root_;
  std::vector<PrimitiveHandles> primitives_;
};

} // namespace shapetf::internal
