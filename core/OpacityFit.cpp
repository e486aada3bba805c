#include <ShapeTF/core/OpacityFit.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace shapetf {
namespace {

constexpr double kExactTolerance = 1e-6;

struct Knot {
  double x, g;
};

// A primitive in double precision: the fit is exact in double, the float Trapezoid comes last.
struct Edges {
  double ll, ul, ur, lr, h;
  bool ramp;
  double at(double p) const {
    if (p < ll || p > lr) return 0.0;
    if (p < ul) return h * (p - ll) / (ul - ll);
    if (p <= ur) return h;
    return h * (lr - p) / (lr - ur);
  }
  Trapezoid toTrapezoid() const {
    Trapezoid t;
    t.lowerLeft = static_cast<float>(ll);
    t.upperLeft = static_cast<float>(ul);
    t.upperRight = static_cast<float>(ur);
    t.lowerRight = static_cast<float>(lr);
    t.height = static_cast<float>(h);
    t.isSimple = ramp;
    t.useGlobalColors = true;
    return t;
  }
};

struct Candidate {
  Edges e;
};

// The knots of g = f + tol on [0, 1], with f's constant ends made explicit.
std::vector<Knot> knotsOf(const std::vector<double>& x, const std::vector<double>& y, double tol) {
  std::vector<Knot> k;
  if (x.front() > 0.0) k.push_back({0.0, y.front() + tol});
  for (size_t i = 0; i < x.size(); ++i) k.push_back({x[i], y[i] + tol});
  if (x.back() < 1.0) k.push_back({1.0, y.back() + tol});
  return k;
}

// Connected pieces [c0, c1] of {g >= h}.
std::vector<std::pair<double, double>> piecesAbove(const std::vector<Knot>& k, double h) {
  std::vector<std::pair<double, double>> out;
  bool inside = k[0].g >= h;
  double start = 0.0;
  for (size_t i = 1; i < k.size(); ++i) {
    const Knot& a = k[i - 1];
    const Knot& b = k[i];
    if (!inside && b.g >= h) {
      start = a.x == b.x ? b.x : a.x + (h - a.g) / (b.g - a.g) * (b.x - a.x);
      inside = true;
    } else if (inside && b.g < h) {
      const double end = a.x == b.x ? a.x : a.x + (a.g - h) / (a.g - b.g) * (b.x - a.x);
      out.emplace_back(start, end);
      inside = false;
    }
  }
  if (inside) out.emplace_back(start, 1.0);
  return out;
}

// The maximal primitive of height h whose plateau is [c0, c1] and which stays under g.
Edges maximalPrimitive(const std::vector<Knot>& k, double h, double c0, double c1) {
  double ll = 0.0;
  double lr = 1.0;
  for (const Knot& q : k) {
    if (q.g >= h) continue;
    // A knot at c0 itself below h is the low side of a step (two points at one position).
    if (q.x <= c0) ll = std::max(ll, (h * q.x - q.g * c0) / (h - q.g));
    if (q.x >= c1) lr = std::min(lr, (h * q.x - q.g * c1) / (h - q.g));
  }
  Edges e{};
  e.h = h;
  e.ul = std::clamp(c0, 0.0, 1.0);
  e.ll = c0 <= 0.0 ? 0.0 : std::clamp(ll, 0.0, e.ul);
  e.ramp = c1 >= 1.0;
  e.ur = e.ramp ? 1.0 : std::clamp(c1, e.ul, 1.0);
  e.lr = e.ramp ? 1.0 : std::clamp(lr, e.ur, 1.0);
  return e;
}

std::vector<double> levels(const std::vector<double>& y, double tol, bool withSteps) {
  std::vector<double> h;
  for (double v : y) {
    h.push_back(v);
    h.push_back(v + tol);
  }
  if (withSteps) {
    for (double v = tol; v < 1.0; v += tol / 2.0) h.push_back(v);
  }
  std::vector<double> out;
  for (double v : h) {
    v = std::min(v, 1.0);
    if (v > tol) out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

using Bits = std::vector<std::uint64_t>;

bool test(const Bits& b, size_t i) { return (b[i >> 6] >> (i & 63)) & 1u; }

// A lower bound on any cover from `covers`: grid positions no two of which one candidate covers
// (each needs a primitive of its own), picked greedily, the least covered first.
int independentPositions(const std::vector<Bits>& covers, size_t n) {
  const size_t words = (covers.size() + 63) / 64;
  std::vector<Bits> by(n, Bits(words, 0));
  std::vector<size_t> count(n, 0);
  for (size_t c = 0; c < covers.size(); ++c) {
    for (size_t i = 0; i < n; ++i) {
      if (test(covers[c], i)) {
        by[i][c >> 6] |= std::uint64_t{1} << (c & 63);
        ++count[i];
      }
    }
  }
  std::vector<size_t> order;
  for (size_t i = 0; i < n; ++i)
    if (count[i] > 0) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return count[a] < count[b]; });
  Bits used(words, 0);
  int independent = 0;
  for (size_t i : order) {
    bool free = true;
    for (size_t w = 0; w < words && free; ++w) free = (by[i][w] & used[w]) == 0;
    if (!free) continue;
    ++independent;
    for (size_t w = 0; w < words; ++w) used[w] |= by[i][w];
  }
  return independent;
}

// Two primitives for one: where a single candidate covers every position that only the pair
// covers, it replaces both. One pass over the pairs of `kept`; `covering` (how many kept
// primitives cover each position) stays up to date.
void mergePairs(const std::vector<Bits>& covers, size_t n, std::vector<int>& covering, std::vector<size_t>& kept) {
  const size_t words = (n + 63) / 64;
  Bits only(words);
  for (size_t a = 0; a < kept.size(); ++a) {
    for (size_t b = a + 1; b < kept.size(); ++b) {
      const Bits& A = covers[kept[a]];
      const Bits& B = covers[kept[b]];
      std::fill(only.begin(), only.end(), 0);
      for (size_t i = 0; i < n; ++i) {
        const int own = test(A, i) + test(B, i);
        if (own > 0 && covering[i] == own) only[i >> 6] |= std::uint64_t{1} << (i & 63);
      }
      for (size_t c = 0; c < covers.size(); ++c) {
        bool all = true;
        for (size_t w = 0; w < words && all; ++w) all = (only[w] & ~covers[c][w]) == 0;
        if (!all) continue;
        for (size_t i = 0; i < n; ++i) covering[i] += test(covers[c], i) - test(A, i) - test(B, i);
        kept[a] = c;
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(b));
        b = a; // the new primitive a against every later one again
        break;
      }
    }
  }
}

bool cover(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& grid,
           double tol, bool withSteps, int maxPrimitives, std::vector<Trapezoid>& chosen, int* lowerBound) {
  const auto knots = knotsOf(x, y, tol);
  const size_t n = grid.size();
  const size_t words = (n + 63) / 64;
  std::vector<double> target(n);
  for (size_t i = 0; i < n; ++i) target[i] = piecewiseLinearAt(x, y, grid[i]) - tol;

  // Each candidate as the set of needed grid positions it lifts to f - tol, and how close it
  // comes to f over all of them (the tie-break: the nearer, the smaller the mean error).
  std::vector<Candidate> candidates;
  std::vector<Bits> covers;
  std::vector<double> closeness;
  for (double h : levels(y, tol, withSteps)) {
    for (const auto& [c0, c1] : piecesAbove(knots, h)) {
      Candidate c{maximalPrimitive(knots, h, c0, c1)};
      Bits bits(words, 0);
      double close = 0.0;
      for (size_t i = 0; i < n; ++i) {
        if (target[i] <= 0.0) continue;
        const double a = c.e.at(grid[i]);
        close += std::min(a, target[i] + tol);
        if (a >= target[i]) bits[i >> 6] |= std::uint64_t{1} << (i & 63);
      }
      candidates.push_back(c);
      covers.push_back(std::move(bits));
      closeness.push_back(close);
    }
  }

  Bits open(words, 0);
  size_t remaining = 0;
  for (size_t i = 0; i < n; ++i) {
    if (target[i] > 0.0) {
      open[i >> 6] |= std::uint64_t{1} << (i & 63);
      ++remaining;
    }
  }
  std::vector<size_t> picks;
  while (remaining > 0 && static_cast<int>(picks.size()) < maxPrimitives) {
    size_t best = candidates.size();
    size_t bestCount = 0;
    for (size_t c = 0; c < candidates.size(); ++c) {
      size_t count = 0;
      for (size_t w = 0; w < words; ++w) count += static_cast<size_t>(__builtin_popcountll(covers[c][w] & open[w]));
      if (count > bestCount || (count == bestCount && count > 0 && closeness[c] > closeness[best])) {
        best = c;
        bestCount = count;
      }
    }
    if (best == candidates.size()) break;
    picks.push_back(best);
    for (size_t w = 0; w < words; ++w) open[w] &= ~covers[best][w];
    remaining -= bestCount;
  }

  // Drop primitives whose every needed position another primitive covers too.
  std::vector<int> covering(n, 0);
  for (size_t c : picks)
    for (size_t i = 0; i < n; ++i) covering[i] += test(covers[c], i);
  std::vector<size_t> kept;
  for (size_t k = picks.size(); k-- > 0;) {
    const Bits& b = covers[picks[k]];
    bool redundant = true;
    for (size_t i = 0; i < n && redundant; ++i) redundant = !(test(b, i) && covering[i] == 1);
    if (redundant) {
      for (size_t i = 0; i < n; ++i) covering[i] -= test(b, i);
    } else {
      kept.push_back(picks[k]);
    }
  }
  if (remaining == 0) mergePairs(covers, n, covering, kept);
  chosen.clear();
  for (size_t k = kept.size(); k-- > 0;) chosen.push_back(candidates[kept[k]].e.toTrapezoid());
  if (lowerBound) *lowerBound = independentPositions(covers, n);
  return remaining == 0;
}

} // namespace

double piecewiseLinearAt(const std::vector<double>& x, const std::vector<double>& y, double p) {
  if (x.empty()) return 0.0;
  if (p < x.front()) return y.front();
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), p) - x.begin());
  if (i >= x.size()) return y.back();
  const double w = x[i] - x[i - 1];
  return w > 0.0 ? y[i - 1] + (y[i] - y[i - 1]) * (p - x[i - 1]) / w : y[i - 1];
}

OpacityFitResult fitOpacity(const std::vector<double>& x, const std::vector<double>& y,
                            const OpacityFitOptions& options) {
  if (x.empty() || x.size() != y.size()) {
    throw Error("opacity fit needs as many positions as values and at least one (got " + std::to_string(x.size()) +
                " and " + std::to_string(y.size()) + ")");
  }
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= 0.0 && x[i] <= 1.0) || !(y[i] >= 0.0 && y[i] <= 1.0)) {
      throw Error("opacity point " + std::to_string(i) + " (" + std::to_string(x[i]) + ", " + std::to_string(y[i]) +
                  ") lies outside [0, 1] x [0, 1]");
    }
    if (i > 0 && x[i] < x[i - 1]) throw Error("opacity point " + std::to_string(i) + " lies left of its predecessor");
  }
  if (!(options.tolerance > kExactTolerance && options.tolerance < 0.5)) {
    throw Error("opacity fit tolerance " + std::to_string(options.tolerance) + " is outside (1e-6, 0.5)");
  }
  if (options.maxPrimitives < 1 || options.maxPrimitives > 256) {
    throw Error("opacity fit limit " + std::to_string(options.maxPrimitives) + " is outside [1, 256]");
  }
  if (x.size() > kMaxFitPoints) {
    throw Error("opacity fit of " + std::to_string(x.size()) + " points: at most " + std::to_string(kMaxFitPoints) +
                " are supported");
  }
  if (options.entries < 2 || options.entries > 65536) {
    throw Error("opacity fit grid of " + std::to_string(options.entries) + " entries is outside [2, 65536]");
  }
  std::vector<double> grid;
  for (int i = 0; i < options.entries; ++i) grid.push_back(static_cast<double>(i) / options.entries);
  grid.insert(grid.end(), x.begin(), x.end());

  OpacityFitResult result;
  if (cover(x, y, grid, kExactTolerance, false, options.maxPrimitives, result.primitives, nullptr)) {
    result.exact = result.withinTolerance = true;
    result.lowerBound = static_cast<int>(result.primitives.size());
    return result;
  }
  // A margin for the float rounding of the edges in the LUT (a slope's error is its steepness
  // times about 6e-8), so that the sampled table stays within tolerance.
  const double tol = options.tolerance * 0.95;
  result.withinTolerance = cover(x, y, grid, tol, true, options.maxPrimitives, result.primitives, &result.lowerBound);
  return result;
}

} // namespace shapetf
