#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <string>

namespace shapetf {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Exact chessboard distance transform by two chamfer sweeps over the 26-neighbourhood (all
// weights 1): forward with the 13 neighbours already visited, then backward with the other 13.
// On a copy with one cell of 255 around it, so that no neighbour needs a bounds check (the 4^3
// cells of a 256^3 volume are 262 k; this is most of a TF change's occupancy update).
// `g` is the bordered copy's memory, kept by the caller: a fresh one per TF change cost more in
// page faults than the sweeps (262 k cells of the aneurism).
void chessboardDistance(const std::vector<char>& occupied, const std::array<int, 3>& n, std::vector<std::uint8_t>& d,
                        std::vector<std::uint8_t>& g) {
  if (n[0] <= 0 || n[1] <= 0 || n[2] <= 0) {
    d.clear();
    return;
  }
  const std::ptrdiff_t sx = 1, sy = n[0] + 2, sz = static_cast<std::ptrdiff_t>(n[0] + 2) * (n[1] + 2);
  g.assign(static_cast<std::size_t>(sz) * static_cast<std::size_t>(n[2] + 2), 255);
  auto at = [&](int x, int y, int z) { return (z + 1) * sz + (y + 1) * sy + (x + 1) * sx; };
  // Row by row without a branch per cell (the occupancy is patchy: a branch mispredicted often).
  const std::size_t rowCells = static_cast<std::size_t>(n[0]);
  std::size_t i = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y, i += rowCells) {
      const char* __restrict in = occupied.data() + i;
      std::uint8_t* __restrict out = g.data() + at(0, y, z);
      for (std::size_t x = 0; x < rowCells; ++x) out[x] = in[x] ? 0 : 255;
    }
  // A sweep gives each cell the minimum of itself and of its 13 neighbours before it (in the
  // sweep's order) plus 1. Twelve of them lie in four rows already swept (three cells each of
  // the rows y - 1, y, y + 1 of the previous slice and of the previous row): their minimum is
  // taken for the whole row at once (loops without dependencies, which the compiler vectorizes);
  // the thirteenth, the previous cell of the same row, follows in a scan along the row. The same
  // distances as cell by cell, about 3x sooner (the aneurism's 262 k cells: about 3.3 -> 1.2 ms).
  std::vector<std::uint8_t> lanes(static_cast<std::size_t>(n[0]) + 2), window(static_cast<std::size_t>(n[0]));
  auto sweep = [&](int dir) {
    for (int zz = 0; zz < n[2]; ++zz)
      for (int yy = 0; yy < n[1]; ++yy) {
        const int z = dir > 0 ? zz : n[2] - 1 - zz, y = dir > 0 ? yy : n[1] - 1 - yy;
        // Rows from cell x = -1 on (the border), n[0] + 2 cells.
        std::uint8_t* row = g.data() + at(-1, y, z);
        const std::uint8_t* __restrict r0 = row - dir * sz - sy;
        const std::uint8_t* __restrict r1 = row - dir * sz;
        const std::uint8_t* __restrict r2 = row - dir * sz + sy;
        const std::uint8_t* __restrict r3 = row - dir * sy;
        std::uint8_t* __restrict l = lanes.data();
        const int width = n[0] + 2;
        for (int x = 0; x < width; ++x) l[x] = std::min(std::min(r0[x], r1[x]), std::min(r2[x], r3[x]));
        std::uint8_t* __restrict w = window.data();
        for (int x = 0; x < n[0]; ++x) {
          const std::uint8_t m = std::min(std::min(l[x], l[x + 1]), l[x + 2]);
          w[x] = static_cast<std::uint8_t>(m + (m < 255 ? 1 : 0));
        }
        std::uint8_t* cells = row + 1;
        for (int x = 0; x < n[0]; ++x) cells[x] = std::min(cells[x], w[x]);
        // The previous cell along the sweep (a zero stays zero; a cell is at most 255, so the
        // minimum never exceeds it), carried in a register: a load of the cell just stored would
        // wait for the store, and a compare-and-branch per cell mispredicted.
        int previous = dir > 0 ? cells[0] : cells[n[0] - 1];
        if (dir > 0) {
          for (int x = 1; x < n[0]; ++x) {
            const int candidate = previous + 1, cell = cells[x];
            previous = cell < candidate ? cell : candidate;
            cells[x] = static_cast<std::uint8_t>(previous);
          }
        } else {
          for (int x = n[0] - 2; x >= 0; --x) {
            const int candidate = previous + 1, cell = cells[x];
            previous = cell < candidate ? cell : candidate;
            cells[x] = static_cast<std::uint8_t>(previous);
          }
        }
      }
  };
  sweep(1);
  sweep(-1);
  d.resize(occupied.size());
  i = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y, i += rowCells) std::copy_n(g.data() + at(0, y, z), rowCells, d.data() + i);
}

} // namespace

RayCaster::RayCaster(int threads) : pool_(threads) {}
RayCaster::~RayCaster() = default;

void RayCaster::setCellSize(int edge) {
  if (edge < 0 || edge > 16) throw Error("RayCaster cell size " + std::to_string(edge) + ": expected 0 (automatic) or 1 to 16 voxels");
  if (edge == cellSizeSetting_) return;
  cellSizeSetting_ = edge;
  if (!volume_) return;
  std::shared_ptr<const Volume> volume = std::move(volume_);
  volume_.reset();
  setVolume(volume, volumeRevision_);
}

int RayCaster::cellSizeFor(const std::array<int, 3>& dims) {
  std::size_t fine = 1;
  for (const int d : dims) fine *= static_cast<std::size_t>((std::max(d, 0) + kFineCellSize - 1) / kFineCellSize);
  return fine <= kMaxFineCells ? kFineCellSize : kCellSize;
}

void RayCaster::setVolume(std::shared_ptr<const Volume> volume, std::uint64_t revision) {
  if (volume == volume_ && revision == volumeRevision_) return;
  const auto start = Clock::now();
  volume_ = std::move(volume);
  volumeRevision_ = revision;
  padded_.clear();
  padded8_.clear();
  paddedDims_ = {{0, 0, 0}};
  cells_ = BrickGrid();
  cellSize_ = kCellSize;
  storedMin_ = storedMax_ = 0.0;
  tableReady_ = false;
  gradients_.clear();
  gradients_.shrink_to_fit();
  gradientsTried_ = false;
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
    cellSize_ = cellSizeSetting_ > 0 ? cellSizeSetting_ : cellSizeFor(volume_->dims);
    cells_ = BrickGrid(*volume_, cellSize_);
    // The values present, from the cells' ranges, for the pre-integrated table's span.
    storedMin_ = cells_.lowestValue();
    storedMax_ = cells_.highestValue();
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
  dropTables();
  lut_.clear();
  occupied_.clear();
  distance_.clear();
  entries_ = OpacityRangeQuery(Classification{});
  statistics_.occupiedCells = 0;
  if (!table_ || table_->empty() || !volume_ || volume_->empty()) return;
  const auto start = Clock::now();
  lut_.assign(table_->rgba.begin(), table_->rgba.end());
  lut_.insert(lut_.end(), table_->rgba.end() - 4, table_->rgba.end());
  map_ = lutIndexMap(*table_, *volume_);
  entries_ = OpacityRangeQuery(*table_);
  cells_.visibility(*table_, *volume_, occupied_, &pool_);
  // The distance transform and the super-blocks side by side: both read only the visibility.
  // A job must not throw (ThreadPool::run), so an exception (bad_alloc) is carried out of it.
  std::exception_ptr failure[2];
  const Box box = volumeBox(*volume_);
  const Vec3 spacing{volume_->spacing[0], volume_->spacing[1], volume_->spacing[2]};
  pool_.run(2, [&](int job) {
    try {
      if (job == 0)
        chessboardDistance(occupied_, cells_.counts(), distance_, distanceScratch_);
      else
        bounds_.setOccupancy(cells_.counts(), occupied_, cellSize_, box, spacing);
    } catch (...) {
      failure[job] = std::current_exception();
    }
  });
  for (const std::exception_ptr& f : failure)
    if (f) std::rethrow_exception(f);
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
  const PositionRange range = storedValuePositions(*table_, *volume_, storedMin_, storedMax_);
  const int size = PreIntegratedTable::chooseSize(range.max - range.min, quality);
  if (preReady_ && size == preSize_) return pre_;
  const auto start = Clock::now();
  dropTables();
  pre_ = PreIntegratedTable(*table_, range.min, range.max, size, &pool_, std::move(spareGrid_));
  preReady_ = true;
  preSize_ = size;
  statistics_.preIntegrationSeconds = since(start);
  statistics_.preIntegratedSize = pre_.size();
  ++statistics_.preIntegrations;
  return pre_;
}

void RayCaster::dropTables() {
  preReady_ = false;
  if (!pre_.empty()) spareGrid_ = pre_.releaseGrid();
  pre_ = PreIntegratedTable();
  quads_.clear(); // keeps its memory; built by render() where a ray needs the unfolded grid
  for (FoldedSlabs& f : folded_) spareHalves_.push_back(std::move(f.halves));
  folded_.clear();
}

void RayCaster::buildGradients() {
  gradientsTried_ = true;
  gradients_.clear();
  const auto start = Clock::now();
  const auto [lo, hi] = std::minmax_element(volume_->voxels.begin(), volume_->voxels.end());
  if (*hi - *lo > 32767) return;
  const std::ptrdiff_t nx = paddedDims_[0], ny = paddedDims_[1], nz = paddedDims_[2];
  const std::ptrdiff_t sy = nx, sz = nx * ny;
  gradients_.assign(4 * static_cast<std::size_t>(sz * nz), 0);
  // Every voxel but the outermost layer of the padding (which no fetch reads).
  auto slice = [&](const auto* v, std::ptrdiff_t z) {
    for (std::ptrdiff_t y = 1; y + 1 < ny; ++y) {
      std::ptrdiff_t i = z * sz + y * sy + 1;
      std::int16_t* g = gradients_.data() + 4 * i;
      for (std::ptrdiff_t x = 1; x + 1 < nx; ++x, ++i, g += 4) {
        g[0] = static_cast<std::int16_t>(static_cast<int>(v[i + 1]) - static_cast<int>(v[i - 1]));
        g[1] = static_cast<std::int16_t>(static_cast<int>(v[i + sy]) - static_cast<int>(v[i - sy]));
        g[2] = static_cast<std::int16_t>(static_cast<int>(v[i + sz]) - static_cast<int>(v[i - sz]));
      }
    }
  };
  pool_.run(static_cast<int>(nz - 2), [&](int z) {
    if (!padded8_.empty()) slice(padded8_.data(), z + 1);
    else slice(padded_.data(), z + 1);
  });
  statistics_.gradientSeconds = since(start);
  ++statistics_.gradientBuilds;
}

void RayCaster::render(const RayCastView& view, const RayCastParameters& p, std::vector<std::uint8_t>& rgba) {
  const auto start = Clock::now();
  const int w = std::max(0, view.width), h = std::max(0, view.height);
  rgba.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
  if (!tableReady_ || w == 0 || h == 0 || !(p.sampleDistance > 0.0f)) return;
  frameFolded_ = nullptr;
  subStepFolded_ = nullptr;
  if (p.mode == CompositingMode::Alpha && p.classification == ClassificationMode::PreIntegrated) {
    preIntegratedTable(p.preIntegrationQuality);
    // Rays along the view axis step sampleDistance voxels: every ray of an orthographic view
    // (core/RayCastView.cpp), the central ones of a perspective view. The linear loop's
    // edge-refinement sub-steps are 1/K of that. (The cubic loop looks up pre_ itself.)
    const int subSteps = p.interpolation != Interpolation::Cubic ? edgeRefinementSteps(p, table_->size()).steps : 1;
    if (fold_) {
      const float whole = p.sampleDistance, part = p.sampleDistance / static_cast<float>(subSteps);
      const float lengths[2] = {whole, part};
      buildFoldedSlabs(lengths, subSteps > 1 ? 2 : 1);
      // Looked up only now: a build moves the cache's entries.
      frameFolded_ = cachedFoldedSlabs(whole);
      subStepFolded_ = subSteps > 1 ? cachedFoldedSlabs(part) : nullptr;
    }
    // The unfolded grid only for rays of other lengths: not folding, or a perspective view (an
    // orthographic one is affine: all rays parallel, all of one length). So an orthographic TF
    // change builds one half-float grid per length in use (two with refinement).
    const auto& m = view.ndcToObject;
    const bool affine = m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f;
    if (preReady_ && quads_.empty() && (!frameFolded_ || !affine)) {
      const auto quadStart = Clock::now();
      buildQuads();
      statistics_.preIntegrationSeconds += since(quadStart);
    }
  }
  if (p.mode == CompositingMode::Alpha && p.shading.enabled && !gradientsTried_) buildGradients();
  // The packets' first and last planes per block of pixels (core/RayCasterPackets.cpp).
  boundsReady_ = false;
  statistics_.boundsSeconds = 0.0;
  if (useBounds_ && p.mode == CompositingMode::Alpha && p.classification == ClassificationMode::PreIntegrated && preReady_ &&
      p.skipEmptySpace && p.interpolation != Interpolation::Cubic) {
    const auto boundsStart = Clock::now();
    const float voxel = std::min(volume_->spacing[0], std::min(volume_->spacing[1], volume_->spacing[2]));
    boundsReady_ = bounds_.project(view, volumeBox(*volume_), p.sampleDistance * voxel);
    statistics_.boundsSeconds = since(boundsStart);
  }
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

std::vector<std::uint8_t> overBackground(const std::vector<std::uint8_t>& rgba, Rgb background) {
  std::vector<std::uint8_t> rgb(rgba.size() / 4 * 3);
  const float bg[3] = {background.r, background.g, background.b};
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i) {
    const float rest = 1.0f - static_cast<float>(rgba[4 * i + 3]) / 255.0f;
    for (int c = 0; c < 3; ++c) {
      const float v = static_cast<float>(rgba[4 * i + static_cast<std::size_t>(c)]) / 255.0f + rest * bg[c];
      rgb[3 * i + static_cast<std::size_t>(c)] = raycast::toByte(v);
    }
  }
  return rgb;
}

} // namespace shapetf
