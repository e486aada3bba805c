#pragma once
// An offscreen float colour buffer the slices are accumulated in, then composited over the frame:
// an 8-bit frame buffer would round every slice's small contribution (fatal for AIP, banding for
// low opacities), and MIP/AIP need a cleared start that the frame's background is not. Its depth
// attachment holds a copy of the frame's depth, so that the GL's own depth test (cheaper than a
// per-fragment lookup, and early) stops the slices at opaque geometry.

#include <ShapeTF/internal/GLHeaders.h>

namespace shapetf::internal {

class AccumulationBuffer {
public:
  AccumulationBuffer() = default;
  AccumulationBuffer(const AccumulationBuffer&) = delete;
  AccumulationBuffer& operator=(const AccumulationBuffer&) = delete;
  ~AccumulationBuffer() = default;

  /// Binds the buffer (sized to cover the current viewport) cleared to zero, keeping the
  /// viewport; remembers the frame buffer to return to. Its depth is a copy of the frame's depth
  /// when `sceneDepth` is true and the frame has a depth buffer, else cleared to 1 (far), so that a
  /// depth test lets slices stop at opaque geometry drawn before. False when FBOs are not complete.
  bool begin(bool sceneDepth);
  /// Rebinds the previous frame buffer and draws the accumulated colour over it with `program`
  /// (premultiplied "over"), reading the buffer through texture unit 0.
  void compositeOver(GLuint program, GLint textureUniform);
  void release();

private:
  GLuint framebuffer_ = 0;
  GLuint color_ = 0;
  GLuint depth_ = 0;
  int width_ = 0;
  int height_ = 0;
  GLint previousDraw_ = 0;
  GLint previousRead_ = 0;
};

} // namespace shapetf::internal
