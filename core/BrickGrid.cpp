#include <ShapeTF/core/BrickGrid.h>

#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>

namespace shapetf {

BrickGrid::BrickGrid(const Volume& volume, int brickSize) : brickSize_(std::max(1, brickSize)) {
  if (volume.empty()) return;
  const auto& d = volume.dims;
  for (int a = 0; a < 3; ++a) counts_[static_cast<std::size_t>(a)] = (d[static_cast<std::size_t>(a)] + brickSize_ - 1) / brickSize_;
  const Box box = volumeBox(volume);
  bricks_.reserve(static_cast<std::size_t>(counts_[0]) * counts_[1] * counts_[2]);
  for (int k = 0; k < counts_[2]; ++k) {
    for (int j = 0; j < counts_[1]; ++j) {
      for (int i = 0; i < counts_[0]; ++i) {
        Brick b;
        const int index[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          const auto ua = static_cast<std::size_t>(a);
          b.lo[ua] = index[a] * brickSize_;
          b.hi[ua] = std::min(d[ua], b.lo[ua] + brickSize_);
          b.box.min[a] = box.min[a] + static_cast<float>(b.lo[ua]) * volume.spacing[ua];
          b.box.max[a] = b.hi[ua] == d[ua] ? box.max[a] : box.min[a] + static_cast<float>(b.hi[ua]) * volume.spacing[ua];
        }
        std::uint16_t mn = 0xffff, mx = 0;
        const int x0 = std::max(0, b.lo[0] - 1), x1 = std::min(d[0], b.hi[0] + 1);
        const int y0 = std::max(0, b.lo[1] - 1), y1 = std::min(d[1], b.hi[1] + 1);
        const int z0 = std::max(0, b.lo[2] - 1), z1 = std::min(d[2], b.hi[2] + 1);
        for (int z = z0; z < z1; ++z) {
          for (int y = y0; y < y1; ++y) {
            const std::uint16_t* row = &volume.voxels[(static_cast<std::size_t>(z) * d[1] + y) * d[0]];
            for (int x = x0; x < x1; ++x) {
              mn = std::min(mn, row[x]);
              mx = std::max(mx, row[x]);
            }
          }
        }
        b.minValue = mn;
        b.maxValue = mx;
        bricks_.push_back(b);
      }
    }
  }
}

void BrickGrid::visibility(const Classification& table, const Volume& volume, std::vector<char>& visible, ThreadPool* pool) const {
  visible.assign(bricks_.size(), 0);
  if (table.empty()) return;
  const OpacityRangeQuery query(table);
  const LutIndexMap map = lutIndexMap(table, volume);
  auto test = [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) visible[b] = query.anyOpaqueForValues(map, bricks_[b].minValue, bricks_[b].maxValue) ? 1 : 0;
  };
  // Chunks of 16 k bricks: a 256^3 volume's 262 k cells of 4^3 split over the threads.
  constexpr std::size_t kChunk = 16384;
  if (!pool || bricks_.size() <= kChunk) {
    test(0, bricks_.size());
    return;
  }
  const int chunks = static_cast<int>((bricks_.size() + kChunk - 1) / kChunk);
  pool->run(chunks, [&](int c) {
    const std::size_t first = static_cast<std::size_t>(c) * kChunk;
    test(first, std::min(bricks_.size(), first + kChunk));
  });
}

} // namespace shapetf
