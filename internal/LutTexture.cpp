#include <ShapeTF/internal/LutTexture.h>

#include <algorithm>
#include <vector>

namespace shapetf::internal {

void LutTexture::update(const Classification& table, std::uint64_t revision, RenderStatistics* statistics) {
  if (valid_ && revision == revision_) return;
  if (update(table.rgba, revision) && statistics) ++statistics->lutUploads;
}

bool LutTexture::update(const std::vector<float>& rgba, std::uint64_t revision) {
  if (valid_ && revision == revision_) return true;
  const int n = static_cast<int>(rgba.size() / 4);
  const int width = std::min(n, kWidth);
  const int height = (n + kWidth - 1) / kWidth;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (height > maxSize) return false;
  std::vector<float> texels(static_cast<std::size_t>(width) * height * 4, 0.0f);
  std::copy(rgba.begin(), rgba.begin() + 4 * static_cast<std::ptrdiff_t>(n), texels.begin());
  if (!texture_) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, texels.data());
  glPopClientAttrib();
  glBindTexture(GL_TEXTURE_2D, 0);
  size_ = n;
  revision_ = revision;
  valid_ = true;
  return true;
}

void LutTexture::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  valid_ = false;
  size_ = 0;
}

} // namespace shapetf::internal
