#include <ShapeTF/core/TfBreakpoints.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace shapetf {
namespace {

// trapezoidAlpha() in double, with the same comparisons, so that values at edges agree with the LUT.
double alphaAt(const Trapezoid& t, double p) {
  const double ll = t.lowerLeft, ul = t.upperLeft, ur = t.upperRight, lr = t.lowerRight, h = t.height;
  if (p < ll || p > lr) return 0.0;
  if (p < ul) return h * (p - ll) / (ul - ll);
  if (p <= ur) return h;
  return h * (lr - p) / (lr - ur);
}

struct Line {
  double at0, slope; // value = at0 + slope * p
  double operator()(double p) const { return at0 + slope * p; }
};

// The affine piece of t on the open interval (a, b), where t has no edge.
Line pieceOn(const Trapezoid& t, double a, double b) {
  const double m1 = a + (b - a) / 3.0, m2 = a + 2.0 * (b - a) / 3.0;
  const double v1 = alphaAt(t, m1), v2 = alphaAt(t, m2);
  const double slope = (v2 - v1) / (m2 - m1);
  return {v1 - slope * m1, slope};
}

// The upper envelope's line on (a, b) when no two pieces cross inside it.
Line envelopeOn(const std::vector<Trapezoid>& ts, double a, double b) {
  Line best{0.0, 0.0};
  double bestValue = 0.0;
  const double mid = 0.5 * (a + b);
  for (const auto& t : ts) {
    const Line l = pieceOn(t, a, b);
    if (l(mid) > bestValue) {
      best = l;
      bestValue = l(mid);
    }
  }
  return best;
}

double maxAt(const std::vector<Trapezoid>& ts, double p) {
  double v = 0.0;
  for (const auto& t : ts) v = std::max(v, alphaAt(t, p));
  return v;
}

// Half the distance to the neighbouring float in direction `to`: no float lies strictly between.
double halfFloatStep(double p, float to) {
  const float f = static_cast<float>(p);
  return 0.5 * std::fabs(static_cast<double>(std::nextafter(f, to)) - static_cast<double>(f));
}

constexpr double kSame = 1e-12;

} // namespace

std::vector<OpacityBreakpoint> opacityBreakpoints(const TransferFunction& tf) {
  std::vector<Trapezoid> ts;
  for (const auto& raw : tf.trapezoids) {
    if (!raw.active) continue;
    const Trapezoid t = isValid(raw) ? raw : repairTrapezoid(raw);
    if (t.height > 0.0f) ts.push_back(t);
  }
  std::vector<double> edges{0.0, 1.0};
  for (const auto& t : ts) {
    for (float e : {t.lowerLeft, t.upperLeft, t.upperRight, t.lowerRight}) {
      if (e > 0.0f && e < 1.0f) edges.push_back(e);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  // Add the crossings of any two pieces inside each interval between edges.
  std::vector<double> q = edges;
  for (size_t j = 0; j + 1 < edges.size(); ++j) {
    const double a = edges[j], b = edges[j + 1];
    std::vector<Line> lines;
    for (const auto& t : ts) lines.push_back(pieceOn(t, a, b));
    for (size_t u = 0; u < lines.size(); ++u) {
      for (size_t v = u + 1; v < lines.size(); ++v) {
        const double ds = lines[u].slope - lines[v].slope;
        if (ds == 0.0) continue;
        const double x = (lines[v].at0 - lines[u].at0) / ds;
        if (x > a && x < b) q.push_back(x);
      }
    }
  }
  std::sort(q.begin(), q.end());
  q.erase(std::unique(q.begin(), q.end()), q.end());

  std::vector<OpacityBreakpoint> raw;
  for (size_t j = 0; j < q.size(); ++j) {
    const double p = q[j];
    const double value = maxAt(ts, p);
    if (j > 0) {
      const double left = envelopeOn(ts, q[j - 1], p)(p);
      if (value - left > kSame) raw.push_back({p - halfFloatStep(p, -1.0f), left});
    }
    raw.push_back({p, value});
    if (j + 1 < q.size()) {
      const double right = envelopeOn(ts, p, q[j + 1])(p);
      if (value - right > kSame) raw.push_back({p + halfFloatStep(p, 2.0f), right});
    }
  }

  // Drop points on the line through their neighbours (never one half of a step).
  std::vector<OpacityBreakpoint> out;
  for (size_t j = 0; j < raw.size(); ++j) {
    if (!out.empty() && j + 1 < raw.size()) {
      const auto& a = out.back();
      const auto& c = raw[j + 1];
      const double w = c.p - a.p;
      if (w > 0.0) {
        const double onLine = a.alpha + (c.alpha - a.alpha) * (raw[j].p - a.p) / w;
        if (std::fabs(onLine - raw[j].alpha) <= kSame) continue;
      }
    }
    out.push_back(raw[j]);
  }
  return out;
}

std::vector<ColorBreakpoint> colorPolyline(const Lut& lut, double tolerance) {
  const int n = lut.size();
  if (n == 0 || static_cast<int>(lut.colors.size()) != n) throw Error("colour polyline of an empty LUT");
  if (!std::isfinite(tolerance) || tolerance < 0.0) {
    throw Error("colour tolerance " + std::to_string(tolerance) + " is not a finite number >= 0");
  }
  auto channel = [&](int i, int c) {
    const Rgb& v = lut.colors[i];
    return static_cast<double>(c == 0 ? v.r : c == 1 ? v.g : v.b);
  };
  std::vector<int> kept{0};
  int a = 0;
  // The slopes from entry a that pass within tolerance of every entry since a (per channel).
  std::array<double, 3> lo{}, hi{};
  auto reset = [&] {
    lo.fill(-INFINITY);
    hi.fill(INFINITY);
  };
  reset();
  for (int b = a + 1; b < n; ++b) {
    bool fits = true;
    for (int c = 0; c < 3 && fits; ++c) {
      const double s = (channel(b, c) - channel(a, c)) / (b - a);
      fits = s >= lo[c] - 1e-12 && s <= hi[c] + 1e-12;
    }
    if (!fits) {
      a = b - 1;
      kept.push_back(a);
      reset();
    }
    for (int c = 0; c < 3; ++c) {
      const double d = b - a;
      lo[c] = std::max(lo[c], (channel(b, c) - tolerance - channel(a, c)) / d);
      hi[c] = std::min(hi[c], (channel(b, c) + tolerance - channel(a, c)) / d);
    }
  }
  if (kept.back() != n - 1) kept.push_back(n - 1);
  std::vector<ColorBreakpoint> out;
  for (int i : kept) out.push_back({static_cast<double>(i) / n, lut.colors[i]});
  return out;
}

} // namespace shapetf
