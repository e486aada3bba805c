// Loading the real volumes of ../shared/data. The expected numbers come from
// tests/data/expected_values.py, which reads the files without ShapeTF (Python's gzip/struct, and
// gdcmraw + opj_decompress for the JPEG 2000 DICOM series).

#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <catch2/catch.hpp>

using namespace shapetf;

namespace {

struct Voxel {
  int x, y, z;
  float value;
};

Volume load(const std::string& relative) {
  const std::string path = test::dataPath(relative);
  test::requireDataOrSkip(path);
  VolumeLoadOptions o;
  o.fileName = path;
  return loadVolume(o);
}

void checkVoxels(const Volume& v, std::initializer_list<Voxel> voxels) {
  for (const Voxel& p : voxels) {
    INFO("voxel " << p.x << " " << p.y << " " << p.z);
    CHECK(v.valueAt(p.x, p.y, p.z) == p.value);
  }
}

} // namespace

TEST_CASE("data: headsq, NRRD with 93 detached slice files", "[data]") {
  const Volume v = load("headsq/quarter.nhdr");
  CHECK(v.dims == std::array<int, 3>{{64, 64, 93}});
  CHECK(v.spacing[0] == Approx(3.2f));
  CHECK(v.spacing[1] == Approx(3.2f));
  CHECK(v.spacing[2] == Approx(1.5f));
  CHECK(v.minValue == 0.0f);
  CHECK(v.maxValue == 3926.0f);
  CHECK(v.bitsUsed == 12);
  checkVoxels(v, {{0, 0, 0, 0.0f}, {32, 32, 46, 122.0f}, {20, 40, 10, 1077.0f}, {63, 63, 92, 0.0f}, {10, 30, 60, 106.0f}});
}

TEST_CASE("data: aneurism, 256^3 uint8 raw.gz", "[data]") {
  const std::string path = test::dataPath("aneurism/aneurism.raw.gz");
  test::requireDataOrSkip(path);
  VolumeLoadOptions o;
  o.fileName = path;
  o.voxelType = VoxelType::UNSIGNED_BYTE;
  o.dimensions = {{256, 256, 256}};
  const Volume v = loadVolume(o);
  CHECK(v.dims == std::array<int, 3>{{256, 256, 256}});
  CHECK(v.spacing == std::array<float, 3>{{1.0f, 1.0f, 1.0f}});
  CHECK(v.minValue == 0.0f);
  CHECK(v.maxValue == 255.0f);
  CHECK(v.bitsUsed == 8);
  CHECK(v.valueOffset == 0.0f);
  checkVoxels(v, {{0, 0, 0, 0.0f}, {128, 96, 128, 255.0f}, {192, 176, 128, 13.0f}, {112, 96, 160, 166.0f},
                  {128, 112, 160, 46.0f}, {255, 255, 255, 0.0f}});
  // The same file read as 16-bit is refused: 16 MiB cannot be 256^3 shorts.
  o.voxelType = VoxelType::UNSIGNED_SHORT;
  CHECK_THROWS_WITH(loadVolume(o), Catch::Contains("aneurism.raw.gz") && Catch::Contains("truncated"));
}

TEST_CASE("data: TotalSegmentator CTA, NIfTI gzip int16 in HU", "[data]") {
  const Volume v = load("totalseg/ct_cropped.nii.gz");
  CHECK(v.dims == std::array<int, 3>{{120, 126, 164}});
  for (float s : v.spacing) CHECK(s == Approx(1.5f));
  CHECK(v.minValue == -1078.0f);
  CHECK(v.maxValue == 3343.0f);
  checkVoxels(v, {{0, 0, 0, -108.0f}, {60, 63, 82, 422.0f}, {30, 90, 120, -845.0f}, {119, 125, 163, 66.0f}});
}

TEST_CASE("data: TotalSegmentator abdomen, NIfTI gzip int16 in HU", "[data]") {
  const Volume v = load("totalseg/example_ct_sm.nii.gz");
  CHECK(v.dims == std::array<int, 3>{{122, 101, 30}});
  for (float s : v.spacing) CHECK(s == Approx(3.0f));
  CHECK(v.minValue == -1100.0f);
  CHECK(v.maxValue == 1207.0f);
  checkVoxels(v, {{0, 0, 0, -1024.0f}, {61, 50, 15, 0.0f}, {20, 80, 5, -97.0f}, {121, 100, 29, -997.0f}});
}

TEST_CASE("data: Siemens JPEG 2000 DICOM series, 20 slices ordered by position", "[data]") {
  std::vector<float> seen;
  const std::string path = test::dataPath("dicom/siemens-j2k");
  test::requireDataOrSkip(path);
  VolumeLoadOptions o;
  o.fileName = path;
  const Volume v = loadVolume(o, [&](float f) { seen.push_back(f); return true; });
  CHECK(v.dims == std::array<int, 3>{{512, 512, 20}});
  CHECK(v.spacing[0] == Approx(0.9765625f));
  CHECK(v.spacing[1] == Approx(0.9765625f));
  CHECK(v.spacing[2] == Approx(2.0f));
  CHECK(v.unit == "HU");
  CHECK(v.minValue == -1024.0f);
  CHECK(v.maxValue == 1839.0f);
  checkVoxels(v, {{0, 0, 0, -1024.0f}, {256, 256, 0, 86.0f}, {256, 300, 10, 152.0f}, {100, 400, 19, -945.0f},
                  {511, 511, 19, -1024.0f}});
  CHECK(seen.size() > 20);
  CHECK(seen.back() == 1.0f);
}

TEST_CASE("data: CT_small.dcm, one explicit little-endian slice", "[data]") {
  const Volume v = load("dicom/CT_small.dcm");
  CHECK(v.dims == std::array<int, 3>{{128, 128, 1}});
  CHECK(v.spacing[0] == Approx(0.661468f));
  CHECK(v.spacing[1] == Approx(0.661468f));
  CHECK(v.spacing[2] == Approx(5.0f));
  CHECK(v.unit == "HU");
  CHECK(v.minValue == -896.0f);
  CHECK(v.maxValue == 1167.0f);
  checkVoxels(v, {{0, 0, 0, -849.0f}, {64, 64, 0, 904.0f}, {30, 90, 0, 28.0f}, {127, 127, 0, -115.0f}});
}
