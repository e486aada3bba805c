// The CPU ray caster's packets of 2 x 2 rays (core/RayCasterPackets.cpp,
// core/RayCasterPacketMarch.h), which draw every pre-integrated ALPHA frame: a pixel does not
// depend on the rays it is marched with, the frames are the bytes of the one-ray loop the packets
// replaced, the visible depth bounds (core/VisibleDepthBounds.h) change no byte and no sample
// count, and rays of more than 2^24 samples end.

#include "core/RayCasterFixture.h"

#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCaster.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

using namespace shapetf;
using namespace shapetf::test;

namespace {

// Odd sizes: the last column and row of packets are partial.
constexpr int kWidth = 45, kHeight = 31;

struct Setting {
  const char* name;
  bool perspective, fold, shading, jitter;
  int refinement;
};

// Orthographic and perspective, folded and unfolded tables, shading, jitter (neighbouring rays
// then start on different planes) and edge refinement.
const Setting kSettings[] = {
    {"orthographic", false, true, false, false, 1},
    {"orthographic, refined, shaded, jittered", false, true, true, true, 3},
    {"orthographic, unfolded, jittered", false, false, false, true, 1},
    {"perspective, refined", true, true, false, false, 3},
    {"perspective, shaded, jittered", true, true, true, true, 1},
};

RayCaster& packetCaster() {
  static RayCaster caster(2);
  static const bool ready = [] {
    caster.setVolume(rayCastPhantom(), 1);
    caster.setTable(std::make_shared<const Classification>(vesselBoneTable(0.3f, 0.8f, 300.0f)), 1);
    return true;
  }();
  (void)ready;
  return caster;
}

std::vector<std::uint8_t> render(const Setting& s, const RayCastView& view, bool bounds = true) {
  RayCaster& caster = packetCaster();
  caster.setFoldSlabLength(s.fold);
  caster.setVisibleDepthBounds(bounds);
  RayCastParameters p;
  p.classification = ClassificationMode::PreIntegrated;
  p.shading.enabled = s.shading;
  p.jitter = s.jitter;
  p.edgeRefinement = s.refinement;
  std::vector<std::uint8_t> rgba;
  caster.render(view, p, rgba);
  caster.setFoldSlabLength(true);
  caster.setVisibleDepthBounds(true);
  return rgba;
}

RayCastView viewOf(const Setting& s) {
  const Box box = volumeBox(*rayCastPhantom());
  const Vec3 direction{0.5f, 0.8f, -0.3f};
  return s.perspective ? perspectiveView(box, direction, kWidth, kHeight) : orthoView(box, direction, kWidth, kHeight);
}

std::uint64_t fnv(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

} // namespace

TEST_CASE("packets: a pixel is the same whatever the other rays of its packet do", "[raycast][packets]") {
  // Opaque geometry in front of some pixels: at the near plane (their rays take no sample) or
  // half-way (their rays end early), in a pattern that gives most packets one or two such lanes.
  for (const Setting& s : kSettings) {
    const RayCastView view = viewOf(s);
    const std::vector<std::uint8_t> free = render(s, view);
    RayCastView blocked = view;
    blocked.depth.assign(static_cast<std::size_t>(kWidth * kHeight), 1.0f);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        float& z = blocked.depth[static_cast<std::size_t>(y * kWidth + x)];
        if ((7 * x + 3 * y) % 4 == 0) z = 0.0f;
        else if ((x + 2 * y) % 5 == 1) z = 0.5f;
      }
    const std::vector<std::uint8_t> partnered = render(s, blocked);
    int same = 0, different = 0, changedBlocked = 0;
    for (std::size_t i = 0; i < blocked.depth.size(); ++i) {
      const bool equal = std::equal(free.begin() + 4 * i, free.begin() + 4 * i + 4, partnered.begin() + 4 * i);
      if (blocked.depth[i] < 1.0f) {
        changedBlocked += equal ? 0 : 1;
        continue;
      }
      (equal ? same : different) += 1;
    }
    INFO(s.name << ": " << same << " free pixels the same, " << different << " different; " << changedBlocked
                << " blocked pixels changed");
    CHECK(different == 0);
    CHECK(same > 0);
    CHECK(changedBlocked > 30); // the geometry did cut rays short (measured: 42-56 pixels)
  }
}

TEST_CASE("packets: the frames are the one-ray loop's, byte for byte", "[raycast][packets]") {
  // Hashes of the frames of the loop that drew pre-integrated ALPHA one ray at a time (commits
  // 9aeccfb to f02bcde) for the same scenes, recorded with it.
  const std::uint64_t hashes[] = {0xa17ae0e7e99da202ull, 0xeb3270eeaed384beull, 0x4b28e89ec4b80c4cull, 0x29e4512a12963ca1ull,
                                  0xe20d59ced91cdb93ull};
  for (std::size_t i = 0; i < std::size(kSettings); ++i) {
    const Setting& s = kSettings[i];
    const std::uint64_t h = fnv(render(s, viewOf(s)));
    INFO(s.name << ": hash 0x" << std::hex << h);
    CHECK(h == hashes[i]);
  }
}

TEST_CASE("packets: the visible depth bounds change no byte and no sample count", "[raycast][packets][bounds]") {
  const Box box = volumeBox(*rayCastPhantom());
  for (const Setting& s : kSettings) {
    for (const Vec3& direction : {Vec3{0.5f, 0.8f, -0.3f}, Vec3{0.0f, 1.0f, 0.0f}}) {
      const RayCastView view = s.perspective ? perspectiveView(box, direction, kWidth, kHeight) : orthoView(box, direction, kWidth, kHeight);
      const auto with = render(s, view, true);
      const auto samplesWith = packetCaster().statistics().samples;
      const auto without = render(s, view, false);
      const auto samplesWithout = packetCaster().statistics().samples;
      INFO(s.name);
      CHECK(with == without);
      CHECK(samplesWith == samplesWithout);
      CHECK(samplesWith > 0);
    }
  }
}

TEST_CASE("packets: a ray of more than 2^24 samples takes every one and ends", "[raycast][packets]") {
  // One pixel through the phantom's centre at 1/500000 of a voxel per sample: sample indices pass
  // 2^24, where a float counter would stop counting.
  RayCaster caster(1);
  caster.setVolume(rayCastPhantom(), 1);
  // Opaque enough that a slab of 2e-6 voxels keeps a non-zero opacity in the halves of the folded
  // table (below 2^-25 they are 0).
  caster.setTable(std::make_shared<const Classification>(vesselBoneTable(0.9f, 0.9f, 1.0f)), 1);
  const Box box = volumeBox(*rayCastPhantom());
  const RayCastView view = orthoView(box, {0.0f, 0.0f, 1.0f}, 1, 1);
  RayCastParameters p;
  p.classification = ClassificationMode::PreIntegrated;
  p.sampleDistance = 2e-6f;
  p.skipEmptySpace = false;
  p.terminationThreshold = 2.0f;
  const float voxel = rayCastPhantom()->spacing[0];
  const RaySegment segment = raySegment(view, box, voxel, p, 0, 0);
  REQUIRE(segment.count > (1 << 24));
  std::vector<std::uint8_t> rgba;
  caster.render(view, p, rgba);
  CHECK(caster.statistics().samples == static_cast<std::uint64_t>(segment.count));
  CHECK(rgba[3] > 0); // the slabs of bone and vessels add up
}

TEST_CASE("packets: leaping drops no slab that leaves a visible cell, whatever the cells' size", "[raycast][packets]") {
  // A bright wall of voxels one voxel past the range of the cells beside it: cells of s voxels
  // along x cover [c s - 0.5, (c + 1) s - 0.5) and read voxels c s - 1 .. (c + 1) s. A wall at
  // x = 9 is (c + 1) s + 1 for s = 1, 2 and 4: a ray towards -x whose sample k - 1 lies in
  // [(c + 1) s, (c + 1) s + 0.5) reads the wall there, and its sample k stands in cell c, whose
  // range does not hold the wall. A wall at x = 6 is (c + 1) s - 2, the same for rays towards +x.
  // The slab from k - 1 to k carries the wall's value, so it must be taken though its back sample
  // stands in an empty cell. Jittered, slightly oblique rays put k - 1 at every phase. Every frame
  // must be the one without leaping, byte for byte. (Before that slab was taken, 303-332 bytes of
  // these frames differed, by up to 13.)
  const Classification band = vesselBoneTable(0.2f, 0.0f, 300.0f);
  struct Wall {
    std::size_t x;
    Vec3 direction;
  };
  for (const Wall& w : {Wall{9, {-1.0f, 0.13f, 0.07f}}, Wall{6, {1.0f, -0.11f, 0.05f}}}) {
    auto wall = std::make_shared<Volume>();
    wall->dims = {{24, 24, 24}};
    wall->valueOffset = -1024.0f; // stored 1024 + HU
    wall->voxels.assign(24u * 24u * 24u, std::uint16_t{1024});
    for (std::size_t zy = 0; zy < 24u * 24u; ++zy) wall->voxels[zy * 24u + w.x] = 1024 + 450; // in the vessel band
    const RayCastView view = orthoView(volumeBox(*wall), w.direction, 40, 40);
    for (const int cells : {4, 2, 1}) {
      RayCaster caster(2);
      caster.setCellSize(cells);
      caster.setVolume(wall, 1);
      caster.setTable(std::make_shared<const Classification>(band), 1);
      RayCastParameters p;
      p.classification = ClassificationMode::PreIntegrated;
      p.jitter = true;
      std::vector<std::uint8_t> leaping, every;
      caster.render(view, p, leaping);
      const auto samples = caster.statistics().samples;
      p.skipEmptySpace = false;
      caster.render(view, p, every);
      int worst = 0, differing = 0, lit = 0;
      for (std::size_t i = 0; i < every.size(); ++i) {
        const int d = std::abs(static_cast<int>(every[i]) - static_cast<int>(leaping[i]));
        worst = std::max(worst, d);
        differing += d > 0 ? 1 : 0;
        lit += i % 4 == 3 && every[i] > 0 ? 1 : 0;
      }
      INFO("wall at x = " << w.x << ", cells of " << cells << ": " << lit << " pixels lit; " << samples << " samples leaping, "
                          << caster.statistics().samples << " without; " << differing << " bytes differ, by up to " << worst);
      CHECK(lit > 500);
      CHECK(samples < caster.statistics().samples / 4);
      CHECK(worst == 0);
    }
  }
}
