#pragma once
// The lookup table on the GPU: RGBA32F texels, entry i at (i % width, i / width) of a 2D texture
// (a 1D texture could not hold 65536 entries everywhere); the shader interpolates between entries
// itself, exactly as core/Classification.h defines.

#include <ShapeTF/internal/GLHeaders.h>

#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/RenderStatistics.h>

#include <cstdint>
#include <vector>

namespace shapetf::internal {

class LutTexture {
public:
  static constexpr int kWidth = 1024;

  LutTexture() = default;
  LutTexture(const LutTexture&) = delete;
  LutTexture& operator=(const LutTexture&) = delete;
  ~LutTexture() = default;

  /// Uploads `table` unless this revision is already held (the context must be current).
  void update(const Classification& table, std::uint64_t revision, RenderStatistics* statistics);
  /// The same for any RGBA entries (4 floats each), e.g. a 2D table in its linear layout; false
  /// (nothing uploaded) when they need more rows than GL_MAX_TEXTURE_SIZE.
  bool update(const std::vector<float>& rgba, std::uint64_t revision);
  void release();

  GLuint texture() const { return texture_; }
  int size() const { return size_; }

private:
  GLuint texture_ = 0;
  std::uint64_t revision_ = 0;
  int size_ = 0;
  bool valid_ = false;
};

} // namespace shapetf::internal
