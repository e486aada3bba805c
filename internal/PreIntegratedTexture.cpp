#include <ShapeTF/internal/PreIntegratedTexture.h>

namespace shapetf::internal {

void PreIntegratedTexture::update(const PreIntegratedTable& table, std::uint64_t revision, RenderStatistics* statistics) {
  if (valid_ && revision == revision_) return;
  const int n = table.size();
  if (!texture_) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (n != size_ || !valid_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, n, n, 0, GL_RGBA, GL_FLOAT, table.grid().data());
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, table.grid().data());
  }
  glPopClientAttrib();
  glBindTexture(GL_TEXTURE_2D, 0);
  size_ = n;
  revision_ = revision;
  valid_ = true;
  if (statistics) {
    ++statistics->preIntegrationUploads;
    statistics->preIntegrationSize = n;
  }
}

void PreIntegratedTexture::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  valid_ = false;
  size_ = 0;
}

} // namespace shapetf::internal
