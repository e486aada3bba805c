#include <ShapeTF/internal/VolumeTextures.h>

#include <algorithm>
#include <chrono>

namespace shapetf::internal {
namespace {

void setSamplingParameters(GLenum target) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (target == GL_TEXTURE_3D) glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
}

// Copies voxels [lo, hi) into a packed buffer, as 8- or 16-bit texels.
template <typename T>
void gather(const Volume& v, const std::array<int, 3>& lo, const std::array<int, 3>& hi, std::vector<T>& out) {
  out.resize(static_cast<std::size_t>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]));
  std::size_t o = 0;
  for (int z = lo[2]; z < hi[2]; ++z)
    for (int y = lo[1]; y < hi[1]; ++y) {
      const std::uint16_t* row = &v.voxels[(static_cast<std::size_t>(z) * v.dims[1] + y) * v.dims[0]];
      for (int x = lo[0]; x < hi[0]; ++x) out[o++] = static_cast<T>(row[x]);
    }
}

} // namespace

bool VolumeTextures::holds(const std::shared_ptr<const Volume>& volume, std::uint64_t revision, TexturePath path,
                           std::size_t maxBrickBytes, int align) const {
  const bool same = !volume_.expired() && !volume_.owner_before(volume) && !volume.owner_before(volume_);
  return same && revision_ == revision && path_ == path &&
         (path == TexturePath::Texture2D || (maxBrickBytes_ == maxBrickBytes && align_ == align));
}

void VolumeTextures::upload(const std::shared_ptr<const Volume>& volumePtr, std::uint64_t revision, TexturePath path, std::size_t maxBrickBytes,
                            int align, RenderStatistics* statistics) {
  const auto start = std::chrono::steady_clock::now();
  const Volume& volume = *volumePtr;
  release();
  volume_ = volumePtr;
  revision_ = revision;
  path_ = path;
  maxBrickBytes_ = maxBrickBytes;
  align_ = align;
  eightBit_ = *std::max_element(volume.voxels.begin(), volume.voxels.end()) <= 255;
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  if (path == TexturePath::Texture3D) {
    upload3D(volume, maxBrickBytes, align);
  } else {
    upload2D(volume);
  }
  glPopClientAttrib();
  // glFinish makes the measured time include the transfer, not only the queuing.
  glFinish();
  if (statistics) {
    ++statistics->volumeUploads;
    statistics->lastUploadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    statistics->textureBytes = bytes_;
    statistics->voxelBytes = volume.voxelCount() * sizeof(std::uint16_t);
    statistics->textureBricks = static_cast<int>(bricks_.size());
  }
}

void VolumeTextures::upload3D(const Volume& volume, std::size_t maxBrickBytes, int align) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  const int bytesPerVoxel = eightBit_ ? 1 : 2;
  const auto layout = textureBrickLayout(volume.dims, bytesPerVoxel, std::max<GLint>(maxSize, 1), maxBrickBytes, align);
  std::vector<std::uint8_t> texels8;
  std::vector<std::uint16_t> texels16;
  for (const TextureBrick& b : layout) {
    Brick3D brick;
    brick.layout = b;
    glGenTextures(1, &brick.texture);
    glBindTexture(GL_TEXTURE_3D, brick.texture);
    setSamplingParameters(GL_TEXTURE_3D);
    const GLsizei w = b.storedHi[0] - b.storedLo[0], h = b.storedHi[1] - b.storedLo[1], d = b.storedHi[2] - b.storedLo[2];
    if (eightBit_) {
      gather(volume, b.storedLo, b.storedHi, texels8);
      glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, w, h, d, 0, GL_RED, GL_UNSIGNED_BYTE, texels8.data());
    } else {
      gather(volume, b.storedLo, b.storedHi, texels16);
      glTexImage3D(GL_TEXTURE_3D, 0, GL_R16, w, h, d, 0, GL_RED, GL_UNSIGNED_SHORT, texels16.data());
    }
    bytes_ += b.storedVoxels() * static_cast<std::size_t>(bytesPerVoxel);
    bricks_.push_back(brick);
  }
  glBindTexture(GL_TEXTURE_3D, 0);
}

void VolumeTextures::upload2D(const Volume& volume) {
  const int bytesPerVoxel = eightBit_ ? 1 : 2;
  std::vector<std::uint8_t> texels8;
  std::vector<std::uint16_t> texels16;
  for (int axis = 0; axis < 3; ++axis) {
    // In-plane axes in ascending order: the slice image's x and y.
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    auto& stack = stacks_[static_cast<std::size_t>(axis)];
    stack.assign(static_cast<std::size_t>(volume.dims[static_cast<std::size_t>(axis)]), 0);
    glGenTextures(static_cast<GLsizei>(stack.size()), stack.data());
    for (int k = 0; k < volume.dims[static_cast<std::size_t>(axis)]; ++k) {
      std::array<int, 3> lo{{0, 0, 0}};
      std::array<int, 3> hi = volume.dims;
      lo[static_cast<std::size_t>(axis)] = k;
      hi[static_cast<std::size_t>(axis)] = k + 1;
      // gather() walks x fastest, then y, then z, which is (u, v) order for every axis.
      glBindTexture(GL_TEXTURE_2D, stack[static_cast<std::size_t>(k)]);
      setSamplingParameters(GL_TEXTURE_2D);
      const GLsizei w = volume.dims[static_cast<std::size_t>(u)], h = volume.dims[static_cast<std::size_t>(v)];
      if (eightBit_) {
        gather(volume, lo, hi, texels8);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, texels8.data());
      } else {
        gather(volume, lo, hi, texels16);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R16, w, h, 0, GL_RED, GL_UNSIGNED_SHORT, texels16.data());
      }
      bytes_ += static_cast<std::size_t>(w) * h * bytesPerVoxel;
    }
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

void VolumeTextures::release() {
  for (auto& b : bricks_) glDeleteTextures(1, &b.texture);
  bricks_.clear();
  for (auto& s : stacks_) {
    if (!s.empty()) glDeleteTextures(static_cast<GLsizei>(s.size()), s.data());
    s.clear();
  }
  bytes_ = 0;
  volume_.reset();
  revision_ = 0;
}

} // namespace shapetf::internal
