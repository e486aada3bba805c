#pragma once
/// \file
/// Empty-space skipping in image space for the CPU ray caster (core/RayCaster.h): per block of
/// kBlockPixels^2 pixels, the range of sampling planes (core/RayCastView.h: sample k of a ray lies
/// on plane RaySegment::plane + k) outside which every sample of every ray of the block lies in a
/// cell the table leaves transparent. A ray then starts at the first plane of its block's range
/// and ends after the last, and a block that no visible cell projects onto casts no ray at all.
///
/// Leaping (RayCaster) already skips those samples, but a ray pays for every leap: a cell lookup
/// and a block exit per empty block, and most leaps happen on the way in and out of the volume.
/// The bounds change no sample that is taken: a sample in a visible cell lies in a visible
/// super-block of cells, which projects onto the sample's pixel and whose depth
/// range along the view axis holds the sample, so its plane lies in its block's range; and a ray
/// that starts late fetches the sample before its first one as its slab's front, as after a leap.
/// Plain C++ without GL; used by core/RayCaster's pre-integrated ALPHA frames.
/// The ranges keep a margin of two planes and one pixel against the float rounding of the
/// segment set-up.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/Vec3.h>

#include <array>
#include <cstdint>
#include <vector>

namespace shapetf {

/// Per screen block, the sampling planes that may hold visible samples; see the file description.
class SHAPETF_EXPORT VisibleDepthBounds {
public:
  /// Edge of a screen block, pixels (even, so that a 2 x 2 ray packet lies in one block).
  static constexpr int kBlockPixels = 8;
  /// Most super-blocks: a super-block's edge (in occupancy cells; the unit projected each frame)
  /// is the smallest power of two from 2 on that cuts the grid into at most this many, so that a
  /// frame's projection stays well under a millisecond.
  static constexpr std::size_t kMaxSuperBlocks = 32768;

  /// The visible super-blocks of an occupancy grid: `counts` cells per axis (x fastest) of
  /// `cellSize` voxels, `distance` 0 for a visible cell (RayCaster::cellDistance()), over the
  /// volume box `box` (object space) of voxel `spacing`. Cell i along an axis covers
  /// [box.min + i cellSize spacing, box.min + (i + 1) cellSize spacing), the last one up to and
  /// beyond box.max. No visible cell: no super-block, and every block is empty.
  void setOccupancy(const std::array<int, 3>& counts, const std::vector<std::uint8_t>& distance, int cellSize, const Box& box,
                    const Vec3& spacing);
  /// The same from the cells' visibility itself, `visible` nonzero for a visible cell
  /// (BrickGrid::visibility()), so that it can run beside the distance transform.
  void setOccupancy(const std::array<int, 3>& counts, const std::vector<char>& visible, int cellSize, const Box& box,
                    const Vec3& spacing);

  /// Projects the super-blocks for one frame: `view`'s image in blocks, planes h apart
  /// perpendicular to viewAxis(view), numbered from the box's nearest corner as raySegment() does
  /// (h = sampleDistance x the smallest spacing). False (and every block covering all planes) where
  /// the view cannot be projected (a singular matrix).
  bool project(const RayCastView& view, const Box& box, float h);

  /// The planes [first, last] of pixel (x, y)'s block; false where no visible super-block
  /// projects onto it (first > last then). Pixels outside the image: false.
  bool planes(int x, int y, int& first, int& last) const;

  /// The visible super-blocks.
  std::size_t blockCount() const { return blocks_.size(); }
  /// A super-block's edge, occupancy cells (0 before setOccupancy()).
  int superBlockCells() const { return blockCells_; }

private:
  // Both setOccupancy()s: `cells` (`size` of them) visible where (cell == 0) == visibleWhenZero.
  void setCells(const std::array<int, 3>& counts, const std::uint8_t* cells, std::size_t size, bool visibleWhenZero, int cellSize,
                const Box& box, const Vec3& spacing);

  std::vector<Box> blocks_;
  int blockCells_ = 0;
  int blocksX_ = 0;
  int blocksY_ = 0;
  std::vector<int> first_;
  std::vector<int> last_;
};

} // namespace shapetf
