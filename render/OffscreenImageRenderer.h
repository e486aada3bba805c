#pragma once
/// \file
/// Rendering a scene graph to bytes with no window: an SoOffscreenRenderer kept between frames
/// (so GL objects such as volume textures stay uploaded), with the headless EGL path enabled.
///
/// A finished frame is render() + getBuffer(): SoOffscreenRenderer reads pixels lazily, so timing
/// render() alone would measure almost nothing (see docs/rendering.md).

#include <ShapeTF/ShapeTFExport.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class SoNode;
class SoOffscreenRenderer;

namespace ShapeTF {

class SHAPETF_EXPORT OffscreenImageRenderer {
public:
  /// An RGB renderer of width x height pixels (each at least 1) with a black background. Calls
  /// enableHeadlessRendering(); throws shapetf::Error when neither EGL nor Coin's own offscreen
  /// path can render.
  OffscreenImageRenderer(int width, int height);
  ~OffscreenImageRenderer();
  OffscreenImageRenderer(const OffscreenImageRenderer&) = delete;
  OffscreenImageRenderer& operator=(const OffscreenImageRenderer&) = delete;

  void setBackground(float r, float g, float b);
  /// Renders `root` and returns the RGB bytes, rows bottom to top. Throws shapetf::Error when the
  /// render fails.
  std::vector<std::uint8_t> render(SoNode* root);

  int width() const { return width_; }
  int height() const { return height_; }

private:
  int width_;
  int height_;
  std::unique_ptr<SoOffscreenRenderer> renderer_;
};

} // namespace ShapeTF
