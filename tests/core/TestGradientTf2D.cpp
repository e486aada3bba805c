// Gradient magnitude, gradient and joint histograms, and the 2D classification (value x
// gradient magnitude) on analytic volumes and hand-built tables.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/JointHistogram.h>

#include <cmath>
#include <algorithm>
#include <numeric>

using namespace shapetf;

namespace {

// stored(i, j, k) = f(i, j, k) on dims with spacing, data value = offset + scale * stored.
template <typename F>
Volume makeVolume(std::array<int, 3> dims, std::array<float, 3> spacing, float scale, F f) {
  Volume v;
  v.dims = dims;
  v.spacing = spacing;
  v.valueScale = scale;
  v.valueOffset = -1024.0f;
  v.unit = "HU";
  v.voxels.resize(v.voxelCount());
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
        v.voxels[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x] = static_cast<std::uint16_t>(f(x, y, z));
  const auto [lo, hi] = std::minmax_element(v.voxels.begin(), v.voxels.end());
  v.minValue = v.valueOffset + scale * *lo;
  v.maxValue = v.valueOffset + scale * *hi;
  return v;
}

float magnitudeAt(const Volume& g, int x, int y, int z) { return g.valueOffset + g.valueScale * g.at(x, y, z); }

} // namespace

TEST_CASE("A linear ramp has its exact slope in mm everywhere, borders included, with anisotropic spacing", "[gradient]") {
  const Volume v = makeVolume({{9, 7, 5}}, {{0.5f, 2.0f, 1.25f}}, 2.0f, [](int x, int y, int z) { return 1000 + 3 * x + 2 * y + z; });
  const Volume g = computeGradientMagnitude(v, 2);
  // Per voxel 6, 4, 2 data units; per mm 12, 2, 1.6.
  const float exact = std::sqrt(12.0f * 12.0f + 2.0f * 2.0f + 1.6f * 1.6f);
  REQUIRE(g.dims == v.dims);
  CHECK(g.spacing == v.spacing);
  CHECK(g.unit == "HU/mm");
  CHECK(g.valueOffset == 0.0f);
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x) REQUIRE(magnitudeAt(g, x, y, z) == Approx(exact).epsilon(1e-5));
  CHECK(g.maxValue == Approx(exact).epsilon(1e-5));
}

TEST_CASE("Gradient: central differences inside, one-sided at the borders, spacing per axis", "[gradient]") {
  // f = x^2 along x only, spacing 2 mm: central (2x)/2 = x inside, (1 - 0)/2 at x = 0,
  // ((n-1)^2 - (n-2)^2)/2 at the last voxel.
  const int n = 8;
  const Volume v = makeVolume({{n, 3, 1}}, {{2.0f, 1.0f, 1.0f}}, 1.0f, [](int x, int, int) { return 100 + x * x; });
  const Volume g = computeGradientMagnitude(v, 1);
  const float tolerance = g.valueScale; // quantization: at most half a step, plus float rounding
  CHECK(magnitudeAt(g, 0, 1, 0) == Approx(0.5f).margin(tolerance));
  for (int x = 1; x < n - 1; ++x) CHECK(magnitudeAt(g, x, 1, 0) == Approx(static_cast<float>(x)).margin(tolerance));
  CHECK(magnitudeAt(g, n - 1, 1, 0) == Approx((49.0f - 36.0f) / 2.0f).margin(tolerance));
  // An axis one voxel long (z) and a constant axis (y) contribute nothing.
  CHECK(magnitudeAt(g, 3, 0, 0) == magnitudeAt(g, 3, 2, 0));
}

TEST_CASE("Gradient: a constant volume gives zeros, the thread count does not change the result", "[gradient]") {
  const Volume flat = makeVolume({{4, 4, 4}}, {{1, 1, 1}}, 1.0f, [](int, int, int) { return 1024; });
  const Volume g0 = computeGradientMagnitude(flat);
  CHECK(g0.valueScale == 1.0f);
  CHECK(g0.maxValue == 0.0f);
  CHECK(std::all_of(g0.voxels.begin(), g0.voxels.end(), [](std::uint16_t s) { return s == 0; }));
  CHECK(computeGradientMagnitude(Volume{}).empty());

  const Volume phantom = makeHeadPhantom(24);
  const Volume one = computeGradientMagnitude(phantom, 1);
  const Volume three = computeGradientMagnitude(phantom, 3);
  CHECK(one.voxels == three.voxels);
  CHECK(one.valueScale == three.valueScale);
  CHECK(one.maxValue > 100.0f); // bone edges: hundreds of HU per mm
}

TEST_CASE("Gradient requantized to 8 bits stays within half its step", "[gradient]") {
  const Volume phantom = makeHeadPhantom(16);
  const Volume g = computeGradientMagnitude(phantom);
  const Volume g8 = requantizeGradient8(g);
  CHECK(*std::max_element(g8.voxels.begin(), g8.voxels.end()) == 255);
  CHECK(g8.maxValue == Approx(g.maxValue).epsilon(1e-5));
  for (std::size_t i = 0; i < g.voxels.size(); ++i)
    REQUIRE(std::fabs(g8.valueScale * g8.voxels[i] - g.valueScale * g.voxels[i]) <= 0.5f * g8.valueScale + 1e-3f);
}

TEST_CASE("Joint histogram: value fastest, every voxel counted once, ranges and errors", "[histogram]") {
  // Values 0..3 along x (data -1024..-1021), gradient 1 per mm everywhere.
  const Volume v = makeVolume({{4, 2, 2}}, {{1, 1, 1}}, 1.0f, [](int x, int, int) { return x; });
  const Volume g = computeGradientMagnitude(v);
  const JointHistogram h = computeJointHistogram(v, g, 4, 2, -1024.0f, -1020.0f, 0.0f, 2.0f);
  REQUIRE(h.counts.size() == 8u);
  // Every magnitude is 1 HU/mm: gradient bin 1 of [0, 2) x 2 bins.
  for (int b = 0; b < 4; ++b) {
    CHECK(h.at(b, 0) == 0.0f);
    CHECK(h.at(b, 1) == 4.0f);
  }
  CHECK(h.outside == 0u);
  CHECK(std::accumulate(h.counts.begin(), h.counts.end(), 0.0f) == 16.0f);
  // Ranges that leave voxels out count them as outside.
  const JointHistogram narrow = computeJointHistogram(v, g, 2, 1, -1024.0f, -1023.0f, 0.0f, 2.0f);
  CHECK(narrow.outside == 8u);
  // The defaults span the data and [0, largest magnitude].
  const JointHistogram d = computeJointHistogram(v, g, 4, 4);
  CHECK(d.valueLo == -1024.0f);
  CHECK(d.valueHi == -1021.0f);
  CHECK(d.gradientHi == Approx(1.0f));
  CHECK(std::accumulate(d.counts.begin(), d.counts.end(), 0.0f) == 16.0f);
  const Histogram gh = computeGradientHistogram(g, 10);
  CHECK(gh.hi == Approx(1.0f));
  CHECK(gh.outside == 0u);
  CHECK(gh.counts.back() == 16.0f);
  CHECK_THROWS_WITH(computeJointHistogram(v, g, 0, 4), Catch::Contains("0 bins"));
  CHECK_THROWS_WITH(computeJointHistogram(v, g, 4, 4, 5.0f, 5.0f, 0.0f, 1.0f), Catch::Contains("value range"));
  CHECK_THROWS_WITH(computeJointHistogram(v, g, 4, 4, 0.0f, 1.0f, 2.0f, 1.0f), Catch::Contains("gradient range"));
  const Volume other = makeVolume({{2, 2, 2}}, {{1, 1, 1}}, 1.0f, [](int, int, int) { return 0; });
  CHECK_THROWS_WITH(computeJointHistogram(v, other, 4, 4), Catch::Contains("differ in size"));
}

namespace {

// A 1D table of n entries with distinct colours and opacities.
void oneD(int n, std::vector<Rgb>& c, std::vector<float>& a) {
  c.resize(static_cast<std::size_t>(n));
  a.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    c[static_cast<std::size_t>(i)] = {i / float(n), 1.0f - i / float(n), 0.5f};
    a[static_cast<std::size_t>(i)] = std::fabs(std::sin(0.7f * i));
  }
}

} // namespace

TEST_CASE("A 2D table whose rows all equal a 1D table classifies as that 1D table", "[classification2d]") {
  const int n = 16, m = 5;
  std::vector<Rgb> c, c2;
  std::vector<float> a, a2;
  oneD(n, c, a);
  for (int g = 0; g < m; ++g) {
    c2.insert(c2.end(), c.begin(), c.end());
    a2.insert(a2.end(), a.begin(), a.end());
  }
  const Classification t1 = makeClassification(c, a, 0.0f, 16.0f);
  const Classification2D t2 = makeClassification2D(c2, a2, n, m, 0.0f, 16.0f, 0.0f, 100.0f);
  REQUIRE(t2.valueEntries == n);
  for (double x : {-3.0, 0.0, 0.25, 3.5, 7.99, 15.0, 15.5, 40.0}) {
    for (double mag : {-10.0, 0.0, 37.0, 99.0, 500.0}) {
      const Rgba p = classify(t1, x), q = classify2D(t2, x, mag);
      CHECK(q.r == Approx(p.r));
      CHECK(q.a == Approx(p.a));
    }
  }
  const Classification e = valueEnvelope(t2);
  REQUIRE(e.size() == n);
  for (std::size_t i = 0; i < e.rgba.size(); ++i) CHECK(e.rgba[i] == Approx(t1.rgba[i]));
}

TEST_CASE("2D classification: bilinear with gradient rows at bin centres, clamped, envelope", "[classification2d]") {
  // 2 value entries x 4 gradient rows over [0, 40] HU/mm: row g stands for 5 + 10 g.
  std::vector<Rgb> c(8, Rgb{0.5f, 0.5f, 0.5f});
  std::vector<float> a = {0.0f, 0.0f, 0.2f, 0.4f, 0.6f, 0.8f, 1.0f, 1.0f};
  c[6] = {1.0f, 0.0f, 0.0f};
  const Classification2D t = makeClassification2D(c, a, 2, 4, 0.0f, 2.0f, 0.0f, 40.0f);
  CHECK(gradientPosition(t, 5.0) == Approx(0.0));
  CHECK(gradientPosition(t, 35.0) == Approx(3.0));
  CHECK(classify2D(t, 0.0, 15.0).a == Approx(0.2f));  // row 1 centre
  CHECK(classify2D(t, 0.0, 20.0).a == Approx(0.4f));  // halfway rows 1 and 2
  CHECK(classify2D(t, 0.5, 20.0).a == Approx(0.5f));  // and halfway in value
  CHECK(classify2D(t, 0.0, 0.0).a == Approx(0.0f));   // below row 0's centre: row 0
  CHECK(classify2D(t, 0.0, 1e6).a == Approx(1.0f));   // above: the last row
  CHECK(classify2D(t, 0.0, std::nan("")).a == Approx(0.0f));
  CHECK(classify2D(Classification2D{}, 0.0, 0.0).a == 0.0f);
  // Envelope: max alpha per value entry, alpha-weighted colour.
  const Classification e = valueEnvelope(t);
  CHECK(e.rgba[3] == Approx(1.0f));
  CHECK(e.rgba[0] == Approx((0.2 * 0.5 + 0.6 * 0.5 + 1.0 * 1.0) / 1.8));
  // Wrong lengths give an empty table.
  CHECK(makeClassification2D(c, a, 3, 4, 0.0f, 2.0f, 0.0f, 40.0f).empty());
}
