#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/render/HeadlessGL.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>

namespace ShapeTF {

OffscreenImageRenderer::OffscreenImageRenderer(int width, int height) : width_(width), height_(height) {
  // SbViewportRegion holds its size in shorts: a larger side would wrap, and render() would then
  // copy width * height * 3 bytes out of a buffer made for the wrapped size.
  if (width < 1 || height < 1 || width > kMaxOffscreenImageSide || height > kMaxOffscreenImageSide) {
    throw shapetf::Error("offscreen image size " + std::to_string(width) + " x " + std::to_string(height) +
                         " is outside 1 x 1 .. " + std::to_string(kMaxOffscreenImageSide) + " x " +
                         std::to_string(kMaxOffscreenImageSide));
  }
  std::string error;
  // Without EGL, Coin's GLX path may still work (a machine with a display); render() reports it.
  enableHeadlessRendering(&error);
  renderer_ = std::make_unique<SoOffscreenRenderer>(SbViewportRegion(static_cast<short>(width), static_cast<short>(height)));
  renderer_->setComponents(SoOffscreenRenderer::RGB);
  renderer_->setBackgroundColor(SbColor(0, 0, 0));
}

OffscreenImageRenderer::~OffscreenImageRenderer() = default;

void OffscreenImageRenderer::setBackground(float r, float g, float b) { renderer_->setBackgroundColor(SbColor(r, g, b)); }

std::vector<std::uint8_t> OffscreenImageRenderer::render(SoNode* root) {
  if (!root || !renderer_->render(root)) {
    std::string why;
    if (!enableHeadlessRendering(&why)) why = " (" + why + ")";
    throw shapetf::Error("offscreen rendering of a " + std::to_string(width_) + " x " + std::to_string(height_) +
                         " image failed" + why);
  }
  const unsigned char* buffer = renderer_->getBuffer();
  return std::vector<std::uint8_t>(buffer, buffer + static_cast<std::size_t>(width_) * height_ * 3);
}

} // namespace ShapeTF
