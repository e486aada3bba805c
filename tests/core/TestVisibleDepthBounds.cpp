// Image-space empty-space skipping (core/VisibleDepthBounds.h): every sample in a visible cell lies
// in its block's planes (checked sample by sample against the sample loops' cell lookup), blocks
// onto which no visible cell projects are empty, and views that cannot be projected say so.
#include "core/RayCasterFixture.h"

#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/VisibleDepthBounds.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

using namespace shapetf;
using namespace shapetf::test;

namespace {

// A perspective view from inside `box` (its centre) along `dir`: super-blocks behind the eye.
RayCastView insideView(const Box& box, Vec3 dir, int w, int h) {
  const float diagonal = length(box.size());
  return perspectiveFrom(box.center(), dir, 1.2f, 0.02f * diagonal, diagonal, w, h);
}

struct Occupancy {
  std::array<int, 3> counts;
  std::vector<std::uint8_t> distance;
  int cellSize = RayCaster::kCellSize;
};

// The caster's occupancy of the phantom under the vessel and bone table, in cells of `cellSize`
// (0: the caster's choice).
Occupancy phantomOccupancy(float vesselAlpha, float boneAlpha, int cellSize = 0) {
  RayCaster caster(1);
  caster.setCellSize(cellSize);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(vesselBoneTable(vesselAlpha, boneAlpha, 300.0f)), 1);
  return {caster.cells().counts(), caster.cellDistance(), caster.cellSize()};
}

// Checks every sample of every pixel's ray (core/RayCastView.h) that stands in a visible cell
// (the sample loops' lookup) against its block's planes; the samples checked.
long checkView(const RayCastView& view, const Occupancy& o, bool jitter) {
  const Volume& v = *rayCastPhantom();
  const Box box = volumeBox(v);
  const Vec3 spacing{v.spacing[0], v.spacing[1], v.spacing[2]};
  const float voxel = std::min(spacing.x, std::min(spacing.y, spacing.z));
  RayCastParameters p;
  p.jitter = jitter;
  VisibleDepthBounds bounds;
  bounds.setOccupancy(o.counts, o.distance, o.cellSize, box, spacing);
  REQUIRE(bounds.blockCount() > 0);
  REQUIRE(bounds.project(view, box, p.sampleDistance * voxel));
  long visible = 0;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const RaySegment s = raySegment(view, box, voxel, p, x, y);
      int first = 0, last = 0;
      const bool any = bounds.planes(x, y, first, last);
      for (int k = 0; k < s.count; ++k) {
        const Vec3 at = s.origin + s.direction * (s.first + static_cast<float>(k) * s.step);
        const float b[3] = {(at.x - box.min.x) / spacing.x, (at.y - box.min.y) / spacing.y, (at.z - box.min.z) / spacing.z};
        int cell[3];
        for (int a = 0; a < 3; ++a)
          cell[a] = std::min(static_cast<int>(b[a] / static_cast<float>(o.cellSize)), o.counts[static_cast<std::size_t>(a)] - 1);
        const std::size_t i = (static_cast<std::size_t>(cell[2]) * static_cast<std::size_t>(o.counts[1]) + static_cast<std::size_t>(cell[1])) *
                                  static_cast<std::size_t>(o.counts[0]) +
                              static_cast<std::size_t>(cell[0]);
        if (o.distance[i] != 0) continue;
        ++visible;
        INFO("pixel " << x << ", " << y << ", sample " << k << " on plane " << s.plane + k);
        REQUIRE(any);
        REQUIRE(s.plane + k >= first);
        REQUIRE(s.plane + k <= last);
      }
    }
  return visible;
}

// Blocks of the view with no visible super-block.
int emptyBlocks(const RayCastView& view, const Occupancy& o) {
  const Volume& v = *rayCastPhantom();
  VisibleDepthBounds bounds;
  bounds.setOccupancy(o.counts, o.distance, o.cellSize, volumeBox(v), {v.spacing[0], v.spacing[1], v.spacing[2]});
  REQUIRE(bounds.project(view, volumeBox(v), std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2]))));
  int empty = 0, first = 0, last = 0;
  for (int y = 0; y < view.height; y += VisibleDepthBounds::kBlockPixels)
    for (int x = 0; x < view.width; x += VisibleDepthBounds::kBlockPixels) empty += bounds.planes(x, y, first, last) ? 0 : 1;
  return empty;
}

} // namespace

TEST_CASE("visible depth bounds hold every visible sample, orthographic, perspective and from inside", "[raycast][bounds]") {
  const Box box = volumeBox(*rayCastPhantom());
  for (const int cellSize : {RayCaster::kFineCellSize, RayCaster::kCellSize}) {
    INFO("cells of " << cellSize);
    const Occupancy cells = phantomOccupancy(0.3f, 0.0f, cellSize);
    REQUIRE(cells.cellSize == cellSize);
    const Vec3 directions[] = {{0.5f, 0.8f, -0.3f}, {0.05f, 0.1f, -1.0f}, {-1.0f, 0.2f, 0.05f}};
    for (const Vec3& d : directions) {
      for (bool jitter : {false, true}) {
        CHECK(checkView(orthoView(box, d, 53, 37), cells, jitter) > 100);
        CHECK(checkView(perspectiveView(box, d, 53, 37), cells, jitter) > 100);
        CHECK(checkView(insideView(box, d, 41, 29), cells, jitter) > 20);
      }
    }
    // One visible cell at the near corner of its super-block, seen corner-on: its first samples
    // lie at the super-block's near face, where the bounds' margin is thinnest. (A 2^3 cell holds
    // fewer samples than a 4^3 one.)
    Occupancy single = cells;
    std::fill(single.distance.begin(), single.distance.end(), std::uint8_t{1});
    single.distance[(2u * static_cast<std::size_t>(single.counts[1]) + 2u) * static_cast<std::size_t>(single.counts[0]) + 2u] = 0;
    const long fewest = cellSize == RayCaster::kCellSize ? 10 : 4;
    for (bool jitter : {false, true}) {
      CHECK(checkView(orthoView(box, {1.0f, 1.0f, 1.0f}, 61, 61), single, jitter) > fewest);
      CHECK(checkView(perspectiveView(box, {1.0f, 1.1f, 0.9f}, 61, 61), single, jitter) > fewest);
    }
  }
  const Occupancy vessels = phantomOccupancy(0.3f, 0.0f);
  // Blocks outside the box's image cast no ray, and so do blocks of the box's image that a thin
  // vessel tree leaves empty.
  const RayCastView view = orthoView(box, {0.5f, 0.8f, -0.3f}, 96, 96);
  Occupancy everything = vessels;
  std::fill(everything.distance.begin(), everything.distance.end(), std::uint8_t{0});
  const int outside = emptyBlocks(view, everything);
  INFO("empty blocks: " << outside << " with every cell visible, " << emptyBlocks(view, vessels) << " with the vessels");
  CHECK(outside > 0);
  CHECK(emptyBlocks(view, vessels) > outside + 20);
}

TEST_CASE("visible depth bounds: no visible cell, a singular view, sizes and super-blocks", "[raycast][bounds]") {
  const Volume& v = *rayCastPhantom();
  const Box box = volumeBox(v);
  const Vec3 spacing{v.spacing[0], v.spacing[1], v.spacing[2]};
  Occupancy o = phantomOccupancy(0.3f, 0.8f);
  VisibleDepthBounds bounds;
  int first = 0, last = 0;
  CHECK_FALSE(bounds.planes(0, 0, first, last)); // nothing projected yet

  std::fill(o.distance.begin(), o.distance.end(), std::uint8_t{255});
  bounds.setOccupancy(o.counts, o.distance, o.cellSize, box, spacing);
  CHECK(bounds.blockCount() == 0);
  REQUIRE(bounds.project(orthoView(box, {1, 0, 0}, 20, 20), box, 1.0f));
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) CHECK_FALSE(bounds.planes(x, y, first, last));

  o.distance[0] = 0; // one visible cell, in a corner of the volume
  bounds.setOccupancy(o.counts, o.distance, o.cellSize, box, spacing);
  CHECK(bounds.blockCount() == 1);
  CHECK(bounds.superBlockCells() == 2);
  REQUIRE(bounds.project(orthoView(box, {1, 0, 0}, 64, 64), box, 1.0f));
  int nonEmpty = 0;
  for (int y = 0; y < 64; y += VisibleDepthBounds::kBlockPixels)
    for (int x = 0; x < 64; x += VisibleDepthBounds::kBlockPixels) nonEmpty += bounds.planes(x, y, first, last) ? 1 : 0;
  CHECK(nonEmpty >= 1);
  CHECK(nonEmpty <= 4);
  CHECK_FALSE(bounds.planes(-1, 0, first, last)); // outside the image
  CHECK_FALSE(bounds.planes(0, 64, first, last));

  RayCastView singular = orthoView(box, {1, 0, 0}, 16, 16);
  singular.ndcToObject = Matrix4{};
  CHECK_FALSE(bounds.project(singular, box, 1.0f));
  CHECK_FALSE(bounds.project(orthoView(box, {1, 0, 0}, 16, 16), box, 0.0f)); // no plane spacing

  // A grid of 96^3 cells is cut into super-blocks of 4 cells (24^3 <= 32768 < 48^3).
  const std::array<int, 3> counts{{96, 96, 96}};
  std::vector<std::uint8_t> dense(static_cast<std::size_t>(96 * 96 * 96), std::uint8_t{0});
  bounds.setOccupancy(counts, dense, RayCaster::kCellSize, box, spacing);
  CHECK(bounds.superBlockCells() == 4);
  CHECK(bounds.blockCount() == 24u * 24u * 24u);
  bounds.setOccupancy(counts, std::vector<std::uint8_t>(7, 0), RayCaster::kCellSize, box, spacing); // mismatched size
  CHECK(bounds.blockCount() == 0);
}

TEST_CASE("visible depth bounds from the cells' visibility equal those from their distances", "[raycast][bounds]") {
  const Volume& v = *rayCastPhantom();
  const Box box = volumeBox(v);
  const Vec3 spacing{v.spacing[0], v.spacing[1], v.spacing[2]};
  // The phantom's occupancy, and a grid whose edge is no multiple of its super-blocks (97 cells,
  // blocks of 4: a last block of 1 cell per axis) with a few visible cells in such blocks.
  Occupancy phantom = phantomOccupancy(0.4f, 0.8f);
  Occupancy odd{{{97, 97, 97}}, std::vector<std::uint8_t>(static_cast<std::size_t>(97 * 97 * 97), std::uint8_t{5})};
  for (const std::size_t cell : {std::size_t{96}, std::size_t{97 * 97 * 97 - 1}, std::size_t{(50 * 97 + 96) * 97 + 3}})
    odd.distance[cell] = 0;
  for (const Occupancy* o : {&phantom, &odd}) {
    std::vector<char> visible(o->distance.size());
    for (std::size_t i = 0; i < visible.size(); ++i) visible[i] = o->distance[i] == 0 ? 1 : 0;
    VisibleDepthBounds fromDistance, fromVisible;
    fromDistance.setOccupancy(o->counts, o->distance, o->cellSize, box, spacing);
    fromVisible.setOccupancy(o->counts, visible, o->cellSize, box, spacing);
    REQUIRE(fromDistance.blockCount() > 0);
    CHECK(fromVisible.blockCount() == fromDistance.blockCount());
    CHECK(fromVisible.superBlockCells() == fromDistance.superBlockCells());
    if (o == &odd) CHECK(fromVisible.blockCount() == 3); // three cells in three blocks, two of them partial
    const RayCastView view = orthoView(box, {0.5f, 0.8f, -0.3f}, 64, 64);
    REQUIRE(fromDistance.project(view, box, 1.0f));
    REQUIRE(fromVisible.project(view, box, 1.0f));
    int differing = 0;
    for (int y = 0; y < 64; y += 8)
      for (int x = 0; x < 64; x += 8) {
        int f0 = 0, l0 = 0, f1 = 0, l1 = 0;
        const bool a = fromDistance.planes(x, y, f0, l0), b = fromVisible.planes(x, y, f1, l1);
        differing += a != b || (a && (f0 != f1 || l0 != l1)) ? 1 : 0;
      }
    CHECK(differing == 0);
  }
  VisibleDepthBounds none;
  none.setOccupancy(odd.counts, std::vector<char>(7, 1), RayCaster::kCellSize, box, spacing); // mismatched size
  CHECK(none.blockCount() == 0);
}
