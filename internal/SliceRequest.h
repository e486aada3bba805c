#pragma once
// What SoVolumeSlicer hands the GL module for one frame: plain data, no node pointer.

#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/RenderStatistics.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace shapetf::internal {

enum class TexturePath { Texture3D, Texture2D };

/// User clip planes the shaders apply (GL guarantees at least 8 clip distances).
constexpr int kMaxClipPlanes = 8;
/// The most sub-slabs per pre-integrated slab: a uniform loop bound in the shader (no arrays), so
/// the limit only bounds a fragment's work; 64 leaves room for 8x the slicer's automatic 6.
constexpr int kMaxSubSlabs = 64;

struct SliceRequest {
  std::shared_ptr<const Volume> volume;
  std::uint64_t volumeRevision = 0;
  std::shared_ptr<const Classification> table;
  std::uint64_t tableRevision = 0;
  /// 2D classification (value x gradient magnitude, core/Classification2D.h; 3D path, post only):
  /// the table (table->gradientTable, revision tableRevision) and the gradient magnitude volume
  /// on the grid of `volume`. NULL gradient: classify with `table` in 1D.
  std::shared_ptr<const Volume> gradient;
  std::uint64_t gradientRevision = 0;
  /// Empty-space bricks of the volume and which the table leaves visible; NULL bricks: draw the
  /// whole box.
  const BrickGrid* bricks = nullptr;
  const std::vector<char>* visible = nullptr;
  /// Changes whenever the node rebuilds its BrickGrid (e.g. a new brickSize).
  std::uint64_t bricksGeneration = 0;
  CompositingMode mode = CompositingMode::Alpha;
  /// Pre-integrated needs `preIntegrated` (built from `table`); used in Alpha mode only.
  ClassificationMode classification = ClassificationMode::Post;
  std::shared_ptr<const PreIntegratedTable> preIntegrated;
  std::uint64_t preIntegratedRevision = 0;
  /// Pre-integrated slabs are classified as this many shorter slabs (subSlabs + 1 samples), in
  /// [1, kMaxSubSlabs].
  int subSlabs = 1;
  /// Pre-integrated: each pixel's slabs shift by (jitterOffset(x, y) - 1/2) slice distances.
  bool jitter = false;
  /// Thickness (mm, object space) that a LUT alpha stands for; <= 0: the smallest voxel spacing.
  float referenceThickness = 0.0f;
  TexturePath path = TexturePath::Texture3D;
  /// Reconstruction of the samples and shading gradients; Cubic on the 3D path only (the node
  /// sends Linear on the 2D path).
  Interpolation interpolation = Interpolation::Linear;
  ShadingParameters shading;
  int slices = 0;
  /// Viewing direction in the volume's object space (need not be unit length): the camera
  /// axis, to which the slices are perpendicular.
  Vec3 viewDirection{0.0f, 0.0f, -1.0f};
  /// Perspective camera: rays start at `eye` (object space); otherwise all go along viewDirection.
  bool perspective = false;
  Vec3 eye;
  /// User clip planes in object space, (a, b, c, d): points with a x + b y + c z + d >= 0 stay.
  std::vector<std::array<float, 4>> clipPlanes;
  /// Slices stop at the depth already in the frame buffer (opaque geometry drawn before).
  bool depthTest = true;
  /// Texture bricks are multiples of this many voxels (the empty-space brick size).
  int brickAlign = 1;
  /// Largest single 3D texture, bytes.
  std::size_t maxBrickBytes = 0;
  RenderStatistics* statistics = nullptr;
};

} // namespace shapetf::internal
