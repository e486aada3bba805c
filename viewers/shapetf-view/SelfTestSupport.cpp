#include "SelfTestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/io/PresetConversion.h>

#include <QApplication>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shapetf::view {

void Checks::operator()(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  std::fflush(stdout);
  if (!ok) ++failed;
}

double meanDifference(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull()) return -1.0;
  double sum = 0.0;
  long count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width() / 2; ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
      count += 3;
    }
  }
  return count ? sum / double(count) : -1.0;
}

double litShare(const QImage& a) {
  long lit = 0, all = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width() / 2; ++x, ++all) {
      const QRgb p = a.pixel(x, y);
      if (qRed(p) + qGreen(p) + qBlue(p) > 3 * 60) ++lit;
    }
  }
  return all ? double(lit) / double(all) : 0.0;
}

void settle() {
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
}

double presetDistance(const shapetf::TransferFunction& tf, const shapetf::VolumePropertyPreset& preset) {
  const shapetf::Lut lut = shapetf::sampleLut(tf);
  double worst = 0.0;
  for (int i = 0; i < lut.size(); ++i) {
    const double x = tf.dataMin + (double(i) / lut.size()) * (double(tf.dataMax) - tf.dataMin);
    worst = std::max(worst, std::fabs(lut.alpha[i] - shapetf::presetOpacityAt(preset, x)));
  }
  return worst;
}

} // namespace shapetf::view
