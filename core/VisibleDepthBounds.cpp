#include <ShapeTF/core/VisibleDepthBounds.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>

namespace shapetf {
namespace {

// Plane indices as ints, kept far inside int's range (a degenerate h gives huge depths).
int clampedPlane(double plane) { return static_cast<int>(std::clamp(plane, -1e9, 1e9)); }

} // namespace

void VisibleDepthBounds::setOccupancy(const std::array<int, 3>& counts, const std::vector<std::uint8_t>& distance, int cellSize,
                                      const Box& box, const Vec3& spacing) {
  setCells(counts, distance.data(), distance.size(), true, cellSize, box, spacing);
}

void VisibleDepthBounds::setOccupancy(const std::array<int, 3>& counts, const std::vector<char>& visible, int cellSize,
                                      const Box& box, const Vec3& spacing) {
  setCells(counts, reinterpret_cast<const std::uint8_t*>(visible.data()), visible.size(), false, cellSize, box, spacing);
}

void VisibleDepthBounds::setCells(const std::array<int, 3>& counts, const std::uint8_t* cellData, std::size_t size,
                                  bool visibleWhenZero, int cellSize, const Box& box, const Vec3& spacing) {
  blocks_.clear();
  blockCells_ = 0;
  const std::size_t cells = static_cast<std::size_t>(std::max(counts[0], 0)) * static_cast<std::size_t>(std::max(counts[1], 0)) *
                            static_cast<std::size_t>(std::max(counts[2], 0));
  if (cells == 0 || size != cells) return;
  int edgeCells = 2, supers[3];
  for (;;) {
    for (int a = 0; a < 3; ++a) supers[a] = (counts[static_cast<std::size_t>(a)] + edgeCells - 1) / edgeCells;
    if (static_cast<std::size_t>(supers[0]) * static_cast<std::size_t>(supers[1]) * static_cast<std::size_t>(supers[2]) <= kMaxSuperBlocks)
      break;
    edgeCells *= 2;
  }
  blockCells_ = edgeCells;
  const float edge[3] = {static_cast<float>(edgeCells * cellSize) * spacing.x, static_cast<float>(edgeCells * cellSize) * spacing.y,
                         static_cast<float>(edgeCells * cellSize) * spacing.z};
  const float lower[3] = {box.min.x, box.min.y, box.min.z};
  const float upper[3] = {box.max.x, box.max.y, box.max.z};
  const float voxel[3] = {spacing.x, spacing.y, spacing.z};
  // Which super-blocks hold a visible cell, in one pass over the cells in memory order.
  int shift = 0;
  while ((1 << shift) < edgeCells) ++shift;
  const std::size_t superRow = static_cast<std::size_t>(supers[0]), superSlice = superRow * static_cast<std::size_t>(supers[1]);
  std::vector<std::uint8_t> holds(superSlice * static_cast<std::size_t>(supers[2]), 0);
  const std::uint8_t* cell = cellData;
  for (int cz = 0; cz < counts[2]; ++cz)
    for (int cy = 0; cy < counts[1]; ++cy) {
      std::uint8_t* row = holds.data() + static_cast<std::size_t>(cz >> shift) * superSlice + static_cast<std::size_t>(cy >> shift) * superRow;
      for (int sx = 0; sx < supers[0]; ++sx) {
        const int run = std::min(edgeCells, counts[0] - sx * edgeCells);
        std::uint8_t any = 0;
        for (int c = 0; c < run; ++c) any |= (cell[c] == 0) == visibleWhenZero ? 1 : 0;
        row[sx] |= any;
        cell += run;
      }
    }
  int s[3];
  for (s[2] = 0; s[2] < supers[2]; ++s[2])
    for (s[1] = 0; s[1] < supers[1]; ++s[1])
      for (s[0] = 0; s[0] < supers[0]; ++s[0]) {
        if (!holds[static_cast<std::size_t>(s[2]) * superSlice + static_cast<std::size_t>(s[1]) * superRow + static_cast<std::size_t>(s[0])]) continue;
        float lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
          // A tenth of a voxel more on each side; the first and last super-blocks also take what the
          // sample loops' cell lookup clamps into the first and last cells.
          lo[a] = lower[a] + static_cast<float>(s[a]) * edge[a] - 0.1f * voxel[a];
          hi[a] = lower[a] + static_cast<float>(s[a] + 1) * edge[a] + 0.1f * voxel[a];
          if (s[a] == 0) lo[a] = std::min(lo[a], lower[a] - voxel[a]);
          if (s[a] == supers[a] - 1) hi[a] = std::max(hi[a], upper[a] + voxel[a]);
        }
        blocks_.push_back(Box{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}});
      }
}

bool VisibleDepthBounds::project(const RayCastView& view, const Box& box, float h) {
  blocksX_ = std::max(0, (view.width + kBlockPixels - 1) / kBlockPixels);
  blocksY_ = std::max(0, (view.height + kBlockPixels - 1) / kBlockPixels);
  const std::size_t n = static_cast<std::size_t>(blocksX_) * static_cast<std::size_t>(blocksY_);
  first_.assign(n, INT_MAX);
  last_.assign(n, INT_MIN);
  Matrix4 toNdc{};
  const Vec3 axis = viewAxis(view);
  const Vec3 size = box.size();
  const float extent = std::fabs(axis.x) * size.x + std::fabs(axis.y) * size.y + std::fabs(axis.z) * size.z;
  if (!invertMatrix(view.ndcToObject, toNdc) || !(h > 0.0f) || !std::isfinite(axis.x) || !(extent > 0.0f)) {
    std::fill(first_.begin(), first_.end(), -1000000000);
    std::fill(last_.begin(), last_.end(), 1000000000);
    return false;
  }
  const double nearest = static_cast<double>(dot(box.center(), axis)) - 0.5 * static_cast<double>(extent);
  const double width = view.width, height = view.height;
  for (const Box& b : blocks_) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, d0 = 1e300, d1 = -1e300;
    bool behind = false;
    for (int i = 0; i < 8; ++i) {
      const Vec3 p = b.corner(i);
      double r[4];
      for (int c = 0; c < 4; ++c) {
        const auto uc = static_cast<std::size_t>(c);
        r[c] = static_cast<double>(p.x) * toNdc[0][uc] + static_cast<double>(p.y) * toNdc[1][uc] +
               static_cast<double>(p.z) * toNdc[2][uc] + toNdc[3][uc];
      }
      const double depth = (static_cast<double>(dot(p, axis)) - nearest) / static_cast<double>(h) - 0.5;
      d0 = std::min(d0, depth);
      d1 = std::max(d1, depth);
      if (!(r[3] > 1e-12)) {
        behind = true; // straddles the eye's plane: its projection is unbounded
        continue;
      }
      const double px = (r[0] / r[3] + 1.0) * 0.5 * width - 0.5, py = (r[1] / r[3] + 1.0) * 0.5 * height - 0.5;
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
    }
    int bx0 = 0, bx1 = blocksX_ - 1, by0 = 0, by1 = blocksY_ - 1;
    if (!behind) {
      // One pixel of margin; pixels outside the image clamp to its border blocks or drop out.
      if (x1 + 1.0 < 0.0 || y1 + 1.0 < 0.0 || x0 - 1.0 > width - 1.0 || y0 - 1.0 > height - 1.0) continue;
      bx0 = static_cast<int>(std::max(0.0, std::floor(x0) - 1.0)) / kBlockPixels;
      by0 = static_cast<int>(std::max(0.0, std::floor(y0) - 1.0)) / kBlockPixels;
      bx1 = static_cast<int>(std::min(width - 1.0, std::ceil(x1) + 1.0)) / kBlockPixels;
      by1 = static_cast<int>(std::min(height - 1.0, std::ceil(y1) + 1.0)) / kBlockPixels;
    }
    // Two planes of margin: one for the jitter's shift of up to a step, one for rounding.
    const int first = clampedPlane(std::floor(d0) - 2.0), last = clampedPlane(std::ceil(d1) + 2.0);
    for (int by = by0; by <= by1; ++by)
      for (int bx = bx0; bx <= bx1; ++bx) {
        const std::size_t i = static_cast<std::size_t>(by) * static_cast<std::size_t>(blocksX_) + static_cast<std::size_t>(bx);
        first_[i] = std::min(first_[i], first);
        last_[i] = std::max(last_[i], last);
      }
  }
  return true;
}

bool VisibleDepthBounds::planes(int x, int y, int& first, int& last) const {
  first = INT_MAX;
  last = INT_MIN;
  if (x < 0 || y < 0 || x / kBlockPixels >= blocksX_ || y / kBlockPixels >= blocksY_) return false;
  const std::size_t i = static_cast<std::size_t>(y / kBlockPixels) * static_cast<std::size_t>(blocksX_) +
                        static_cast<std::size_t>(x / kBlockPixels);
  first = first_[i];
  last = last_[i];
  return first <= last;
}

} // namespace shapetf
