#include "VolumeTestFiles.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/RawReader.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace shapetf;
using shapetf::test::bytesOf;
using shapetf::test::ramp;

namespace {

VolumeLoadOptions rawOptions(const std::string& file, VoxelType type, int x, int y, int z) {
  VolumeLoadOptions o;
  o.fileName = file;
  o.format = VolumeFormat::RAW;
  o.voxelType = type;
  o.dimensions = {{x, y, z}};
  return o;
}

} // namespace

TEST_CASE("raw: 16-bit little-endian volume keeps every value, dims and spacing", "[raw]") {
  const std::string dir = test::makeTempDir("raw-u16");
  const auto values = ramp<std::uint16_t>(4 * 3 * 2, [](std::size_t i) { return 1000 + 37 * i; });
  test::writeBytes(dir + "/v.raw", bytesOf(values));
  auto o = rawOptions(dir + "/v.raw", VoxelType::UNSIGNED_SHORT, 4, 3, 2);
  o.spacing = {{0.5f, 0.75f, 2.0f}};
  const Volume v = readRawVolume(o);
  CHECK(v.dims == std::array<int, 3>{{4, 3, 2}});
  CHECK(v.spacing == std::array<float, 3>{{0.5f, 0.75f, 2.0f}});
  CHECK(v.voxels == values);
  CHECK(v.valueOffset == 0.0f);
  CHECK(v.valueScale == 1.0f);
  CHECK(v.valueAt(3, 2, 1) == 1000.0f + 37.0f * 23.0f);
  CHECK(v.minValue == 1000.0f);
  CHECK(v.maxValue == 1000.0f + 37.0f * 23.0f);
  CHECK(v.bitsUsed == 11);
}

TEST_CASE("raw: header size, big endian and rescale to HU", "[raw]") {
  const std::string dir = test::makeTempDir("raw-be");
  const auto values = ramp<std::int16_t>(8, [](std::size_t i) { return -1024 + 500 * static_cast<int>(i); });
  test::writeBytes(dir + "/v.raw", std::string(100, 'x') + bytesOf(values, true));
  auto o = rawOptions(dir + "/v.raw", VoxelType::SHORT, 2, 2, 2);
  o.byteOrder = ByteOrder::BIG;
  o.headerSize = 100;
  o.rescaleSlope = 0.5f;
  o.rescaleIntercept = 10.0f;
  const Volume v = readRawVolume(o);
  for (int i = 0; i < 8; ++i) CHECK(v.valueAt(i % 2, (i / 2) % 2, i / 4) == Approx(0.5f * values[i] + 10.0f));
  // Signed CT convention: stored = sample + 1024.
  CHECK(v.voxels[0] == 0);
  CHECK(v.minValue == Approx(-502.0f));
}

TEST_CASE("raw.gz: gzip-compressed bytes read like raw", "[raw]") {
  const std::string dir = test::makeTempDir("raw-gz");
  const auto values = ramp<std::uint8_t>(5 * 5 * 5, [](std::size_t i) { return i % 256; });
  test::writeGzip(dir + "/v.raw.gz", std::string(16, '\0') + bytesOf(values));
  auto o = rawOptions(dir + "/v.raw.gz", VoxelType::UNSIGNED_BYTE, 5, 5, 5);
  o.headerSize = 16;
  o.format = VolumeFormat::AUTO;
  const Volume v = loadVolume(o);
  CHECK(v.voxels == std::vector<std::uint16_t>(values.begin(), values.end()));
  CHECK(v.bitsUsed == 8);
}

TEST_CASE("raw: every voxel type maps to the right data values", "[raw]") {
  const std::string dir = test::makeTempDir("raw-types");
  SECTION("SIGNED_BYTE") {
    test::writeBytes(dir + "/v.raw", bytesOf(std::vector<std::int8_t>{-128, -1, 0, 127}));
    const Volume v = readRawVolume(rawOptions(dir + "/v.raw", VoxelType::SIGNED_BYTE, 4, 1, 1));
    CHECK(v.valueAt(0, 0, 0) == -128.0f);
    CHECK(v.valueAt(1, 0, 0) == -1.0f);
    CHECK(v.valueAt(3, 0, 0) == 127.0f);
  }
  SECTION("INT with a small range stays exact") {
    test::writeBytes(dir + "/v.raw", bytesOf(std::vector<std::int32_t>{-2000, 0, 3000, 40000}));
    const Volume v = readRawVolume(rawOptions(dir + "/v.raw", VoxelType::INT, 4, 1, 1));
    CHECK(v.valueAt(0, 0, 0) == -2000.0f);
    CHECK(v.valueAt(2, 0, 0) == 3000.0f);
    CHECK(v.valueAt(3, 0, 0) == 40000.0f);
    CHECK(v.valueScale == 1.0f);
  }
  SECTION("INT with a wide range is quantized within half a step") {
    const std::vector<std::int32_t> in{-1000000, 0, 12345, 1000000};
    test::writeBytes(dir + "/v.raw", bytesOf(in));
    const Volume v = readRawVolume(rawOptions(dir + "/v.raw", VoxelType::INT, 4, 1, 1));
    const float step = 2000000.0f / 65535.0f;
    for (int i = 0; i < 4; ++i) CHECK(std::fabs(v.valueAt(i, 0, 0) - float(in[i])) <= 0.5f * step + 0.1f);
    CHECK(v.minValue == Approx(-1000000.0f));
    CHECK(v.maxValue == Approx(1000000.0f));
    CHECK(v.bitsUsed == 16);
  }
  SECTION("FLOAT with fractions is quantized, whole-number FLOAT is exact") {
    const std::vector<float> in{-0.5f, 0.25f, 0.3f, 1.5f};
    test::writeBytes(dir + "/v.raw", bytesOf(in));
    const Volume v = readRawVolume(rawOptions(dir + "/v.raw", VoxelType::FLOAT, 4, 1, 1));
    for (int i = 0; i < 4; ++i) CHECK(v.valueAt(i, 0, 0) == Approx(in[i]).margin(2.0 / 65535));
    test::writeBytes(dir + "/w.raw", bytesOf(std::vector<float>{-1024.0f, 0.0f, 3071.0f, 40.0f}));
    const Volume w = readRawVolume(rawOptions(dir + "/w.raw", VoxelType::FLOAT, 4, 1, 1));
    CHECK(w.valueAt(0, 0, 0) == -1024.0f);
    CHECK(w.valueAt(2, 0, 0) == 3071.0f);
    CHECK(w.bitsUsed == 12);
  }
  SECTION("FLOAT beyond 2^31 is quantized, not cast") {
    test::writeBytes(dir + "/v.raw", bytesOf(std::vector<float>{1e30f, 1e30f, 1e30f, 1e30f}));
    const Volume v = readRawVolume(rawOptions(dir + "/v.raw", VoxelType::FLOAT, 4, 1, 1));
    CHECK(v.valueAt(0, 0, 0) == 1e30f);
    CHECK(v.voxels[0] == 0);
  }
  SECTION("a rescale that overflows float is refused") {
    test::writeBytes(dir + "/v.raw", bytesOf(std::vector<std::int32_t>{0, 1000, 2000, 30000}));
    auto o = rawOptions(dir + "/v.raw", VoxelType::INT, 4, 1, 1);
    o.rescaleSlope = 1e36f;
    CHECK_THROWS_WITH(readRawVolume(o), Catch::Contains("overflow"));
  }
  SECTION("FLOAT NaN is refused with the sample index") {
    test::writeBytes(dir + "/v.raw", bytesOf(std::vector<float>{0.0f, std::nanf(""), 1.0f, 2.0f}));
    CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/v.raw", VoxelType::FLOAT, 4, 1, 1)),
                      Catch::Contains("v.raw") && Catch::Contains("sample 1"));
  }
}

TEST_CASE("raw: bitsUsed is checked against the data", "[raw]") {
  const std::string dir = test::makeTempDir("raw-bits");
  test::writeBytes(dir + "/v.raw", bytesOf(std::vector<std::uint16_t>{0, 4095, 4096, 1}));
  auto o = rawOptions(dir + "/v.raw", VoxelType::UNSIGNED_SHORT, 4, 1, 1);
  o.bitsUsed = 12;
  CHECK_THROWS_WITH(readRawVolume(o), Catch::Contains("4096") && Catch::Contains("bitsUsed 12"));
  o.bitsUsed = 13;
  CHECK(readRawVolume(o).bitsUsed == 13);
}

TEST_CASE("raw: missing file, truncated and too long files are refused by name", "[raw][errors]") {
  const std::string dir = test::makeTempDir("raw-bad");
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/none.raw", VoxelType::UNSIGNED_BYTE, 2, 2, 2)),
                    Catch::Contains("none.raw") && Catch::Contains("no such file"));
  test::writeBytes(dir + "/short.raw", std::string(7, '\1'));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/short.raw", VoxelType::UNSIGNED_BYTE, 2, 2, 2)),
                    Catch::Contains("short.raw") && Catch::Contains("truncated") && Catch::Contains("7 bytes"));
  test::writeBytes(dir + "/long.raw", std::string(9, '\1'));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/long.raw", VoxelType::UNSIGNED_BYTE, 2, 2, 2)),
                    Catch::Contains("long.raw") && Catch::Contains("1 bytes more"));
  test::writeGzip(dir + "/short.raw.gz", std::string(7, '\1'));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/short.raw.gz", VoxelType::UNSIGNED_BYTE, 2, 2, 2)),
                    Catch::Contains("short.raw.gz") && Catch::Contains("truncated"));
  test::writeGzip(dir + "/long.raw.gz", std::string(10, '\1'));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/long.raw.gz", VoxelType::UNSIGNED_BYTE, 2, 2, 2)),
                    Catch::Contains("long.raw.gz") && Catch::Contains("2 bytes more"));
  std::string corrupt = std::string("\x1f\x8b\x08\x00", 4) + std::string(40, '\x55');
  test::writeBytes(dir + "/corrupt.raw.gz", corrupt);
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/corrupt.raw.gz", VoxelType::UNSIGNED_BYTE, 2, 2, 2)),
                    Catch::Contains("corrupt.raw.gz"));
}

TEST_CASE("raw: absurd dimensions are refused before any allocation", "[raw][errors]") {
  const std::string dir = test::makeTempDir("raw-dims");
  test::writeBytes(dir + "/v.raw", std::string(8, '\0'));
  const std::string f = dir + "/v.raw";
  CHECK_THROWS_WITH(readRawVolume(rawOptions(f, VoxelType::UNSIGNED_BYTE, 0, 2, 2)), Catch::Contains("dimension x = 0"));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(f, VoxelType::UNSIGNED_BYTE, 2, -5, 2)), Catch::Contains("dimension y = -5"));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(f, VoxelType::UNSIGNED_BYTE, 2, 2, 70000)), Catch::Contains("dimension z = 70000"));
  // 65536^3 would overflow 32 bits many times over; 2^48 voxels is far above the limit.
  CHECK_THROWS_WITH(readRawVolume(rawOptions(f, VoxelType::UNSIGNED_BYTE, 65536, 65536, 65536)),
                    Catch::Contains("more than the limit"));
  // Within the voxel limit but far larger than the file: the size check comes before allocation.
  CHECK_THROWS_WITH(readRawVolume(rawOptions(f, VoxelType::FLOAT, 1024, 1024, 1024)), Catch::Contains("truncated"));
  test::writeGzip(dir + "/v.raw.gz", std::string(8, '\0'));
  CHECK_THROWS_WITH(readRawVolume(rawOptions(dir + "/v.raw.gz", VoxelType::FLOAT, 1024, 1024, 1024)),
                    Catch::Contains("cannot hold"));
  auto o = rawOptions(f, VoxelType::UNSIGNED_BYTE, 2, 2, 2);
  o.spacing = {{1.0f, std::nanf(""), 1.0f}};
  CHECK_THROWS_WITH(readRawVolume(o), Catch::Contains("spacing y"));
  o.spacing = {{1.0f, 1.0f, 1.0f}};
  o.rescaleSlope = 0.0f;
  CHECK_THROWS_WITH(readRawVolume(o), Catch::Contains("rescale slope"));
}

TEST_CASE("raw: progress runs from 0 to 1 and a cancel stops the load", "[raw][progress]") {
  const std::string dir = test::makeTempDir("raw-progress");
  test::writeBytes(dir + "/v.raw", std::string(64 * 64 * 64 * 2, '\2'));
  auto o = rawOptions(dir + "/v.raw", VoxelType::UNSIGNED_SHORT, 64, 64, 64);
  std::vector<float> seen;
  loadVolume(o, [&](float f) { seen.push_back(f); return true; });
  REQUIRE(seen.size() >= 3);
  CHECK(seen.front() == 0.0f);
  CHECK(seen.back() == 1.0f);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
  int calls = 0;
  CHECK_THROWS_WITH(loadVolume(o, [&](float) { return ++calls < 2; }), Catch::Contains("v.raw: loading cancelled"));
}

TEST_CASE("loadVolume: AUTO detection by content and name", "[raw][detect]") {
  const std::string dir = test::makeTempDir("detect");
  test::writeBytes(dir + "/a.nhdr", "NRRD0004\ntype: uchar\n");
  test::writeBytes(dir + "/b.data", "NRRD0005\n");
  test::writeBytes(dir + "/c.bin", std::string(64, '\0'));
  test::writeBytes(dir + "/d.dcm", std::string(10, '\0'));
  CHECK(detectVolumeFormat(dir + "/a.nhdr") == VolumeFormat::NRRD);
  CHECK(detectVolumeFormat(dir + "/b.data") == VolumeFormat::NRRD);
  CHECK(detectVolumeFormat(dir + "/c.bin") == VolumeFormat::RAW);
  CHECK(detectVolumeFormat(dir + "/d.dcm") == VolumeFormat::DICOM);
  CHECK(detectVolumeFormat(dir) == VolumeFormat::DICOM);
  CHECK_THROWS_WITH(detectVolumeFormat(dir + "/none"), Catch::Contains("no such file"));
  VolumeLoadOptions o;
  o.fileName = dir + "/c.bin";
  CHECK_THROWS_WITH(loadVolume(o), Catch::Contains("c.bin") && Catch::Contains("needs its dimensions"));
  o.fileName.clear();
  CHECK_THROWS_WITH(loadVolume(o), Catch::Contains("no file name"));
}
