#include <ShapeTF/core/BrickGrid.h>

#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>

namespace shapetf {
namespace {

// out[b] = 1 where from[the low end of ranges[b] - low] <= to[its high end - low]. The arrays
// come in as parameters: a char written through a pointer held in a vector or a closure would
// make the compiler load that pointer again for every brick (a char may alias anything).
void testRanges(const std::array<std::uint16_t, 2>* ranges, std::size_t count, const int* from, const int* to, int low,
                std::size_t lowEnd, char* out) {
  const std::size_t highEnd = 1 - lowEnd;
  for (std::size_t b = 0; b < count; ++b) out[b] = from[ranges[b][lowEnd] - low] <= to[ranges[b][highEnd] - low] ? 1 : 0;
}

} // namespace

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
  ranges_.reserve(bricks_.size());
  lowestValue_ = 0xffff;
  highestValue_ = 0;
  for (const Brick& b : bricks_) {
    ranges_.push_back({{b.minValue, b.maxValue}});
    lowestValue_ = std::min(lowestValue_, b.minValue);
    highestValue_ = std::max(highestValue_, b.maxValue);
  }
  if (bricks_.empty()) lowestValue_ = 0;
}

void BrickGrid::visibility(const Classification& table, const Volume& volume, std::vector<char>& visible, ThreadPool* pool) const {
  visible.assign(bricks_.size(), 0);
  if (table.empty() || bricks_.empty()) return;
  const OpacityRangeQuery query(table);
  const LutIndexMap map = lutIndexMap(table, volume);
  // Per stored value v: from[v] = the first visible entry that a range starting at v can reach,
  // to[v] = the last entry a range ending at v reaches; a brick is visible when from[its lower
  // end] <= to[its upper end] (OpacityRangeQuery::nextOpaque), which is anyOpaqueForValues'
  // answer. A decreasing map (a negative value scale) turns the range around.
  const int low = lowestValue_, values = highestValue_ - lowestValue_ + 1;
  std::vector<int> from(static_cast<std::size_t>(values)), to(static_cast<std::size_t>(values));
  for (int v = 0; v < values; ++v) {
    const double x = map(static_cast<double>(low + v));
    from[static_cast<std::size_t>(v)] = query.nextOpaque(query.firstEntryAt(x));
    to[static_cast<std::size_t>(v)] = query.lastEntryAt(x);
  }
  const std::size_t lowEnd = map.scale < 0.0 ? 1 : 0;
  auto test = [&](std::size_t first, std::size_t last) {
    testRanges(ranges_.data() + first, last - first, from.data(), to.data(), low, lowEnd, visible.data() + first);
  };
  // Chunks of 64 k bricks: a 256^3 volume's 262 k cells of 4^3 split over the threads.
  constexpr std::size_t kChunk = 65536;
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
