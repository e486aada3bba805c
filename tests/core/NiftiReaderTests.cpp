#include "VolumeTestFiles.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/NiftiReader.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>

using namespace shapetf;
using shapetf::test::bytesOf;
using shapetf::test::ramp;

namespace {

struct NiftiSpec {
  std::int16_t dims[8] = {3, 4, 3, 2, 1, 1, 1, 1};
  std::int16_t datatype = 4;
  std::int16_t bitpix = 16;
  float pixdim[8] = {1.0f, 0.9f, 1.1f, 3.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  float voxOffset = 352.0f;
  float slope = 1.0f;
  float inter = 0.0f;
  const char* magic = "n+1";
  std::int32_t sizeofHdr = 348;
};

template <typename T> void put(std::string& h, int offset, T v, bool big) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  std::memcpy(&h[offset], b, sizeof(T));
}

// A 352-byte single-file header (348 + the 4-byte extension flag).
std::string niftiHeader(const NiftiSpec& s, bool big = false) {
  std::string h(352, '\0');
  put(h, 0, s.sizeofHdr, big);
  for (int i = 0; i < 8; ++i) put(h, 40 + 2 * i, s.dims[i], big);
  put(h, 70, s.datatype, big);
  put(h, 72, s.bitpix, big);
  for (int i = 0; i < 8; ++i) put(h, 76 + 4 * i, s.pixdim[i], big);
  put(h, 108, s.voxOffset, big);
  put(h, 112, s.slope, big);
  put(h, 116, s.inter, big);
  std::memcpy(&h[344], s.magic, 4);
  return h;
}

const std::vector<std::int16_t> kValues = ramp<std::int16_t>(24, [](std::size_t i) { return -1000 + 150 * int(i); });

} // namespace

TEST_CASE("nifti: .nii and .nii.gz with int16 and rescale", "[nifti]") {
  const std::string dir = test::makeTempDir("nifti-ok");
  NiftiSpec s;
  s.slope = 2.0f;
  s.inter = -24.0f;
  test::writeBytes(dir + "/v.nii", niftiHeader(s) + bytesOf(kValues));
  test::writeGzip(dir + "/v.nii.gz", niftiHeader(s) + bytesOf(kValues));
  for (const char* name : {"/v.nii", "/v.nii.gz"}) {
    const Volume v = loadVolume({dir + name});
    REQUIRE(v.dims == std::array<int, 3>{{4, 3, 2}});
    CHECK(v.spacing[0] == Approx(0.9f));
    CHECK(v.spacing[1] == Approx(1.1f));
    CHECK(v.spacing[2] == Approx(3.0f));
    for (int i = 0; i < 24; ++i) CHECK(v.valueAt(i % 4, (i / 4) % 3, i / 12) == 2.0f * kValues[i] - 24.0f);
    CHECK(v.minValue == -2024.0f);
  }
}

TEST_CASE("nifti: big-endian header and data, zero slope means no scaling", "[nifti]") {
  const std::string dir = test::makeTempDir("nifti-be");
  NiftiSpec s;
  s.slope = 0.0f;
  s.inter = 55.0f;
  test::writeBytes(dir + "/be.nii", niftiHeader(s, true) + bytesOf(kValues, true));
  const Volume v = readNiftiVolume(dir + "/be.nii");
  CHECK(v.valueAt(1, 0, 0) == float(kValues[1]));
  CHECK(v.valueAt(3, 2, 1) == float(kValues[23]));
}

TEST_CASE("nifti: uint8, float and the .hdr/.img pair", "[nifti]") {
  const std::string dir = test::makeTempDir("nifti-types");
  NiftiSpec s;
  s.datatype = 2;
  s.bitpix = 8;
  const auto bytes = ramp<std::uint8_t>(24, [](std::size_t i) { return 10 * i; });
  test::writeBytes(dir + "/u8.nii", niftiHeader(s) + bytesOf(bytes));
  CHECK(readNiftiVolume(dir + "/u8.nii").valueAt(3, 2, 1) == 230.0f);
  s.datatype = 16;
  s.bitpix = 32;
  const auto floats = ramp<float>(24, [](std::size_t i) { return 0.25f * i; });
  test::writeBytes(dir + "/f.nii", niftiHeader(s) + bytesOf(floats));
  CHECK(readNiftiVolume(dir + "/f.nii").valueAt(2, 0, 0) == Approx(0.5f).margin(1e-4));
  s.magic = "ni1";
  s.voxOffset = 0.0f;
  s.datatype = 4;
  s.bitpix = 16;
  test::writeBytes(dir + "/p.hdr", niftiHeader(s).substr(0, 348));
  test::writeBytes(dir + "/p.img", bytesOf(kValues));
  CHECK(loadVolume({dir + "/p.hdr"}).valueAt(3, 2, 1) == float(kValues[23]));
  test::writeBytes(dir + "/lonely.hdr", niftiHeader(s).substr(0, 348));
  CHECK_THROWS_WITH(readNiftiVolume(dir + "/lonely.hdr"), Catch::Contains("lonely.hdr") && Catch::Contains("no "));
}

TEST_CASE("nifti: bad files are refused with the field named", "[nifti][errors]") {
  const std::string dir = test::makeTempDir("nifti-bad");
  const auto refuse = [&](const std::string& name, const NiftiSpec& s, const std::string& data, const std::string& why) {
    test::writeBytes(dir + "/" + name, niftiHeader(s) + data);
    CHECK_THROWS_WITH(readNiftiVolume(dir + "/" + name), Catch::Contains(name) && Catch::Contains(why));
  };
  const std::string good = bytesOf(kValues);
  NiftiSpec s;
  refuse("trunc.nii", s, good.substr(0, 40), "truncated");
  refuse("long.nii", s, good + "12", "2 bytes more");
  NiftiSpec t = s;
  t.datatype = 64;
  refuse("double.nii", t, good, "FLOAT64");
  t = s;
  t.dims[0] = 4;
  t.dims[4] = 7;
  refuse("time.nii", t, good, "only 3D");
  t = s;
  t.dims[2] = 0;
  refuse("zero.nii", t, good, "dimension y = 0");
  t = s;
  t.dims[1] = -4;
  refuse("neg.nii", t, good, "dimension x = -4");
  t = s;
  t.dims[1] = t.dims[2] = t.dims[3] = 32000;
  refuse("huge.nii", t, good, "more than the limit");
  t = s;
  t.magic = "abc";
  refuse("magic.nii", t, good, "no NIfTI-1 magic");
  t = s;
  t.sizeofHdr = 540;
  refuse("v2.nii", t, good, "NIfTI-2");
  t = s;
  t.pixdim[2] = 0.0f;
  refuse("spacing.nii", t, good, "spacing y");
  test::writeBytes(dir + "/tiny.nii", "abc");
  CHECK_THROWS_WITH(readNiftiVolume(dir + "/tiny.nii"), Catch::Contains("tiny.nii") && Catch::Contains("348"));
  CHECK_THROWS_WITH(readNiftiVolume(dir + "/none.nii"), Catch::Contains("none.nii") && Catch::Contains("no such file"));
}

TEST_CASE("nifti: the sform, else the qform, gives the LPS orientation, a degenerate one is refused", "[nifti]") {
  const std::string dir = test::makeTempDir("nifti-orientation");
  const std::string data = bytesOf(kValues);
  // sform: i towards the patient's right (RAS +x), j towards superior, k towards posterior; its
  // column lengths (2, 3, 4) are not the spacing, pixdim is.
  std::string s = niftiHeader(NiftiSpec{});
  put<std::int16_t>(s, 254, 1, false);
  const float srow[3][4] = {{2, 0, 0, 10}, {0, 0, -4, 20}, {0, 3, 0, 30}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(s, 280 + 16 * r + 4 * c, srow[r][c], false);
  // A qform that the sform overrides.
  put<std::int16_t>(s, 252, 1, false);
  put(s, 264, 1.0f, false);
  test::writeBytes(dir + "/sform.nii", s + data);
  const Volume v = readNiftiVolume(dir + "/sform.nii");
  const std::array<std::array<float, 3>, 3> lps{{{{-1, 0, 0}}, {{0, 0, 1}}, {{0, 1, 0}}}};
  CHECK(v.direction == lps);
  CHECK(v.origin == std::array<float, 3>{{-10, -20, 30}});
  CHECK(v.spacing == std::array<float, 3>{{0.9f, 1.1f, 3.0f}});

  // qform only: quaternion (b, c, d) = (0, 0, 1), 180 degrees about z in RAS (i towards left, j
  // towards posterior: the LPS identity), and qfac -1 mirrors k (towards inferior).
  std::string q = niftiHeader(NiftiSpec{});
  put<std::int16_t>(q, 252, 2, false);
  put(q, 264, 1.0f, false);
  put(q, 76, -1.0f, false);
  put(q, 268, 5.0f, false);
  test::writeBytes(dir + "/qform.nii", q + data);
  const Volume w = readNiftiVolume(dir + "/qform.nii");
  const std::array<std::array<float, 3>, 3> mirrored{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, -1}}}};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) CHECK(w.direction[a][c] == Approx(mirrored[a][c]).margin(1e-6));
  CHECK(w.origin[0] == -5.0f);

  // Neither: the identity.
  test::writeBytes(dir + "/none.nii", niftiHeader(NiftiSpec{}) + data);
  CHECK(readNiftiVolume(dir + "/none.nii").direction == Volume{}.direction);

  std::string bad = niftiHeader(NiftiSpec{});
  put<std::int16_t>(bad, 254, 1, false); // an sform of zeros
  test::writeBytes(dir + "/bad.nii", bad + data);
  CHECK_THROWS_WITH(readNiftiVolume(dir + "/bad.nii"), Catch::Contains("bad.nii: sform") && Catch::Contains("zero"));
}
