// Patient orientation of the real volumes, checked against anatomy: with the file's orientation
// applied (LPS), the spine lies posterior of the body in the TotalSegmentator CT, and headsq's
// cranium lies superior of its neck.

#include "support/TestSupport.h"

#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace shapetf;

namespace {

Volume load(const std::string& relative) {
  const std::string path = test::dataPath(relative);
  test::requireDataOrSkip(path);
  VolumeLoadOptions o;
  o.fileName = path;
  return loadVolume(o);
}

// LPS position (mm) of voxel (i, j, k) from Volume::direction and origin.
std::array<double, 3> patient(const Volume& v, int i, int j, int k) {
  const int idx[3] = {i, j, k};
  std::array<double, 3> p{{v.origin[0], v.origin[1], v.origin[2]}};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) p[c] += double(idx[a]) * v.spacing[a] * v.direction[a][c];
  return p;
}

// Mean LPS position of the voxels whose value lies in [lo, hi] (and within `band` mm of x = midX).
std::array<double, 3> centroid(const Volume& v, float lo, float hi, double midX = 0.0, double band = 1e9) {
  std::array<double, 3> sum{};
  double n = 0;
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i) {
        const float value = v.valueAt(i, j, k);
        if (value < lo || value > hi) continue;
        const auto p = patient(v, i, j, k);
        if (std::abs(p[0] - midX) > band) continue;
        for (int c = 0; c < 3; ++c) sum[c] += p[c];
        ++n;
      }
  REQUIRE(n > 0);
  for (auto& s : sum) s /= n;
  return sum;
}

} // namespace

TEST_CASE("data: the TotalSegmentator CT's sform puts the spine posterior (LPS +y)", "[data][orientation]") {
  const Volume v = load("totalseg/ct_cropped.nii.gz");
  // The sform is RAS with x and y negative: the identity in LPS.
  CHECK(hasIdentityOrientation(v));
  const auto body = centroid(v, -200.0f, 3000.0f);
  // Bone on the midline: the vertebral bodies (behind) outweigh the sternum (in front).
  const auto bone = centroid(v, 700.0f, 3000.0f, body[0], 15.0);
  INFO("body centroid y " << body[1] << " mm, midline bone centroid y " << bone[1] << " mm");
  CHECK(bone[1] > body[1] + 10.0);
}

TEST_CASE("data: headsq's left-handed space puts the cranium superior of the neck (LPS +z)", "[data][orientation]") {
  const Volume v = load("headsq/quarter.nhdr");
  CHECK(v.direction[2] == std::array<float, 3>{{0.0f, 0.0f, -1.0f}});
  // Tissue cross-section (values above the air level) per slice, at the patient's top and bottom.
  const auto area = [&](int k) {
    int n = 0;
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i) n += v.valueAt(i, j, k) > 500.0f;
    return n;
  };
  const int topSlice = patient(v, 0, 0, 0)[2] > patient(v, 0, 0, v.dims[2] - 1)[2] ? 0 : v.dims[2] - 1;
  const int bottomSlice = v.dims[2] - 1 - topSlice;
  const int step = topSlice == 0 ? 1 : -1;
  int top = 0, bottom = 0;
  for (int s = 0; s < 10; ++s) {
    top += area(topSlice + step * s);
    bottom += area(bottomSlice - step * s);
  }
  INFO("tissue voxels in the 10 most superior slices " << top << ", in the 10 most inferior " << bottom);
  CHECK(top > bottom);
}
