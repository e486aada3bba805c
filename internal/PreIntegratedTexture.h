#pragma once
// The pre-integrated table on the GPU: one RGBA32F texel per grid point (mean emission, mean
// extinction; core/PreIntegratedTable.h), filtered bilinearly by the GL, clamped at the edges.
// A TF change re-uploads it (and the LUT), never the volume.

#include <ShapeTF/internal/GLHeaders.h>

#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/RenderStatistics.h>

#include <cstdint>

namespace shapetf::internal {

class PreIntegratedTexture {
public:
  PreIntegratedTexture() = default;
  PreIntegratedTexture(const PreIntegratedTexture&) = delete;
  PreIntegratedTexture& operator=(const PreIntegratedTexture&) = delete;
  ~PreIntegratedTexture() = default;

  /// Uploads `table` unless this revision is already held (the context must be current).
  void update(const PreIntegratedTable& table, std::uint64_t revision, RenderStatistics* statistics);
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
