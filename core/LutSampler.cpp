#include <ShapeTF/core/LutSampler.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shapetf {
namespace {

// Walks the anchors of a trapezoid's colours with ascending p, so that each entry costs O(1).
class AnchorWalker {
public:
  explicit AnchorWalker(const Trapezoid& t) : anchors_(t.colorAnchors()), colors_(t.colors) {}

  Rgb colorAt(float p) {
    if (p <= anchors_[0]) return colors_[0];
    while (segment_ < Trapezoid::kColorCount && p > anchors_[segment_]) ++segment_;
    if (segment_ >= Trapezoid::kColorCount) return colors_.back();
    const float width = anchors_[segment_] - anchors_[segment_ - 1];
    if (width <= 0.0f) return colors_[segment_];
    return lerp(colors_[segment_ - 1], colors_[segment_], (p - anchors_[segment_ - 1]) / width);
  }

private:
  std::array<float, Trapezoid::kColorCount> anchors_;
  std::array<Rgb, Trapezoid::kColorCount> colors_;
  int segment_ = 1;
};

void fillColorBarTable(const ColorBar& bar, int entries, std::vector<Rgb>& table) {
  table.resize(entries);
  for (int i = 0; i < entries; ++i) table[i] = colorAt(bar, static_cast<float>(i) / entries);
}

} // namespace

void sampleLut(const TransferFunction& tf, int entries, Lut& out) {
  if (entries < 1 || entries > kMaxLutEntries) {
    throw Error("LUT size " + std::to_string(entries) + " is outside [1, " + std::to_string(kMaxLutEntries) + "]");
  }
  const float n = static_cast<float>(entries);
  out.alpha.assign(entries, 0.0f);
  out.colors.assign(entries, Rgb{});
  std::vector<float> weight(entries, 0.0f);

  std::vector<Rgb> globalTable;
  const bool haveGlobal = !tf.globalColors.empty();
  if (haveGlobal) fillColorBarTable(tf.globalColors, entries, globalTable);

  for (const Trapezoid& raw : tf.trapezoids) {
    if (!raw.active) continue;
    const Trapezoid t = isValid(raw) ? raw : repairTrapezoid(raw);
    if (t.height <= 0.0f) continue;
    // One entry of margin each side: trapezoidAlpha() decides at the borders.
    const int first = std::max(0, static_cast<int>(std::floor(t.lowerLeft * n)) - 1);
    const int last = std::min(entries - 1, static_cast<int>(std::ceil(t.lowerRight * n)) + 1);
    AnchorWalker walker(t);
    for (int i = first; i <= last; ++i) {
      const float p = static_cast<float>(i) / n;
      const float a = trapezoidAlpha(t, p);
      if (a <= 0.0f) continue;
      const Rgb c = t.useGlobalColors ? (haveGlobal ? globalTable[i] : Rgb{}) : walker.colorAt(p);
      Rgb& sum = out.colors[i];
      sum.r += a * c.r;
      sum.g += a * c.g;
      sum.b += a * c.b;
      weight[i] += a;
      out.alpha[i] = std::max(out.alpha[i], a);
    }
  }

  for (int i = 0; i < entries; ++i) {
    if (weight[i] > 0.0f) {
      const float inv = 1.0f / weight[i];
      out.colors[i] = {out.colors[i].r * inv, out.colors[i].g * inv, out.colors[i].b * inv};
    } else {
      out.colors[i] = haveGlobal ? globalTable[i] : Rgb{};
    }
  }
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
