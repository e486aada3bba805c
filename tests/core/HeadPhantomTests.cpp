#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using shapetf::HeadPhantomCoverage;
using shapetf::HeadPhantomImage;
using shapetf::HeadPhantomLabel;
using shapetf::HeadPhantomOptions;
using shapetf::makeHeadPhantom;
using shapetf::makeHeadPhantomImage;
using shapetf::Volume;

namespace {

const HeadPhantomImage& phantom128() {
  static const HeadPhantomImage v = makeHeadPhantomImage(HeadPhantomOptions{});
  return v;
}

// Voxel index nearest to a position in mm (the phantom is centred on the origin).
int nearest(const Volume& v, int axis, float mm) {
  return static_cast<int>(std::floor(mm / v.spacing[axis] + 0.5f * v.dims[axis]));
}

std::size_t indexNear(const Volume& v, float x, float y, float z) {
  return (static_cast<std::size_t>(nearest(v, 2, z)) * v.dims[1] + nearest(v, 1, y)) * v.dims[0] + nearest(v, 0, x);
}

float valueNear(const Volume& v, float x, float y, float z) {
  return v.valueAt(nearest(v, 0, x), nearest(v, 1, y), nearest(v, 2, z));
}

HeadPhantomLabel labelNear(const HeadPhantomImage& p, float x, float y, float z) {
  return static_cast<HeadPhantomLabel>(p.labels[indexNear(p.volume, x, y, z)]);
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

// Largest jump between x-neighbours on the line y = z = 0 (the skull and skin cross it twice).
float largestJump(const Volume& v) {
  float jump = 0.0f;
  const int j = nearest(v, 1, 0.0f), k = nearest(v, 2, 0.0f);
  for (int i = 1; i < v.dims[0]; ++i) jump = std::max(jump, std::fabs(v.valueAt(i, j, k) - v.valueAt(i - 1, j, k)));
  return jump;
}

} // namespace

TEST_CASE("head phantom has the documented shape, spacing and value mapping", "[phantom]") {
  const Volume& v = phantom128().volume;
  CHECK(v.dims == std::array<int, 3>{{128, 128, 128}});
  CHECK(v.voxels.size() == 128u * 128u * 128u);
  CHECK(phantom128().labels.size() == v.voxels.size());
  for (float s : v.spacing) CHECK(s == Approx(250.0f / 128.0f));
  CHECK(v.valueOffset == -1024.0f);
  CHECK(v.valueScale == 1.0f);
  CHECK(v.bitsUsed == 12);
  CHECK(v.unit == "HU");
  const auto [mn, mx] = std::minmax_element(v.voxels.begin(), v.voxels.end());
  CHECK(v.minValue == -1024.0f + *mn);
  CHECK(v.maxValue == -1024.0f + *mx);
  CHECK(*mx < 4096);
  CHECK(makeHeadPhantom(128).voxels == v.voxels); // the two-argument form is the default options
}

TEST_CASE("head phantom is about 200 mm wide", "[phantom]") {
  const Volume& v = phantom128().volume;
  const int j = v.dims[1] / 2, k = v.dims[2] / 2;
  int tissue = 0;
  for (int i = 0; i < v.dims[0]; ++i)
    if (v.valueAt(i, j, k) > -500.0f) ++tissue;
  CHECK(std::fabs(tissue * v.spacing[0] - 200.0f) <= 2.0f * v.spacing[0]);
}

TEST_CASE("head phantom: every voxel is a mean of the tissues around it", "[phantom]") {
  // Partial volume and the PSF (support 2 voxels) average tissues: a voxel's value lies within the
  // values of the tissues labelled in its 5x5x5 neighbourhood, widened by the noise; a voxel whose
  // whole neighbourhood is one tissue has that tissue's value.
  const HeadPhantomImage& p = phantom128();
  const Volume& v = p.volume;
  const float lo[6] = {-1000, 40, 1000, 30, 200, 250}, hi[6] = {-1000, 40, 1800, 30, 450, 380};
  const float slack = shapetf::kHeadPhantomNoise + 1.0f;
  int outside = 0, pureAir = 0, pureBrain = 0, seen[6] = {};
  for (int k = 2; k < v.dims[2] - 2; k += 2)
    for (int j = 2; j < v.dims[1] - 2; ++j)
      for (int i = 2; i < v.dims[0] - 2; ++i) {
        float a = 1e9f, b = -1e9f;
        for (int c = k - 2; c <= k + 2; ++c)
          for (int y = j - 2; y <= j + 2; ++y)
            for (int x = i - 2; x <= i + 2; ++x) {
              const int l = p.labels[(static_cast<std::size_t>(c) * 128 + y) * 128 + x];
              a = std::min(a, lo[l]);
              b = std::max(b, hi[l]);
            }
        const int label = p.labels[(static_cast<std::size_t>(k) * 128 + j) * 128 + i];
        ++seen[label];
        const float hu = v.valueAt(i, j, k);
        if (hu < a - slack || hu > b + slack) {
          if (outside++ < 5) UNSCOPED_INFO("label " << label << " at " << i << "," << j << "," << k << ": " << hu << " HU");
        }
        if (a == b && label == 0) ++pureAir;
        if (a == b && label == 3) ++pureBrain;
      }
  CHECK(outside == 0);
  CHECK(pureAir > 100000);
  CHECK(pureBrain > 50000);
  for (int c : seen) CHECK(c > 0);
  CHECK(seen[int(HeadPhantomLabel::VESSEL)] < seen[int(HeadPhantomLabel::BRAIN)] / 20);
}

TEST_CASE("head phantom: labels and tissues sit where the header says", "[phantom]") {
  const HeadPhantomImage& p = phantom128();
  const Volume& v = p.volume;
  CHECK(v.valueAt(0, 0, 0) == -1000.0f);
  CHECK(v.valueAt(127, 127, 127) == -1000.0f);
  CHECK(labelNear(p, 40.0f, 20.0f, -40.0f) == HeadPhantomLabel::BRAIN);
  const float brain = valueNear(v, 40.0f, 20.0f, -40.0f);
  CHECK(brain >= 25.0f);
  CHECK(brain <= 35.0f);
  CHECK(labelNear(p, 98.0f, 0.0f, 0.0f) == HeadPhantomLabel::SCALP);
  CHECK(labelNear(p, 92.5f, 0.0f, 0.0f) == HeadPhantomLabel::BONE);
  CHECK(labelNear(p, 102.0f, 0.0f, 0.0f) == HeadPhantomLabel::AIR);
  CHECK(maxNear(v, 92.5f, 0.0f, 0.0f, 2) > 1500.0f);
  // LPS: the aneurysm sac at the front (y = -32 mm), the basilar artery at the back.
  CHECK(labelNear(p, 0.0f, -32.0f, -26.0f) == HeadPhantomLabel::ANEURYSM);
  CHECK(labelNear(p, 0.0f, 32.0f, -26.0f) == HeadPhantomLabel::BRAIN);
  const float sac = valueNear(v, 0.0f, -32.0f, -26.0f);
  CHECK(sac >= 340.0f);
  CHECK(sac <= 385.0f);
  // The ring of the circle of Willis at z = -30 mm, and a carotid from below.
  const float c = std::cos(0.785f), s = std::sin(0.785f);
  CHECK(labelNear(p, 22.0f * c, 26.0f * s, -30.0f) == HeadPhantomLabel::VESSEL);
  CHECK(maxNear(v, 22.0f * c, 26.0f * s, -30.0f, 1) >= 300.0f);
  CHECK(maxNear(v, -22.0f * c, -26.0f * s, -30.0f, 1) >= 300.0f);
  CHECK(maxNear(v, 22.0f, -10.0f, -85.0f, 1) >= 300.0f);
}

TEST_CASE("head phantom: the CTA scan range ends above the circle of Willis, FULL_HEAD keeps the cap", "[phantom]") {
  HeadPhantomOptions o;
  o.size = 64;
  const HeadPhantomImage cta = makeHeadPhantomImage(o);
  o.coverage = HeadPhantomCoverage::FULL_HEAD;
  const HeadPhantomImage full = makeHeadPhantomImage(o);
  const Volume& v = cta.volume;
  int tissueAbove = 0, capVoxels = 0;
  for (int k = 0; k < 64; ++k) {
    const float z = (k + 0.5f - 32.0f) * v.spacing[2];
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        const std::size_t at = (static_cast<std::size_t>(k) * 64 + j) * 64 + i;
        if (z > shapetf::kHeadPhantomCtaTop + 2.0f * v.spacing[2]) {
          if (v.voxels[at] != -1000 + 1024 || cta.labels[at] != 0) ++tissueAbove;
          if (full.labels[at] == static_cast<std::uint8_t>(HeadPhantomLabel::BONE)) ++capVoxels;
        } else if (z < shapetf::kHeadPhantomCtaTop - 2.0f * v.spacing[2]) {
          // Below the top the two coverages are the same image.
          if (v.voxels[at] != full.volume.voxels[at]) ++tissueAbove;
        }
      }
  }
  CHECK(tissueAbove == 0);
  CHECK(capVoxels > 500);
  // The circle of Willis and the aneurysm are inside the scan, the vertex is not.
  CHECK(labelNear(cta, 0.0f, -32.0f, -26.0f) == HeadPhantomLabel::ANEURYSM);
  CHECK(labelNear(cta, 0.0f, 0.0f, 95.0f) == HeadPhantomLabel::AIR);
  CHECK(labelNear(full, 0.0f, 0.0f, 95.0f) == HeadPhantomLabel::BONE);
}

TEST_CASE("head phantom: boundaries are partial-volume means, not stair-steps", "[phantom]") {
  HeadPhantomOptions o;
  o.coverage = HeadPhantomCoverage::FULL_HEAD;
  o.noise = false;
  o.psfFwhmVoxels = 0.0f;
  const Volume pv = makeHeadPhantom(o);
  // Voxels on the skin (air -1000 HU outside, scalp 40 HU inside): value = -1000 + 1040 x the
  // fraction of the voxel cube inside the ellipsoid, here counted on 16^3 subsamples per voxel.
  const float s = pv.spacing[0];
  const float ax = 100.0f, ay = 115.0f, az = 105.0f;
  const auto inside = [&](float x, float y, float z) { return (x / ax) * (x / ax) + (y / ay) * (y / ay) + (z / az) * (z / az) <= 1.0f; };
  int tested = 0;
  float worst = 0.0f;
  for (int k = 0; k < 128; k += 3)
    for (int j = 0; j < 128; j += 5)
      for (int i = 0; i < 128; ++i) {
        const float x = (i + 0.5f - 64.0f) * s, y = (j + 0.5f - 64.0f) * s, z = (k + 0.5f - 64.0f) * s;
        const float r = std::sqrt((x / ax) * (x / ax) + (y / ay) * (y / ay) + (z / az) * (z / az));
        if (std::fabs(r - 1.0f) * 100.0f > 0.9f * s) continue; // only voxels the skin may cross
        int in = 0;
        for (int c = 0; c < 16; ++c)
          for (int b = 0; b < 16; ++b)
            for (int a = 0; a < 16; ++a)
              in += inside(x + ((a + 0.5f) / 16 - 0.5f) * s, y + ((b + 0.5f) / 16 - 0.5f) * s, z + ((c + 0.5f) / 16 - 0.5f) * s);
        const float expected = -1000.0f + 1040.0f * static_cast<float>(in) / 4096.0f;
        worst = std::max(worst, std::fabs(pv.valueAt(i, j, k) - expected));
        ++tested;
      }
  INFO(tested << " skin voxels, largest difference " << worst << " HU");
  CHECK(tested > 200);
  CHECK(worst <= 0.03f * 1040.0f);

  // Across skin and skull: the point-sampled phantom jumps by whole contrasts between neighbours,
  // the partial-volume one less, and with the scanner's PSF less again.
  o.partialVolume = false;
  const float stairs = largestJump(makeHeadPhantom(o));
  o.partialVolume = true;
  const float footprint = largestJump(pv);
  o.psfFwhmVoxels = 1.0f;
  const float scanner = largestJump(makeHeadPhantom(o));
  INFO("largest neighbour jump: point-sampled " << stairs << ", footprint mean " << footprint << ", with PSF " << scanner);
  // The sharpest contrast is brain (30 HU) against the inner table (1800 HU): 1770 HU. A Gaussian
  // PSF of 1 voxel FWHM over the voxel's box gives an edge of sigma 0.51 voxels, whose steepest
  // step between neighbours is 67 % of the contrast.
  CHECK(stairs >= 0.9f * 1770.0f);
  CHECK(footprint < 0.9f * stairs);
  CHECK(scanner < footprint);
  CHECK(scanner <= 0.7f * 1770.0f);
}

TEST_CASE("head phantom is deterministic and the seed changes only the noise", "[phantom]") {
  HeadPhantomOptions o;
  o.size = 48;
  o.seed = 7;
  const HeadPhantomImage a = makeHeadPhantomImage(o);
  const HeadPhantomImage b = makeHeadPhantomImage(o);
  CHECK(a.volume.voxels == b.volume.voxels);
  CHECK(a.labels == b.labels);
  CHECK(a.volume.minValue == b.volume.minValue);
  CHECK(a.volume.maxValue == b.volume.maxValue);
  o.seed = 8;
  const HeadPhantomImage c = makeHeadPhantomImage(o);
  CHECK(a.volume.voxels != c.volume.voxels);
  CHECK(a.labels == c.labels);
  int maxDiff = 0;
  for (std::size_t i = 0; i < a.volume.voxels.size(); ++i)
    maxDiff = std::max(maxDiff, std::abs(int(a.volume.voxels[i]) - int(c.volume.voxels[i])));
  CHECK(maxDiff <= 2 * shapetf::kHeadPhantomNoise);
}

TEST_CASE("head phantom keeps its vessels on a coarse grid", "[phantom]") {
  const HeadPhantomImage p = makeHeadPhantomImage(HeadPhantomOptions{32});
  const auto vessels = std::count(p.labels.begin(), p.labels.end(), static_cast<std::uint8_t>(HeadPhantomLabel::VESSEL));
  CHECK(vessels > 20);
  CHECK(std::count(p.labels.begin(), p.labels.end(), static_cast<std::uint8_t>(HeadPhantomLabel::ANEURYSM)) > 0);
  float brightest = -1000.0f;
  for (std::size_t i = 0; i < p.labels.size(); ++i)
    if (p.labels[i] == static_cast<std::uint8_t>(HeadPhantomLabel::VESSEL))
      brightest = std::max(brightest, p.volume.valueOffset + p.volume.voxels[i]);
  CHECK(brightest > 200.0f);
}

TEST_CASE("head phantom refuses sizes and PSF widths outside the documented limits", "[phantom]") {
  CHECK_THROWS_WITH(makeHeadPhantom(7), Catch::Contains("size 7"));
  CHECK_THROWS_WITH(makeHeadPhantom(513), Catch::Contains("size 513"));
  CHECK_THROWS_AS(makeHeadPhantom(-1), shapetf::Error);
  CHECK_NOTHROW(makeHeadPhantom(shapetf::kHeadPhantomMinSize));
  HeadPhantomOptions o;
  o.size = 16;
  o.psfFwhmVoxels = 5.0f;
  CHECK_THROWS_WITH(makeHeadPhantom(o), Catch::Contains("psfFwhmVoxels"));
  o.psfFwhmVoxels = std::nanf("");
  CHECK_THROWS_WITH(makeHeadPhantom(o), Catch::Contains("psfFwhmVoxels"));
}
