#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using shapetf::makeHeadPhantom;
using shapetf::Volume;

namespace {

const Volume& phantom128() {
  static const Volume v = makeHeadPhantom(128);
  return v;
}

// Voxel index nearest to a position in mm (the phantom is centred on the origin).
int nearest(const Volume& v, int axis, float mm) {
  return static_cast<int>(std::floor(mm / v.spacing[axis] + 0.5f * v.dims[axis]));
}

float valueNear(const Volume& v, float x, float y, float z) {
  return v.valueAt(nearest(v, 0, x), nearest(v, 1, y), nearest(v, 2, z));
}

// Largest value within `r` voxels of a position.
float maxNear(const Volume& v, float x, float y, float z, int r) {
  float best = -1e9f;
  const int ci = nearest(v, 0, x), cj = nearest(v, 1, y), ck = nearest(v, 2, z);
  for (int k = ck - r; k <= ck + r; ++k)
    for (int j = cj - r; j <= cj + r; ++j)
      for (int i = ci - r; i <= ci + r; ++i) best = std::max(best, v.valueAt(i, j, k));
  return best;
}

} // namespace

TEST_CASE("head phantom has the documented shape, spacing and value mapping", "[phantom]") {
  const Volume& v = phantom128();
  CHECK(v.dims == std::array<int, 3>{{128, 128, 128}});
  CHECK(v.voxels.size() == 128u * 128u * 128u);
  for (float s : v.spacing) CHECK(s == Approx(250.0f / 128.0f));
  CHECK(v.valueOffset == -1024.0f);
  CHECK(v.valueScale == 1.0f);
  CHECK(v.bitsUsed == 12);
  CHECK(v.unit == "HU");
  const auto [mn, mx] = std::minmax_element(v.voxels.begin(), v.voxels.end());
  CHECK(v.minValue == -1024.0f + *mn);
  CHECK(v.maxValue == -1024.0f + *mx);
  CHECK(*mx < 4096);
}

TEST_CASE("head phantom is about 200 mm wide", "[phantom]") {
  const Volume& v = phantom128();
  const int j = v.dims[1] / 2, k = v.dims[2] / 2;
  int tissue = 0;
  for (int i = 0; i < v.dims[0]; ++i)
    if (v.valueAt(i, j, k) > -1000.0f) ++tissue;
  CHECK(std::fabs(tissue * v.spacing[0] - 200.0f) <= 2.0f * v.spacing[0]);
}

TEST_CASE("head phantom values fall only in the documented tissue ranges", "[phantom]") {
  const Volume& v = phantom128();
  int air = 0, soft = 0, vessel = 0, bone = 0, other = 0;
  for (std::uint16_t s : v.voxels) {
    const float hu = v.valueOffset + s;
    if (hu == -1000.0f) ++air;
    else if (hu >= 26.0f && hu <= 44.0f) ++soft;
    else if (hu >= 196.0f && hu <= 454.0f) ++vessel;
    else if (hu >= 996.0f && hu <= 1804.0f) ++bone;
    else ++other;
  }
  CHECK(other == 0);
  CHECK(air > 0);
  CHECK(soft > 0);
  CHECK(bone > 0);
  CHECK(vessel > 0);
  // The vessel tree is a small fraction of the head, the skull a thin shell.
  CHECK(vessel < soft / 20);
  CHECK(bone < soft / 2);
  CHECK(v.maxValue > 1700.0f);
}

TEST_CASE("head phantom tissues sit where the header says", "[phantom]") {
  const Volume& v = phantom128();
  CHECK(v.valueAt(0, 0, 0) == -1000.0f);
  CHECK(v.valueAt(127, 127, 127) == -1000.0f);
  // Brain away from every vessel.
  const float brain = valueNear(v, 40.0f, -20.0f, 40.0f);
  CHECK(brain >= 26.0f);
  CHECK(brain <= 34.0f);
  // Scalp just inside the skin at +x (skin at 100 mm, scalp 4 mm).
  const float scalp = valueNear(v, 98.0f, 0.0f, 0.0f);
  CHECK(scalp >= 36.0f);
  CHECK(scalp <= 44.0f);
  // Middle of the skull (96 to 89 mm along +x) is diploe near 1000 HU, its surfaces near 1800.
  CHECK(maxNear(v, 92.5f, 0.0f, 0.0f, 2) > 1500.0f);
  float minBone = 1e9f;
  for (int i = nearest(v, 0, 90.5f); i <= nearest(v, 0, 95.0f); ++i)
    minBone = std::min(minBone, v.valueAt(i, v.dims[1] / 2, v.dims[2] / 2));
  CHECK(minBone >= 996.0f);
  CHECK(minBone < 1400.0f);
  // The aneurysm sac centre, and vessels on the ring and a carotid.
  const float sac = valueNear(v, 0.0f, 32.0f, -26.0f);
  CHECK(sac >= 355.0f);
  CHECK(sac <= 384.0f);
  CHECK(maxNear(v, 22.0f * std::cos(0.785f), 26.0f * std::sin(0.785f), -30.0f, 1) >= 300.0f);
  CHECK(maxNear(v, -22.0f * std::cos(0.785f), -26.0f * std::sin(0.785f), -30.0f, 1) >= 300.0f);
  CHECK(maxNear(v, 22.0f, 10.0f, -85.0f, 1) >= 300.0f);
}

TEST_CASE("head phantom is deterministic and the seed changes only the noise", "[phantom]") {
  const Volume a = makeHeadPhantom(48, 7);
  const Volume b = makeHeadPhantom(48, 7);
  CHECK(a.voxels == b.voxels);
  CHECK(a.minValue == b.minValue);
  CHECK(a.maxValue == b.maxValue);
  const Volume c = makeHeadPhantom(48, 8);
  CHECK(a.voxels != c.voxels);
  int maxDiff = 0;
  for (std::size_t i = 0; i < a.voxels.size(); ++i)
    maxDiff = std::max(maxDiff, std::abs(int(a.voxels[i]) - int(c.voxels[i])));
  CHECK(maxDiff <= 2 * shapetf::kHeadPhantomNoise);
}

TEST_CASE("head phantom keeps its vessels on a coarse grid", "[phantom]") {
  const Volume v = makeHeadPhantom(32);
  int vessel = 0;
  for (std::uint16_t s : v.voxels) {
    const float hu = v.valueOffset + s;
    if (hu >= 196.0f && hu <= 454.0f) ++vessel;
  }
  CHECK(vessel > 20);
}

TEST_CASE("head phantom refuses sizes outside the documented limits", "[phantom]") {
  CHECK_THROWS_WITH(makeHeadPhantom(7), Catch::Contains("size 7"));
  CHECK_THROWS_WITH(makeHeadPhantom(513), Catch::Contains("size 513"));
  CHECK_THROWS_AS(makeHeadPhantom(-1), shapetf::Error);
  CHECK_NOTHROW(makeHeadPhantom(shapetf::kHeadPhantomMinSize));
}
