// The CPU ray caster's occupancy cells (core/RayCaster.h): chessboard distances to the visible
// cells for both cell edges, and the choice of the edge per volume.
#include "core/RayCasterFixture.h"

#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCaster.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

using namespace shapetf;
using namespace shapetf::test;

namespace {

// White, transparent but for its last entry, over values [0, 2000]: in the cell-distance tests a
// cell is visible only where it holds one of their bright voxels (1000) and empty (value 0)
// elsewhere.
std::shared_ptr<const Classification> brightVoxelTable() {
  return std::make_shared<const Classification>(
      makeClassification({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, {0.0f, 0.0f, 0.0f, 1.0f}, 0.0f, 2000.0f));
}

// A volume of zeros of `dims` with the value 1000 at each of `bright`.
std::shared_ptr<Volume> brightVoxels(const std::array<int, 3>& dims, const std::vector<std::array<int, 3>>& bright) {
  auto v = std::make_shared<Volume>();
  v->dims = dims;
  v->voxels.assign(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 0);
  for (const auto& b : bright) v->voxels[(static_cast<std::size_t>(b[2]) * dims[1] + b[1]) * dims[0] + b[0]] = 1000;
  return v;
}

// The cells along one axis (edge s voxels, n of them) whose value range holds voxel v: cell j
// reads voxels j s - 1 .. (j + 1) s (core/BrickGrid.h's one-voxel margin).
std::vector<int> cellsReading(int v, int s, int n) {
  std::vector<int> cells;
  for (int j = 0; j < n; ++j)
    if (j * s - 1 <= v && v <= (j + 1) * s) cells.push_back(j);
  return cells;
}

// Every cell that reads one of the bright voxels, for cells of edge s over n[0] x n[1] x n[2].
std::vector<std::array<int, 3>> cellsReadingAny(const std::vector<std::array<int, 3>>& voxels, int s, const int (&n)[3]) {
  std::vector<std::array<int, 3>> cells;
  for (const auto& v : voxels)
    for (int z : cellsReading(v[2], s, n[2]))
      for (int y : cellsReading(v[1], s, n[1]))
        for (int x : cellsReading(v[0], s, n[0])) cells.push_back({{x, y, z}});
  return cells;
}

// Checks the caster's cell distances against the chessboard distance to the nearest of `seeds`.
void checkDistances(const RayCaster& caster, const std::vector<std::array<int, 3>>& seeds, const int (&n)[3]) {
  const auto& d = caster.cellDistance();
  REQUIRE(d.size() == static_cast<std::size_t>(n[0] * n[1] * n[2]));
  REQUIRE(caster.cells().counts() == (std::array<int, 3>{{n[0], n[1], n[2]}}));
  int wrong = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        int expected = 255;
        for (const auto& c : seeds) expected = std::min(expected, std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}));
        const int got = d[static_cast<std::size_t>((z * n[1] + y) * n[0] + x)];
        if (got != expected) {
          if (++wrong <= 5) UNSCOPED_INFO("cell " << x << " " << y << " " << z << ": " << got << ", expected " << expected);
        }
      }
  CHECK(wrong == 0);
}

} // namespace

TEST_CASE("cell distances are chessboard distances to the nearest visible cell", "[raycast]") {
  // 40^3 of zeros with one bright voxel inside cell (2, 1, 4), for both cell edges: with 4^3
  // cells off their one-voxel margins (so no other cell reads it), with 2^3 cells in a 2^3 block
  // of cells (every voxel is in a neighbour's margin there).
  for (const int s : {RayCaster::kCellSize, RayCaster::kFineCellSize}) {
    const int cells = 40 / s, n[3] = {cells, cells, cells}, inside = s / 2 - 1;
    const std::array<int, 3> bright{{2 * s + inside, 1 * s + inside, 4 * s + inside}};
    const auto v = brightVoxels({{40, 40, 40}}, {bright});
    RayCaster caster(1);
    caster.setCellSize(s);
    caster.setVolume(v, 1);
    caster.setTable(brightVoxelTable(), 1);
    INFO("cells of " << s);
    CHECK(caster.cellSize() == s);
    const auto seeds = cellsReadingAny({bright}, s, n);
    CHECK(seeds.size() == (s == RayCaster::kCellSize ? 1u : 8u));
    checkDistances(caster, seeds, n);
    CHECK(caster.statistics().occupiedCells == static_cast<int>(seeds.size()));
  }
}

TEST_CASE("cell distances with several visible cells on an uneven grid are chessboard distances", "[raycast]") {
  // Cells 10 x 8 x 6 (each axis different, so a swapped stride shows), seven bright voxels
  // scattered at random, for both cell edges (the caster's own choice for these dims included).
  for (const int setting : {0, RayCaster::kCellSize, RayCaster::kFineCellSize}) {
    const int s = setting == 0 ? RayCaster::kFineCellSize : setting, inside = s / 2 - 1;
    const int n[3] = {10, 8, 6};
    std::mt19937 rng(21);
    std::vector<std::array<int, 3>> bright;
    for (int i = 0; i < 7; ++i) {
      const std::array<int, 3> c = {static_cast<int>(rng() % 10), static_cast<int>(rng() % 8), static_cast<int>(rng() % 6)};
      bright.push_back({{c[0] * s + inside, c[1] * s + inside, c[2] * s + inside}});
    }
    const auto v = brightVoxels({{n[0] * s, n[1] * s, n[2] * s}}, bright);
    RayCaster caster(2);
    caster.setCellSize(setting);
    caster.setVolume(v, 1);
    caster.setTable(brightVoxelTable(), 1);
    INFO("cell size setting " << setting);
    REQUIRE(caster.cellSize() == s);
    checkDistances(caster, cellsReadingAny(bright, s, n), n);
  }
}

TEST_CASE("occupancy cells: 2^3 for volumes up to a million of them, 4^3 beyond, or as set", "[raycast]") {
  CHECK(RayCaster::cellSizeFor({{40, 40, 40}}) == RayCaster::kFineCellSize);
  CHECK(RayCaster::cellSizeFor({{204, 204, 200}}) == RayCaster::kFineCellSize); // 102 x 102 x 100 cells
  CHECK(RayCaster::cellSizeFor({{204, 204, 204}}) == RayCaster::kCellSize);     // 102^3 > 2^20
  CHECK(RayCaster::cellSizeFor({{256, 256, 256}}) == RayCaster::kCellSize);
  CHECK(RayCaster::cellSizeFor({{0, 0, 0}}) == RayCaster::kFineCellSize);
  RayCaster caster(1);
  CHECK(caster.cellSize() == RayCaster::kCellSize); // no volume yet
  auto v = std::make_shared<Volume>();
  v->dims = {{16, 12, 8}};
  v->voxels.assign(16u * 12u * 8u, 0);
  caster.setVolume(v, 1);
  caster.setTable(brightVoxelTable(), 1);
  CHECK(caster.cellSize() == RayCaster::kFineCellSize);
  CHECK(caster.cells().counts() == (std::array<int, 3>{{8, 6, 4}}));
  caster.setCellSize(4); // prepares the volume again
  CHECK(caster.cellSize() == 4);
  CHECK(caster.cells().counts() == (std::array<int, 3>{{4, 3, 2}}));
  CHECK(caster.cellDistance().size() == 24u);
  CHECK_THROWS_WITH(caster.setCellSize(17), Catch::Contains("cell size 17"));
  CHECK_THROWS_WITH(caster.setCellSize(-1), Catch::Contains("cell size -1"));
  CHECK(caster.cellSizeSetting() == 4); // a refused value changes nothing
  caster.setCellSize(0);
  CHECK(caster.cellSize() == RayCaster::kFineCellSize);
}
