#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace shapetf {
namespace {

using raycast::F4;
using raycast::trilinear;

constexpr int kTile = 16;
constexpr int kPad = 2;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Exact chessboard distance transform by two chamfer sweeps over the 26-neighbourhood (all
// weights 1): forward with the 13 neighbours already visited, then backward with the other 13.
// On a copy with one cell of 255 around it, so that no neighbour needs a bounds check (the 4^3
// cells of a 256^3 volume are 262 k; this is most of a TF change's occupancy update).
void chessboardDistance(const std::vector<char>& occupied, const std::array<int, 3>& n, std::vector<std::uint8_t>& d) {
  const std::ptrdiff_t sx = 1, sy = n[0] + 2, sz = static_cast<std::ptrdiff_t>(n[0] + 2) * (n[1] + 2);
  std::vector<std::uint8_t> g(static_cast<std::size_t>(sz) * static_cast<std::size_t>(n[2] + 2), 255);
  auto at = [&](int x, int y, int z) { return (z + 1) * sz + (y + 1) * sy + (x + 1) * sx; };
  std::size_t i = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x, ++i)
        if (occupied[i]) g[static_cast<std::size_t>(at(x, y, z))] = 0;
  // The 13 neighbours before a cell in x-fastest order.
  std::ptrdiff_t before[13];
  int k = 0;
  for (int dz = -1; dz <= 0; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz < 0 || dy < 0 || (dy == 0 && dx < 0)) before[k++] = dz * sz + dy * sy + dx * sx;
  auto sweep = [&](int dir) {
    for (int zz = 0; zz < n[2]; ++zz)
      for (int yy = 0; yy < n[1]; ++yy) {
        const int z = dir > 0 ? zz : n[2] - 1 - zz, y = dir > 0 ? yy : n[1] - 1 - yy;
        std::uint8_t* row = g.data() + at(dir > 0 ? 0 : n[0] - 1, y, z);
        for (int xx = 0; xx < n[0]; ++xx, row += dir) {
          int best = *row;
          if (best == 0) continue;
          for (std::ptrdiff_t o : before) best = std::min(best, row[dir * o] + 1);
          *row = static_cast<std::uint8_t>(std::min(best, 255));
        }
      }
  };
  sweep(1);
  sweep(-1);
  d.resize(occupied.size());
  i = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x, ++i) d[i] = g[static_cast<std::size_t>(at(x, y, z))];
}

inline std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::min(v, 1.0f) * 255.0f + 0.5f); }

} // namespace

RayCaster::RayCaster(int threads) : pool_(threads) {}
RayCaster::~RayCaster() = default;

void RayCaster::setVolume(std::shared_ptr<const Volume> volume, std::uint64_t revision) {
  if (volume == volume_ && revision == volumeRevision_) return;
  const auto start = Clock::now();
  volume_ = std::move(volume);
  volumeRevision_ = revision;
  padded_.clear();
  padded8_.clear();
  paddedDims_ = {{0, 0, 0}};
  cells_ = BrickGrid();
  tableReady_ = false;
  if (volume_ && !volume_->empty()) {
    const auto& d = volume_->dims;
    for (std::size_t a = 0; a < 3; ++a) paddedDims_[a] = d[a] + 2 * kPad;
    padded_.resize(static_cast<std::size_t>(paddedDims_[0]) * paddedDims_[1] * paddedDims_[2]);
    std::size_t o = 0;
    for (int z = 0; z < paddedDims_[2]; ++z) {
      const int sz = std::clamp(z - kPad, 0, d[2] - 1);
      for (int y = 0; y < paddedDims_[1]; ++y) {
        const int sy = std::clamp(y - kPad, 0, d[1] - 1);
        const std::uint16_t* row = &volume_->voxels[(static_cast<std::size_t>(sz) * d[1] + sy) * d[0]];
        for (int x = 0; x < kPad; ++x) padded_[o++] = row[0];
        std::copy(row, row + d[0], padded_.begin() + static_cast<std::ptrdiff_t>(o));
        o += static_cast<std::size_t>(d[0]);
        for (int x = 0; x < kPad; ++x) padded_[o++] = row[d[0] - 1];
      }
    }
    cells_ = BrickGrid(*volume_, kCellSize);
    if (*std::max_element(volume_->voxels.begin(), volume_->voxels.end()) <= 255) {
      padded8_.assign(padded_.begin(), padded_.end());
      padded_.clear();
      padded_.shrink_to_fit();
    }
  }
  statistics_.cells = static_cast<int>(cells_.bricks().size());
  statistics_.volumeSeconds = since(start);
  ++statistics_.volumePreparations;
  prepareTable();
}

void RayCaster::setTable(std::shared_ptr<const Classification> table, std::uint64_t revision) {
  if (table == table_ && revision == tableRevision_ && tableReady_) return;
  table_ = std::move(table);
  tableRevision_ = revision;
  tableReady_ = false;
  prepareTable();
}

void RayCaster::prepareTable() {
  ++occupancyGeneration_;
  preReady_ = false;
  pre_ = PreIntegratedTable();
  quads_.clear();
  lut_.clear();
  occupied_.clear();
  distance_.clear();
  statistics_.occupiedCells = 0;
  if (!table_ || table_->empty() || !volume_ || volume_->empty()) return;
  const auto start = Clock::now();
  lut_.assign(table_->rgba.begin(), table_->rgba.end());
  lut_.insert(lut_.end(), table_->rgba.end() - 4, table_->rgba.end());
  map_ = lutIndexMap(*table_, *volume_);
  cells_.visibility(*table_, *volume_, occupied_);
  chessboardDistance(occupied_, cells_.counts(), distance_);
  statistics_.occupiedCells = static_cast<int>(std::count(occupied_.begin(), occupied_.end(), 1));
  statistics_.tableSeconds = since(start);
  ++statistics_.tablePreparations;
  tableReady_ = true;
}

const PreIntegratedTable& RayCaster::preIntegratedTable(float quality) {
  if (!tableReady_) {
    pre_ = PreIntegratedTable();
    preReady_ = false;
    return pre_;
  }
  // The values present, from the cells' ranges (computed once per volume for the leaping).
  double lo = 65535.0, hi = 0.0;
  for (const Brick& b : cells_.bricks()) {
    lo = std::min<double>(lo, b.minValue);
    hi = std::max<double>(hi, b.maxValue);
  }
  if (lo > hi) lo = hi = 0.0;
  const PositionRange range = storedValuePositions(*table_, *volume_, lo, hi);
  const int size = PreIntegratedTable::chooseSize(range.max - range.min, quality);
  if (preReady_ && size == preSize_) return pre_;
  const auto start = Clock::now();
  pre_ = PreIntegratedTable(*table_, range.min, range.max, size);
  buildQuads();
  preReady_ = true;
  preSize_ = size;
  statistics_.preIntegrationSeconds = since(start);
  statistics_.preIntegratedSize = pre_.size();
  ++statistics_.preIntegrations;
  return pre_;
}

void RayCaster::buildQuads() {
  quads_.clear();
  const int n = pre_.size();
  if (n < 2) return;
  // Cell (i, j) of the grid: its four corners (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1) as 16
  // halves, 32 bytes, never across a cache line once the start is 32-byte aligned (16 halves of
  // slack for that).
  const std::size_t cells = static_cast<std::size_t>(n - 1) * static_cast<std::size_t>(n - 1);
  quads_.assign(cells * 16 + 16, 0);
  const std::size_t misalign = (reinterpret_cast<std::uintptr_t>(quads_.data()) / sizeof(std::uint16_t)) % 16;
  quadStart_ = misalign ? 16 - misalign : 0;
  // Each grid point is converted once (it serves four cells), then copied.
  const std::vector<float>& grid = pre_.grid();
  std::vector<std::uint16_t> halves(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) halves[i] = raycast::toHalf(grid[i]);
  std::uint16_t* q = quads_.data() + quadStart_;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i, q += 16) {
      const std::uint16_t* c = halves.data() + 4 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i));
      std::copy(c, c + 8, q);
      std::copy(c + 4 * static_cast<std::size_t>(n), c + 4 * static_cast<std::size_t>(n) + 8, q + 8);
    }
}

void RayCaster::render(const RayCastView& view, const RayCastParameters& p, std::vector<std::uint8_t>& rgba) {
  const auto start = Clock::now();
  const int w = std::max(0, view.width), h = std::max(0, view.height);
  rgba.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
  if (!tableReady_ || w == 0 || h == 0 || !(p.sampleDistance > 0.0f)) return;
  if (p.mode == CompositingMode::Alpha && p.classification == ClassificationMode::PreIntegrated)
    preIntegratedTable(p.preIntegrationQuality);
  const int tiles = ((w + kTile - 1) / kTile) * ((h + kTile - 1) / kTile);
  std::vector<std::uint64_t> samples(static_cast<std::size_t>(tiles), 0);
  std::uint8_t* out = rgba.data();
  if (p.interpolation == Interpolation::Cubic) {
    renderCubicTiles(view, p, tiles, out, samples); // core/RayCasterCubic.cpp
  } else if (!padded8_.empty()) {
    pool_.run(tiles, [&](int t) { renderTile(view, p, t, padded8_.data(), out, samples[static_cast<std::size_t>(t)]); });
  } else {
    pool_.run(tiles, [&](int t) { renderTile(view, p, t, padded_.data(), out, samples[static_cast<std::size_t>(t)]); });
  }
  statistics_.samples = 0;
  for (auto s : samples) statistics_.samples += s;
  statistics_.frameSeconds = since(start);
  ++statistics_.frames;
}

template <typename T>
void RayCaster::renderTile(const RayCastView& view, const RayCastParameters& p, int tile, const T* vol, std::uint8_t* rgba,
                           std::uint64_t& samples) const {
  const Volume& v = *volume_;
  const Box box = volumeBox(v);
  const float voxel = std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2]));
  const float inv[3] = {1.0f / v.spacing[0], 1.0f / v.spacing[1], 1.0f / v.spacing[2]};
  const std::ptrdiff_t sy = paddedDims_[0], sz = static_cast<std::ptrdiff_t>(paddedDims_[0]) * paddedDims_[1];
  const float qmin = kPad - 0.5f;
  const auto counts = cells_.counts();
  const float invCell = 1.0f / static_cast<float>(kCellSize);
  const std::uint8_t* distance = distance_.data();
  const bool skip = p.skipEmptySpace && !distance_.empty();
  const float* lut = lut_.data();
  const float lutLast = static_cast<float>(table_->size() - 1);
  const float mapScale = static_cast<float>(map_.scale), mapOffset = static_cast<float>(map_.offset);
  const bool alpha = p.mode == CompositingMode::Alpha, mip = p.mode == CompositingMode::Mip;
  const bool shade = alpha && p.shading.enabled;
  const float threshold = p.terminationThreshold;
  const ShadingParameters& sh = p.shading;
  const float gradientScale[3] = {inv[0] / (2.0f * 65535.0f), inv[1] / (2.0f * 65535.0f), inv[2] / (2.0f * 65535.0f)};
  // Headlight factors at a sample; false where the gradient defines no normal.
  auto lighting = [&](float qx, float qy, float qz, const float* toEye, float& light, float& spec) {
    const float gx = (trilinear(vol, sy, sz, qx + 1, qy, qz) - trilinear(vol, sy, sz, qx - 1, qy, qz)) * gradientScale[0];
    const float gy = (trilinear(vol, sy, sz, qx, qy + 1, qz) - trilinear(vol, sy, sz, qx, qy - 1, qz)) * gradientScale[1];
    const float gz = (trilinear(vol, sy, sz, qx, qy, qz + 1) - trilinear(vol, sy, sz, qx, qy, qz - 1)) * gradientScale[2];
    const float gl = std::sqrt(gx * gx + gy * gy + gz * gz);
    if (!(gl >= sh.gradientThreshold)) return false;
    const float nl = std::fabs(gx * toEye[0] + gy * toEye[1] + gz * toEye[2]) / gl;
    light = sh.ambient + sh.diffuse * nl;
    spec = sh.specular * std::pow(nl, sh.shininess);
    return true;
  };
  const bool pre = alpha && p.classification == ClassificationMode::PreIntegrated && preReady_ && !pre_.empty();
  const int gridSize = pre ? pre_.size() : 0;
  // Grid cell (ix, iy) with its four corners, in halves (buildQuads).
  const std::uint16_t* quads = pre ? quads_.data() + quadStart_ : nullptr;
  const std::ptrdiff_t quadRow = 16 * static_cast<std::ptrdiff_t>(gridSize - 1);
  const float gridLast = static_cast<float>(gridSize - 1);
  const float gridMin = static_cast<float>(pre_.positionMin());
  const float gridScale = pre ? static_cast<float>((gridSize - 1) / (pre_.positionMax() - pre_.positionMin())) : 0.0f;

  const int tilesX = (view.width + kTile - 1) / kTile;
  const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
  const int x1 = std::min(view.width, x0 + kTile), y1 = std::min(view.height, y0 + kTile);
  std::uint64_t taken = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const RaySegment s = raySegment(view, box, voxel, p, x, y);
      if (s.count == 0) continue;
      float q0[3], dq[3];
      for (int a = 0; a < 3; ++a) {
        q0[a] = (s.origin[a] + s.direction[a] * s.first - box.min[a]) * inv[a] + (kPad - 0.5f);
        dq[a] = s.direction[a] * s.step * inv[a];
      }
      const float idq[3] = {dq[0] != 0.0f ? 1.0f / dq[0] : 0.0f, dq[1] != 0.0f ? 1.0f / dq[1] : 0.0f,
                            dq[2] != 0.0f ? 1.0f / dq[2] : 0.0f};
      int nextCheck = 0;
      const float ratio = s.opacityRatio;
      const bool correct = std::fabs(ratio - 1.0f) > 1e-6f;
      const float toEye[3] = {-s.direction.x, -s.direction.y, -s.direction.z};
      float C0 = 0, C1 = 0, C2 = 0, A = 0;
      F4 acc = raycast::splat(0.0f); // pre-integrated ALPHA: (C, A)
      int previousK = -2;
      float previous = 0.0f; // table position of sample previousK
      for (int k = 0; k < s.count; ++k) {
        // Inside the box by construction (the segment is); rounding stays well within the two
        // padding voxels, so no clamping.
        const float kf = static_cast<float>(k);
        const float qx = q0[0] + kf * dq[0];
        const float qy = q0[1] + kf * dq[1];
        const float qz = q0[2] + kf * dq[2];
        if (skip && k >= nextCheck) {
          // Box coordinates in voxels, then the cell.
          const float b[3] = {qx - qmin, qy - qmin, qz - qmin};
          int c[3];
          for (int a = 0; a < 3; ++a)
            c[a] = std::clamp(static_cast<int>(b[a] * invCell), 0, counts[static_cast<std::size_t>(a)] - 1);
          const int empty = distance[(static_cast<std::ptrdiff_t>(c[2]) * counts[1] + c[1]) * counts[0] + c[0]];
          // An empty cell: the block of cells [c - (d - 1), c + d) is empty, leave it. A visible
          // cell: sample it without further look-ups up to its far face. Either way the steps to
          // that face along the ray give the next sample to look at.
          const int below = empty ? empty - 1 : 0, above = empty ? empty : 1;
          float steps = 1e30f;
          for (int a = 0; a < 3; ++a) {
            if (dq[a] > 0.0f) steps = std::min(steps, (static_cast<float>((c[a] + above) * kCellSize) - b[a]) * idq[a]);
            else if (dq[a] < 0.0f) steps = std::min(steps, (static_cast<float>((c[a] - below) * kCellSize) - b[a]) * idq[a]);
          }
          const int jump = static_cast<int>(std::min(std::ceil(steps), 1e9f));
          if (empty) {
            if (jump > 1) k += jump - 1;
            continue;
          }
          nextCheck = k + std::max(jump, 1);
        }
        ++taken;
        const float value = trilinear(vol, sy, sz, qx, qy, qz);
        if (pre) {
          const float back = mapScale * value + mapOffset;
          float front = back;
          if (k > 0 && previousK == k - 1) {
            front = previous;
          } else if (k > 0) {
            // After a leap: the sample before, exactly as the lattice has it.
            const float kb = static_cast<float>(k - 1);
            front = mapScale * trilinear(vol, sy, sz, q0[0] + kb * dq[0], q0[1] + kb * dq[1], q0[2] + kb * dq[2]) + mapOffset;
          }
          previousK = k;
          previous = back;
          const float gx = std::clamp((front - gridMin) * gridScale, 0.0f, gridLast);
          const float gy = std::clamp((back - gridMin) * gridScale, 0.0f, gridLast);
          const int ix = std::min(static_cast<int>(gx), gridSize - 2), iy = std::min(static_cast<int>(gy), gridSize - 2);
          const float fx = gx - static_cast<float>(ix), fy = gy - static_cast<float>(iy);
          const std::uint16_t* cell = quads + quadRow * iy + 16 * ix;
          // The bilinear lookup of the means (E_r, E_g, E_b, S), all four at once.
          F4 a0, a1, b0, b1;
          raycast::loadHalves(cell, a0, a1);
          raycast::loadHalves(cell + 8, b0, b1);
          const F4 vfx = raycast::splat(fx);
          const F4 lo = a0 + (a1 - a0) * vfx, hi = b0 + (b1 - b0) * vfx;
          const F4 m = lo + (hi - lo) * raycast::splat(fy);
          const float extinction = raycast::lane3(m);
          if (!(extinction > 0.0f)) continue;
          // core/PreIntegratedTable.h slabFromMeans, in float: rgb = min(E weight, alpha).
          const float tau = extinction * ratio;
          const float ac = raycast::opacityFromDepth(tau);
          const float weight = tau > 1e-12f ? ac / extinction : ratio;
          float slab[4];
          raycast::store4(slab, raycast::min4(m * raycast::splat(weight), raycast::splat(ac)));
          slab[3] = ac;
          if (shade) {
            float light = 1.0f, spec = 0.0f;
            if (lighting(qx, qy, qz, toEye, light, spec)) {
              for (int c = 0; c < 3; ++c) slab[c] = std::min(ac, slab[c] * light + spec * ac);
            }
          }
          // Front to back: (C, A) += (1 - A) slab.
          acc = acc + raycast::splat(1.0f - A) * raycast::load4(slab);
          A = raycast::lane3(acc);
          if (A >= threshold) break;
          continue;
        }
        const float xl = std::clamp(mapScale * value + mapOffset, 0.0f, lutLast);
        const int i = static_cast<int>(xl);
        const float f = xl - static_cast<float>(i);
        const float* e = lut + 4 * i;
        const float a = e[3] + (e[7] - e[3]) * f;
        if (alpha && a <= 0.0f) continue; // most samples: no colour needed
        float r = e[0] + (e[4] - e[0]) * f, g = e[1] + (e[5] - e[1]) * f, bl = e[2] + (e[6] - e[2]) * f;
        if (alpha) {
          float light = 1.0f, spec = 0.0f;
          if (shade && lighting(qx, qy, qz, toEye, light, spec)) {
            r = std::min(1.0f, r * light + spec);
            g = std::min(1.0f, g * light + spec);
            bl = std::min(1.0f, bl * light + spec);
          }
          const float ac = !correct ? a : (a >= 1.0f ? 1.0f : 1.0f - std::exp2(ratio * std::log2(1.0f - a)));
          const float t = (1.0f - A) * ac;
          C0 += t * r;
          C1 += t * g;
          C2 += t * bl;
          A += t;
          if (A >= threshold) break;
        } else if (mip) {
          C0 = std::max(C0, r * a);
          C1 = std::max(C1, g * a);
          C2 = std::max(C2, bl * a);
          A = std::max(A, a);
        } else {
          C0 += r * a * s.aipWeight;
          C1 += g * a * s.aipWeight;
          C2 += bl * a * s.aipWeight;
          A += a * s.aipWeight;
        }
      }
      if (pre) {
        float c[4];
        raycast::store4(c, acc);
        C0 = c[0], C1 = c[1], C2 = c[2], A = c[3];
      }
      std::uint8_t* o = rgba + (static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) + static_cast<std::size_t>(x)) * 4;
      o[0] = toByte(C0);
      o[1] = toByte(C1);
      o[2] = toByte(C2);
      o[3] = toByte(A);
    }
  }
  samples = taken;
}

std::vector<std::uint8_t> overBackground(const std::vector<std::uint8_t>& rgba, Rgb background) {
  std::vector<std::uint8_t> rgb(rgba.size() / 4 * 3);
  const float bg[3] = {background.r, background.g, background.b};
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i) {
    const float rest = 1.0f - static_cast<float>(rgba[4 * i + 3]) / 255.0f;
    for (int c = 0; c < 3; ++c) {
      const float v = static_cast<float>(rgba[4 * i + static_cast<std::size_t>(c)]) / 255.0f + rest * bg[c];
      rgb[3 * i + static_cast<std::size_t>(c)] = toByte(std::max(v, 0.0f));
    }
  }
  return rgb;
}

} // namespace shapetf
