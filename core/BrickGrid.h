#pragma once
/// \file
/// Empty-space skipping: the volume cut into cubic bricks with the range of stored values each
/// brick's samples can take, and which bricks a lookup table makes fully transparent.
///
/// Brick (i, j, k) covers voxels [lo, hi) on each axis (hi - lo = brickSize except at the far
/// faces). Its range [minValue, maxValue] is taken over those voxels and one more on each side
/// (clamped to the volume), because trilinear interpolation at a point of the brick reads its
/// neighbours; so any sample inside the brick lies in the range and a brick whose range the table
/// maps to alpha 0 everywhere contributes nothing and need not be drawn. Rebuilt only when the
/// voxels change; visibility() is O(bricks) after an O(table) pass, cheap on every TF change.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstdint>
#include <vector>

namespace shapetf {

struct Brick {
  std::array<int, 3> lo{{0, 0, 0}};
  std::array<int, 3> hi{{0, 0, 0}};
  std::uint16_t minValue = 0;
  std::uint16_t maxValue = 0;
  /// The brick's part of volumeBox(volume), in millimetres.
  Box box;
};

class SHAPETF_EXPORT BrickGrid {
public:
  BrickGrid() = default;
  /// brickSize in voxels, at least 1 (smaller values are taken as 1).
  BrickGrid(const Volume& volume, int brickSize);

  const std::vector<Brick>& bricks() const { return bricks_; }
  int brickSize() const { return brickSize_; }
  /// Bricks along x, y, z.
  std::array<int, 3> counts() const { return counts_; }

  /// visible[b] = 1 when some sample of brick b can get alpha > 0 through `table`, else 0.
  /// An empty table makes every brick invisible.
  void visibility(const Classification& table, const Volume& volume, std::vector<char>& visible) const;

private:
  std::vector<Brick> bricks_;
  std::array<int, 3> counts_{{0, 0, 0}};
  int brickSize_ = 0;
};

} // namespace shapetf
