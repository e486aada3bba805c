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
  const std::size_t rowLength = 4 * static_cast<std::size_t>(pre_.size()), row = halfTableRow(pre_.size());
  // The unfolded loop's float formula at the grid points (so a sample on a grid point gets the
  // same slab either way, up to the halves).
  pool_.run(pre_.size(), [&, g, tables](int j) {
    float r[kMax];
    std::uint16_t* q[kMax];
    std::copy(lengths, lengths + tables, r);
    std::copy(outputs, outputs + tables, q);
    const float* points = g + static_cast<std::size_t>(j) * rowLength;
    for (std::size_t t = 0; t < tables; ++t) q[t] += static_cast<std::size_t>(j) * row;
    // Four grid points at a time (opacityFromDepth4 and the lane operations give the scalar
    // formula's bits), the row's last points one by one.
    std::size_t i = 0;
    for (; i + 16 <= rowLength; i += 16) {
      raycast::F4 er = raycast::load4(points + i), eg = raycast::load4(points + i + 4), eb = raycast::load4(points + i + 8),
                  extinction = raycast::load4(points + i + 12);
      raycast::transpose4(er, eg, eb, extinction);
      const raycast::M4 transparent = raycast::greaterEqual(raycast::splat(0.0f), extinction) | raycast::unordered(extinction);
      for (std::size_t t = 0; t < tables; ++t) {
        const raycast::F4 length = raycast::splat(r[t]);
        const raycast::F4 tau = extinction * length;
        const raycast::F4 ac = raycast::opacityFromDepth4(tau);
        const raycast::F4 weight = raycast::select(raycast::greaterThan(tau, raycast::splat(1e-12f)), ac / extinction, length);
        // (min(E weight, ac) per colour, ac), as halves; 0 where the grid point is transparent.
        raycast::F4 cr = raycast::clearWhere(transparent, raycast::min4(er * weight, ac));
        raycast::F4 cg = raycast::clearWhere(transparent, raycast::min4(eg * weight, ac));
        raycast::F4 cb = raycast::clearWhere(transparent, raycast::min4(eb * weight, ac));
        raycast::F4 ca = raycast::clearWhere(transparent, ac);
        raycast::transpose4(cr, cg, cb, ca);
        raycast::storeHalves(q[t] + i, cr);
        raycast::storeHalves(q[t] + i + 4, cg);
        raycast::storeHalves(q[t] + i + 8, cb);
        raycast::storeHalves(q[t] + i + 12, ca);
      }
    }
    for (; i < rowLength; i += 4) {
      const float extinction = points[i + 3];
      if (!(extinction > 0.0f)) {
        for (std::size_t t = 0; t < tables; ++t) std::fill(q[t] + i, q[t] + i + 4, std::uint16_t{0});
        continue;
      }
      const raycast::F4 e = raycast::load4(points + i);
      for (std::size_t t = 0; t < tables; ++t) {
        const float tau = extinction * r[t];
        const float ac = raycast::opacityFromDepth(tau);
        const float weight = tau > 1e-12f ? ac / extinction : r[t];
        float slab[4];
        raycast::store4(slab, raycast::min4(e * raycast::splat(weight), raycast::splat(ac)));
        slab[3] = ac;
        raycast::storeHalves(q[t] + i, raycast::load4(slab));
      }
    }
  });
  statistics_.foldSeconds = since(start);
  statistics_.foldBuilds += tables;
}

} // namespace shapetf
