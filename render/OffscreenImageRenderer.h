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

/// Largest width or height of an OffscreenImageRenderer: Coin's SbViewportRegion holds its size in
/// shorts. (The GL implementation may refuse smaller sizes; render() then throws.)
constexpr int kMaxOffscreenImageSide = 32767;

/// One offscreen RGB image of a fixed size, rendered again and again from scene graphs. Not
/// thread-safe: use it on one thread, with Coin initialised (ShapeTF::init()).
class SHAPETF_EXPORT OffscreenImageRenderer {
public:
  /// An RGB renderer of width x height pixels with a black background. Throws shapetf::Error
  /// ("offscreen image size W x H is outside 1 x 1 .. 32767 x 32767") when a side is below 1 or
  /// above kMaxOffscreenImageSide. Calls enableHeadlessRendering() and goes on when EGL is missing
  /// (Coin's own GLX path may still work on a machine with a display); a machine where neither
  /// works fails in render().
  OffscreenImageRenderer(int width, int height);
  /// Frees the SoOffscreenRenderer (and with it its GL context).
  ~OffscreenImageRenderer();
  OffscreenImageRenderer(const OffscreenImageRenderer&) = delete;
  OffscreenImageRenderer& operator=(const OffscreenImageRenderer&) = delete;

  /// Background colour of the following renders, RGB components in [0, 1]. Default black.
  void setBackground(float r, float g, float b);
  /// Renders `root` and returns the RGB bytes, 3 per pixel, width * height * 3 in all, rows bottom
  /// to top (OpenGL's order). Throws shapetf::Error ("offscreen rendering of a W x H image failed",
  /// with EGL's reason when EGL is unavailable) when `root` is NULL or SoOffscreenRenderer::render()
  /// fails.
  std::vector<std::uint8_t> render(SoNode* root);

  /// Image width in pixels, as constructed.
  int width() const { return width_; }
  /// Image height in pixels, as constructed.
  int height() const { return height_; }

private:
  int width_;
  int height_;
  std::unique_ptr<SoOffscreenRenderer> renderer_;
};

} // namespace ShapeTF
