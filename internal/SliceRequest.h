#pragma once
// What SoVolumeSlicer hands the GL module for one frame: plain data, no node pointer.

#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/RenderStatistics.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace shapetf::internal {

enum class TexturePath { Texture3D, Texture2D };

struct SliceRequest {
  std::shared_ptr<const Volume> volume;
  std::uint64_t volumeRevision = 0;
  std::shared_ptr<const Classification> table;
  std::uint64_t tableRevision = 0;
  /// Empty-space bricks of the volume and which the table leaves visible; NULL bricks: draw the
  /// whole box.
  const BrickGrid* bricks = nullptr;
  const std::vector<char>* visible = nullptr;
  /// Changes whenever the node rebuilds its BrickGrid (e.g. a new brickSize).
  std::uint64_t bricksGeneration = 0;
  CompositingMode mode = CompositingMode::Alpha;
  TexturePath path = TexturePath::Texture3D;
  ShadingParameters shading;
  int slices = 0;
  /// Viewing direction in the volume's object space (need not be unit length).
  Vec3 viewDirection{0.0f, 0.0f, -1.0f};
  /// Texture bricks are multiples of this many voxels (the empty-space brick size).
  int brickAlign = 1;
  /// Largest single 3D texture, bytes.
  std::size_t maxBrickBytes = 0;
  RenderStatistics* statistics = nullptr;
};

} // namespace shapetf::internal
