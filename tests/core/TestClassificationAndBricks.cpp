// Post-classification table semantics, opacity correction, empty-space bricks, texture bricks,
// PSNR and the PNG encoder.
#include <catch2/catch.hpp>

#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/TextureBrickLayout.h>
#include <ShapeTF/core/ThreadPool.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace shapetf;

namespace {

// 4 entries spanning data 0..4: entry i is data value i.
Classification rampTable() {
  return makeClassification({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0.0f, 0.25f, 0.5f, 1.0f}, 0.0f, 4.0f);
}

Volume cube(int n, std::uint16_t fill) {
  Volume v;
  v.dims = {{n, n, n}};
  v.voxels.assign(static_cast<std::size_t>(n) * n * n, fill);
  return v;
}

} // namespace

TEST_CASE("table positions follow the data range and clamp at both ends", "[classification]") {
  const Classification t = rampTable();
  Volume v = cube(1, 0);
  v.valueOffset = -1.0f;
  v.valueScale = 0.5f;
  const LutIndexMap map = lutIndexMap(t, v);
  CHECK(map(2.0) == Approx(0.0)); // data 0
  CHECK(map(6.0) == Approx(2.0)); // data 2
  CHECK(classify(t, 1.5).a == Approx(0.375f));
  CHECK(classify(t, 1.5).r == Approx(0.5f));
  CHECK(classify(t, -3.0).a == 0.0f);
  CHECK(classify(t, 10.0).a == 1.0f);
  CHECK(classify(t, 3.5).b == 1.0f); // beyond the last entry: the last entry
  CHECK(classify(t, std::numeric_limits<double>::quiet_NaN()).a == 0.0f);
  CHECK(classify(Classification{}, 1.0).a == 0.0f);
}

TEST_CASE("degenerate data range maps everything to entry 0", "[classification]") {
  Classification t = rampTable();
  t.dataMax = t.dataMin;
  const LutIndexMap map = lutIndexMap(t, cube(1, 0));
  CHECK(map(1000.0) == 0.0);
}

TEST_CASE("makeClassification clamps values, zeroes NaN opacity and cuts unequal arrays", "[classification]") {
  const Classification t = makeClassification({{2, -1, 0.5f}, {0, 0, 0}}, {std::nanf(""), 1.5f, 0.3f}, 0, 1);
  REQUIRE(t.size() == 2);
  CHECK(t.rgba[0] == 1.0f);
  CHECK(t.rgba[1] == 0.0f);
  CHECK(t.rgba[3] == 0.0f);
  CHECK(t.rgba[7] == 1.0f);
}

TEST_CASE("opacity correction: unit ratio keeps alpha, double thickness composes twice", "[classification]") {
  CHECK(correctOpacity(0.3f, 1.0f) == Approx(0.3f));
  CHECK(correctOpacity(0.3f, 2.0f) == Approx(1.0f - 0.7f * 0.7f));
  CHECK(correctOpacity(0.0f, 0.5f) == 0.0f);
  CHECK(correctOpacity(1.0f, 0.5f) == 1.0f);
}

TEST_CASE("opacity range query answers over table entries, including the interpolation partner", "[classification]") {
  const Classification t = makeClassification({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {0, 0, 0.5f, 0}, 0, 4);
  const OpacityRangeQuery q(t);
  CHECK_FALSE(q.anyOpaque(0, 1));
  CHECK(q.anyOpaque(1, 2));
  CHECK(q.anyOpaque(2, 2));
  CHECK_FALSE(q.anyOpaque(3, 3));
  CHECK_FALSE(q.anyOpaque(3, 1));
  const LutIndexMap identity{1.0, 0.0};
  CHECK(q.anyOpaqueForValues(identity, 1.2, 1.4)); // interpolates towards entry 2
  CHECK_FALSE(q.anyOpaqueForValues(identity, 0.0, 0.9));
  CHECK_FALSE(q.anyOpaqueForValues(identity, 3.0, 99.0));
}

TEST_CASE("opacity range query: the entries a position reaches, and the next visible entry", "[classification]") {
  const Classification t = makeClassification({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {0, 0.5f, 0, 0, 0.5f}, 0, 5);
  const OpacityRangeQuery q(t);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK(q.firstEntryAt(-7.0) == 0);
  CHECK(q.firstEntryAt(2.5) == 2);
  CHECK(q.firstEntryAt(4.0) == 4);
  CHECK(q.firstEntryAt(inf) == 4);
  CHECK(q.firstEntryAt(nan) == 0);
  CHECK(q.lastEntryAt(-7.0) == 0);
  CHECK(q.lastEntryAt(-0.5) == 0);
  CHECK(q.lastEntryAt(2.5) == 3); // the interpolation partner
  CHECK(q.lastEntryAt(3.0) == 4);
  CHECK(q.lastEntryAt(inf) == 4);
  CHECK(q.lastEntryAt(nan) == 4);
  CHECK(q.nextOpaque(0) == 1);
  CHECK(q.nextOpaque(1) == 1);
  CHECK(q.nextOpaque(2) == 4);
  CHECK(q.nextOpaque(99) == 4);
  const OpacityRangeQuery clear(makeClassification({{0, 0, 0}, {0, 0, 0}}, {0, 0}, 0, 2));
  CHECK(clear.nextOpaque(0) == 2); // none: N
  const OpacityRangeQuery empty{Classification{}};
  CHECK(empty.firstEntryAt(1.0) == 0);
  CHECK(empty.lastEntryAt(1.0) == 0);
  CHECK_FALSE(empty.anyOpaqueForValues(LutIndexMap{1.0, 0.0}, 0.0, 9.0));
  // A NaN position hides nothing: the whole table is reachable.
  CHECK(q.anyOpaqueForValues(LutIndexMap{nan, 0.0}, 0.0, 1.0));
}

TEST_CASE("brick ranges include a one-voxel margin and visibility follows the table", "[bricks]") {
  Volume v = cube(8, 0);
  v.voxels[(static_cast<std::size_t>(3) * 8 + 3) * 8 + 3] = 3; // voxel (3,3,3), last of brick 0
  const BrickGrid grid(v, 4);
  REQUIRE(grid.bricks().size() == 8);
  CHECK(grid.counts() == std::array<int, 3>{{2, 2, 2}});
  for (const Brick& b : grid.bricks()) CHECK(b.maxValue == 3); // every brick reaches (3,3,3) with its margin
  Volume far = cube(8, 0);
  far.voxels[0] = 3;
  const BrickGrid g2(far, 4);
  CHECK(g2.bricks()[0].maxValue == 3);
  CHECK(g2.bricks()[7].maxValue == 0);
  const Classification t = makeClassification({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {0, 0, 0, 1}, 0, 4);
  std::vector<char> visible;
  g2.visibility(t, far, visible);
  CHECK(visible[0] == 1);
  CHECK(visible[7] == 0);
  g2.visibility(Classification{}, far, visible);
  CHECK(visible[0] == 0);
  CHECK(g2.bricks()[7].box.max == volumeBox(far).max);
}

TEST_CASE("brick visibility is each brick's opacity range query", "[bricks]") {
  // Random 16-bit values around an offset, tables with a few visible entries, both signs of the
  // value scale (a decreasing map turns each brick's range around) and a table narrower and
  // wider than the values.
  std::uint32_t state = 12345;
  auto next = [&]() { return state = state * 1664525u + 1013904223u; };
  std::size_t hidden = 0, seen = 0;
  for (int round = 0; round < 12; ++round) {
    Volume v = cube(12, 0);
    v.dims = {{12, 10, 9}};
    v.voxels.resize(12 * 10 * 9);
    const std::uint16_t base = static_cast<std::uint16_t>(next() % 60000);
    const std::uint32_t spread = 1 + next() % 3000;
    // A ramp along x and y with noise, so that the bricks' ranges differ.
    for (std::size_t i = 0; i < v.voxels.size(); ++i) {
      const std::uint32_t ramp = static_cast<std::uint32_t>((i % 12) * 8 + (i / 12) % 10) * spread / 200;
      v.voxels[i] = static_cast<std::uint16_t>(base + ramp + next() % (spread / 20 + 1));
    }
    v.valueScale = round % 3 == 2 ? -0.75f : 1.0f + static_cast<float>(round);
    v.valueOffset = -static_cast<float>(base) * v.valueScale;
    const int entries = 4 + static_cast<int>(next() % 300);
    std::vector<Rgb> colors(static_cast<std::size_t>(entries), Rgb{1, 1, 1});
    std::vector<float> alpha(static_cast<std::size_t>(entries), 0.0f);
    for (int k = 0; k < 3; ++k) alpha[next() % static_cast<std::uint32_t>(entries)] = 0.5f;
    const float span = static_cast<float>(spread) * std::fabs(v.valueScale);
    const Classification t = makeClassification(colors, alpha, round % 3 == 2 ? -span : 0.0f, round % 2 ? span : 0.3f * span);
    const BrickGrid grid(v, 1 + round % 3);
    std::vector<char> visible;
    grid.visibility(t, v, visible);
    REQUIRE(visible.size() == grid.bricks().size());
    const OpacityRangeQuery query(t);
    const LutIndexMap map = lutIndexMap(t, v);
    std::size_t mismatches = 0, shown = 0;
    for (std::size_t b = 0; b < visible.size(); ++b) {
      const Brick& brick = grid.bricks()[b];
      const bool expected = query.anyOpaqueForValues(map, brick.minValue, brick.maxValue);
      mismatches += (visible[b] == 1) != expected ? 1 : 0;
      shown += expected ? 1 : 0;
    }
    INFO("round " << round << ", " << shown << " of " << visible.size() << " bricks visible");
    CHECK(mismatches == 0);
    hidden += visible.size() - shown;
    seen += shown;
  }
  // Both answers occur often, so the comparison means something.
  CHECK(hidden > 200);
  CHECK(seen > 200);
}

TEST_CASE("brick visibility on a thread pool is the serial one", "[bricks]") {
  // 70 x 66 x 62 bricks of 1 voxel (more than one 64 k chunk), values a ramp along x and z.
  Volume v = cube(70, 0);
  v.dims = {{70, 66, 62}};
  v.voxels.assign(static_cast<std::size_t>(70 * 66 * 62), 0);
  for (std::size_t i = 0; i < v.voxels.size(); ++i) v.voxels[i] = static_cast<std::uint16_t>((i % 70) / 7 + (i / (70 * 66)) / 9);
  const BrickGrid grid(v, 1);
  REQUIRE(grid.bricks().size() > 65536);
  const Classification t = makeClassification({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {0, 0, 1, 0}, 0, 16);
  std::vector<char> serial, parallel;
  grid.visibility(t, v, serial);
  ThreadPool pool(2);
  grid.visibility(t, v, parallel, &pool);
  CHECK(parallel == serial);
  CHECK(std::count(serial.begin(), serial.end(), 1) > 0);
  CHECK(std::count(serial.begin(), serial.end(), 0) > 0);
}

TEST_CASE("texture brick layout: one brick when it fits, aligned bricks with borders otherwise", "[bricks]") {
  const auto one = textureBrickLayout({{64, 64, 32}}, 2, 2048, 1u << 30, 16);
  REQUIRE(one.size() == 1);
  CHECK(one[0].storedLo == std::array<int, 3>{{0, 0, 0}});
  CHECK(one[0].storedHi == std::array<int, 3>{{64, 64, 32}});
  const auto many = textureBrickLayout({{64, 64, 32}}, 2, 40, 1u << 30, 16);
  REQUIRE(many.size() > 1);
  std::size_t covered = 0;
  for (const auto& b : many) {
    for (int a = 0; a < 3; ++a) {
      CHECK(b.storedHi[static_cast<std::size_t>(a)] - b.storedLo[static_cast<std::size_t>(a)] <= 40);
      CHECK(b.lo[static_cast<std::size_t>(a)] % 16 == 0);
      CHECK(b.storedLo[static_cast<std::size_t>(a)] == std::max(0, b.lo[static_cast<std::size_t>(a)] - 1));
    }
    covered += static_cast<std::size_t>(b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]);
  }
  CHECK(covered == 64u * 64u * 32u);
  const auto budget = textureBrickLayout({{64, 64, 64}}, 2, 2048, 100000, 16);
  CHECK(budget.size() > 1);
  for (const auto& b : budget) CHECK(b.storedVoxels() * 2 <= 100000);
  CHECK(textureBrickLayout({{0, 4, 4}}, 2, 2048, 1000, 4).empty());
}

TEST_CASE("trilinear sampling uses texel centres and clamps at the faces", "[classification]") {
  Volume v;
  v.dims = {{2, 1, 1}};
  v.voxels = {100, 300};
  CHECK(sampleTrilinear(v, {0.25f, 0.5f, 0.5f}) == Approx(100.0f));
  CHECK(sampleTrilinear(v, {0.5f, 0.5f, 0.5f}) == Approx(200.0f));
  CHECK(sampleTrilinear(v, {0.0f, 0.5f, 0.5f}) == Approx(100.0f));
  CHECK(sampleTrilinear(v, {1.0f, 0.5f, 0.5f}) == Approx(300.0f));
}

TEST_CASE("reference compositor: one opaque slab in front hides the one behind", "[classification]") {
  // 1 x 1 x 2 volume along z: value 1 at the back (z = 0 side), 2 at the front.
  Volume v;
  v.dims = {{1, 1, 2}};
  v.voxels = {1, 2};
  const Classification t =
      makeClassification({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}}, {0.0f, 1.0f, 1.0f, 0.0f}, 0.0f, 4.0f);
  ReferenceView view;
  view.width = view.height = 1;
  // Looking along -z from above: the z = +0.5 (value 2, green) half is in front.
  view.rayThroughPixel = [](int, int) { return Ray{{0, 0, 5}, {0, 0, -1}}; };
  const SlicePlanes planes = viewAlignedPlanes(volumeBox(v), {0, 0, -1}, 8);
  const auto image = compositeReference(v, t, planes, CompositingMode::Alpha, {}, view, {0, 0, 1});
  REQUIRE(image.size() == 3);
  CHECK(static_cast<int>(image[0]) == 0);
  CHECK(static_cast<int>(image[1]) == 255);
  CHECK(static_cast<int>(image[2]) == 0);
  const auto mip = compositeReference(v, t, planes, CompositingMode::Mip, {}, view, {0, 0, 0});
  CHECK(static_cast<int>(mip[0]) == 255); // red reached 1 somewhere along the ray
  CHECK(static_cast<int>(mip[1]) == 255);
  // Nothing to draw without a table: the background.
  const auto none = compositeReference(v, Classification{}, planes, CompositingMode::Alpha, {}, view, {0, 0, 1});
  CHECK(static_cast<int>(none[2]) == 255);
}

TEST_CASE("PSNR is infinite for equal images and refuses mismatched sizes", "[psnr]") {
  const std::vector<std::uint8_t> a(30, 100);
  std::vector<std::uint8_t> b = a;
  CHECK(std::isinf(psnr(a, b)));
  b[0] = 110; // MSE = 100 / 30
  CHECK(psnr(a, b) == Approx(10.0 * std::log10(255.0 * 255.0 / (100.0 / 30.0))));
  CHECK_THROWS_AS(psnr(a, std::vector<std::uint8_t>(3)), Error);
}

TEST_CASE("PNG encoder writes signature, header and refuses bad sizes", "[png]") {
  const std::vector<std::uint8_t> pixels = {255, 0, 0, 0, 255, 0};
  const std::string png = encodePng(2, 1, 3, pixels, true);
  CHECK(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(png.substr(12, 4) == "IHDR");
  CHECK(static_cast<unsigned char>(png[19]) == 2); // width 2, big-endian
  CHECK(png.substr(png.size() - 8, 4) == "IEND");
  CHECK_THROWS_AS(encodePng(2, 2, 3, pixels, true), Error);
  CHECK_THROWS_AS(encodePng(0, 1, 3, {}, true), Error);
}
