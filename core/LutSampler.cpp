#include <ShapeTF/core/LutSampler.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shapetf {
namespace {

// Smallest i with i / n >= a (resp. > a), exact with respect to the float comparisons of
// trapezoidAlpha(): the estimate from a * n is corrected by a step or two.
int firstAtLeast(float a, float n, int entries) {
  int i = std::clamp(static_cast<int>(std::ceil(a * n)), 0, entries);
  while (i > 0 && static_cast<float>(i - 1) / n >= a) --i;
  while (i < entries && static_cast<float>(i) / n < a) ++i;
  return i;
}

int firstAbove(float a, float n, int entries) {
  int i = std::clamp(static_cast<int>(std::floor(a * n)), 0, entries);
  while (i > 0 && static_cast<float>(i - 1) / n > a) --i;
  while (i < entries && static_cast<float>(i) / n <= a) ++i;
  return i;
}

// Per-entry sums in separate arrays, so that the inner loops vectorize.
struct Sums {
  std::vector<float> r, g, b, weight;
  explicit Sums(int n) : r(n, 0.0f), g(n, 0.0f), b(n, 0.0f), weight(n, 0.0f) {}
};

// An affine function of p: value = at0 + slope * (p - p0).
struct Affine {
  float p0 = 0.0f, at0 = 0.0f, slope = 0.0f;
  float operator()(float p) const { return at0 + slope * (p - p0); }
};

Affine through(float pa, float va, float pb, float vb) {
  const float width = pb - pa;
  return {pa, va, width > 0.0f ? (vb - va) / width : 0.0f};
}

// Adds entries [begin, end) of one piece, where opacity and own colour are both affine; `global`
// (the colourbar per entry) replaces the own colour when given.
void addPiece(int begin, int end, float invN, const Affine& alpha, const Affine* rgb, const Rgb* global, Sums& sums,
              std::vector<float>& maxAlpha) {
  float* __restrict sr = sums.r.data();
  float* __restrict sg = sums.g.data();
  float* __restrict sb = sums.b.data();
  float* __restrict sw = sums.weight.data();
  float* __restrict ma = maxAlpha.data();
  if (global) {
    for (int i = begin; i < end; ++i) {
      const float a = std::max(alpha(static_cast<float>(i) * invN), 0.0f);
      sr[i] += a * global[i].r;
      sg[i] += a * global[i].g;
      sb[i] += a * global[i].b;
      sw[i] += a;
      ma[i] = std::max(ma[i], a);
    }
    return;
  }
  for (int i = begin; i < end; ++i) {
    const float p = static_cast<float>(i) * invN;
    const float a = std::max(alpha(p), 0.0f);
    sr[i] += a * rgb[0](p);
    sg[i] += a * rgb[1](p);
    sb[i] += a * rgb[2](p);
    sw[i] += a;
    ma[i] = std::max(ma[i], a);
  }
}

// A trapezoid cut into five pieces on which opacity and own colour are affine: entries
// [bounds[k], bounds[k + 1]) (after the clamping in forEachPiece()) belong to piece k.
struct Pieces {
  int bounds[6];
  Affine alphas[5];
  Affine rgb[5][3];
};

Pieces piecesOf(const Trapezoid& t, int entries) {
  const float n = static_cast<float>(entries);
  const auto x = t.colorAnchors();
  const auto& c = t.colors;
  // Piece boundaries in entry indices: rising [LL, UL) split at the slope's middle, plateau
  // [UL, UR], falling (UR, LR] split at its middle (the comparisons of trapezoidAlpha()).
  Pieces out{{firstAtLeast(t.lowerLeft, n, entries), firstAtLeast(x[1], n, entries),
              firstAtLeast(t.upperLeft, n, entries), firstAbove(t.upperRight, n, entries),
              firstAbove(x[4], n, entries), firstAbove(t.lowerRight, n, entries)},
             {through(t.lowerLeft, 0.0f, t.upperLeft, t.height), through(t.lowerLeft, 0.0f, t.upperLeft, t.height),
              {t.upperLeft, t.height, 0.0f}, through(t.upperRight, t.height, t.lowerRight, 0.0f),
              through(t.upperRight, t.height, t.lowerRight, 0.0f)},
             {}};
  for (int k = 0; k < 5; ++k) {
    out.rgb[k][0] = through(x[k], c[k].r, x[k + 1], c[k + 1].r);
    out.rgb[k][1] = through(x[k], c[k].g, x[k + 1], c[k + 1].g);
    out.rgb[k][2] = through(x[k], c[k].b, x[k + 1], c[k + 1].b);
  }
  return out;
}

// Calls f(k, begin, end) for each non-empty piece k, in order.
template <class F>
void forEachPiece(const Pieces& pieces, F&& f) {
  for (int k = 0; k < 5; ++k) {
    const int begin = std::max(pieces.bounds[k], k > 0 ? pieces.bounds[k - 1] : 0);
    const int end = std::max(begin, pieces.bounds[k + 1]);
    if (begin < end) f(k, begin, end);
  }
}

void addTrapezoid(const Trapezoid& t, int entries, const Rgb* global, Sums& sums, std::vector<float>& maxAlpha) {
  const Pieces pieces = piecesOf(t, entries);
  const float invN = 1.0f / static_cast<float>(entries);
  forEachPiece(pieces, [&](int k, int begin, int end) {
    addPiece(begin, end, invN, pieces.alphas[k], pieces.rgb[k], t.useGlobalColors ? global : nullptr, sums, maxAlpha);
  });
}

// The colourbar at every entry, one affine segment at a time.
void fillColorBarTable(const ColorBar& bar, int entries, std::vector<Rgb>& table) {
  table.assign(entries, Rgb{});
  const size_t count = std::min(bar.positions.size(), bar.colors.size());
  if (count == 0) return;
  const float n = static_cast<float>(entries);
  int i = 0;
  for (; i < entries && static_cast<float>(i) / n < bar.positions[0]; ++i) table[i] = bar.colors[0];
  for (size_t k = 1; k < count; ++k) {
    const Affine r = through(bar.positions[k - 1], bar.colors[k - 1].r, bar.positions[k], bar.colors[k].r);
    const Affine g = through(bar.positions[k - 1], bar.colors[k - 1].g, bar.positions[k], bar.colors[k].g);
    const Affine b = through(bar.positions[k - 1], bar.colors[k - 1].b, bar.positions[k], bar.colors[k].b);
    for (; i < entries; ++i) {
      const float p = static_cast<float>(i) / n;
      if (p >= bar.positions[k]) break;
      table[i] = {r(p), g(p), b(p)};
    }
  }
  for (; i < entries; ++i) table[i] = bar.colors[count - 1];
}

} // namespace

void sampleLut(const TransferFunction& tf, int entries, Lut& out) {
  if (entries < 1 || entries > kMaxLutEntries) {
    throw Error("LUT size " + std::to_string(entries) + " is outside [1, " + std::to_string(kMaxLutEntries) + "]");
  }
  out.alpha.assign(entries, 0.0f);
  out.colors.resize(entries);
  Sums sums(entries);
  std::vector<Rgb> globalTable;
  fillColorBarTable(tf.globalColors, entries, globalTable);

  for (const Trapezoid& raw : tf.trapezoids) {
    if (!raw.active) continue;
    const Trapezoid t = isValid(raw) ? raw : repairTrapezoid(raw);
    if (t.height > 0.0f) addTrapezoid(t, entries, globalTable.data(), sums, out.alpha);
  }

  for (int i = 0; i < entries; ++i) {
    const float w = sums.weight[i];
    const float inv = w > 0.0f ? 1.0f / w : 0.0f;
    out.colors[i] = w > 0.0f ? Rgb{sums.r[i] * inv, sums.g[i] * inv, sums.b[i] * inv} : globalTable[i];
  }
}

void sampleTrapezoid(const Trapezoid& t, int entries, const std::vector<Rgb>& globalTable, TrapezoidSamples& out) {
  if (entries < 1 || entries > kMaxLutEntries) {
    throw Error("LUT size " + std::to_string(entries) + " is outside [1, " + std::to_string(kMaxLutEntries) + "]");
  }
  const bool global = t.useGlobalColors;
  if (global && static_cast<int>(globalTable.size()) != entries) {
    throw Error("colourbar table has " + std::to_string(globalTable.size()) + " entries, the LUT " +
                std::to_string(entries));
  }
  const Pieces pieces = piecesOf(t, entries);
  out.begin = out.end = 0;
  out.alpha.clear();
  out.r.clear();
  out.g.clear();
  out.b.clear();
  if (!(t.height > 0.0f)) return;
  int begin = entries, end = 0;
  forEachPiece(pieces, [&](int, int b, int e) {
    begin = std::min(begin, b);
    end = std::max(end, e);
  });
  if (begin >= end) return;
  out.begin = begin;
  out.end = end;
  out.alpha.assign(end - begin, 0.0f);
  out.r.assign(end - begin, 0.0f);
  out.g.assign(end - begin, 0.0f);
  out.b.assign(end - begin, 0.0f);
  const float invN = 1.0f / static_cast<float>(entries);
  // The same expressions as addPiece(), so that alpha * colour is the term sampleLut() adds.
  forEachPiece(pieces, [&](int k, int b, int e) {
    const Affine& alpha = pieces.alphas[k];
    const Affine* rgb = pieces.rgb[k];
    for (int i = b; i < e; ++i) {
      const float p = static_cast<float>(i) * invN;
      const int j = i - begin;
      out.alpha[j] = std::max(alpha(p), 0.0f);
      out.r[j] = global ? globalTable[i].r : rgb[0](p);
      out.g[j] = global ? globalTable[i].g : rgb[1](p);
      out.b[j] = global ? globalTable[i].b : rgb[2](p);
    }
  });
}

std::vector<Rgb> colorBarTable(const ColorBar& bar, int entries) {
  if (entries < 1 || entries > kMaxLutEntries) {
    throw Error("LUT size " + std::to_string(entries) + " is outside [1, " + std::to_string(kMaxLutEntries) + "]");
  }
  std::vector<Rgb> table;
  fillColorBarTable(bar, entries, table);
  return table;
}

Lut sampleLut(const TransferFunction& tf) {
  if (tf.bitsUsed < 1 || tf.bitsUsed > 16) {
    throw Error("bitsUsed " + std::to_string(tf.bitsUsed) + " is outside [1, 16]");
  }
  Lut lut;
  sampleLut(tf, 1 << tf.bitsUsed, lut);
  return lut;
}

} // namespace shapetf
