#include <ShapeTF/core/TextureBrickLayout.h>

#include <algorithm>

namespace shapetf {
namespace {

// Region length per brick along one axis for `count` bricks: a multiple of align.
int regionLength(int dim, int count, int align) {
  const int raw = (dim + count - 1) / count;
  return std::min(dim, (raw + align - 1) / align * align);
}

int storedLength(int dim, int region) { return std::min(dim, region + 2); }

} // namespace

std::vector<TextureBrick> textureBrickLayout(std::array<int, 3> dims, int bytesPerVoxel, int maxDimension,
                                             std::size_t maxBytes, int align) {
  std::vector<TextureBrick> out;
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1) return out;
  align = std::max(1, align);
  bytesPerVoxel = std::max(1, bytesPerVoxel);
  maxDimension = std::max(maxDimension, 2 * align + 2);
  const std::size_t minBytes = static_cast<std::size_t>(align + 2) * (align + 2) * (align + 2) * bytesPerVoxel;
  maxBytes = std::max(maxBytes, minBytes);

  std::array<int, 3> counts{{1, 1, 1}};
  std::array<int, 3> region{};
  for (;;) {
    std::size_t bytes = static_cast<std::size_t>(bytesPerVoxel);
    int longest = 0;
    bool tooLong = false;
    for (std::size_t a = 0; a < 3; ++a) {
      region[a] = regionLength(dims[a], counts[a], align);
      const int stored = storedLength(dims[a], region[a]);
      bytes *= static_cast<std::size_t>(stored);
      tooLong = tooLong || stored > maxDimension;
      if (region[a] > region[static_cast<std::size_t>(longest)]) longest = static_cast<int>(a);
    }
    if (!tooLong && bytes <= maxBytes) break;
    // Split the longest region; stop when it cannot shrink further (only possible at the minima
    // raised above, which always fit).
    auto& c = counts[static_cast<std::size_t>(longest)];
    const int before = region[static_cast<std::size_t>(longest)];
    while (regionLength(dims[static_cast<std::size_t>(longest)], c, align) == before && before > align) ++c;
    if (before <= align) break;
  }
  for (int k = 0; k * region[2] < dims[2]; ++k) {
    for (int j = 0; j * region[1] < dims[1]; ++j) {
      for (int i = 0; i * region[0] < dims[0]; ++i) {
        TextureBrick b;
        const int index[3] = {i, j, k};
        for (std::size_t a = 0; a < 3; ++a) {
          b.lo[a] = index[a] * region[a];
          b.hi[a] = std::min(dims[a], b.lo[a] + region[a]);
          b.storedLo[a] = std::max(0, b.lo[a] - 1);
          b.storedHi[a] = std::min(dims[a], b.hi[a] + 1);
        }
        out.push_back(b);
      }
    }
  }
  return out;
}

} // namespace shapetf
