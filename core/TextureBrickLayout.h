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

struct TextureBrick {
  std::array<int, 3> lo{{0, 0, 0}};
  std::array<int, 3> hi{{0, 0, 0}};
  std::array<int, 3> storedLo{{0, 0, 0}};
  std::array<int, 3> storedHi{{0, 0, 0}};
  std::size_t storedVoxels() const {
    return static_cast<std::size_t>(storedHi[0] - storedLo[0]) * static_cast<std::size_t>(storedHi[1] - storedLo[1]) *
           static_cast<std::size_t>(storedHi[2] - storedLo[2]);
  }
};

/// The fewest bricks (splitting the longest brick axis first) such that each brick's stored size
/// is at most maxDimension voxels on every axis and at most maxBytes bytes at bytesPerVoxel; a
/// volume that fits gives one brick equal to the whole volume. maxDimension below 2 * align + 2
/// or maxBytes too small for one align^3 brick are raised to those minima (the smallest bricks
/// that can exist). Empty dims give no bricks.
SHAPETF_EXPORT std::vector<TextureBrick> textureBrickLayout(std::array<int, 3> dims, int bytesPerVoxel,
                                                            int maxDimension, std::size_t maxBytes, int align);

} // namespace shapetf
