// Pre-integrated classification: the table against a brute-force integration of the same slab,
// the limits (constant TF, zero-length slab, homogeneous slab = post-classification), the grid
// and the size choice.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace shapetf;

namespace {

Classification randomTable(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<Rgb> colors(static_cast<std::size_t>(n));
  std::vector<float> alpha(static_cast<std::size_t>(n));
  // Piecewise features: runs of random length, some transparent, some steep, some opaque.
  int i = 0;
  while (i < n) {
    const int run = 1 + static_cast<int>(u(rng) * 12.0f);
    const float kind = u(rng);
    for (int k = 0; k < run && i < n; ++k, ++i) {
      colors[static_cast<std::size_t>(i)] = {u(rng), u(rng), u(rng)};
      alpha[static_cast<std::size_t>(i)] = kind < 0.3f ? 0.0f : (kind < 0.9f ? u(rng) * 0.6f : 1.0f);
    }
  }
  return makeClassification(colors, alpha, 0.0f, static_cast<float>(n));
}

struct Exact {
  double r = 0, g = 0, b = 0, a = 0;
  double colorMin[3] = {1, 1, 1}, colorMax[3] = {0, 0, 0};
  double unattenuated[3] = {0, 0, 0}; // the model's colour: extinction-weighted mean times alpha
  double depth = 0;
};

// Emission-absorption along the slab by the midpoint rule with `steps` sub-steps, the data linear
// from front to back, extinction and emission linear between LUT entries (the model of
// PreIntegratedTable.h), written out independently of the class.
Exact bruteForce(const Classification& t, double front, double back, double ratio, int steps) {
  const int n = t.size();
  auto entry = [&](int i, int k) { return static_cast<double>(t.rgba[4 * static_cast<std::size_t>(i) + static_cast<std::size_t>(k)]); };
  auto sigmaOf = [&](int i) {
    const double a = entry(i, 3);
    return a >= 1.0 ? PreIntegratedTable::kMaxExtinction : std::min(-std::log(1.0 - a), PreIntegratedTable::kMaxExtinction);
  };
  Exact e;
  double transmittance = 1.0, emission[3] = {0, 0, 0};
  const double dt = ratio / steps;
  for (int s = 0; s < steps; ++s) {
    const double x = std::clamp(front + (back - front) * (s + 0.5) / steps, 0.0, static_cast<double>(n - 1));
    const int i0 = std::min(static_cast<int>(x), n - 1), i1 = std::min(i0 + 1, n - 1);
    const double f = x - i0;
    const double sigma = sigmaOf(i0) * (1 - f) + sigmaOf(i1) * f;
    double c[3];
    for (int k = 0; k < 3; ++k) {
      const double em = sigmaOf(i0) * entry(i0, k) * (1 - f) + sigmaOf(i1) * entry(i1, k) * f;
      c[k] = sigma > 0 ? em / sigma : 0.0;
      emission[k] += em * dt;
      if (sigma > 0) {
        e.colorMin[k] = std::min(e.colorMin[k], c[k]);
        e.colorMax[k] = std::max(e.colorMax[k], c[k]);
      }
    }
    // Exact within the sub-step for its constant extinction and colour.
    const double layer = -std::expm1(-sigma * dt);
    e.r += transmittance * layer * c[0];
    e.g += transmittance * layer * c[1];
    e.b += transmittance * layer * c[2];
    transmittance *= 1.0 - layer;
    e.depth += sigma * dt;
  }
  e.a = 1.0 - transmittance;
  for (int k = 0; k < 3; ++k) e.unattenuated[k] = e.depth > 0 ? emission[k] / e.depth * e.a : 0.0;
  return e;
}

} // namespace

TEST_CASE("pre-integrated slabs match a brute-force integration for random TFs", "[core][preintegration]") {
  std::mt19937 rng(20011);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = trial % 2 ? 64 : 300;
    const Classification t = randomTable(rng, n);
    const PreIntegratedTable table(t, 0.0, n - 1.0, 64);
    for (int s = 0; s < 60; ++s) {
      const double front = u(rng) * (n + 10) - 5, back = u(rng) * (n + 10) - 5;
      const double ratio = s % 3 == 0 ? 0.05 + 0.2 * u(rng) : 0.5 + 2.5 * u(rng);
      const Exact e = bruteForce(t, front, back, ratio, 6000);
      const Rgba p = table.slab(front, back, ratio);
      INFO("trial " << trial << " front " << front << " back " << back << " ratio " << ratio);
      // The opacity is exact for linear data.
      CHECK(p.a == Approx(e.a).margin(2e-4));
      // The colour is the model's extinction-weighted mean times alpha ...
      CHECK(p.r == Approx(e.unattenuated[0]).margin(2e-4));
      CHECK(p.g == Approx(e.unattenuated[1]).margin(2e-4));
      CHECK(p.b == Approx(e.unattenuated[2]).margin(2e-4));
      // ... which is within the documented bound of the exact emission-absorption colour.
      const double exact[3] = {e.r, e.g, e.b};
      const double got[3] = {p.r, p.g, p.b};
      for (int k = 0; k < 3; ++k) {
        const double range = std::max(0.0, e.colorMax[k] - e.colorMin[k]);
        CHECK(std::fabs(got[k] - exact[k]) <= std::min(e.depth, 2.0) * e.a * range + 2e-4);
        CHECK(got[k] <= p.a + 1e-6);
      }
    }
  }
}

TEST_CASE("a thin TF feature between the two samples is integrated, not missed", "[core][preintegration]") {
  // Transparent except one entry: post-classification at 0 and 200 sees nothing.
  std::vector<Rgb> colors(256, {1, 1, 1});
  std::vector<float> alpha(256, 0.0f);
  alpha[100] = 0.9f;
  const Classification t = makeClassification(colors, alpha, 0.0f, 256.0f);
  CHECK(classify(t, 0.0).a == 0.0f);
  CHECK(classify(t, 200.0).a == 0.0f);
  const PreIntegratedTable table(t, 0.0, 255.0, 256);
  const Rgba p = table.slab(0.0, 200.0, 1.0);
  // The feature is one entry wide (a triangle of extinction -ln(0.1) over two entries).
  const double expected = 1.0 - std::exp(-std::log(10.0) / 200.0);
  CHECK(p.a == Approx(expected).epsilon(1e-4));
  CHECK(table.lookup(0.0, 200.0, 1.0).a == Approx(expected).epsilon(1e-3));
  CHECK(bruteForce(t, 0.0, 200.0, 1.0, 20000).a == Approx(expected).epsilon(1e-3));
}

TEST_CASE("pre-integration limits: constant TF, homogeneous and zero-length slabs", "[core][preintegration]") {
  SECTION("a constant TF gives the post-classification result for every slab") {
    const Classification t = makeClassification(std::vector<Rgb>(16, {0.2f, 0.5f, 0.9f}), std::vector<float>(16, 0.3f), 0.0f, 16.0f);
    const PreIntegratedTable table(t, 0.0, 15.0, 32);
    for (double ratio : {0.1, 0.7, 1.0, 2.5}) {
      const float a = correctOpacity(0.3f, static_cast<float>(ratio));
      for (const auto& [f, b] : {std::pair{0.0, 15.0}, {3.3, 3.3}, {14.0, 1.5}, {-4.0, 40.0}}) {
        const Rgba p = table.slab(f, b, ratio);
        CHECK(p.a == Approx(a).epsilon(1e-5));
        CHECK(p.r == Approx(0.2f * a).epsilon(1e-5));
        CHECK(p.b == Approx(0.9f * a).epsilon(1e-5));
        CHECK(table.lookup(f, b, ratio).a == Approx(a).epsilon(1e-5));
      }
    }
  }
  SECTION("a homogeneous slab at an entry is the post-classified, opacity-corrected sample") {
    std::mt19937 rng(7);
    const Classification t = randomTable(rng, 128);
    const PreIntegratedTable table(t, 0.0, 127.0, 128);
    for (int i = 0; i < 128; i += 7) {
      const Rgba c = classify(t, i);
      const float a = c.a >= 1.0f ? 1.0f : correctOpacity(c.a, 1.6f);
      const Rgba p = table.slab(i, i, 1.6);
      CHECK(p.a == Approx(a).margin(1e-6));
      CHECK(p.g == Approx(c.g * a).margin(1e-6));
      // Grid point i is position i here: the lookup is exact too.
      CHECK(table.lookup(i, i, 1.6).a == Approx(a).margin(1e-6));
    }
  }
  SECTION("a zero-length slab is transparent") {
    const Classification t = makeClassification(std::vector<Rgb>(4, {1, 1, 1}), std::vector<float>(4, 1.0f), 0.0f, 4.0f);
    const PreIntegratedTable table(t, 0.0, 3.0, 8);
    for (double ratio : {0.0, -1.0}) {
      const Rgba p = table.slab(0.5, 2.5, ratio);
      CHECK((p.r == 0.0f && p.g == 0.0f && p.b == 0.0f && p.a == 0.0f));
    }
    CHECK(table.slab(0.5, 2.5, 1e-9).a == Approx(4e-8).margin(1e-9)); // alpha ~ 40 * length
  }
  SECTION("an empty LUT gives an empty table and transparent slabs") {
    const PreIntegratedTable table(Classification{}, 0.0, 1.0, 256);
    CHECK(table.empty());
    CHECK(table.slab(0.0, 1.0, 1.0).a == 0.0f);
    CHECK(table.lookup(0.0, 1.0, 1.0).a == 0.0f);
  }
}

TEST_CASE("the pre-integrated grid holds exact slabs at its points and is symmetric", "[core][preintegration]") {
  std::mt19937 rng(99);
  const Classification t = randomTable(rng, 4096);
  const PreIntegratedTable table(t, 100.0, 3000.0, 64);
  REQUIRE(table.size() == 64);
  REQUIRE(table.grid().size() == 64u * 64u * 4u);
  const double step = 2900.0 / 63.0;
  const auto folded = table.rgbaForSlab(0.8);
  for (int j = 0; j < 64; j += 5) {
    for (int i = 0; i < 64; i += 3) {
      const double xf = 100.0 + step * i, xb = 100.0 + step * j;
      const Rgba exact = table.slab(xf, xb, 0.8);
      const Rgba grid = table.lookup(xf, xb, 0.8);
      CHECK(grid.a == Approx(exact.a).margin(1e-5));
      CHECK(grid.r == Approx(exact.r).margin(1e-5));
      const std::size_t at = 4 * (static_cast<std::size_t>(j) * 64 + static_cast<std::size_t>(i));
      const std::size_t mirrored = 4 * (static_cast<std::size_t>(i) * 64 + static_cast<std::size_t>(j));
      CHECK(table.grid()[at + 3] == table.grid()[mirrored + 3]);
      CHECK(folded[at + 3] == Approx(exact.a).margin(1e-5));
      CHECK(folded[at + 1] == Approx(exact.g).margin(1e-5));
    }
  }
  CHECK(table.gridCoordinate(100.0) == 0.0);
  CHECK(table.gridCoordinate(3000.0) == 63.0);
  CHECK(table.gridCoordinate(-1e9) == 0.0);
  CHECK(table.gridCoordinate(1e9) == 63.0);
}

TEST_CASE("a finer pre-integration grid lowers the lookup error", "[core][preintegration]") {
  // A smooth TF (a Gaussian bump of opacity) over a 12-bit LUT, looked up between grid points.
  std::vector<Rgb> colors(4096);
  std::vector<float> alpha(4096);
  for (int i = 0; i < 4096; ++i) {
    const double z = (i - 1500.0) / 120.0;
    colors[static_cast<std::size_t>(i)] = {1.0f, static_cast<float>(i) / 4096.0f, 0.2f};
    alpha[static_cast<std::size_t>(i)] = static_cast<float>(0.8 * std::exp(-z * z));
  }
  const Classification t = makeClassification(colors, alpha, 0.0f, 4096.0f);
  double previous = 1e9;
  for (int size : {64, 256, 1024}) {
    const PreIntegratedTable table(t, 0.0, 4095.0, size);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 4095.0);
    double worst = 0.0;
    for (int s = 0; s < 2000; ++s) {
      const double f = u(rng), b = std::clamp(f + (u(rng) - 2047.0) * 0.05, 0.0, 4095.0);
      worst = std::max(worst, static_cast<double>(std::fabs(table.lookup(f, b, 1.0).a - table.slab(f, b, 1.0).a)));
    }
    INFO("size " << size << ": worst alpha error " << worst);
    CHECK(worst < previous / 3.0);
    previous = worst;
  }
  CHECK(previous < 2e-3);
}

TEST_CASE("the pre-integration size follows the data range and the quality", "[core][preintegration]") {
  CHECK(PreIntegratedTable::chooseSize(255.0, 0.5f) == 256);    // 8-bit data: one point per entry
  CHECK(PreIntegratedTable::chooseSize(40.0, 1.0f) == 256);     // at least 256
  CHECK(PreIntegratedTable::chooseSize(4095.0, 0.0f) == 256);   // 12-bit data, by quality
  CHECK(PreIntegratedTable::chooseSize(4095.0, 0.5f) == 512);
  CHECK(PreIntegratedTable::chooseSize(4095.0, 1.0f) == 1024);
  CHECK(PreIntegratedTable::chooseSize(65535.0, 7.0f) == 1024); // quality clamped to 1
  CHECK(PreIntegratedTable::chooseSize(600.0, 1.0f) == 601);
  CHECK(PreIntegratedTable::chooseSize(65535.0, NAN) == 512);
  CHECK(PreIntegratedTable::chooseSize(NAN, 0.0f) == 256);
}

TEST_CASE("stored-value positions span the volume's values through the LUT", "[core][preintegration]") {
  Volume v;
  v.dims = {{2, 2, 1}};
  v.voxels = {10, 30, 20, 25};
  v.valueOffset = -1024.0f;
  const Classification t = makeClassification(std::vector<Rgb>(4096), std::vector<float>(4096, 0.0f), -1024.0f, 3072.0f);
  const PositionRange r = storedValuePositions(t, v);
  CHECK(r.min == Approx(10.0));
  CHECK(r.max == Approx(30.0));
  v.voxels = {7, 7, 7, 7};
  const PositionRange one = storedValuePositions(t, v);
  CHECK(one.min == Approx(6.5));
  CHECK(one.max == Approx(7.5));
  const PreIntegratedTable inverted(t, 30.0, 10.0, 16);
  CHECK(inverted.positionMin() == 10.0);
  CHECK(inverted.positionMax() == 30.0);
}

TEST_CASE("the pre-integrated reference tiles each ray inside the box exactly", "[core][preintegration]") {
  // A constant TF: whatever the planes, a ray's opacity must be that of its chord through the box.
  Volume v;
  v.dims = {{6, 7, 8}};
  v.spacing = {{1.0f, 1.5f, 2.0f}};
  v.voxels.assign(v.voxelCount(), 3);
  const Classification t = makeClassification(std::vector<Rgb>(16, {1, 1, 1}), std::vector<float>(16, 0.05f), 0.0f, 16.0f);
  const Box box = volumeBox(v);
  const Vec3 dir = normalize(Vec3{0.3f, 0.4f, 0.87f});
  ReferenceView view;
  view.width = 9;
  view.height = 9;
  view.rayThroughPixel = [&](int x, int y) {
    const Vec3 target{(x - 4) * 0.9f, (y - 4) * 1.2f, 0.5f};
    return Ray{target - dir * 50.0f, dir};
  };
  for (int count : {3, 7, 20}) {
    for (int parts : {1, 3}) {
      ReferenceOptions options;
      options.classification = ClassificationMode::PreIntegrated;
      options.subSlabs = parts;
      const auto image = compositeReference(v, t, viewAlignedPlanes(box, dir, count), CompositingMode::Alpha, {}, view,
                                            {0, 0, 0}, options);
      for (int y = 0; y < 9; ++y) {
        for (int x = 0; x < 9; ++x) {
          const Ray r = view.rayThroughPixel(x, y);
          float t0 = -1e30f, t1 = 1e30f;
          for (int a = 0; a < 3; ++a) {
            float u = (box.min[a] - r.origin[a]) / dir[a], w = (box.max[a] - r.origin[a]) / dir[a];
            if (u > w) std::swap(u, w);
            t0 = std::max(t0, u);
            t1 = std::min(t1, w);
          }
          const double chord = std::max(0.0f, t1 - t0);
          const double alpha = 1.0 - std::pow(0.95, chord / 1.0);
          INFO("planes " << count << ", parts " << parts << ", pixel " << x << "," << y << ", chord " << chord);
          CHECK(std::abs(image[(static_cast<std::size_t>(y) * 9 + x) * 3] - alpha * 255.0) <= 0.6);
        }
      }
    }
  }
}

TEST_CASE("pre-integrated grid: built in given storage it is the same, releaseGrid empties the table", "[preintegration]") {
  std::mt19937 rng(7);
  const Classification t = randomTable(rng, 300);
  const PreIntegratedTable fresh(t, 10.0, 280.0, 256);
  PreIntegratedTable large(t, 0.0, 299.0, 512);
  std::vector<float> storage = large.releaseGrid();
  CHECK(large.empty());
  CHECK(large.size() == 0);
  CHECK(large.grid().empty());
  REQUIRE(storage.size() == 4u * 512u * 512u);
  std::fill(storage.begin(), storage.end(), -7.0f); // stale values must not survive
  const PreIntegratedTable reused(t, 10.0, 280.0, 256, nullptr, std::move(storage));
  CHECK(reused.size() == 256);
  CHECK(reused.grid() == fresh.grid());
}
