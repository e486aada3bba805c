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
#include <ShapeTF/core/ThreadPool.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstdint>
#include <vector>

namespace shapetf {

/// One brick of a BrickGrid.
struct Brick {
  /// First voxel index (x, y, z) the brick covers: its grid index times the brick size.
  std::array<int, 3> lo{{0, 0, 0}};
  /// One past the last voxel index it covers: min(lo + brickSize, dims) on each axis.
  std::array<int, 3> hi{{0, 0, 0}};
  /// Smallest stored value (not data units) over [lo - 1, hi + 1) clamped to the volume.
  std::uint16_t minValue = 0;
  /// Largest stored value over the same voxels.
  std::uint16_t maxValue = 0;
  /// The brick's part of volumeBox(volume), in millimetres: from box.min + lo * spacing to
  /// box.min + hi * spacing, the far bricks ending exactly at the volume box's faces.
  Box box;
};

/// The bricks of one volume and their value ranges, built once per volume. Holds no reference to
/// the volume; a const grid may be read from several threads.
class SHAPETF_EXPORT BrickGrid {
public:
  /// No bricks (brickSize() 0, counts() 0 0 0).
  BrickGrid() = default;
  /// Cuts `volume` into bricks of brickSize voxels per axis, at least 1 (smaller values are taken
  /// as 1), and scans each brick's value range (O(voxels)). An empty volume gives no bricks and
  /// counts 0 0 0.
  BrickGrid(const Volume& volume, int brickSize);

  /// The bricks, x fastest, then y, then z: brick (i, j, k) is element (k counts[1] + j) counts[0]
  /// + i.
  const std::vector<Brick>& bricks() const { return bricks_; }
  /// Voxels per brick edge (0 for a default-constructed grid).
  int brickSize() const { return brickSize_; }
  /// Bricks along x, y, z: ceil(dims / brickSize).
  std::array<int, 3> counts() const { return counts_; }
  /// The smallest minValue of the bricks (0 without bricks).
  std::uint16_t lowestValue() const { return lowestValue_; }
  /// The largest maxValue of the bricks (0 without bricks).
  std::uint16_t highestValue() const { return highestValue_; }

  /// Resizes `visible` to bricks().size() and sets visible[b] = 1 when a table entry that a value
  /// in brick b's [minValue, maxValue] can reach has alpha > 0, else 0. The entries tested are
  /// floor(x0) .. floor(x1) + 1 (clamped to the table), x0 and x1 the positions of minValue and
  /// maxValue through lutIndexMap(table, volume): every entry that classify()'s interpolation
  /// reads, so the test is conservative (never hides a visible sample). `volume` must be the one
  /// the grid was built from (only its value mapping is read). An empty table makes every brick
  /// invisible.
  /// With `pool`, the bricks are tested on its threads (the same result). The entries are found
  /// once per stored value between the smallest minValue and the largest maxValue (at most 65536),
  /// so each brick costs two lookups: O(values + bricks).
  void visibility(const Classification& table, const Volume& volume, std::vector<char>& visible, ThreadPool* pool = nullptr) const;

private:
  std::vector<Brick> bricks_;
  // Each brick's (minValue, maxValue), packed, for visibility(): a 256^3 volume's 262 k bricks
  // are 14 MB of Brick but 1 MB of these.
  std::vector<std::array<std::uint16_t, 2>> ranges_;
  std::uint16_t lowestValue_ = 0, highestValue_ = 0;
  std::array<int, 3> counts_{{0, 0, 0}};
  int brickSize_ = 0;
};

} // namespace shapetf
