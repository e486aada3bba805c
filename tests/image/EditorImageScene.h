#pragma once
// The scene of the editor image tests (EditorImageTest, EditorTissueLabelImageTest,
// Editor2DImageTest): an SoTransferEditor editing a description under a referenced root, rendered
// offscreen over the editor's background.

#include <Inventor/SbViewVolume.h>

#include <cstdint>
#include <memory>
#include <vector>

class SoNode;
class SoSeparator;
class SoTransferEditor;
namespace ShapeTF {
class OffscreenImageRenderer;
}

namespace shapetf::test {

class EditorImageScene {
public:
  /// An SoTransferEditor whose params is `params` (an SoTFParams1D or SoTFParams2D; the editor
  /// takes its reference), alone under a referenced root.
  explicit EditorImageScene(SoNode* params);
  ~EditorImageScene();
  EditorImageScene(const EditorImageScene&) = delete;
  EditorImageScene& operator=(const EditorImageScene&) = delete;

  SoTransferEditor* editor() const { return editor_; }
  SoSeparator* root() const { return root_; }

  /// The scene as a width x height RGB image (rows from the bottom) over the editor's background
  /// (0.09, 0.1, 0.12). One renderer is kept while the size stays, as a viewer keeps its window.
  std::vector<std::uint8_t> render(int width, int height);

  /// The editor camera's view volume in a width x height image: world (normalized position,
  /// editor y) to screen, for finding the pixel under a point.
  SbViewVolume viewVolume(int width, int height) const;

private:
  SoSeparator* root_;
  SoTransferEditor* editor_;
  std::unique_ptr<ShapeTF::OffscreenImageRenderer> renderer_;
  int width_ = 0;
  int height_ = 0;
};

} // namespace shapetf::test
