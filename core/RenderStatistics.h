#pragma once
/// \file
/// Counters a volume renderer keeps about its GPU work, for tests and benchmarks (plain values).

#include <cstddef>
#include <cstdint>

namespace shapetf {

/// What a volume renderer uploaded and drew, for benchmarks and tests.
struct RenderStatistics {
  /// Times a volume was uploaded (a whole volume counts once, however many bricks it took).
  std::uint64_t volumeUploads = 0;
  /// Times a lookup table was uploaded.
  std::uint64_t lutUploads = 0;
  /// Times a pre-integrated table was uploaded (core/PreIntegratedTable.h), and its grid size.
  std::uint64_t preIntegrationUploads = 0;
  /// Grid size (entries per side) of the last pre-integrated table uploaded.
  int preIntegrationSize = 0;
  /// Wall time of the last volume upload, in seconds (texture creation and transfer).
  double lastUploadSeconds = 0.0;
  /// Bytes of the volume textures now held (all bricks, borders included).
  std::size_t textureBytes = 0;
  /// Bytes of the voxels in memory (2 per voxel).
  std::size_t voxelBytes = 0;
  /// 3D texture bricks the volume was uploaded as (0 on the 2D path).
  int textureBricks = 0;
  /// Empty-space bricks drawn in the last frame.
  int bricksDrawn = 0;
  /// Empty-space bricks skipped (fully transparent under the LUT) in the last frame.
  int bricksSkipped = 0;
  /// Slice planes of the last frame.
  int slices = 0;
  /// Frames drawn.
  std::uint64_t frames = 0;
  /// Times a gradient magnitude volume was uploaded for 2D classification, and its texture bytes.
  std::uint64_t gradientUploads = 0;
  std::size_t gradientTextureBytes = 0; ///< See gradientUploads.
  /// Times a 2D lookup table (value x gradient magnitude) was uploaded.
  std::uint64_t lut2DUploads = 0;
  /// Frames classified with the 2D table.
  std::uint64_t frames2D = 0;
};

} // namespace shapetf
