#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/Histogram.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/io/VoxelConversion.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

using namespace shapetf;

namespace {

Volume line(std::vector<std::uint16_t> stored, float offset = 0.0f, float scale = 1.0f) {
  Volume v;
  v.dims = {{static_cast<int>(stored.size()), 1, 1}};
  v.voxels = std::move(stored);
  v.valueOffset = offset;
  v.valueScale = scale;
  const auto [mn, mx] = std::minmax_element(v.voxels.begin(), v.voxels.end());
  v.minValue = offset + scale * *mn;
  v.maxValue = offset + scale * *mx;
  return v;
}

} // namespace

TEST_CASE("histogram: bins are half-open, the last one closed, outside values are counted apart", "[histogram]") {
  const Volume v = line({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 20}, -5.0f, 1.0f); // values -5..5 and 15
  const Histogram h = computeHistogram(v, 5, -5.0f, 5.0f);                    // width 2
  REQUIRE(h.counts.size() == 5);
  CHECK(h.counts == std::vector<float>{2, 2, 2, 2, 3});
  CHECK(h.outside == 1);
  CHECK(h.lo == -5.0f);
  CHECK(h.hi == 5.0f);
}

TEST_CASE("histogram: default range is the data range and counts every voxel", "[histogram]") {
  shapetf::HeadPhantomOptions full;
  full.size = 24;
  full.coverage = shapetf::HeadPhantomCoverage::FULL_HEAD; // the whole brain, not a CTA's slab
  const Volume p = makeHeadPhantom(full);
  const Histogram h = computeHistogram(p, 256);
  CHECK(h.lo == p.minValue);
  CHECK(h.hi == p.maxValue);
  CHECK(std::accumulate(h.counts.begin(), h.counts.end(), 0.0) == double(p.voxelCount()));
  CHECK(h.outside == 0);
  // Brain at 30 HU (with +-4 HU noise) lands in the bin that holds 30 and its neighbours.
  const int brainBin = static_cast<int>((30.0f - h.lo) / (h.hi - h.lo) * 256);
  CHECK(h.counts[brainBin - 1] + h.counts[brainBin] + h.counts[brainBin + 1] > 0.05f * p.voxelCount());
  const Volume flat = line({7, 7, 7});
  const Histogram f = computeHistogram(flat, 4);
  CHECK(f.lo == 7.0f);
  CHECK(f.hi == 8.0f);
  CHECK(f.counts == std::vector<float>{3, 0, 0, 0});
  const Histogram e = computeHistogram(Volume{}, 3);
  CHECK(e.counts == std::vector<float>{0, 0, 0});
}

TEST_CASE("histogram: scaled data values decide the bin", "[histogram]") {
  const Volume v = line({0, 1, 2, 3}, 100.0f, 0.5f); // 100, 100.5, 101, 101.5
  const Histogram h = computeHistogram(v, 2, 100.0f, 102.0f);
  CHECK(h.counts == std::vector<float>{2, 2});
}

TEST_CASE("histogram: bad bins or range are refused with the value", "[histogram][errors]") {
  const Volume v = line({1, 2});
  CHECK_THROWS_WITH(computeHistogram(v, 0), Catch::Contains("bins 0"));
  CHECK_THROWS_WITH(computeHistogram(v, kMaxHistogramBins + 1), Catch::Contains("bins 65537"));
  CHECK_THROWS_AS(computeHistogram(v, 4, 3.0f, 3.0f), Error);
  CHECK_THROWS_AS(computeHistogram(v, 4, std::nanf(""), 3.0f), Error);
}

TEST_CASE("model matrix: texture coordinates to mm, centred on the origin", "[geometry]") {
  const Matrix4 m = volumeModelMatrix({{100, 50, 20}}, {{0.5f, 1.0f, 2.5f}});
  const auto apply = [&](float u, float v, float w) {
    std::array<float, 3> p{};
    for (int c = 0; c < 3; ++c) p[c] = u * m[0][c] + v * m[1][c] + w * m[2][c] + m[3][c];
    return p;
  };
  CHECK(apply(0, 0, 0) == std::array<float, 3>{{-25.0f, -25.0f, -25.0f}});
  CHECK(apply(1, 1, 1) == std::array<float, 3>{{25.0f, 25.0f, 25.0f}});
  CHECK(apply(0.5f, 0.5f, 0.5f) == std::array<float, 3>{{0.0f, 0.0f, 0.0f}});
  CHECK(m[3][3] == 1.0f);
  CHECK(m[0][3] == 0.0f);
  // Voxel centres sit half a voxel inside the box.
  const auto c0 = voxelCentre({{100, 50, 20}}, {{0.5f, 1.0f, 2.5f}}, 0, 0, 0);
  CHECK(c0[0] == Approx(-24.75f));
  CHECK(c0[2] == Approx(-23.75f));
  const auto c1 = voxelCentre({{100, 50, 20}}, {{0.5f, 1.0f, 2.5f}}, 99, 49, 19);
  CHECK(c1[0] == Approx(24.75f));
}

TEST_CASE("conversion: signed data below -1024 shifts by its minimum and stays exact", "[conversion]") {
  std::vector<std::int16_t> in{-3000, -1024, 0, 20000};
  Volume v;
  v.dims = {{4, 1, 1}};
  samplesToVolume("mem", {reinterpret_cast<unsigned char*>(in.data()), 4, VoxelType::SHORT, nativeByteOrder()}, 1.0f,
                  0.0f, 0, v);
  for (int i = 0; i < 4; ++i) CHECK(v.valueAt(i, 0, 0) == float(in[i]));
  CHECK(v.voxels[0] == 0);
  CHECK(v.valueOffset == -3000.0f);
  CHECK(v.bitsUsed == 15);
  Volume wrong;
  wrong.dims = {{3, 1, 1}};
  CHECK_THROWS_WITH(samplesToVolume("mem", {reinterpret_cast<unsigned char*>(in.data()), 4, VoxelType::SHORT,
                                            nativeByteOrder()}, 1.0f, 0.0f, 0, wrong),
                    Catch::Contains("4 samples for 3 voxels"));
}
