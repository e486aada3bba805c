#include <ShapeTF/io/PresetConversion.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TfBreakpoints.h>
#include <ShapeTF/io/PresetValidation.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

double maxChannelError(const Rgb& a, const Rgb& b) {
  return std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b)});
}

// Fills the opacity and colour errors of `report` from the sampled LUT of `tf`.
void measure(const TransferFunction& tf, const VolumePropertyPreset& preset, PresetImportReport& report) {
  Lut lut;
  sampleLut(tf, 1 << tf.bitsUsed, lut);
  const int n = lut.size();
  double sum = 0.0;
  report.maxOpacityError = report.maxColorError = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = tf.dataMin + (static_cast<double>(i) / n) * (static_cast<double>(tf.dataMax) - tf.dataMin);
    const double e = std::fabs(lut.alpha[i] - presetOpacityAt(preset, x));
    sum += e;
    report.maxOpacityError = std::max(report.maxOpacityError, e);
    if (lut.alpha[i] > 0.0f) {
      report.maxColorError = std::max(report.maxColorError, maxChannelError(lut.colors[i], presetColorAt(preset, x)));
    }
  }
  report.meanOpacityError = sum / n;
}

} // namespace

double presetOpacityAt(const VolumePropertyPreset& preset, double x) {
  std::vector<double> xs, ys;
  for (const auto& p : preset.opacity) {
    xs.push_back(p.x);
    ys.push_back(p.alpha);
  }
  return piecewiseLinearAt(xs, ys, x);
}

Rgb presetColorAt(const VolumePropertyPreset& preset, double x) {
  std::vector<double> xs, c[3];
  for (const auto& p : preset.colors) {
    xs.push_back(p.x);
    c[0].push_back(p.r);
    c[1].push_back(p.g);
    c[2].push_back(p.b);
  }
  return {static_cast<float>(piecewiseLinearAt(xs, c[0], x)), static_cast<float>(piecewiseLinearAt(xs, c[1], x)),
          static_cast<float>(piecewiseLinearAt(xs, c[2], x))};
}

PresetImport importPreset(const VolumePropertyPreset& preset, const PresetImportOptions& options) {
  validatePreset(preset, "import");
  const std::string where = "preset \"" + preset.name + "\"";
  if (options.bitsUsed < 1 || options.bitsUsed > 16) {
    throw Error(where + ": bitsUsed " + std::to_string(options.bitsUsed) + " is outside [1, 16]");
  }
  const bool ownRange = !(std::isfinite(options.rangeMin) && std::isfinite(options.rangeMax));
  const double lo = ownRange ? std::min(preset.opacity.front().x, preset.colors.front().x) : options.rangeMin;
  const double hi = ownRange ? std::max(preset.opacity.back().x, preset.colors.back().x) : options.rangeMax;
  if (!(hi > lo)) {
    throw Error(where + (ownRange ? ": every point lies at " + std::to_string(lo) + ", so there is no data range"
                                  : ": data range " + std::to_string(lo) + " .. " + std::to_string(hi) + " is empty"));
  }

  // The model keeps its range in floats: it must fit there and stay an interval.
  constexpr double kLargest = 1e30;
  if (std::fabs(lo) > kLargest || std::fabs(hi) > kLargest || !(static_cast<float>(hi) > static_cast<float>(lo))) {
    throw Error(where + ": data range " + std::to_string(lo) + " .. " + std::to_string(hi) +
                " is too large or too narrow for a TF's float dataRange");
  }
  PresetImport out;
  TransferFunction& tf = out.tf;
  tf.dataMin = static_cast<float>(lo);
  tf.dataMax = static_cast<float>(hi);
  tf.bitsUsed = options.bitsUsed;
  const double width = static_cast<double>(tf.dataMax) - tf.dataMin;

  // The opacity on [0, 1]: the points inside, and the preset's values at both ends of the range.
  std::vector<double> xs{0.0}, ys{presetOpacityAt(preset, tf.dataMin)};
  for (const auto& p : preset.opacity) {
    const double q = (p.x - tf.dataMin) / width;
    if (q <= 0.0 || q >= 1.0) continue;
    xs.push_back(q);
    ys.push_back(p.alpha);
  }
  xs.push_back(1.0);
  ys.push_back(presetOpacityAt(preset, tf.dataMax));
  OpacityFitOptions fit = options.fit;
  fit.entries = 1 << options.bitsUsed;
  const OpacityFitResult result = fitOpacity(xs, ys, fit);
  tf.trapezoids = result.primitives;
  auto addColor = [&](double p, const Rgb& c) {
    tf.globalColors.positions.push_back(static_cast<float>(p));
    tf.globalColors.colors.push_back(c);
  };
  addColor(0.0, presetColorAt(preset, tf.dataMin));
  for (const auto& c : preset.colors) {
    const double q = (c.x - tf.dataMin) / width;
    if (q > 0.0 && q < 1.0) addColor(q, {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)});
  }
  addColor(1.0, presetColorAt(preset, tf.dataMax));

  PresetImportReport& report = out.report;
  report.name = preset.name;
  report.primitives = static_cast<int>(tf.trapezoids.size());
  report.lowerBound = result.lowerBound;
  report.exact = result.exact;
  report.withinTolerance = result.withinTolerance;

  // Per-primitive colours where they reproduce the colour transfer well enough.
  TransferFunction own = tf;
  for (auto& t : own.trapezoids) {
    t.useGlobalColors = false;
    const auto anchors = t.colorAnchors();
    for (int k = 0; k < Trapezoid::kColorCount; ++k) t.colors[k] = presetColorAt(preset, own.toDataValue(anchors[k]));
  }
  PresetImportReport ownReport = report;
  measure(own, preset, ownReport);
  if (!own.trapezoids.empty() && ownReport.maxColorError <= options.colorTolerance) {
    tf = own;
    report = ownReport;
    report.perPrimitiveColors = true;
  } else {
    measure(tf, preset, report);
  }
  // The sampled table has the last word over the fit's own bookkeeping.
  report.withinTolerance = report.withinTolerance && report.maxOpacityError <= options.fit.tolerance;
  report.exact = report.exact && report.maxOpacityError < 1e-4;
  return out;
}

VolumePropertyPreset exportPreset(const TransferFunction& tf, const std::string& name, const PresetShading& shading,
                                  double colorTolerance) {
  if (!std::isfinite(tf.dataMin) || !std::isfinite(tf.dataMax) || !(tf.dataMax > tf.dataMin)) {
    throw Error("TF \"" + name + "\": data range " + std::to_string(tf.dataMin) + " .. " + std::to_string(tf.dataMax) +
                " is not an interval");
  }
  VolumePropertyPreset p;
  p.name = name;
  p.shading = shading;
  const double lo = tf.dataMin;
  const double width = static_cast<double>(tf.dataMax) - lo;
  for (const auto& b : opacityBreakpoints(tf)) p.opacity.push_back({lo + b.p * width, b.alpha});
  Lut lut;
  sampleLut(tf, 1 << std::clamp(tf.bitsUsed, 1, 16), lut);
  for (const auto& c : colorPolyline(lut, colorTolerance)) p.colors.push_back({lo + c.p * width, c.color.r, c.color.g, c.color.b});
  return p;
}

} // namespace shapetf
