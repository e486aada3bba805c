#include "VolumeTestFiles.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/DicomReader.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <gdcmAttribute.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>

using namespace shapetf;

namespace {

struct SliceSpec {
  std::string series = "1.2.826.0.1.3680043.2.1125.1";
  double z = 0.0;
  double intercept = -1024.0;
  double slope = 1.0;
  int nx = 4, ny = 3;
  std::int16_t base = 0; // pixel (i) = base + i
  bool jpeg2000 = false;
};

void writeSlice(const std::string& path, const SliceSpec& s) {
  gdcm::ImageWriter w;
  gdcm::Image& img = w.GetImage();
  img.SetNumberOfDimensions(2);
  img.SetDimension(0, s.nx);
  img.SetDimension(1, s.ny);
  img.SetPixelFormat(gdcm::PixelFormat::INT16);
  img.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
  img.SetSpacing(0, 0.7);
  img.SetSpacing(1, 0.8);
  img.SetSpacing(2, 1.0);
  img.SetOrigin(0, -10.0);
  img.SetOrigin(1, -20.0);
  img.SetOrigin(2, s.z);
  const double cosines[6] = {1, 0, 0, 0, 1, 0};
  img.SetDirectionCosines(cosines);
  img.SetIntercept(s.intercept);
  img.SetSlope(s.slope);
  std::vector<std::int16_t> pix(static_cast<std::size_t>(s.nx * s.ny));
  for (std::size_t i = 0; i < pix.size(); ++i) pix[i] = static_cast<std::int16_t>(s.base + static_cast<int>(i));
  gdcm::DataElement data(gdcm::Tag(0x7fe0, 0x0010));
  data.SetByteValue(reinterpret_cast<const char*>(pix.data()), static_cast<std::uint32_t>(pix.size() * 2));
  img.SetDataElement(data);
  img.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  gdcm::DataSet& ds = w.GetFile().GetDataSet();
  gdcm::Attribute<0x0008, 0x0016> sop;
  sop.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage));
  ds.Replace(sop.GetAsDataElement());
  gdcm::Attribute<0x0008, 0x0060> modality;
  modality.SetValue("CT");
  ds.Replace(modality.GetAsDataElement());
  gdcm::Attribute<0x0020, 0x000e> series;
  series.SetValue(s.series.c_str());
  ds.Replace(series.GetAsDataElement());
  if (s.jpeg2000) {
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(gdcm::TransferSyntax::JPEG2000Lossless);
    change.SetInput(img);
    REQUIRE(change.Change());
    w.GetImage() = change.GetOutput();
  }
  w.SetFileName(path.c_str());
  REQUIRE(w.Write());
}

// Explicit VR little-endian element with a short value.
std::string element(std::uint16_t g, std::uint16_t e, const char* vr, const std::string& value) {
  std::string out(8, '\0');
  std::memcpy(&out[0], &g, 2);
  std::memcpy(&out[2], &e, 2);
  std::memcpy(&out[4], vr, 2);
  const auto len = static_cast<std::uint16_t>(value.size());
  std::memcpy(&out[6], &len, 2);
  return out + value;
}

std::string us(std::uint16_t v) { return std::string(reinterpret_cast<const char*>(&v), 2); }

// A hand-made file whose pixel data claim MPEG-2, which GDCM cannot decode.
void writeMpeg2(const std::string& path) {
  const std::string ts = std::string("1.2.840.10008.1.2.4.100") + '\0';
  const std::string meta = element(0x0002, 0x0010, "UI", ts);
  std::uint32_t metaLen = static_cast<std::uint32_t>(meta.size());
  std::string group = element(0x0002, 0x0000, "UL", std::string(reinterpret_cast<const char*>(&metaLen), 4)) + meta;
  std::string ds = element(0x0008, 0x0060, "CS", "CT") + element(0x0028, 0x0002, "US", us(1)) +
                   element(0x0028, 0x0004, "CS", "MONOCHROME2 ") + element(0x0028, 0x0010, "US", us(2)) +
                   element(0x0028, 0x0011, "US", us(2)) + element(0x0028, 0x0100, "US", us(16)) +
                   element(0x0028, 0x0101, "US", us(16)) + element(0x0028, 0x0102, "US", us(15)) +
                   element(0x0028, 0x0103, "US", us(1));
  // Encapsulated pixel data: undefined length, an empty offset table, one junk fragment, delimiter.
  const unsigned char pixel[] = {0xe0, 0x7f, 0x10, 0x00, 'O', 'B', 0, 0, 0xff, 0xff, 0xff, 0xff,
                                 0xfe, 0xff, 0x00, 0xe0, 0, 0, 0, 0,
                                 0xfe, 0xff, 0x00, 0xe0, 8, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8,
                                 0xfe, 0xff, 0xdd, 0xe0, 0, 0, 0, 0};
  test::writeBytes(path, std::string(128, '\0') + "DICM" + group + ds +
                             std::string(reinterpret_cast<const char*>(pixel), sizeof pixel));
}

} // namespace

TEST_CASE("dicom: slices are ordered by position, spacing from the step, HU from rescale", "[dicom]") {
  const std::string dir = test::makeTempDir("dicom-order");
  const double z[4] = {10.0, 12.5, 5.0, 7.5}; // file names in a different order than positions
  for (int i = 0; i < 4; ++i) {
    SliceSpec s;
    s.z = z[i];
    s.base = static_cast<std::int16_t>(1000 + 100 * i);
    writeSlice(dir + "/slice" + std::to_string(i) + ".dcm", s);
  }
  test::writeBytes(dir + "/README.txt", "not a DICOM file, skipped");
  const Volume v = loadVolume({dir});
  REQUIRE(v.dims == std::array<int, 3>{{4, 3, 4}});
  CHECK(v.spacing[0] == Approx(0.7f));
  CHECK(v.spacing[1] == Approx(0.8f));
  CHECK(v.spacing[2] == Approx(2.5f));
  CHECK(v.unit == "HU");
  // Sorted by z: files 2, 3, 0, 1.
  const int order[4] = {2, 3, 0, 1};
  for (int k = 0; k < 4; ++k) {
    CHECK(v.valueAt(0, 0, k) == float(1000 + 100 * order[k] - 1024));
    CHECK(v.valueAt(3, 2, k) == float(1000 + 100 * order[k] + 11 - 1024));
  }
}

TEST_CASE("dicom: slices with different rescale intercepts are each converted to HU", "[dicom]") {
  const std::string dir = test::makeTempDir("dicom-rescale");
  for (int i = 0; i < 3; ++i) {
    SliceSpec s;
    s.z = 2.0 * i;
    s.base = 500;
    s.intercept = -1000.0 - 10.0 * i;
    s.slope = i == 2 ? 2.0 : 1.0;
    writeSlice(dir + "/" + std::to_string(i) + ".dcm", s);
  }
  const Volume v = readDicomVolume(dir);
  CHECK(v.valueAt(1, 0, 0) == Approx(501.0f - 1000.0f));
  CHECK(v.valueAt(1, 0, 1) == Approx(501.0f - 1010.0f));
  CHECK(v.valueAt(1, 0, 2) == Approx(2.0f * 501.0f - 1020.0f));
}

TEST_CASE("dicom: a JPEG 2000 lossless file decodes to the same values", "[dicom]") {
  const std::string dir = test::makeTempDir("dicom-j2k");
  SliceSpec s;
  s.nx = 16;
  s.ny = 8;
  s.base = 1200;
  s.jpeg2000 = true;
  writeSlice(dir + "/j.dcm", s);
  const Volume v = loadVolume({dir + "/j.dcm"});
  REQUIRE(v.dims == std::array<int, 3>{{16, 8, 1}});
  CHECK(v.valueAt(0, 0, 0) == 1200.0f - 1024.0f);
  CHECK(v.valueAt(15, 7, 0) == 1200.0f + 127.0f - 1024.0f);
}

TEST_CASE("dicom: mixed series, duplicates, gaps, sizes and empty folders are refused", "[dicom][errors]") {
  SECTION("mixed series") {
    const std::string dir = test::makeTempDir("dicom-mixed");
    SliceSpec a, b;
    b.series = "1.2.826.0.1.3680043.2.1125.2";
    b.z = 1.0;
    writeSlice(dir + "/a.dcm", a);
    writeSlice(dir + "/b.dcm", b);
    CHECK_THROWS_WITH(loadVolume({dir}), Catch::Contains("more than one series") && Catch::Contains(a.series) &&
                                              Catch::Contains(b.series) && Catch::Contains("b.dcm"));
  }
  SECTION("two slices at one position") {
    const std::string dir = test::makeTempDir("dicom-dup");
    writeSlice(dir + "/a.dcm", SliceSpec{});
    writeSlice(dir + "/b.dcm", SliceSpec{});
    CHECK_THROWS_WITH(readDicomVolume(dir), Catch::Contains("same position"));
  }
  SECTION("uneven spacing") {
    const std::string dir = test::makeTempDir("dicom-gap");
    for (double z : {0.0, 1.0, 3.0}) {
      SliceSpec s;
      s.z = z;
      writeSlice(dir + "/" + std::to_string(int(z)) + ".dcm", s);
    }
    CHECK_THROWS_WITH(readDicomVolume(dir), Catch::Contains("not evenly spaced"));
  }
  SECTION("different sizes") {
    const std::string dir = test::makeTempDir("dicom-size");
    SliceSpec a, b;
    b.z = 1.0;
    b.nx = 5;
    writeSlice(dir + "/a.dcm", a);
    writeSlice(dir + "/b.dcm", b);
    CHECK_THROWS_WITH(readDicomVolume(dir), Catch::Contains("b.dcm") && Catch::Contains("5 x 3"));
  }
  SECTION("pixel data shorter than Rows x Columns") {
    const std::string dir = test::makeTempDir("dicom-short");
    writeSlice(dir + "/a.dcm", SliceSpec{});
    // Raise Columns from 4 to 400 in the file; the 24 bytes of pixel data stay.
    std::string bytes = test::readTextFile(dir + "/a.dcm");
    const std::string columns("\x28\x00\x11\x00US\x02\x00\x04\x00", 10);
    const auto at = bytes.find(columns);
    REQUIRE(at != std::string::npos);
    bytes[at + 8] = static_cast<char>(400 % 256);
    bytes[at + 9] = static_cast<char>(400 / 256);
    test::writeBytes(dir + "/a.dcm", bytes);
    CHECK_THROWS_WITH(readDicomVolume(dir), Catch::Contains("a.dcm") && Catch::Contains("cannot hold"));
  }
  SECTION("a meta header element longer than the file (GDCM would abort)") {
    const std::string dir = test::makeTempDir("dicom-meta");
    writeSlice(dir + "/a.dcm", SliceSpec{});
    std::string bytes = test::readTextFile(dir + "/a.dcm");
    const auto at = bytes.find(std::string("\x02\x00\x10\x00UI", 6));
    REQUIRE(at != std::string::npos);
    bytes[at + 6] = '\xf5';
    bytes[at + 7] = '\xff';
    test::writeBytes(dir + "/a.dcm", bytes);
    CHECK_THROWS_WITH(readDicomVolume(dir + "/a.dcm"),
                      Catch::Contains("a.dcm") && Catch::Contains("(0002,0010) of 65525 bytes runs past the end"));
    test::writeBytes(dir + "/b.dcm", std::string(128, '\0') + "DICM" + std::string("\x02\x00\x01\x00\x01\x02\x00\x00", 8));
    CHECK_THROWS_WITH(readDicomVolume(dir + "/b.dcm"), Catch::Contains("(0002,0001) has no valid VR"));
    test::writeBytes(dir + "/c.dcm", std::string(128, '\0') + "DICM" + std::string("\x02\x00\x01\x00", 4));
    CHECK_THROWS_WITH(readDicomVolume(dir + "/c.dcm"), Catch::Contains("ends inside an element"));
  }
  SECTION("a pixel module GDCM would abort on") {
    const std::string dir = test::makeTempDir("dicom-spp");
    writeSlice(dir + "/a.dcm", SliceSpec{});
    std::string bytes = test::readTextFile(dir + "/a.dcm");
    const auto at = bytes.find(std::string("\x28\x00\x02\x00US\x02\x00\x01\x00", 10));
    REQUIRE(at != std::string::npos);
    bytes[at + 8] = '\xfd';
    test::writeBytes(dir + "/a.dcm", bytes);
    CHECK_THROWS_WITH(readDicomVolume(dir + "/a.dcm"), Catch::Contains("a.dcm: SamplesPerPixel 253"));
  }
  SECTION("no DICOM image") {
    const std::string dir = test::makeTempDir("dicom-empty");
    test::writeBytes(dir + "/notes.txt", "hello");
    CHECK_THROWS_WITH(readDicomVolume(dir), Catch::Contains("no DICOM image"));
    CHECK_THROWS_WITH(readDicomVolume(dir + "/none"), Catch::Contains("no such file"));
  }
}

TEST_CASE("dicom: pixel data in a transfer syntax GDCM cannot decode is refused by name", "[dicom][errors]") {
  const std::string dir = test::makeTempDir("dicom-mpeg");
  writeMpeg2(dir + "/m.dcm");
  CHECK(detectVolumeFormat(dir + "/m.dcm") == VolumeFormat::DICOM);
  CHECK_THROWS_WITH(loadVolume({dir + "/m.dcm"}), Catch::Contains("m.dcm") && Catch::Contains("MPEG"));
}

TEST_CASE("dicom: progress rises from the header scan on, and a cancel there stops the load", "[dicom][progress]") {
  const std::string dir = test::makeTempDir("dicom-progress");
  for (int i = 0; i < 6; ++i) {
    SliceSpec s;
    s.z = 2.0 * i;
    writeSlice(dir + "/slice" + std::to_string(i) + ".dcm", s);
  }
  std::vector<float> seen;
  loadVolume({dir}, [&](float f) { seen.push_back(f); return true; });
  REQUIRE(seen.size() >= 6 + 6 + 2);
  CHECK(seen.front() == 0.0f);
  CHECK(std::count_if(seen.begin(), seen.end(), [](float f) { return f > 0.0f && f <= 0.05f; }) >= 6);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
  CHECK(seen.back() == 1.0f);
  // Cancelled at the third report: inside the header scan, before any pixel is decoded.
  int calls = 0;
  CHECK_THROWS_WITH(loadVolume({dir}, [&](float) { return ++calls < 3; }), Catch::Contains("loading cancelled"));
  CHECK(calls == 3);
}
