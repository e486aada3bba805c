// The CPU ray caster's folded slab length (RayCaster::setFoldSlabLength): pre-integrated ALPHA
// rays of the frame's sample distance look up opacity-corrected (c a, a) interpolated between grid
// points instead of interpolating the mean extinction and emission and applying the length per
// sample. What that changes is bounded here, per slab and per image; and when the tables are built.
#include "core/RayCasterFixture.h"

#include <catch2/catch.hpp>

#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>

using namespace shapetf;
using namespace shapetf::test;

namespace {

constexpr int kSize = 96;

// A red vessel band and a steep bone ramp (opacity 1 per 300 HU) up to boneAlpha; steep edges,
// where interpolating opacity and interpolating extinction differ most.
Classification table(float vesselAlpha, float boneAlpha) { return vesselBoneTable(vesselAlpha, boneAlpha, 300.0f); }

int maxDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
  return d;
}

// Bilinear between the grid points of a (size x size x 4) table, as the caster looks up.
Rgba bilinear(const std::vector<float>& g, int n, double gx, double gy) {
  const int x0 = std::min(static_cast<int>(gx), n - 2), y0 = std::min(static_cast<int>(gy), n - 2);
  const double fx = gx - x0, fy = gy - y0;
  double m[4];
  for (std::size_t k = 0; k < 4; ++k) {
    auto at = [&](int i, int j) { return static_cast<double>(g[4 * (static_cast<std::size_t>(j) * n + i) + k]); };
    const double lo = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx, hi = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
    m[k] = lo * (1 - fy) + hi * fy;
  }
  return {static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2]), static_cast<float>(m[3])};
}

} // namespace

TEST_CASE("folded slab length: per slab as close to the exact slab as interpolating the means", "[raycast]") {
  // Interpolating opacity instead of extinction differs most in grid cells across a TF edge (one
  // LUT entry from 0 to 0.9 here, a cell 8 entries wide): there both are far from the exact slab
  // (which is a step across the cell), on either side of it.
  for (const double ratio : {1.0, 0.5, 2.0}) {
    const Classification t = table(0.9f, 0.6f);
    const PreIntegratedTable pre(t, 0.0, 4095.0, 512);
    const std::vector<float> folded = pre.rgbaForSlab(ratio);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> position(0.0, 511.0), step(-3.0, 3.0);
    double worst[2] = {0, 0}, squares[2] = {0, 0};
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      // Consecutive samples of a ray mostly hold near values: half the slabs within 3 grid steps.
      const double gx = position(random);
      const double gy = i % 2 ? position(random) : std::clamp(gx + step(random), 0.0, 511.0);
      const double scale = (pre.positionMax() - pre.positionMin()) / 511.0;
      const double xf = pre.positionMin() + gx * scale, xb = pre.positionMin() + gy * scale;
      const Rgba exact = pre.slab(xf, xb, ratio);
      const Rgba both[2] = {pre.lookup(xf, xb, ratio), bilinear(folded, 512, gx, gy)};
      for (int k = 0; k < 2; ++k) {
        const Rgba& f = both[k];
        const double d = std::max({std::fabs(exact.r - f.r), std::fabs(exact.g - f.g), std::fabs(exact.b - f.b), std::fabs(exact.a - f.a)});
        worst[k] = std::max(worst[k], d);
        squares[k] += d * d;
      }
    }
    const double rms[2] = {std::sqrt(squares[0] / n), std::sqrt(squares[1] / n)};
    // Measured: max 0.68 / 0.54, rms 0.0078 / 0.0066 (means / folded) at ratio 1.
    INFO("ratio " << ratio << ": against the exact slab, interpolated means max " << worst[0] << " rms " << rms[0]
                  << ", folded max " << worst[1] << " rms " << rms[1]);
    CHECK(worst[1] <= worst[0]);
    CHECK(rms[1] <= rms[0]);
  }
}

TEST_CASE("folded slab length: images within 4 grey levels and 65 dB of the unfolded ones, the reference within 40 dB", "[raycast]") {
  const Box box = volumeBox(*rayCastPhantom());
  const RayCastView view = orthoView(box, {0.5f, 0.8f, -0.3f}, kSize, kSize);
  struct Setting {
    const char* what;
    float vessel, bone, distance;
    bool shading, jitter;
  };
  for (const Setting& s : {Setting{"plain", 0.4f, 0.08f, 1.0f, false, false}, Setting{"shaded", 0.4f, 0.08f, 1.0f, true, false},
                           Setting{"opaque, jittered two-voxel steps", 0.9f, 0.6f, 2.0f, false, true},
                           Setting{"opaque, half steps", 0.9f, 0.6f, 0.5f, false, false}}) {
    const Classification t = table(s.vessel, s.bone);
    RayCaster caster(2);
    caster.setVolume(rayCastPhantom(), 1);
    caster.setTable(std::make_shared<const Classification>(t), 1);
    RayCastParameters p;
    p.classification = ClassificationMode::PreIntegrated;
    p.sampleDistance = s.distance;
    p.shading.enabled = s.shading;
    p.jitter = s.jitter;
    REQUIRE(caster.foldSlabLength());
    const auto folded = frame(caster, view, p);
    caster.setFoldSlabLength(false);
    const auto unfolded = frame(caster, view, p);
    const auto ref = rayCastReference(*rayCastPhantom(), t, p, view, {0, 0, 0});
    const double db = psnr(folded, unfolded);
    INFO(s.what << ": folded/unfolded " << db << " dB, at most " << maxDifference(folded, unfolded) << " grey levels; "
                << "folded/reference " << psnr(folded, ref) << " dB, unfolded/reference " << psnr(unfolded, ref) << " dB");
    // Measured 73-78 dB, at most 1-3 grey levels; the reference 56-75 dB from both.
    CHECK(folded != unfolded); // the folded table is what the orthographic rays used
    CHECK(db >= 65.0);
    CHECK(maxDifference(folded, unfolded) <= 4);
    CHECK(psnr(folded, ref) >= 40.0);
  }
}

TEST_CASE("folded slab length: a table per length in use, kept across frames, dropped with the LUT, not for POST or MIP", "[raycast]") {
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(table(0.4f, 0.08f)), 1);
  const RayCastView view = orthoView(volumeBox(*rayCastPhantom()), {0.3f, 1.0f, 0.2f}, 24, 24);
  RayCastParameters p;
  std::vector<std::uint8_t> rgba;
  caster.render(view, p, rgba); // POST
  CHECK(caster.statistics().foldBuilds == 0);
  p.classification = ClassificationMode::PreIntegrated;
  caster.render(view, p, rgba);
  caster.render(view, p, rgba);
  CHECK(caster.statistics().foldBuilds == 1);
  p.sampleDistance = 2.0f; // interacting
  caster.render(view, p, rgba);
  CHECK(caster.statistics().foldBuilds == 2);
  p.sampleDistance = 1.0f; // still again: kept
  caster.render(view, p, rgba);
  CHECK(caster.statistics().foldBuilds == 2);
  caster.setTable(std::make_shared<const Classification>(table(0.8f, 0.08f)), 2);
  caster.render(view, p, rgba);
  CHECK(caster.statistics().foldBuilds == 3);
  p.mode = CompositingMode::Mip;
  caster.render(view, p, rgba);
  CHECK(caster.statistics().foldBuilds == 3);
  p.mode = CompositingMode::Alpha;
  caster.setFoldSlabLength(false);
  p.sampleDistance = 1.5f;
  caster.render(view, p, rgba);
  CHECK(caster.statistics().foldBuilds == 3);
}

TEST_CASE("folded slab length: perspective rays off the axis take the unfolded grid, built for them", "[raycast]") {
  const Classification t = table(0.9f, 0.6f);
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(t), 1);
  RayCastParameters p;
  p.classification = ClassificationMode::PreIntegrated;
  const Box box = volumeBox(*rayCastPhantom());
  frame(caster, orthoView(box, {0.5f, 0.8f, -0.3f}, 16, 16), p); // orthographic first: folded only
  const RayCastView view = perspectiveView(box, {0.5f, 0.8f, -0.3f}, kSize, kSize);
  const auto folded = frame(caster, view, p);
  caster.setFoldSlabLength(false);
  const auto unfolded = frame(caster, view, p);
  const auto ref = rayCastReference(*rayCastPhantom(), t, p, view, {0, 0, 0});
  INFO("folded/unfolded " << psnr(folded, unfolded) << " dB; folded/reference " << psnr(folded, ref) << " dB");
  CHECK(lit(ref) > kSize * kSize / 20);
  CHECK(psnr(folded, ref) >= 40.0);
  // Only the rays within kFoldTolerance of the axis (here none but the centre's few) differ.
  int differing = 0;
  for (std::size_t i = 0; i < folded.size(); i += 3)
    differing += (folded[i] != unfolded[i] || folded[i + 1] != unfolded[i + 1] || folded[i + 2] != unfolded[i + 2]) ? 1 : 0;
  CHECK(differing <= 4);
}

TEST_CASE("a TF change builds its tables in the dropped tables' memory: the frames are a fresh caster's bytes", "[raycast]") {
  const RayCastView view = orthoView(volumeBox(*rayCastPhantom()), {0.3f, 1.0f, 0.2f}, 32, 32);
  const RayCastView perspective = perspectiveView(volumeBox(*rayCastPhantom()), {0.3f, 1.0f, 0.2f}, 32, 32);
  RayCastParameters p;
  p.classification = ClassificationMode::PreIntegrated;
  p.edgeRefinement = 3; // a folded table of the sub-step length too
  const auto first = std::make_shared<const Classification>(table(0.4f, 0.08f));
  const auto second = std::make_shared<const Classification>(table(0.8f, 0.3f));
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(first, 1);
  // Fill every cache: two folded lengths, the unfolded grid, a larger grid.
  p.preIntegrationQuality = 1.0f;
  frame(caster, view, p);
  p.sampleDistance = 2.0f;
  frame(caster, perspective, p);
  p.sampleDistance = 1.0f;
  p.preIntegrationQuality = 0.5f;
  const int sizeBefore = caster.statistics().preIntegratedSize;
  for (int change = 0; change < 3; ++change) {
    const auto& now = change % 2 == 0 ? second : first;
    caster.setTable(now, 2 + static_cast<std::uint64_t>(change));
    RayCaster fresh(2);
    fresh.setVolume(rayCastPhantom(), 1);
    fresh.setTable(now, 1);
    for (const RayCastView* v : {&view, &perspective}) {
      const auto reused = frame(caster, *v, p), expected = frame(fresh, *v, p);
      CHECK(lit(expected) > 50);
      CHECK(maxDifference(reused, expected) == 0);
    }
  }
  CHECK(caster.statistics().preIntegratedSize < sizeBefore); // the smaller grid in the larger one's memory
}
