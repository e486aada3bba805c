// The CPU ray caster's copies of the pre-integrated table as its sample loops read them
// (core/RayCaster.h): the unfolded grid as halves, and the grids with a slab length folded in,
// four grid points at a time.

#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/RayCasterLaneMask.h>
#include <ShapeTF/core/RayCasterSimd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace shapetf {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The halves to skip in a buffer of 16 spare ones so that the table starts on 32 bytes: a
// 16-byte lookup then never straddles a cache line.
std::size_t alignedStart(const std::uint16_t* data) {
  const std::size_t misalign = (reinterpret_cast<std::uintptr_t>(data) / sizeof(std::uint16_t)) % 16;
  return misalign ? 16 - misalign : 0;
}

} // namespace

void RayCaster::buildQuads() {
  quads_.clear();
  const int n = pre_.size();
  if (n < 2) return;
  // The grid as halves, row-major as grid(): a bilinear lookup reads two 16-byte pieces, points
  // (i, j), (i + 1, j) and the same of row j + 1. A quarter of the floats' bytes, and a quarter of
  // a copy with each cell's four corners together (which needed one cache line per lookup but
  // held every point four times: 8 MiB at 512 points, past the caches); the lookups of a ray
  // stay near the diagonal (consecutive samples have similar values), so the rows they touch
  // are in cache.
  const std::vector<float>& grid = pre_.grid();
  const std::size_t rowLength = 4 * static_cast<std::size_t>(n), row = halfTableRow(n);
  quads_.assign(row * static_cast<std::size_t>(n) + 16, 0);
  quadStart_ = alignedStart(quads_.data());
  std::uint16_t* q = quads_.data() + quadStart_;
  pool_.run(n, [&](int j) {
    const std::size_t from = static_cast<std::size_t>(j) * rowLength;
    std::uint16_t* out = q + static_cast<std::size_t>(j) * row;
    for (std::size_t i = 0; i < rowLength; i += 4) raycast::storeHalves(out + i, raycast::load4(&grid[from + i]));
  });
}

const RayCaster::FoldedSlabs* RayCaster::cachedFoldedSlabs(float ratio) const {
  for (const FoldedSlabs& f : folded_)
    if (f.ratio == ratio) return &f;
  return nullptr;
}

void RayCaster::buildFoldedSlabs(const float* ratios, int count) {
  if (!preReady_ || pre_.size() < 2) return;
  auto requested = [&](float r) { return std::find(ratios, ratios + count, r) != ratios + count; };
  std::vector<float> missing;
  for (int i = 0; i < count; ++i)
    if (ratios[i] > 0.0f && !cachedFoldedSlabs(ratios[i]) && std::find(missing.begin(), missing.end(), ratios[i]) == missing.end())
      missing.push_back(ratios[i]);
  if (missing.empty()) return;
  const auto start = Clock::now();
  const std::vector<float>& grid = pre_.grid();
  for (float ratio : missing) {
    // Memory of the oldest table this frame does not use, else of a dropped one.
    std::vector<std::uint16_t> memory;
    if (folded_.size() >= kFoldedKept) {
      const auto old = std::find_if(folded_.begin(), folded_.end(), [&](const FoldedSlabs& f) { return !requested(f.ratio); });
      memory = std::move(old->halves);
      folded_.erase(old);
    } else if (!spareHalves_.empty()) {
      memory = std::move(spareHalves_.back());
      spareHalves_.pop_back();
    }
    folded_.emplace_back();
    FoldedSlabs& f = folded_.back();
    f.ratio = ratio;
    f.halves = std::move(memory);
    f.halves.resize(halfTableRow(pre_.size()) * static_cast<std::size_t>(pre_.size()) + 16); // every point is written below
    f.start = alignedStart(f.halves.data());
  }
  // All lengths in one pass over the grid, a row per job: each grid point is read once, and
  // transparent points write their zeros here instead of in a fill before. (What a build costs
  // now is the exponential and the division per point: 2.2 ms a table on headsq.)
  constexpr std::size_t kMax = kFoldedKept;
  float lengths[kMax];
  std::uint16_t* outputs[kMax];
  const std::size_t tables = missing.size();
  for (std::size_t t = 0; t < tables; ++t) {
    FoldedSlabs& f = *std::find_if(folded_.begin(), folded_.end(), [&](const FoldedSlabs& e) { return e.ratio == missing[t]; });
    lengths[t] = f.ratio;
    outputs[t] = f.halves.data() + f.start;
  }
  const float* g = grid.data();
  const int n = pre_.size();
  const std::size_t rowLength = 4 * static_cast<std::size_t>(n), row = halfTableRow(n);
  // The grid is symmetric to the bit (core/PreIntegratedTable.cpp) and a folded point is a
  // function of its grid point alone, so each pair of points (i, j), (j, i) is folded once and
  // stored twice, tile pair by tile pair. The unfolded loop's float formula at the grid points
  // (so a sample on a grid point gets the same slab either way, up to the halves).
  constexpr int kTile = 16;
  const int tiles = (n + kTile - 1) / kTile;
  auto pair = [&, g, tables](int t) {
    int tileJ = 0;
    while ((tileJ + 1) * (tileJ + 2) / 2 <= t) ++tileJ;
    const int tileI = t - tileJ * (tileJ + 1) / 2;
    const bool mirror = tileI != tileJ;
    const int i0 = tileI * kTile, i1 = std::min(n, i0 + kTile), j1 = std::min(n, (tileJ + 1) * kTile);
    auto at = [&](std::size_t table, int i, int j) {
      return outputs[table] + static_cast<std::size_t>(j) * row + 4 * static_cast<std::size_t>(i);
    };
    for (int j = tileJ * kTile; j < j1; ++j) {
      const float* points = g + static_cast<std::size_t>(j) * rowLength;
      int i = i0;
      for (; i + 4 <= i1; i += 4) {
        const float* p4 = points + 4 * static_cast<std::size_t>(i);
        raycast::F4 er = raycast::load4(p4), eg = raycast::load4(p4 + 4), eb = raycast::load4(p4 + 8), extinction = raycast::load4(p4 + 12);
        raycast::transpose4(er, eg, eb, extinction);
        const raycast::M4 transparent = raycast::greaterEqual(raycast::splat(0.0f), extinction) | raycast::unordered(extinction);
        for (std::size_t t2 = 0; t2 < tables; ++t2) {
          const raycast::F4 length = raycast::splat(lengths[t2]);
          const raycast::F4 tau = extinction * length;
          const raycast::F4 ac = raycast::opacityFromDepth4(tau);
          const raycast::F4 weight = raycast::select(raycast::greaterThan(tau, raycast::splat(1e-12f)), ac / extinction, length);
          raycast::F4 slab[4] = {raycast::clearWhere(transparent, raycast::min4(er * weight, ac)),
                                 raycast::clearWhere(transparent, raycast::min4(eg * weight, ac)),
                                 raycast::clearWhere(transparent, raycast::min4(eb * weight, ac)), raycast::clearWhere(transparent, ac)};
          raycast::transpose4(slab[0], slab[1], slab[2], slab[3]);
          for (int k = 0; k < 4; ++k) {
            raycast::storeHalves(at(t2, i + k, j), slab[k]);
            if (mirror) raycast::storeHalves(at(t2, j, i + k), slab[k]);
          }
        }
      }
      for (; i < i1; ++i) {
        const float* point = points + 4 * static_cast<std::size_t>(i);
        const float extinction = point[3];
        const raycast::F4 e = raycast::load4(point);
        for (std::size_t t2 = 0; t2 < tables; ++t2) {
          raycast::F4 slab = raycast::splat(0.0f);
          if (extinction > 0.0f) {
            const float tau = extinction * lengths[t2];
            const float ac = raycast::opacityFromDepth(tau);
            const float weight = tau > 1e-12f ? ac / extinction : lengths[t2];
            float s4[4];
            raycast::store4(s4, raycast::min4(e * raycast::splat(weight), raycast::splat(ac)));
            s4[3] = ac;
            slab = raycast::load4(s4);
          }
          raycast::storeHalves(at(t2, i, j), slab);
          if (mirror) raycast::storeHalves(at(t2, j, i), slab);
        }
      }
    }
  };
  pool_.run(tiles * (tiles + 1) / 2, pair);
  statistics_.foldSeconds = since(start);
  statistics_.foldBuilds += tables;
}

} // namespace shapetf
