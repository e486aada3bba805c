// Presets to trapezoids and back: every CT preset of Slicer's file within tolerance, and both
// round trips of issue 15 (export -> import on iv/tf/*.iv, import -> export on the presets).
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <cmath>
#include <filesystem>

namespace {

constexpr double kTolerance = 1.0 / 255.0;

std::vector<shapetf::VolumePropertyPreset> slicerPresets() {
  const std::string path = shapetf::test::dataPath("presets/slicer-presets.xml");
  shapetf::test::requireDataOrSkip(path);
  return shapetf::readSlicerPresets(path);
}

double channelError(const shapetf::Rgb& a, const shapetf::Rgb& b) {
  return std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b)});
}

} // namespace

TEST_CASE("every CT preset of Slicer's file imports within 1/255", "[interop][presets][data]") {
  const auto presets = slicerPresets();
  int ct = 0;
  for (const auto& p : presets) {
    if (p.name.rfind("CT-", 0) != 0) continue;
    ++ct;
    const auto imported = shapetf::importPreset(p);
    const auto& r = imported.report;
    INFO(p.name << ": " << r.primitives << " primitives, max error " << r.maxOpacityError);
    CHECK(r.withinTolerance);
    CHECK(r.maxOpacityError <= kTolerance);
    CHECK(r.meanOpacityError <= r.maxOpacityError);
    CHECK(r.lowerBound >= 1);
    CHECK(r.lowerBound <= r.primitives);
    CHECK(r.maxColorError <= 0.5 / 255.0);
    CHECK(imported.tf.dataMin == float(std::min(p.opacity.front().x, p.colors.front().x)));
    // Recompute the error independently of the report, on the 4096-entry LUT.
    shapetf::Lut lut = shapetf::sampleLut(imported.tf);
    double worst = 0.0;
    for (int i = 0; i < lut.size(); ++i) {
      const double x = imported.tf.dataMin + (double(i) / lut.size()) * (double(imported.tf.dataMax) - imported.tf.dataMin);
      worst = std::max(worst, std::fabs(lut.alpha[i] - shapetf::presetOpacityAt(p, x)));
    }
    CHECK(worst == Approx(r.maxOpacityError).margin(1e-9));
  }
  CHECK(ct == 22);
}

TEST_CASE("presets that are a maximum of trapezoids import exactly", "[interop][presets][data]") {
  const auto presets = slicerPresets();
  for (const char* name : {"CT-Fat", "CT-Lung", "CT-MIP", "CT-Soft-Tissue", "CT-Cropped-Volume-Bone", "MR-T2-Brain"}) {
    const auto r = shapetf::importPreset(shapetf::findPreset(presets, name, "presets")).report;
    INFO(name);
    CHECK(r.exact);
    CHECK(r.maxOpacityError < 1e-4);
  }
  // CT-Fat is one box from -100 to -59 HU at 0.15: one trapezoid.
  const auto fat = shapetf::importPreset(shapetf::findPreset(presets, "CT-Fat", "presets"));
  REQUIRE(fat.tf.trapezoids.size() == 1);
  CHECK(fat.tf.toDataValue(fat.tf.trapezoids[0].lowerLeft) == Approx(-100.0).margin(0.01));
  CHECK(fat.tf.toDataValue(fat.tf.trapezoids[0].lowerRight) == Approx(-59.0).margin(0.01));
  CHECK(fat.tf.trapezoids[0].height == Approx(0.15));
}

TEST_CASE("import -> export reproduces each Slicer preset within 1/255", "[interop][roundtrip][data]") {
  for (const auto& p : slicerPresets()) {
    const auto imported = shapetf::importPreset(p);
    if (!imported.report.withinTolerance) continue;
    const auto exported = shapetf::exportPreset(imported.tf, p.name, p.shading);
    INFO(p.name);
    // At the preset's own points and densely between them.
    double worst = 0.0, worstColor = 0.0;
    const double lo = imported.tf.dataMin, hi = imported.tf.dataMax;
    for (int i = 0; i < 4096; ++i) {
      const double x = lo + (hi - lo) * i / 4096.0;
      worst = std::max(worst, std::fabs(shapetf::presetOpacityAt(exported, x) - shapetf::presetOpacityAt(p, x)));
      worstColor = std::max(worstColor, channelError(shapetf::presetColorAt(exported, x), shapetf::presetColorAt(p, x)));
    }
    for (const auto& q : p.opacity) {
      worst = std::max(worst, std::fabs(shapetf::presetOpacityAt(exported, q.x) - shapetf::presetOpacityAt(p, q.x)));
    }
    CHECK(worst <= kTolerance + 1e-6);
    CHECK(worstColor <= kTolerance);
    CHECK(exported.shading.shade == p.shading.shade);
  }
}

TEST_CASE("export -> import keeps the LUT of every iv/tf file within 1/255", "[interop][roundtrip]") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shapetf::test::sourcePath("iv/tf"))) {
    if (entry.path().extension() != ".iv") continue;
    ++files;
    std::string error;
    SoTFParams1D* params = shapetf::test::loadTransferFunction(entry.path().string(), &error);
    REQUIRE(params);
    const shapetf::TransferFunction tf = params->toModel();
    params->unref();
    const auto preset = shapetf::exportPreset(tf, entry.path().stem().string(), {});
    shapetf::PresetImportOptions options;
    options.bitsUsed = tf.bitsUsed;
    const auto back = shapetf::importPreset(preset, options);
    INFO(entry.path().filename().string() << ": " << back.report.primitives << " primitives");
    REQUIRE(back.tf.dataMin == tf.dataMin);
    REQUIRE(back.tf.dataMax == tf.dataMax);
    const shapetf::Lut a = shapetf::sampleLut(tf), b = shapetf::sampleLut(back.tf);
    REQUIRE(a.size() == b.size());
    double worstAlpha = 0.0, worstColor = 0.0;
    for (int i = 0; i < a.size(); ++i) {
      worstAlpha = std::max(worstAlpha, double(std::fabs(a.alpha[i] - b.alpha[i])));
      if (a.alpha[i] > 0.0f) worstColor = std::max(worstColor, channelError(a.colors[i], b.colors[i]));
    }
    CHECK(worstAlpha <= kTolerance);
    CHECK(worstColor <= kTolerance);
  }
  CHECK(files >= 19);
}
