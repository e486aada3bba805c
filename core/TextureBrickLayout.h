#pragma once
/// \file
/// How a volume too large for one 3D texture is cut into several (bricked upload).
///
/// Each texture brick renders the region [lo, hi) of voxels and stores [storedLo, storedHi): the
/// region plus one voxel on each side where the volume has one, so that trilinear interpolation
/// anywhere in the region reads the same voxels as it would from a single texture (no seams).
/// Regions are multiples of `align` voxels (the empty-space brick size) except at the far faces,
/// so every empty-space brick lies in exactly one texture brick.

#include <ShapeTF/ShapeTFExport.h>

#include <array>
#include <cstddef>
#include <vector>

namespace shapetf {

/// One texture of a bricked upload; all ranges are voxel indices, half-open.
struct TextureBrick {
  std::array<int, 3> lo{{0, 0, 0}};       ///< First voxel (x, y, z) of the region it renders.
  std::array<int, 3> hi{{0, 0, 0}};       ///< One past the last voxel of that region.
  std::array<int, 3> storedLo{{0, 0, 0}}; ///< First voxel it stores: max(lo - 1, 0).
  std::array<int, 3> storedHi{{0, 0, 0}}; ///< One past the last voxel it stores: min(hi + 1, dims).
  /// Voxels the texture holds: the product of storedHi - storedLo over the three axes.
  std::size_t storedVoxels() const {
    return static_cast<std::size_t>(storedHi[0] - storedLo[0]) * static_cast<std::size_t>(storedHi[1] - storedLo[1]) *
           static_cast<std::size_t>(storedHi[2] - storedLo[2]);
  }
};

/// Cuts a volume of `dims` voxels into texture bricks such that each brick's stored size is at most
/// maxDimension voxels on every axis and at most maxBytes bytes at bytesPerVoxel. Greedy: starting
/// from one brick, the axis with the longest region is cut into one more piece (regions rounded up
/// to multiples of align) until every brick fits; so a volume that fits gives one brick equal to
/// the whole volume, but the count is not promised to be the minimum. The fit is tested on the
/// region + 2 voxels per axis (the worst case of the one-voxel borders). Arguments below their
/// minima are raised: align and bytesPerVoxel to 1, maxDimension to 2 * align + 2, maxBytes to
/// (align + 2)^3 * bytesPerVoxel (so that bricks of align voxels always fit). A dimension below 1
/// gives no bricks. Bricks are listed x fastest, then y, then z.
SHAPETF_EXPORT std::vector<TextureBrick> textureBrickLayout(std::array<int, 3> dims, int bytesPerVoxel,
                                                            int maxDimension, std::size_t maxBytes, int align);

} // namespace shapetf
