#include <ShapeTF/core/LutSampler2D.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LutSampler.h>

#include <algorithm>
#include <string>

namespace shapetf {
namespace {

struct Primitive {
  TrapezoidSamples samples;
  std::vector<float> shape; // s(q_g) per gradient entry
};

} // namespace

void sampleLut2D(const TransferFunction2D& tf, int valueEntries, int gradientEntries, Lut2D& out) {
  if (valueEntries < 1 || valueEntries > kMaxLutEntries) {
    throw Error("2D LUT value entries " + std::to_string(valueEntries) + " is outside [1, " +
                std::to_string(kMaxLutEntries) + "]");
  }
  if (gradientEntries < 1 || gradientEntries > kMaxGradientEntries) {
    throw Error("2D LUT gradient entries " + std::to_string(gradientEntries) + " is outside [1, " +
                std::to_string(kMaxGradientEntries) + "]");
  }
  const long long total = static_cast<long long>(valueEntries) * gradientEntries;
  if (total > kMaxLut2DEntries) {
    throw Error("2D LUT of " + std::to_string(valueEntries) + " x " + std::to_string(gradientEntries) + " = " +
                std::to_string(total) + " entries is above the limit of " + std::to_string(kMaxLut2DEntries));
  }
  const int n = valueEntries;
  const int m = gradientEntries;
  out.valueEntries = n;
  out.gradientEntries = m;
  out.colors.resize(static_cast<size_t>(total));
  out.alpha.resize(static_cast<size_t>(total));

  const std::vector<Rgb> global = colorBarTable(tf.globalColors, n);
  std::vector<Primitive> prims;
  for (const Trapezoid2D& raw : tf.primitives) {
    if (!raw.value.active) continue;
    const Trapezoid2D t = isValid(raw) ? raw : repairTrapezoid2D(raw);
    if (!(t.value.height > 0.0f)) continue;
    Primitive p;
    sampleTrapezoid(t.value, n, global, p.samples);
    if (p.samples.begin >= p.samples.end) continue;
    p.shape.resize(m);
    for (int g = 0; g < m; ++g) p.shape[g] = gradientShape(t, gradientBinPosition(g, m));
    prims.push_back(std::move(p));
  }

  std::vector<float> sr(n), sg(n), sb(n), sw(n), ma(n);
  for (int g = 0; g < m; ++g) {
    Rgb* rowColor = out.colors.data() + static_cast<size_t>(g) * n;
    float* rowAlpha = out.alpha.data() + static_cast<size_t>(g) * n;
    if (g > 0) {
      const bool same = std::all_of(prims.begin(), prims.end(),
                                    [g](const Primitive& p) { return p.shape[g] == p.shape[g - 1]; });
      if (same) {
        std::copy(rowColor - n, rowColor, rowColor);
        std::copy(rowAlpha - n, rowAlpha, rowAlpha);
        continue;
      }
    }
    std::fill(sr.begin(), sr.end(), 0.0f);
    std::fill(sg.begin(), sg.end(), 0.0f);
    std::fill(sb.begin(), sb.end(), 0.0f);
    std::fill(sw.begin(), sw.end(), 0.0f);
    std::fill(ma.begin(), ma.end(), 0.0f);
    for (const Primitive& p : prims) {
      const float s = p.shape[g];
      if (!(s > 0.0f)) continue;
      const TrapezoidSamples& ts = p.samples;
      const int count = ts.end - ts.begin;
      // Raw pointers with __restrict so that the loop vectorizes; the arithmetic is sampleLut()'s
      // (a * colour summed per entry), with a scaled by s (exactly a when s = 1).
      float* __restrict r = sr.data() + ts.begin;
      float* __restrict gg = sg.data() + ts.begin;
      float* __restrict b = sb.data() + ts.begin;
      float* __restrict w = sw.data() + ts.begin;
      float* __restrict mx = ma.data() + ts.begin;
      const float* __restrict pa = ts.alpha.data();
      const float* __restrict pr = ts.r.data();
      const float* __restrict pg = ts.g.data();
      const float* __restrict pb = ts.b.data();
      for (int j = 0; j < count; ++j) {
        const float a = pa[j] * s;
        r[j] += a * pr[j];
        gg[j] += a * pg[j];
        b[j] += a * pb[j];
        w[j] += a;
        mx[j] = std::max(mx[j], a);
      }
    }
    for (int i = 0; i < n; ++i) {
      const float weight = sw[i];
      const float inv = weight > 0.0f ? 1.0f / weight : 0.0f;
      rowColor[i] = weight > 0.0f ? Rgb{sr[i] * inv, sg[i] * inv, sb[i] * inv} : global[i];
      rowAlpha[i] = ma[i];
    }
  }
}

Lut2D sampleLut2D(const TransferFunction2D& tf, int gradientEntries) {
  if (tf.bitsUsed < 1 || tf.bitsUsed > 16) {
    throw Error("bitsUsed " + std::to_string(tf.bitsUsed) + " is outside [1, 16]");
  }
  Lut2D lut;
  sampleLut2D(tf, 1 << tf.bitsUsed, gradientEntries, lut);
  return lut;
}

} // namespace shapetf
