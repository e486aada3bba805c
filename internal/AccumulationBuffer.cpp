#include <ShapeTF/internal/AccumulationBuffer.h>

namespace shapetf::internal {

bool AccumulationBuffer::begin(bool sceneDepth) {
  GLint viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_VIEWPORT, viewport);
  const int w = viewport[0] + viewport[2], h = viewport[1] + viewport[3];
  if (w <= 0 || h <= 0) return false;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw_);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead_);
  if (!framebuffer_) glGenFramebuffers(1, &framebuffer_);
  if (!color_ || w != width_ || h != height_) {
    if (!depth_) glGenTextures(1, &depth_);
    glBindTexture(GL_TEXTURE_2D, depth_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, w, h, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    if (!color_) glGenTextures(1, &color_);
    glBindTexture(GL_TEXTURE_2D, color_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
    width_ = w;
    height_ = h;
  }
  // The frame's depth (opaque geometry drawn before the volume) into the buffer's depth texture;
  // a frame without a depth buffer leaves it cleared (nothing hides the volume).
  GLint depthBits = 0;
  if (sceneDepth) {
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousDraw_));
    glGetIntegerv(GL_DEPTH_BITS, &depthBits);
    if (depthBits > 0) {
      glBindTexture(GL_TEXTURE_2D, depth_);
      glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, w, h);
      glBindTexture(GL_TEXTURE_2D, 0);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead_));
    return false;
  }
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
  glClearColor(0, 0, 0, 0);
  if (depthBits > 0) {
    glClear(GL_COLOR_BUFFER_BIT);
  } else {
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  return true;
}

void AccumulationBuffer::compositeOver(GLuint program, GLint textureUniform) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead_));
  // The frame's own draw buffer was saved with the attribute stack by the caller.
  glUseProgram(program);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, color_);
  glUniform1i(textureUniform, 0);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // A quad over the whole viewport in clip space (the vertex shader ignores the matrices).
  glBegin(GL_QUADS);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(1.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  glBindTexture(GL_TEXTURE_2D, 0);
}

void AccumulationBuffer::release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (color_) glDeleteTextures(1, &color_);
  if (depth_) glDeleteTextures(1, &depth_);
  framebuffer_ = color_ = depth_ = 0;
  width_ = height_ = 0;
}

} // namespace shapetf::internal
