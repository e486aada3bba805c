#pragma once
// The volume on the GPU, in one GL context: 3D-texture bricks (one brick when the volume fits) or
// three stacks of 2D textures. Values stay exact: GL_R8 when every stored value fits in 8 bits,
// GL_R16 otherwise (12/16-bit CT is never squeezed into 8 bits).

#include <ShapeTF/internal/GLHeaders.h>
#include <ShapeTF/internal/SliceRequest.h>

#include <ShapeTF/core/TextureBrickLayout.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace shapetf::internal {

class VolumeTextures {
public:
  struct Brick3D {
    TextureBrick layout;
    GLuint texture = 0;
  };

  VolumeTextures() = default;
  VolumeTextures(const VolumeTextures&) = delete;
  VolumeTextures& operator=(const VolumeTextures&) = delete;
  ~VolumeTextures() = default;

  /// True when the textures hold this volume revision in this form.
  bool holds(const std::shared_ptr<const Volume>& volume, std::uint64_t revision, TexturePath path, std::size_t maxBrickBytes,
             int align) const;
  /// Replaces what is held (the context must be current). `align` is the empty-space brick size,
  /// so that texture bricks are unions of empty-space bricks.
  void upload(const std::shared_ptr<const Volume>& volume, std::uint64_t revision, TexturePath path, std::size_t maxBrickBytes, int align,
              RenderStatistics* statistics);
  void release();

  const std::vector<Brick3D>& bricks() const { return bricks_; }
  /// stack(axis)[k]: the 2D texture of voxel layer k perpendicular to axis.
  const std::vector<GLuint>& stack(int axis) const { return stacks_[static_cast<std::size_t>(axis)]; }
  /// Stored value that a texel value of 1.0 stands for (255 or 65535).
  float texelRange() const { return eightBit_ ? 255.0f : 65535.0f; }
  std::size_t bytes() const { return bytes_; }

private:
  void upload3D(const Volume& volume, std::size_t maxBrickBytes, int align);
  void upload2D(const Volume& volume);

  // Identity of the uploaded volume without keeping its voxels alive: an expired weak pointer's
  // control block is never reused, so a new volume at the same address cannot match.
  std::weak_ptr<const Volume> volume_;
  std::uint64_t revision_ = 0;
  TexturePath path_ = TexturePath::Texture3D;
  std::size_t maxBrickBytes_ = 0;
  int align_ = 1;
  bool eightBit_ = false;
  std::size_t bytes_ = 0;
  std::vector<Brick3D> bricks_;
  std::array<std::vector<GLuint>, 3> stacks_;
};

} // namespace shapetf::internal
