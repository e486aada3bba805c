#include <ShapeTF/internal/LutTexture.h>

#include <algorithm>
#include <vector>

namespace shapetf::internal {

void LutTexture::update(const Classification& table, std::uint64_t revision, RenderStatistics* statistics) {
  if (valid_ && revision == revision_) return;
  const int n = table.size();
  const int width = std::min(n, kWidth);
  const int height = (n + kWidth - 1) / kWidth;
  std::vector<float> texels(static_cast<std::size_t>(width) * height * 4, 0.0f);
  std::copy(table.rgba.begin(), table.rgba.end(), texels.begin());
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
  if (statistics) ++statistics->lutUploads;
}

void LutTexture::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  valid_ = false;
  size_ = 0;
}

} // namespace shapetf::internal
