#include <ShapeTF/core/TfCommandEffect.h>

#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf {
namespace {

constexpr double kLimitTolerance = 1e-6; // a limit counts as reached beyond float rounding

std::string formatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// Each edit works in double on the four points and writes them back as floats.
struct Points {
  double ll, ul, ur, lr;
  explicit Points(const Trapezoid& t) : ll(t.lowerLeft), ul(t.upperLeft), ur(t.upperRight), lr(t.lowerRight) {}
  void store(Trapezoid& t) const {
    t.lowerLeft = static_cast<float>(ll);
    t.upperLeft = static_cast<float>(ul);
    t.upperRight = static_cast<float>(ur);
    t.lowerRight = static_cast<float>(lr);
  }
};

class Editor {
public:
  Editor(Trapezoid& t, const std::string& label, double range, std::vector<std::string>& notes)
      : t_(t), label_(label), range_(range), notes_(notes) {}

  void opacity(bool more, double f) {
    const double h = t_.height;
    const double next = more ? h + f * (1.0 - h) : h * (1.0 - f);
    if (more && h >= 1.0) note("already fully opaque");
    if (!more && h <= 0.0) note("already fully transparent");
    t_.height = static_cast<float>(std::clamp(next, 0.0, 1.0));
  }

  // Slope widths: relative (f, growing or not) or absolute (d in normalized units).
  void slopes(bool sharpen, double f, double d) {
    Points p(t_);
    auto width = [&](double w) {
      if (d > 0.0) return sharpen ? w - d : w + d;
      return sharpen ? w * (1.0 - f) : w * (1.0 + f);
    };
    double left = width(p.ul - p.ll);
    if (left < 0.0) left = 0.0, note("left slope reached zero width (a step)");
    p.ll = p.ul - left;
    if (p.ll < 0.0) p.ll = 0.0, note("lowerLeft stopped at the start of the data range");
    if (!t_.isSimple) {
      double right = width(p.lr - p.ur);
      if (right < 0.0) right = 0.0, note("right slope reached zero width (a step)");
      p.lr = p.ur + right;
      if (p.lr > 1.0) p.lr = 1.0, note("lowerRight stopped at the end of the data range");
    }
    if (d <= 0.0 && !sharpen && p.ul - p.ll == 0.0 && (t_.isSimple || p.lr - p.ur == 0.0))
      note("its slopes have zero width, which a percentage does not change (give an amount in HU)");
    p.store(t_);
  }

  // Scales the points about the window's centre (a ramp: about 1).
  void window(bool widen, double f, double d) {
    Points p(t_);
    const double centre = t_.isSimple ? 1.0 : 0.5 * (p.ll + p.lr);
    const double w = p.lr - p.ll;
    double s = 1.0;
    if (d > 0.0) {
      if (w <= 0.0) return note("its window has zero width and cannot be scaled");
      s = widen ? (w + d) / w : std::max(0.0, (w - d) / w);
      if (!widen && s == 0.0) note("window shrank to zero width");
    } else {
      s = widen ? 1.0 + f : 1.0 - f;
    }
    if (widen) {
      // The largest s that keeps lowerLeft >= 0 and lowerRight <= 1.
      double limit = s;
      if (centre - p.ll > 0.0) limit = std::min(limit, centre / (centre - p.ll));
      if (!t_.isSimple && p.lr - centre > 0.0) limit = std::min(limit, (1.0 - centre) / (p.lr - centre));
      if (limit < s - kLimitTolerance) note("widening stopped at the data range (factor " + formatNumber(limit) + " of " + formatNumber(s) + ")");
      s = std::min(s, limit);
    }
    auto scale = [&](double x) { return centre + (x - centre) * s; };
    p.ll = std::max(0.0, scale(p.ll));
    p.ul = scale(p.ul);
    if (!t_.isSimple) {
      p.ur = scale(p.ur);
      p.lr = std::min(1.0, scale(p.lr));
    }
    p.store(t_);
  }

  void shift(double delta) {
    Points p(t_);
    double limit = delta;
    if (delta < 0.0) limit = std::max(delta, -p.ll);
    else limit = std::min(delta, (t_.isSimple ? 1.0 - p.ul : 1.0 - p.lr));
    if (std::abs(limit) < std::abs(delta) - kLimitTolerance)
      note("shift stopped at the " + std::string(delta < 0 ? "start" : "end") + " of the data range after " +
           formatNumber(std::abs(limit) * range_) + " of " + formatNumber(std::abs(delta) * range_) + " HU");
    p.ll += limit;
    p.ul += limit;
    if (!t_.isSimple) {
      p.ur += limit;
      p.lr += limit;
    }
    p.store(t_);
  }

  void note(const std::string& s) { notes_.push_back(label_ + ": " + s); }

private:
  Trapezoid& t_;
  std::string label_;
  double range_;
  std::vector<std::string>& notes_;
};

std::string listTissues(const TransferFunction& tf) {
  std::string out;
  for (const auto& n : tissueNames(tf)) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none are named" : out;
}

} // namespace

double relativeAmount(const TfAmount& a) {
  switch (a.kind) {
  case TfAmountKind::Default: return 0.25;
  case TfAmountKind::Slightly: return 0.10;
  case TfAmountKind::ALittle: return 0.20;
  case TfAmountKind::Much: return 0.50;
  case TfAmountKind::Percent: return a.value / 100.0;
  case TfAmountKind::DataUnits: return 0.0;
  }
  return 0.0;
}

double shiftAmount(const TfAmount& a) {
  switch (a.kind) {
  case TfAmountKind::Default: return 50.0;
  case TfAmountKind::Slightly: return 10.0;
  case TfAmountKind::ALittle: return 20.0;
  case TfAmountKind::Much: return 100.0;
  case TfAmountKind::Percent: return 0.0;
  case TfAmountKind::DataUnits: return a.value;
  }
  return 0.0;
}

TfCommandResult applyTfCommand(const TransferFunction& tf, const TfCommand& c, const TransferFunction* resetTarget) {
  TfCommandResult r;
  r.tf = tf;
  const std::string what = describeTfCommand(c);
  if (c.allTissues) {
    for (size_t i = 0; i < tf.trapezoids.size(); ++i) r.changed.push_back(static_cast<int>(i));
    if (r.changed.empty()) return r.message = what + ": the TF has no trapezoids", r;
  } else {
    r.changed = trapezoidsOfTissue(tf, c.tissue);
    if (r.changed.empty())
      return r.message = what + ": no trapezoid of the TF is " + c.tissue + " (its tissues: " + listTissues(tf) + ")", r;
  }
  if (c.verb == TfVerb::Reset) {
    if (!resetTarget) return r.message = what + ": there is no stored TF or model mean to reset to", r;
    if (resetTarget->trapezoids.size() != tf.trapezoids.size())
      return r.message = what + ": the reset target has " + std::to_string(resetTarget->trapezoids.size()) +
                         " trapezoids, the TF " + std::to_string(tf.trapezoids.size()), r;
  }
  const double range = static_cast<double>(tf.dataMax) - tf.dataMin;
  const double f = relativeAmount(c.amount);
  const double d = c.amount.kind == TfAmountKind::DataUnits ? c.amount.value / range : 0.0;
  for (int index : r.changed) {
    Trapezoid& t = r.tf.trapezoids[index];
    const std::string label = "trapezoid " + std::to_string(index) + (t.tissue.empty() ? "" : " (" + t.tissue + ")");
    Editor e(t, label, range, r.notes);
    switch (c.verb) {
    case TfVerb::Show:
      if (t.active) e.note("already shown");
      t.active = true;
      break;
    case TfVerb::Hide:
      if (!t.active) e.note("already hidden");
      t.active = false;
      break;
    case TfVerb::MoreOpaque: e.opacity(true, f); break;
    case TfVerb::LessOpaque: e.opacity(false, f); break;
    case TfVerb::Sharpen: e.slopes(true, f, d); break;
    case TfVerb::Soften: e.slopes(false, f, d); break;
    case TfVerb::Widen: e.window(true, f, d); break;
    case TfVerb::Narrow: e.window(false, f, d); break;
    case TfVerb::ShiftUp: e.shift(shiftAmount(c.amount) / range); break;
    case TfVerb::ShiftDown: e.shift(-shiftAmount(c.amount) / range); break;
    case TfVerb::Reset: {
      const std::string tissue = t.tissue;
      t = resetTarget->trapezoids[index];
      t.tissue = tissue;
      break;
    }
    }
    // Float rounding of the double results can leave a point a hair outside the order; the
    // repair moves it by at most that rounding (larger changes were limited and noted above).
    if (!isValid(t)) t = repairTrapezoid(t);
  }
  r.ok = true;
  r.message = what + ": " + std::to_string(r.changed.size()) + " trapezoid" + (r.changed.size() == 1 ? "" : "s");
  for (const auto& n : r.notes) r.message += "; " + n;
  return r;
}

} // namespace shapetf
