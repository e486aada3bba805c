// Edge refinement of the ray caster (core/RayCastView.h, "Edge refinement"; RayCastParameters::
// edgeRefinement, edgeThreshold): off, the image is the one from before the refinement existed
// (byte hashes recorded from the caster of commit cebc455); on, a step across a voxel-sharp edge
// is split into sub-steps, which brings the image closer to the same caster's 8x-sampled one; the
// fast caster and the reference agree with it on; bad values are clamped as documented.
#include "core/RayCasterFixture.h"

#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <cmath>
#include <limits>
#include <memory>

using namespace shapetf;
using namespace shapetf::test;

namespace {

// Vessels red in a narrow band (150-300 HU), bone a white ramp from 700 HU (12-bit CT, entry i =
// HU -1024 + i): a step from soft tissue into bone crosses the band within a fraction of a voxel.
Classification steepTable() {
  std::vector<Rgb> colors(4096);
  std::vector<float> alpha(4096, 0.0f);
  for (int i = 0; i < 4096; ++i) {
    const float hu = -1024.0f + static_cast<float>(i);
    if (hu >= 150.0f && hu <= 300.0f) {
      colors[static_cast<std::size_t>(i)] = {1.0f, 0.15f, 0.1f};
      alpha[static_cast<std::size_t>(i)] = 0.35f;
    } else if (hu > 700.0f) {
      colors[static_cast<std::size_t>(i)] = {0.95f, 0.95f, 0.85f};
      alpha[static_cast<std::size_t>(i)] = std::min(0.6f, (hu - 700.0f) / 800.0f);
    }
  }
  return makeClassification(colors, alpha, -1024.0f, 3072.0f);
}

// A 24^3 volume of soft tissue (40 HU) with a voxel-sharp ball of bone (1600 HU) of radius 8
// voxels: every ray into it crosses a 1560 HU step within one voxel.
std::shared_ptr<const Volume> steepBall() {
  static const auto v = [] {
    auto vol = std::make_shared<Volume>();
    vol->dims = {{24, 24, 24}};
    vol->spacing = {{1.0f, 1.0f, 1.0f}};
    vol->valueOffset = -1024.0f;
    vol->voxels.resize(24 * 24 * 24);
    std::size_t i = 0;
    for (int z = 0; z < 24; ++z)
      for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x, ++i) {
          const float dx = static_cast<float>(x) - 11.3f, dy = static_cast<float>(y) - 11.6f, dz = static_cast<float>(z) - 11.8f;
          vol->voxels[i] = static_cast<std::uint16_t>(dx * dx + dy * dy + dz * dz <= 64.0f ? 1600 + 1024 : 40 + 1024);
        }
    return std::shared_ptr<const Volume>(vol);
  }();
  return v;
}

std::vector<std::uint8_t> render(RayCaster& caster, const RayCastView& view, const RayCastParameters& p) {
  std::vector<std::uint8_t> rgba;
  caster.render(view, p, rgba);
  return rgba;
}

std::uint64_t fnv(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

RayCaster& casterFor(const std::shared_ptr<const Volume>& volume) {
  static RayCaster caster(2);
  caster.setVolume(volume, 1);
  caster.setTable(std::make_shared<const Classification>(steepTable()), 1);
  return caster;
}

} // namespace

TEST_CASE("edge refinement off gives the image of the caster before it existed, byte for byte", "[raycast][edges]") {
  // The 40^3 phantom, 64 x 64, along (0.5, 0.8, -0.3); the hashes are those of the caster of
  // commit cebc455 (before edge refinement) for the same scenes, but for the two shaded
  // pre-integrated ones, which are of the caster that shades a slab at its middle instead of its
  // back sample (since the change after 5bc1d0e; bounded against the reference in the tests below).
  // The cebc455 caster had no folded slab length; its unfolded slabs are what
  // setFoldSlabLength(false) gives (the folded ones are bounded against them in
  // TestRayCasterFold.cpp).
  RayCaster& caster = casterFor(rayCastPhantom());
  caster.setFoldSlabLength(false);
  const RayCastView view = orthoView(volumeBox(*rayCastPhantom()), {0.5f, 0.8f, -0.3f}, 64, 64);
  struct Scene {
    const char* name;
    ClassificationMode classification;
    Interpolation interpolation;
    bool shading, jitter;
    std::uint64_t hash;
  };
  const Scene scenes[] = {
      {"pre-integrated", ClassificationMode::PreIntegrated, Interpolation::Linear, false, false, 0xd45da158d2087a8cull},
      {"pre-integrated, shaded, jittered", ClassificationMode::PreIntegrated, Interpolation::Linear, true, true, 0xac3803e9b07a2bf9ull},
      {"post, shaded", ClassificationMode::Post, Interpolation::Linear, true, false, 0xb69581c5b3437222ull},
      {"pre-integrated cubic, shaded, jittered", ClassificationMode::PreIntegrated, Interpolation::Cubic, true, true, 0xf83e5e44f380db69ull},
      {"post cubic", ClassificationMode::Post, Interpolation::Cubic, false, false, 0x6c4da02615ad2236ull},
  };
  for (const Scene& s : scenes) {
    RayCastParameters p;
    p.classification = s.classification;
    p.interpolation = s.interpolation;
    p.shading.enabled = s.shading;
    p.jitter = s.jitter;
    p.edgeRefinement = 1;
    const std::uint64_t h = fnv(render(caster, view, p));
    INFO(s.name << ": hash " << std::hex << h);
    CHECK(h == s.hash);
    // A threshold no step exceeds is off as well.
    p.edgeRefinement = 8;
    p.edgeThreshold = 2.0f;
    CHECK(fnv(render(caster, view, p)) == h);
  }
  caster.setFoldSlabLength(true);
}

TEST_CASE("edge refinement brings a voxel-sharp edge closer to the 8x-sampled image", "[raycast][edges]") {
  RayCaster& caster = casterFor(steepBall());
  const RayCastView view = orthoView(volumeBox(*steepBall()), {0.45f, 0.8f, -0.35f}, 64, 64);
  for (Interpolation interpolation : {Interpolation::Linear, Interpolation::Cubic}) {
    for (ClassificationMode classification : {ClassificationMode::PreIntegrated, ClassificationMode::Post}) {
      RayCastParameters p;
      p.classification = classification;
      p.interpolation = interpolation;
      p.shading.enabled = true;
      p.sampleDistance = 0.125f;
      const auto reference = frame(caster, view, p);
      p.sampleDistance = 1.0f;
      const auto off = frame(caster, view, p);
      const auto samplesOff = caster.statistics().samples;
      p.edgeRefinement = 4;
      p.edgeThreshold = 0.05f;
      const auto on = frame(caster, view, p);
      const auto samplesOn = caster.statistics().samples;
      const double dbOff = psnr(off, reference), dbOn = psnr(on, reference);
      INFO((interpolation == Interpolation::Cubic ? "cubic" : "linear")
           << (classification == ClassificationMode::Post ? " post" : " pre-integrated") << ": off " << dbOff << " dB, on "
           << dbOn << " dB against 8x; samples " << samplesOff << " -> " << samplesOn);
      // Measured: pre-integrated +4.2 dB (linear) and +2.9 dB (cubic), post +1.9 and +3.1 dB
      // (post still point-samples the band at the sub-steps).
      CHECK(dbOn >= dbOff + (classification == ClassificationMode::Post ? 1.5 : 2.5));
      if (classification == ClassificationMode::PreIntegrated) {
        // Slabs shaded at their middle (core/RayCastView.h): measured 41.8 dB (linear) and 44.8 dB
        // (cubic); shading them at their back sample, as before, gave 39.6 and 42.0 dB.
        CHECK(dbOn >= (interpolation == Interpolation::Cubic ? 44.0 : 41.0));
      }
      // Only the steps across the ball's surface are refined: a few extra samples, not 4x
      // (measured 1.5x with 4^3 occupancy cells, 1.6x with this volume's 2^3 ones, which leave
      // fewer unrefined samples around the ball).
      CHECK(samplesOn > samplesOff);
      CHECK(samplesOn < 2 * samplesOff);
    }
  }
}

TEST_CASE("edge refinement: the fast caster matches the reference", "[raycast][edges]") {
  const Classification table = steepTable();
  RayCaster& caster = casterFor(steepBall());
  const RayCastView view = orthoView(volumeBox(*steepBall()), {0.45f, 0.8f, -0.35f}, 48, 48);
  for (Interpolation interpolation : {Interpolation::Linear, Interpolation::Cubic}) {
    for (ClassificationMode classification : {ClassificationMode::PreIntegrated, ClassificationMode::Post}) {
      RayCastParameters p;
      p.classification = classification;
      p.interpolation = interpolation;
      p.shading.enabled = classification == ClassificationMode::PreIntegrated;
      p.jitter = interpolation == Interpolation::Cubic;
      p.terminationThreshold = 1.0f;
      p.edgeRefinement = 3;
      p.edgeThreshold = 0.1f;
      const auto fast = frame(caster, view, p);
      const auto reference = rayCastReference(*steepBall(), table, p, view, {0, 0, 0});
      p.edgeRefinement = 1;
      const auto unrefined = rayCastReference(*steepBall(), table, p, view, {0, 0, 0});
      INFO("fast against reference " << psnr(fast, reference) << " dB; refined against unrefined reference "
                                     << psnr(reference, unrefined) << " dB");
      CHECK(psnr(fast, reference) >= 40.0);
      CHECK(reference != unrefined); // the reference refines too
    }
  }
}

TEST_CASE("edge refinement: sub-steps and threshold are clamped as documented, MIP and AIP never refine", "[raycast][edges]") {
  RayCastParameters p;
  CHECK(edgeRefinementSteps(p, 4096).steps == 1); // off by default in core
  p.edgeRefinement = 4;
  p.edgeThreshold = 0.05f;
  CHECK(edgeRefinementSteps(p, 4096).steps == 4);
  CHECK(edgeRefinementSteps(p, 4096).span == Approx(204.8f));
  p.edgeRefinement = 0;
  CHECK(edgeRefinementSteps(p, 4096).steps == 1);
  p.edgeRefinement = -7;
  CHECK(edgeRefinementSteps(p, 4096).steps == 1);
  p.edgeRefinement = 1000;
  CHECK(edgeRefinementSteps(p, 4096).steps == kMaxEdgeRefinement);
  p.edgeThreshold = -1.0f;
  CHECK(edgeRefinementSteps(p, 4096).span == 0.0f);
  p.edgeThreshold = std::numeric_limits<float>::quiet_NaN();
  CHECK(edgeRefinementSteps(p, 4096).steps == 1);
  p.edgeThreshold = 0.05f;
  p.mode = CompositingMode::Mip;
  CHECK(edgeRefinementSteps(p, 4096).steps == 1);
  p.mode = CompositingMode::Aip;
  CHECK(edgeRefinementSteps(p, 4096).steps == 1);
  // The casters clamp alike: 1000 sub-steps draw the image of kMaxEdgeRefinement.
  RayCaster& caster = casterFor(steepBall());
  const RayCastView view = orthoView(volumeBox(*steepBall()), {0.45f, 0.8f, -0.35f}, 32, 32);
  p = RayCastParameters{};
  p.classification = ClassificationMode::PreIntegrated;
  p.edgeRefinement = 1000;
  const auto many = render(caster, view, p);
  p.edgeRefinement = kMaxEdgeRefinement;
  CHECK(render(caster, view, p) == many);
  p.edgeRefinement = 2;
  CHECK(render(caster, view, p) != many);
}
