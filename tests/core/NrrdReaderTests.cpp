#include "VolumeTestFiles.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/NrrdReader.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>

using namespace shapetf;
using shapetf::test::bytesOf;
using shapetf::test::ramp;

namespace {

const std::vector<std::int16_t> kValues = ramp<std::int16_t>(3 * 4 * 5, [](std::size_t i) { return -1024 + 70 * int(i); });

void checkValues(const Volume& v) {
  REQUIRE(v.dims == std::array<int, 3>{{3, 4, 5}});
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 3; ++i) CHECK(v.valueAt(i, j, k) == float(kValues[(k * 4 + j) * 3 + i]));
}

std::string header(const std::string& extra) {
  return "NRRD0004\n# a comment\ntype: short\ndimension: 3\nsizes: 3 4 5\nspacings: 0.5 0.6 2.5\n" + extra;
}

} // namespace

TEST_CASE("nrrd: attached raw data, both byte orders", "[nrrd]") {
  const std::string dir = test::makeTempDir("nrrd-attached");
  test::writeBytes(dir + "/le.nrrd", header("endian: little\nencoding: raw\n\n") + bytesOf(kValues));
  test::writeBytes(dir + "/be.nrrd", header("endian: big\nencoding: raw\nkey:=value\n\n") + bytesOf(kValues, true));
  for (const char* name : {"/le.nrrd", "/be.nrrd"}) {
    const Volume v = readNrrdVolume(dir + name);
    checkValues(v);
    CHECK(v.spacing == std::array<float, 3>{{0.5f, 0.6f, 2.5f}});
  }
}

TEST_CASE("nrrd: attached gzip data and ascii data", "[nrrd]") {
  const std::string dir = test::makeTempDir("nrrd-gzip");
  test::writeGzip(dir + "/body.gz", bytesOf(kValues));
  test::writeBytes(dir + "/g.nrrd", header("endian: little\nencoding: gzip\n\n") + test::readTextFile(dir + "/body.gz"));
  checkValues(readNrrdVolume(dir + "/g.nrrd"));
  std::string text;
  for (auto v : kValues) text += std::to_string(v) + (text.size() % 7 ? " " : "\n");
  test::writeBytes(dir + "/a.nrrd", header("encoding: ascii\n\n") + text);
  checkValues(readNrrdVolume(dir + "/a.nrrd"));
  test::writeBytes(dir + "/short.nrrd", header("encoding: ascii\n\n") + "1 2 3");
  CHECK_THROWS_WITH(readNrrdVolume(dir + "/short.nrrd"), Catch::Contains("short.nrrd") && Catch::Contains("truncated"));
}

TEST_CASE("nrrd: detached header with one data file, byte skip and space directions", "[nrrd]") {
  const std::string dir = test::makeTempDir("nrrd-detached");
  test::writeBytes(dir + "/d.raw", std::string(6, 'h') + bytesOf(kValues));
  test::writeBytes(dir + "/d.nhdr",
                   "NRRD0005\ntype: int16\ndimension: 3\nsizes: 3 4 5\n"
                   "space directions: (0,-0.8,0) (0.6,0,0) (0,0,3)\nendian: little\nencoding: raw\n"
                   "byte skip: 6\ndata file: d.raw\n");
  const Volume v = loadVolume({dir + "/d.nhdr"});
  checkValues(v);
  CHECK(v.spacing[0] == Approx(0.8f));
  CHECK(v.spacing[1] == Approx(0.6f));
  CHECK(v.spacing[2] == Approx(3.0f));
  // byte skip -1: the data are the last bytes of the file.
  test::writeBytes(dir + "/e.nhdr", "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 4 5\nendian: little\n"
                                    "encoding: raw\nbyte skip: -1\ndatafile: d.raw\n");
  checkValues(readNrrdVolume(dir + "/e.nhdr"));
}

TEST_CASE("nrrd: multi-file data, printf form and LIST form", "[nrrd]") {
  const std::string dir = test::makeTempDir("nrrd-multi");
  for (int k = 0; k < 5; ++k) {
    const std::vector<std::int16_t> slice(kValues.begin() + k * 12, kValues.begin() + (k + 1) * 12);
    test::writeBytes(dir + "/s." + std::to_string(k + 1), bytesOf(slice));
    test::writeGzip(dir + "/g" + std::to_string(k) + ".gz", bytesOf(slice));
  }
  test::writeBytes(dir + "/m.nhdr", header("endian: little\nencoding: raw\ndata file: s.%d 1 5 1\n"));
  checkValues(readNrrdVolume(dir + "/m.nhdr"));
  test::writeBytes(dir + "/r.nhdr", header("endian: little\nencoding: raw\ndata file: s.%d 5 1 -1\n"));
  test::writeBytes(dir + "/p.nhdr", header("endian: little\nencoding: raw\ndata file: %%/../s.%1d 1 5 1\n"));
  std::filesystem::create_directories(dir + "/%");
  checkValues(readNrrdVolume(dir + "/p.nhdr"));
  const Volume reversed = readNrrdVolume(dir + "/r.nhdr");
  CHECK(reversed.valueAt(0, 0, 0) == float(kValues[4 * 12]));
  test::writeBytes(dir + "/l.nhdr", header("endian: little\nencoding: gzip\ndata file: LIST\ng0.gz\ng1.gz\ng2.gz\ng3.gz\ng4.gz\n"));
  checkValues(readNrrdVolume(dir + "/l.nhdr"));
  test::writeBytes(dir + "/few.nhdr", header("endian: little\nencoding: raw\ndata file: s.%d 1 4 1\n"));
  CHECK_THROWS_WITH(readNrrdVolume(dir + "/few.nhdr"), Catch::Contains("few.nhdr") && Catch::Contains("4 files"));
  test::writeBytes(dir + "/gap.nhdr", header("endian: little\nencoding: raw\ndata file: s.%d 2 6 1\n"));
  CHECK_THROWS_WITH(readNrrdVolume(dir + "/gap.nhdr"), Catch::Contains("gap.nhdr") && Catch::Contains("s.6\" does not exist"));
}

TEST_CASE("nrrd: bad headers are refused with the field named", "[nrrd][errors]") {
  const std::string dir = test::makeTempDir("nrrd-bad");
  const auto refuse = [&](const std::string& name, const std::string& text, const std::string& why) {
    test::writeBytes(dir + "/" + name, text);
    CHECK_THROWS_WITH(readNrrdVolume(dir + "/" + name), Catch::Contains(name) && Catch::Contains(why));
  };
  refuse("magic.nrrd", "NRRX0004\n", "not a NRRD file");
  refuse("type.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 1 1 1\nencoding: raw\nendian: little\n\n",
         "type \"double\" is not supported");
  refuse("notype.nrrd", "NRRD0004\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n", "no \"type\" field");
  refuse("dim.nrrd", "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 1 1 1\nencoding: raw\n\n", "dimension 4");
  refuse("sizes.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2\nencoding: raw\n\n", "\"sizes\" has 2 values");
  refuse("zero.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 0 2\nencoding: raw\n\n", "dimension y = 0");
  refuse("neg.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 -3 2\nencoding: raw\n\n", "dimension y = -3");
  refuse("huge.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 60000 60000 60000\nencoding: raw\n\n",
         "more than the limit");
  refuse("asciihuge.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1000 1000 1000\nencoding: ascii\n\n1 2 3",
         "cannot hold 1000000000 samples");
  refuse("pattern.nhdr", header("endian: little\nencoding: raw\ndata file: s.%s%n 1 5 1\n"), "needs exactly one %d");
  refuse("nopattern.nhdr", header("endian: little\nencoding: raw\ndata file: s.x 1 5 1\n"), "s.x 1 5 1\" does not exist");
  refuse("asciirange.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 1 1\nencoding: ascii\n\n7 300",
         "ascii sample 1 (300.000000) does not fit type UNSIGNED_BYTE");
  refuse("word.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 x 2\nencoding: raw\n\n", "\"x\" is not an integer");
  refuse("enc.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: bzip2\n\nx", "encoding \"bzip2\"");
  refuse("endian.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\nxx", "no \"endian\" field");
  refuse("trunc.nrrd", header("endian: little\nencoding: raw\n\n") + bytesOf(kValues).substr(0, 100), "truncated");
  refuse("long.nrrd", header("endian: little\nencoding: raw\n\n") + bytesOf(kValues) + "xy", "2 bytes more");
  refuse("detached.nhdr", header("endian: little\nencoding: raw\n"), "needs a \"data file\"");
  refuse("line.nrrd", "NRRD0004\ntype", "malformed header line");
  CHECK_THROWS_WITH(readNrrdVolume(dir + "/missing.nrrd"), Catch::Contains("missing.nrrd") && Catch::Contains("no such file"));
}

TEST_CASE("nrrd: space directions and origin give the LPS orientation, from RAS and left-handed spaces too", "[nrrd]") {
  const std::string dir = test::makeTempDir("nrrd-orientation");
  const std::string body = "endian: little\nencoding: raw\n\n" + bytesOf(kValues);
  const auto file = [&](const std::string& name, const std::string& fields) {
    test::writeBytes(dir + "/" + name, "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 4 5\n" + fields + body);
    return readNrrdVolume(dir + "/" + name);
  };
  using Frame = std::array<std::array<float, 3>, 3>;
  const Volume ras = file("ras.nrrd", "space: right-anterior-superior\nspace directions: (0,0.5,0) (-0.6,0,0) (0,0,2.5)\n"
                                      "space origin: (1,2,3)\n");
  CHECK(ras.direction == Frame{{{{0, -1, 0}}, {{1, 0, 0}}, {{0, 0, 1}}}});
  CHECK(ras.origin == std::array<float, 3>{{-1, -2, 3}});
  CHECK(ras.spacing == std::array<float, 3>{{0.5f, 0.6f, 2.5f}});
  const Volume lps = file("lps.nrrd", "space: LPS\nspace directions: (0.5,0,0) (0,0,-0.6) (0,2.5,0)\n");
  CHECK(lps.direction == Frame{{{{1, 0, 0}}, {{0, 0, -1}}, {{0, 1, 0}}}});
  // A left-handed space without directions (VTK's headsq): slices towards inferior.
  const Volume left = file("left.nrrd", "space: 3D-left-handed\nspacings: 0.5 0.6 2.5\n");
  CHECK(left.direction == Frame{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, -1}}}});
  CHECK(file("plain.nrrd", "spacings: 0.5 0.6 2.5\n").direction == Volume{}.direction);
  CHECK_THROWS_WITH(file("flat.nrrd", "space: LPS\nspace directions: (1,0,0) (0,1,0) (1,1,0)\n"),
                    Catch::Contains("flat.nrrd: space directions") && Catch::Contains("coplanar"));
  CHECK_THROWS_WITH(file("origin.nrrd", "space: LPS\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (1,2)\n"),
                    Catch::Contains("space origin"));
}
