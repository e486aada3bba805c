#include <ShapeTF/core/PreIntegratedTable.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace shapetf {

PositionRange storedValuePositions(const Classification& table, const Volume& volume, double storedMin,
                                   double storedMax) {
  const LutIndexMap map = lutIndexMap(table, volume);
  double a = map(storedMin), b = map(storedMax);
  if (!std::isfinite(a) || !std::isfinite(b)) return {};
  if (a > b) std::swap(a, b);
  if (b - a < 1.0) {
    const double c = 0.5 * (a + b);
    a = c - 0.5;
    b = c + 0.5;
  }
  return {a, b};
}

PositionRange storedValuePositions(const Classification& table, const Volume& volume) {
  if (volume.voxels.empty()) return storedValuePositions(table, volume, 0.0, 0.0);
  const auto [lo, hi] = std::minmax_element(volume.voxels.begin(), volume.voxels.end());
  return storedValuePositions(table, volume, *lo, *hi);
}

PreIntegratedTable::PreIntegratedTable(const Classification& table, double positionMin, double positionMax, int size,
                                       ThreadPool* pool, std::vector<float> storage)
    : grid_(std::move(storage)) {
  grid_.clear();
  lutSize_ = table.size();
  if (lutSize_ == 0) return;
  if (!std::isfinite(positionMin) || !std::isfinite(positionMax)) {
    positionMin = 0.0;
    positionMax = 1.0;
  }
  if (positionMin > positionMax) std::swap(positionMin, positionMax);
  if (positionMax - positionMin < 1e-9) {
    positionMin -= 0.5;
    positionMax += 0.5;
  }
  positionMin_ = positionMin;
  positionMax_ = positionMax;
  size_ = std::clamp(size, kMinSize, kMaxSize);

  // Per-entry extinction and emission, and their integrals from entry 0 (exact for linear pieces).
  const double alphaCap = -std::expm1(-kMaxExtinction);
  entries_.resize(4 * static_cast<std::size_t>(lutSize_));
  for (int i = 0; i < lutSize_; ++i) {
    const float* c = &table.rgba[4 * static_cast<std::size_t>(i)];
    const double a = std::clamp(static_cast<double>(c[3]), 0.0, 1.0);
    const double sigma = a >= alphaCap ? kMaxExtinction : -std::log1p(-a);
    double* e = &entries_[4 * static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) e[k] = sigma * std::clamp(static_cast<double>(c[k]), 0.0, 1.0);
    e[3] = sigma;
  }
  prefix_.assign(4 * static_cast<std::size_t>(lutSize_), 0.0);
  for (int i = 1; i < lutSize_; ++i) {
    for (int k = 0; k < 4; ++k) {
      const std::size_t at = 4 * static_cast<std::size_t>(i) + static_cast<std::size_t>(k);
      prefix_[at] = prefix_[at - 4] + 0.5 * (entries_[at - 4] + entries_[at]);
    }
  }

  // The integral-function method: integrals at the grid points once (O(size)), then every
  // entry is a difference quotient (O(size^2)); the table is symmetric by construction.
  const int n = size_;
  const double step = (positionMax_ - positionMin_) / static_cast<double>(n - 1);
  std::vector<double> x(static_cast<std::size_t>(n)), integral(4 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    x[static_cast<std::size_t>(i)] = i == n - 1 ? positionMax_ : positionMin_ + step * i;
    integralAt(x[static_cast<std::size_t>(i)], &integral[4 * static_cast<std::size_t>(i)]);
  }
  grid_.resize(4 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  // Row by row in memory order (a mirrored write per entry would stride through 16 MiB at 1024).
  auto row = [&](int j) {
    const auto uj = static_cast<std::size_t>(j);
    const double* back = &integral[4 * uj];
    float* row = &grid_[4 * uj * static_cast<std::size_t>(n)];
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      float* out = row + 4 * ui;
      if (i == j) {
        double value[4];
        valueAt(x[uj], value);
        for (int k = 0; k < 4; ++k) out[k] = static_cast<float>(value[k]);
        continue;
      }
      const double* front = &integral[4 * ui];
      const double inverse = 1.0 / (x[uj] - x[ui]);
      for (int k = 0; k < 4; ++k) out[k] = static_cast<float>((back[k] - front[k]) * inverse);
    }
  };
  if (pool) {
    pool->run(n, row);
  } else {
    for (int j = 0; j < n; ++j) row(j);
  }
}

std::vector<float> PreIntegratedTable::releaseGrid() {
  std::vector<float> grid = std::move(grid_);
  grid_.clear();
  size_ = 0;
  return grid;
}

void PreIntegratedTable::valueAt(double x, double out[4]) const {
  const int last = lutSize_ - 1;
  if (!(x > 0.0)) x = 0.0;
  const int i = x >= last ? last : static_cast<int>(std::floor(x));
  const int i1 = std::min(i + 1, last);
  const double f = i == last ? 0.0 : x - i;
  for (int k = 0; k < 4; ++k) {
    const double a = entries_[4 * static_cast<std::size_t>(i) + static_cast<std::size_t>(k)];
    const double b = entries_[4 * static_cast<std::size_t>(i1) + static_cast<std::size_t>(k)];
    out[k] = a + (b - a) * f;
  }
}

void PreIntegratedTable::integralAt(double x, double out[4]) const {
  const int last = lutSize_ - 1;
  if (x <= 0.0) {
    for (int k = 0; k < 4; ++k) out[k] = entries_[static_cast<std::size_t>(k)] * x;
    return;
  }
  const int i = x >= last ? last : static_cast<int>(std::floor(x));
  // From entry i to x the quantity is linear: its mean is the value at the midpoint.
  double mid[4];
  valueAt(0.5 * (i + x), mid);
  for (int k = 0; k < 4; ++k) out[k] = prefix_[4 * static_cast<std::size_t>(i) + static_cast<std::size_t>(k)] + mid[k] * (x - i);
}

Rgba PreIntegratedTable::meanExtinction(double front, double back) const {
  if (empty() || !std::isfinite(front) || !std::isfinite(back)) return {};
  double a = std::min(front, back), b = std::max(front, back);
  double out[4];
  const int last = lutSize_ - 1;
  // Linear pieces: (-inf, 0] is piece -1, [i, i + 1] piece i, [last, inf) piece last.
  auto piece = [last](double x) { return x <= 0.0 ? -1 : (x >= last ? last : static_cast<int>(std::floor(x))); };
  const int pa = piece(a), pb = piece(b);
  if (pa == pb || b - a == 0.0) {
    // Within one linear piece the mean is the midpoint value, without cancellation.
    valueAt(0.5 * (a + b), out);
    return {static_cast<float>(out[0]), static_cast<float>(out[1]), static_cast<float>(out[2]), static_cast<float>(out[3])};
  }
  // Local integrals at both ends plus whole entries in between, so that a short slab across an
  // entry boundary keeps its precision.
  const double endA = pa + 1, startB = pb;
  double va[4], vb[4];
  valueAt(0.5 * (a + endA), va);
  valueAt(0.5 * (startB + b), vb);
  for (int k = 0; k < 4; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const double between = prefix_[4 * static_cast<std::size_t>(pb) + uk] - prefix_[4 * static_cast<std::size_t>(pa + 1) + uk];
    out[k] = (va[k] * (endA - a) + between + vb[k] * (b - startB)) / (b - a);
  }
  return {static_cast<float>(out[0]), static_cast<float>(out[1]), static_cast<float>(out[2]), static_cast<float>(out[3])};
}

Rgba PreIntegratedTable::slabFromMeans(const Rgba& m, double ratio) {
  if (!(ratio > 0.0) || !std::isfinite(ratio) || !(m.a > 0.0f)) return {};
  const double tau = static_cast<double>(m.a) * ratio;
  // alpha / S, the weight of the mean emission; tends to ratio as S -> 0.
  const double alpha = -std::expm1(-tau);
  const double weight = tau > 1e-12 ? alpha / m.a : ratio;
  return {static_cast<float>(std::min<double>(m.r * weight, alpha)), static_cast<float>(std::min<double>(m.g * weight, alpha)),
          static_cast<float>(std::min<double>(m.b * weight, alpha)), static_cast<float>(alpha)};
}

Rgba PreIntegratedTable::slab(double front, double back, double ratio) const {
  return slabFromMeans(meanExtinction(front, back), ratio);
}

double PreIntegratedTable::gridCoordinate(double x) const {
  if (empty()) return 0.0;
  const double g = (x - positionMin_) / (positionMax_ - positionMin_) * (size_ - 1);
  return std::isfinite(g) ? std::clamp(g, 0.0, static_cast<double>(size_ - 1)) : 0.0;
}

Rgba PreIntegratedTable::lookup(double front, double back, double ratio) const {
  if (empty()) return {};
  const double gx = gridCoordinate(front), gy = gridCoordinate(back);
  const int x0 = std::min(static_cast<int>(gx), size_ - 2), y0 = std::min(static_cast<int>(gy), size_ - 2);
  const double fx = gx - x0, fy = gy - y0;
  auto at = [this](int i, int j, int k) {
    return static_cast<double>(grid_[4 * (static_cast<std::size_t>(j) * size_ + i) + static_cast<std::size_t>(k)]);
  };
  double m[4];
  for (int k = 0; k < 4; ++k) {
    const double lo = at(x0, y0, k) * (1 - fx) + at(x0 + 1, y0, k) * fx;
    const double hi = at(x0, y0 + 1, k) * (1 - fx) + at(x0 + 1, y0 + 1, k) * fx;
    m[k] = lo * (1 - fy) + hi * fy;
  }
  return slabFromMeans({static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2]), static_cast<float>(m[3])},
                       ratio);
}

std::vector<float> PreIntegratedTable::rgbaForSlab(double ratio) const {
  std::vector<float> out(grid_.size());
  for (std::size_t i = 0; i < grid_.size(); i += 4) {
    const Rgba c = slabFromMeans({grid_[i], grid_[i + 1], grid_[i + 2], grid_[i + 3]}, ratio);
    out[i] = c.r;
    out[i + 1] = c.g;
    out[i + 2] = c.b;
    out[i + 3] = c.a;
  }
  return out;
}

int PreIntegratedTable::chooseSize(double spannedEntries, float quality) {
  const double q = std::isnan(quality) ? 0.5 : std::clamp(static_cast<double>(quality), 0.0, 1.0);
  const int cap = static_cast<int>(std::lround(256.0 * std::pow(4.0, q)));
  if (!std::isfinite(spannedEntries) || spannedEntries > 1e6) return cap;
  const int wanted = static_cast<int>(std::ceil(std::max(spannedEntries, 0.0))) + 1;
  return std::clamp(wanted, 256, cap);
}

} // namespace shapetf
