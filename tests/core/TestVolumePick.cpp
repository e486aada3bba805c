// core/VolumePick: the first sample along a ray whose LUT opacity passes the threshold, on the
// procedural HU phantom, checked against an independent scan of the voxels along the ray.
#include <catch2/catch.hpp>

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/core/VolumePick.h>

#include <cmath>

namespace {

constexpr int kSize = 48;

const shapetf::Volume& phantom() {
  static const shapetf::Volume volume = shapetf::makeHeadPhantom(kSize);
  return volume;
}

// 12-bit CT: entry i is HU -1024 + i. Bone (>= 900 HU) opaque white-ish, everything else `rest`.
shapetf::Classification boneTable(float boneAlpha, float rest = 0.0f) {
  std::vector<shapetf::Rgb> colors(4096, shapetf::Rgb{0.2f, 0.3f, 0.4f});
  std::vector<float> alpha(4096, rest);
  for (int i = 1024 + 900; i < 4096; ++i) {
    colors[static_cast<std::size_t>(i)] = {0.9f, 0.8f, 0.7f};
    alpha[static_cast<std::size_t>(i)] = boneAlpha;
  }
  return shapetf::makeClassification(colors, alpha, -1024.0f, 3072.0f);
}

// A ray along +y (from the face, anterior, backwards) through the centres of column (i, k).
struct Column {
  int i, k;
  shapetf::Vec3 origin() const {
    const auto& v = phantom();
    const auto c = shapetf::voxelCentre(v.dims, v.spacing, i, 0, k);
    return {c[0], -200.0f, c[2]};
  }
  // The first voxel j along the column whose value is bone (>= 900 HU); -1 when none.
  int firstBoneVoxel() const {
    for (int j = 0; j < kSize; ++j)
      if (phantom().valueAt(i, j, k) >= 900.0f) return j;
    return -1;
  }
};

} // namespace

TEST_CASE("a pick ray stops at the first sample whose opacity passes the threshold", "[pick]") {
  const auto& v = phantom();
  const auto table = boneTable(1.0f);
  for (const Column column : {Column{24, 20}, Column{18, 16}, Column{30, 22}}) {
    const int j0 = column.firstBoneVoxel();
    REQUIRE(j0 > 0);
    const auto hit = shapetf::pickVolume(v, table, column.origin(), {0.0f, 1.0f, 0.0f});
    REQUIRE(hit);
    INFO("column " << column.i << ", " << column.k << ": first bone voxel j = " << j0 << ", hit voxel j = " << hit->voxel[1]
                   << " at " << hit->value << " HU");
    // Along the column the value is linear between voxel centres; the crossing of 900 HU lies
    // between voxel j0 - 1 and j0, so the hit's nearest voxel is one of the two.
    CHECK(hit->voxel[0] == column.i);
    CHECK(hit->voxel[2] == column.k);
    CHECK((hit->voxel[1] == j0 || hit->voxel[1] == j0 - 1));
    const float yLo = shapetf::voxelCentre(v.dims, v.spacing, 0, j0 - 1, 0)[1];
    const float yHi = shapetf::voxelCentre(v.dims, v.spacing, 0, j0, 0)[1];
    CHECK(hit->position.y > yLo);
    CHECK(hit->position.y <= yHi + 1e-3f);
    // The value at the hit is bone, a quarter voxel earlier it was not.
    CHECK(hit->value >= 900.0f);
    const float before = shapetf::interpolatedStoredValue(v, hit->position - shapetf::Vec3{0.0f, 0.25f * v.spacing[1], 0.0f});
    CHECK(v.valueOffset + v.valueScale * before < 900.0f);
    // The value is the linear interpolation of the two voxels; the voxel value is that voxel's.
    const float a = v.valueAt(column.i, j0 - 1, column.k), b = v.valueAt(column.i, j0, column.k);
    const float f = (hit->position.y - yLo) / (yHi - yLo);
    CHECK(hit->value == Approx(a + (b - a) * f).margin(0.05));
    CHECK(hit->voxelValue == v.valueAt(hit->voxel[0], hit->voxel[1], hit->voxel[2]));
    CHECK(hit->rgba.r == Approx(0.9f));
    CHECK(hit->rgba.a == Approx(1.0f));
    CHECK(hit->distance == Approx(hit->position.y + 200.0f).margin(1e-3));
  }
}

TEST_CASE("a pick misses when the TF is transparent, below the threshold, or the ray misses", "[pick]") {
  const auto& v = phantom();
  const Column column{24, 20};
  CHECK_FALSE(shapetf::pickVolume(v, boneTable(0.0f), column.origin(), {0, 1, 0}));
  shapetf::VolumePickOptions high;
  high.opacityThreshold = 0.5f;
  CHECK_FALSE(shapetf::pickVolume(v, boneTable(0.3f), column.origin(), {0, 1, 0}, high));
  CHECK(shapetf::pickVolume(v, boneTable(0.5f), column.origin(), {0, 1, 0}, high));
  // Threshold 0: the first sample with any opacity, here the air at the box's face.
  shapetf::VolumePickOptions any;
  any.opacityThreshold = 0.0f;
  const auto first = shapetf::pickVolume(v, boneTable(1.0f, 0.01f), column.origin(), {0, 1, 0}, any);
  REQUIRE(first);
  CHECK(first->position.y == Approx(shapetf::volumeBox(v).min.y));
  CHECK(first->value == Approx(-1000.0f).margin(1.0));
  CHECK(first->voxel[1] == 0);
  // Away from the box, backwards, zero direction, empty table.
  CHECK_FALSE(shapetf::pickVolume(v, boneTable(1.0f), {500.0f, -200.0f, 0.0f}, {0, 1, 0}));
  CHECK_FALSE(shapetf::pickVolume(v, boneTable(1.0f), column.origin(), {0, -1, 0}));
  CHECK_FALSE(shapetf::pickVolume(v, boneTable(1.0f), column.origin(), {0, 0, 0}));
  CHECK_FALSE(shapetf::pickVolume(v, shapetf::Classification{}, column.origin(), {0, 1, 0}));
}

TEST_CASE("a clip plane and the distance range skip samples", "[pick]") {
  const auto& v = phantom();
  const Column column{24, 20};
  const auto table = boneTable(1.0f);
  const auto front = shapetf::pickVolume(v, table, column.origin(), {0, 1, 0});
  REQUIRE(front);
  // Keep y >= front + 30 mm: past the frontal bone, the next bone is the occipital one.
  shapetf::VolumePickOptions clipped;
  const float cut = front->position.y + 30.0f;
  clipped.clipPlanes.push_back({{0.0f, 1.0f, 0.0f, -cut}});
  const auto back = shapetf::pickVolume(v, table, column.origin(), {0, 1, 0}, clipped);
  REQUIRE(back);
  CHECK(back->position.y >= cut);
  CHECK(back->value >= 900.0f);
  CHECK(back->voxel[1] > front->voxel[1] + 5);
  shapetf::VolumePickOptions range;
  range.minDistance = cut + 200.0f;
  const auto ranged = shapetf::pickVolume(v, table, column.origin(), {0, 1, 0}, range);
  REQUIRE(ranged);
  // Its samples start at the range's start, not on the clipped ray's lattice: within a voxel.
  CHECK(std::abs(ranged->voxel[1] - back->voxel[1]) <= 1);
  range.maxDistance = range.minDistance - 1.0f;
  CHECK_FALSE(shapetf::pickVolume(v, table, column.origin(), {0, 1, 0}, range));
}

TEST_CASE("the picked position in the patient frame follows the file's orientation and origin", "[pick]") {
  shapetf::Volume v = phantom();
  // A mirrored, permuted grid: i along -y, j along +x, k along +z, origin (10, 20, 30).
  shapetf::setVolumeOrientation(v, {{{{0, -1, 0}}, {{1, 0, 0}}, {{0, 0, 1}}}}, {10, 20, 30}, "test");
  const Column column{24, 20};
  const auto hit = shapetf::pickVolume(v, boneTable(1.0f), column.origin(), {0, 1, 0});
  REQUIRE(hit);
  // The pick works in the unturned box: the same voxel as without orientation.
  const auto plain = shapetf::pickVolume(phantom(), boneTable(1.0f), column.origin(), {0, 1, 0});
  REQUIRE(plain);
  CHECK(hit->voxel == plain->voxel);
  // Continuous index of the hit, then the file's affine: origin + sum index_a spacing_a dir_a.
  const shapetf::Box box = shapetf::volumeBox(v);
  const float ci = (hit->position.x - box.min.x) / v.spacing[0] - 0.5f;
  const float cj = (hit->position.y - box.min.y) / v.spacing[1] - 0.5f;
  const float ck = (hit->position.z - box.min.z) / v.spacing[2] - 0.5f;
  CHECK(hit->patientPosition.x == Approx(10.0f + cj * v.spacing[1]));
  CHECK(hit->patientPosition.y == Approx(20.0f - ci * v.spacing[0]));
  CHECK(hit->patientPosition.z == Approx(30.0f + ck * v.spacing[2]));
}
