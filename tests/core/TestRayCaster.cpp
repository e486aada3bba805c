// The ray-casting definition (core/RayCastView.h), its CPU reference and the fast multi-threaded
// caster (core/RayCaster.h): the fast one must give the reference's image on every mode, and its
// shortcuts (early termination, empty-space leaping) must save work without changing the image.
#include "core/RayCasterFixture.h"

#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/ReferenceRayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/ThreadPool.h>

#include <array>
#include <atomic>
#include <cmath>
#include <memory>

using namespace shapetf;
using namespace shapetf::test;

namespace {

constexpr int kSize = 96;

// Vessels red, bone a faint white ramp, the rest transparent.
Classification table(float vesselAlpha = 0.4f, float boneAlpha = 0.08f) { return vesselBoneTable(vesselAlpha, boneAlpha, 3000.0f); }

double compare(const RayCastView& view, const RayCastParameters& p, const Classification& t, const char* what) {
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(t), 1);
  const auto a = frame(caster, view, p);
  const auto ref = rayCastReference(*rayCastPhantom(), t, p, view, {0, 0, 0});
  const double db = psnr(a, ref);
  INFO(what << ": " << db << " dB, " << lit(ref) << " pixels lit");
  CHECK(lit(ref) > kSize * kSize / 20);
  CHECK(db >= 40.0);
  return db;
}

} // namespace

TEST_CASE("ray segments: box entry, sample lattice, clip planes, depth and jitter", "[raycast]") {
  Box box{{-10, -10, -10}, {10, 10, 10}};
  RayCastView view = orthoView(box, {0, 1, 0}, 4, 4);
  RayCastParameters p;
  p.sampleDistance = 0.5f;
  const RaySegment s = raySegment(view, box, 1.0f, p, 1, 2);
  // Looking along +y through the 20 mm box: the planes at -9.75, -9.25, ..., 9.75 (half a step in).
  CHECK(s.direction.y == Approx(1.0f));
  CHECK(s.count == 40);
  const Vec3 first = s.origin + s.direction * s.first;
  CHECK(first.y == Approx(-9.75f).margin(1e-4));
  CHECK(s.step == Approx(0.5f));
  CHECK(s.opacityRatio == Approx(0.5f));
  CHECK(s.aipWeight == Approx(0.5f / 20.0f));
  // Keep y >= 5 only: the first plane inside is 5.25.
  view.clipPlanes.push_back({0, 1, 0, -5});
  const RaySegment c = raySegment(view, box, 1.0f, p, 1, 2);
  CHECK((c.origin + c.direction * c.first).y == Approx(5.25f).margin(1e-4));
  CHECK(c.count == 10);
  // A plane that keeps nothing of the box.
  view.clipPlanes = {{0, 1, 0, -11}};
  CHECK(raySegment(view, box, 1.0f, p, 1, 2).count == 0);
  // Opaque geometry just behind the box centre (window depth 0.5 is the middle of near..far).
  view.clipPlanes.clear();
  view.depth.assign(16, 1.0f);
  view.depth[2 * 4 + 1] = 0.5001f;
  const RaySegment d = raySegment(view, box, 1.0f, p, 1, 2);
  CHECK((d.origin + d.direction * (d.first + (d.count - 1) * d.step)).y == Approx(-0.25f).margin(1e-3));
  CHECK(d.count == 20);
  view.depth.clear();
  p.jitter = true;
  const RaySegment j = raySegment(view, box, 1.0f, p, 1, 2);
  CHECK(j.first - s.first == Approx(jitterOffset(1, 2) * 0.5f).margin(1e-5));
  CHECK(jitterOffset(1, 2) == jitterOffset(1, 2));
  float mean = 0.0f;
  for (int i = 0; i < 1000; ++i) {
    const float o = jitterOffset(i % 37, i / 37);
    CHECK(o >= 0.0f);
    CHECK(o < 1.0f);
    mean += o / 1000.0f;
  }
  CHECK(mean == Approx(0.5f).margin(0.05f));
}

TEST_CASE("oblique perspective rays sample on the planes of the view axis", "[raycast]") {
  Box box{{-10, -10, -10}, {10, 10, 10}};
  // A perspective frustum looking along +y from y = -40: near plane at y = -30 (half size 6),
  // far plane at y = 30 (half size 42).
  RayCastView view;
  view.width = view.height = 8;
  Matrix4 objectToNdc{};
  // Built as the inverse of ndc -> object, which for a frustum is projective: solve it directly.
  // x_ndc = x / (0.2 (y + 40)), z_ndc likewise, y_ndc maps -30..30 to -1..1 projectively.
  const float n = 10.0f, f = 70.0f; // distances from the eye
  objectToNdc[0] = {{5.0f, 0.0f, 0.0f, 0.0f}};
  objectToNdc[2] = {{0.0f, 0.0f, 0.0f, 0.0f}};
  objectToNdc[1] = {{0.0f, 0.0f, (f + n) / (f - n), 1.0f}};
  objectToNdc[3] = {{0.0f, 0.0f, 40.0f * (f + n) / (f - n) - 2.0f * f * n / (f - n), 40.0f}};
  objectToNdc[2] = {{0.0f, 5.0f, 0.0f, 0.0f}};
  REQUIRE(invertMatrix(objectToNdc, view.ndcToObject));
  CHECK(viewAxis(view).y == Approx(1.0f));
  RayCastParameters p;
  const RaySegment s = raySegment(view, box, 1.0f, p, 7, 6);
  REQUIRE(s.count > 0);
  const float cosine = s.direction.y;
  CHECK(cosine < 0.99f);
  CHECK(s.step == Approx(1.0f / cosine));
  CHECK(s.opacityRatio == Approx(1.0f / cosine));
  for (int k = 0; k < s.count; k += 5) {
    const float y = (s.origin + s.direction * (s.first + static_cast<float>(k) * s.step)).y;
    CHECK(y - std::floor(y) == Approx(0.5f).margin(1e-3)); // on a plane y = m + 0.5
  }
}

TEST_CASE("matrix inverse and product", "[raycast]") {
  Matrix4 m{{{{2, 0, 0, 0}}, {{0, 0, 3, 0}}, {{0, -1, 0, 0}}, {{5, 6, 7, 1}}}};
  Matrix4 inv{};
  REQUIRE(invertMatrix(m, inv));
  const Matrix4 id = multiplyMatrix(m, inv);
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) CHECK(id[r][c] == Approx(r == c ? 1.0f : 0.0f).margin(1e-6));
  Matrix4 singular{};
  CHECK_FALSE(invertMatrix(singular, inv));
}

TEST_CASE("the fast caster matches the reference for ALPHA, MIP and AIP", "[raycast]") {
  const Box box = volumeBox(*rayCastPhantom());
  RayCastParameters p;
  p.terminationThreshold = 1.0f; // the reference never stops early
  compare(orthoView(box, {0.5f, 0.8f, -0.3f}, kSize, kSize), p, table(), "alpha");
  p.mode = CompositingMode::Mip;
  compare(orthoView(box, {-0.7f, 0.6f, 0.2f}, kSize, kSize), p, table(), "mip");
  p.mode = CompositingMode::Aip;
  compare(orthoView(box, {0.2f, -0.9f, 0.4f}, kSize, kSize), p, table(1.0f, 0.5f), "aip");
}

TEST_CASE("the fast caster matches the reference with shading, jitter, half steps and early termination", "[raycast]") {
  const Box box = volumeBox(*rayCastPhantom());
  const RayCastView view = orthoView(box, {0.5f, 0.8f, -0.3f}, kSize, kSize);
  RayCastParameters p;
  p.shading.enabled = true;
  compare(view, p, table(), "shaded, termination 0.99");
  p.shading.enabled = false;
  p.jitter = true;
  p.sampleDistance = 0.5f;
  compare(view, p, table(0.9f, 0.3f), "jittered, half voxel steps");
  p.jitter = false;
  p.sampleDistance = 2.0f;
  compare(view, p, table(0.9f, 0.3f), "two voxel steps");
}

TEST_CASE("the fast caster matches the reference with clip planes and opaque geometry", "[raycast]") {
  const Box box = volumeBox(*rayCastPhantom());
  RayCastView view = orthoView(box, {0.3f, 1.0f, -0.2f}, kSize, kSize);
  view.clipPlanes.push_back({1.0f, 0.2f, 0.0f, 2.0f});
  view.depth.assign(static_cast<std::size_t>(kSize) * kSize, 1.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x = kSize / 2; x < kSize; ++x) view.depth[static_cast<std::size_t>(y) * kSize + x] = 0.5f;
  RayCastParameters p;
  const double db = compare(view, p, table(), "clip + depth");
  // Both really cut: each image differs from the uncut one.
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(table()), 1);
  const auto cut = frame(caster, view, p);
  RayCastView plain = view;
  plain.clipPlanes.clear();
  CHECK(frame(caster, plain, p) != cut);
  plain = view;
  plain.depth.clear();
  CHECK(frame(caster, plain, p) != cut);
  CHECK(db > 40.0);
}

TEST_CASE("empty-space leaping and early termination save samples, not image", "[raycast]") {
  const Box box = volumeBox(*rayCastPhantom());
  const RayCastView view = orthoView(box, {0.5f, 0.8f, -0.3f}, kSize, kSize);
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(table(0.4f, 0.0f)), 1);
  RayCastParameters p;
  p.skipEmptySpace = false;
  p.terminationThreshold = 1.0f;
  const auto full = frame(caster, view, p);
  const auto fullSamples = caster.statistics().samples;
  p.skipEmptySpace = true;
  const auto skipped = frame(caster, view, p);
  const auto skippedSamples = caster.statistics().samples;
  CHECK(skipped == full); // leaping takes the same samples or only transparent ones
  CHECK(skippedSamples * 10 < fullSamples * 9); // 8^3 cells on a 40^3 phantom: coarse
  CHECK(caster.statistics().occupiedCells < caster.statistics().cells);
  caster.setTable(std::make_shared<const Classification>(table(0.5f, 0.0f)), 2);
  const auto opaque = frame(caster, view, p);
  const auto opaqueSamples = caster.statistics().samples;
  p.terminationThreshold = 0.9f;
  const auto terminated = frame(caster, view, p);
  CHECK(caster.statistics().samples < opaqueSamples);
  CHECK(psnr(terminated, opaque) >= 35.0);
}

TEST_CASE("a table change re-prepares only the table, an empty table draws nothing", "[raycast]") {
  RayCaster caster(2);
  const auto volume = rayCastPhantom();
  caster.setVolume(volume, 7);
  auto t = std::make_shared<const Classification>(table());
  caster.setTable(t, 1);
  caster.setTable(t, 1);
  CHECK(caster.statistics().volumePreparations == 1);
  CHECK(caster.statistics().tablePreparations == 1);
  caster.setTable(std::make_shared<const Classification>(table(0.8f)), 2);
  CHECK(caster.statistics().volumePreparations == 1);
  CHECK(caster.statistics().tablePreparations == 2);
  caster.setVolume(volume, 8); // a new revision of the same volume is prepared again
  CHECK(caster.statistics().volumePreparations == 2);
  caster.setTable(std::make_shared<const Classification>(), 3);
  std::vector<std::uint8_t> rgba;
  caster.render(orthoView(volumeBox(*volume), {0, 1, 0}, 16, 16), {}, rgba);
  REQUIRE(rgba.size() == 16u * 16u * 4u);
  CHECK(std::all_of(rgba.begin(), rgba.end(), [](std::uint8_t b) { return b == 0; }));
}

TEST_CASE("the thread pool runs every index once, frame after frame", "[raycast]") {
  ThreadPool pool(3);
  CHECK(pool.threadCount() == 3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(257);
    pool.run(257, [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); });
    for (auto& h : hits) REQUIRE(h.load() == 1);
  }
  pool.run(0, [](int) { FAIL("no job for an empty run"); });
  CHECK(ThreadPool(0).threadCount() >= 1);
}


TEST_CASE("pre-integrated ALPHA: the fast caster matches the reference, with leaping, shading and jitter", "[raycast]") {
  const Box box = volumeBox(*rayCastPhantom());
  const RayCastView view = orthoView(box, {0.5f, 0.8f, -0.3f}, kSize, kSize);
  RayCastParameters p;
  p.classification = ClassificationMode::PreIntegrated;
  p.terminationThreshold = 1.0f;
  compare(view, p, table(), "pre-integrated");
  p.terminationThreshold = 0.99f;
  p.shading.enabled = true;
  compare(view, p, table(), "pre-integrated, shaded");
  p.shading.enabled = false;
  p.jitter = true;
  p.sampleDistance = 2.0f;
  compare(view, p, table(0.9f, 0.3f), "pre-integrated, jittered two voxel steps");
  // The slab into a visible cell after a leap has a transparent front sample but is not
  // transparent: leaping must not change the image.
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(table(0.4f, 0.0f)), 1);
  p = RayCastParameters{};
  p.classification = ClassificationMode::PreIntegrated;
  p.terminationThreshold = 1.0f;
  p.skipEmptySpace = false;
  const auto full = frame(caster, view, p);
  const auto fullSamples = caster.statistics().samples;
  p.skipEmptySpace = true;
  CHECK(psnr(frame(caster, view, p), full) >= 50.0);
  CHECK(caster.statistics().samples < fullSamples);
  // Pre-integration differs from post at the same samples (the slabs see the TF between them).
  p.classification = ClassificationMode::Post;
  CHECK(frame(caster, view, p) != full);
}

TEST_CASE("pre-integrated table: built once per table or quality, not per frame or volume pass", "[raycast]") {
  RayCaster caster(2);
  caster.setVolume(rayCastPhantom(), 1);
  caster.setTable(std::make_shared<const Classification>(table()), 1);
  const RayCastView view = orthoView(volumeBox(*rayCastPhantom()), {0, 1, 0}, 16, 16);
  RayCastParameters p;
  std::vector<std::uint8_t> rgba;
  caster.render(view, p, rgba);
  CHECK(caster.statistics().preIntegrations == 0); // POST needs none
  p.classification = ClassificationMode::PreIntegrated;
  caster.render(view, p, rgba);
  caster.render(view, p, rgba);
  CHECK(caster.statistics().preIntegrations == 1);
  // 12-bit phantom: one grid point per spanned entry, capped at 512 for quality 0.5, 1024 for 1.
  CHECK(caster.statistics().preIntegratedSize == 512);
  p.preIntegrationQuality = 1.0f;
  caster.render(view, p, rgba);
  CHECK(caster.statistics().preIntegrations == 2);
  CHECK(caster.statistics().preIntegratedSize > 512);
  caster.setTable(std::make_shared<const Classification>(table(0.8f)), 2);
  caster.render(view, p, rgba);
  CHECK(caster.statistics().preIntegrations == 3);
  CHECK(caster.statistics().volumePreparations == 1);
  p.mode = CompositingMode::Mip; // MIP ignores the classification
  caster.render(view, p, rgba);
  CHECK(caster.statistics().preIntegrations == 3);
}
