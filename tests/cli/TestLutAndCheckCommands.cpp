// `shapetf lut` and `shapetf check`: output, exit codes, and every kind of bad input.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <fstream>
#include <sstream>

using shapetf::test::runShapetf;

namespace {
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
} // namespace

TEST_CASE("shapetf lut prints one CSV row an entry with value in data units", "[cli][lut]") {
  const auto r = runShapetf({"lut", shapetf::test::sourcePath("iv/tf/cta_01.iv")});
  REQUIRE(r.exitCode == 0);
  const auto rows = lines(r.out);
  REQUIRE(rows.size() == 4097);
  CHECK(rows[0] == "index,value,r,g,b,a");
  CHECK(rows[1] == "0,-1024,0,0,0,0");
  // Entry 3072 = 2048 HU lies on the bone ramp's plateau: white, opaque.
  CHECK(rows[3073] == "3072,2048,1,1,1,1");
  // Entry 1200 (p = 0.29297) is on the vessel plateau [0.2894, 0.3005]: red, alpha 0.2274.
  CHECK(rows[1201] == "1200,176,1,0,0,0.2274");
}

TEST_CASE("shapetf lut --bits and --format json", "[cli][lut]") {
  const auto r = runShapetf({"lut", shapetf::test::sourcePath("iv/tf/cta_01.iv"), "--bits", "4", "--format", "json"});
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("\"entries\": 16") != std::string::npos);
  CHECK(r.out.find("\"dataRange\": [-1024, 3072]") != std::string::npos);
  CHECK(r.out.find("[12, 2048, 1, 1, 1, 1]") != std::string::npos);
  CHECK(r.out.find("[15, 2816, 1, 1, 1, 1]\n") != std::string::npos);
}

TEST_CASE("shapetf check passes the CTA files and lists each violation of a broken one", "[cli][check]") {
  const auto ok = runShapetf({"check", shapetf::test::sourcePath("iv/tf/cta_05.iv")});
  CHECK(ok.exitCode == 0);
  CHECK(ok.out.find("valid (2 trapezoids)") != std::string::npos);

  const std::string dir = shapetf::test::makeTempDir("cli-check");
  const std::string bad = writeFile(dir, "bad.iv",
                                    "#Inventor V2.1 ascii\nSoTFParams1D { trapezoids [\n"
                                    "  SoTrapezoid { lowerLeft 0.5 upperLeft 0.4 upperRight 0.6 lowerRight 0.7 height 2 },\n"
                                    "  SoTrapezoid { isSimple TRUE upperRight 0.9 lowerRight 1 } ]\n"
                                    "  globalLUT SoGlobalLUT { positions [ 0.5, 0.2 ] colors [ 1 0 0, 0 1 0 ] } }\n");
  const auto r = runShapetf({"check", bad});
  CHECK(r.exitCode == 1);
  const auto rows = lines(r.out);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].find("colourbar position 1 (0.2) is below position 0") != std::string::npos);
  CHECK(rows[1] == bad + ": trapezoid 0: lowerLeft 0.5 > upperLeft 0.4");
  CHECK(rows[2] == bad + ": trapezoid 0: height 2 is outside [0, 1]");
  CHECK(rows[3].find("trapezoid 1: a ramp (isSimple) needs upperRight = lowerRight = 1") != std::string::npos);
}

TEST_CASE("bad input exits 2 with a message naming the file and line", "[cli][errors]") {
  const std::string dir = shapetf::test::makeTempDir("cli-bad");
  struct Case {
    std::string name;
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {"syntax.iv", "#Inventor V2.1 ascii\nSoTFParams1D {\n  trapezoids [ SoTrapezoid { height 1 }\n", "syntax.iv"},
      {"node.iv", "#Inventor V2.1 ascii\nSeparator {\n  SoFancyTF { }\n}\n", "node.iv line 3"},
      {"field.iv", "#Inventor V2.1 ascii\nSoTFParams1D {\n  bitsUsed 12\n  colour 3\n}\n", "field.iv line 4: Unknown field \"colour\""},
      {"type.iv", "#Inventor V2.1 ascii\nSoTFParams1D {\n  dataRange low high\n}\n", "type.iv line 3"},
      {"empty.iv", "#Inventor V2.1 ascii\nSeparator { Cube {} }\n", "empty.iv: holds no SoTFParams1D node"},
      {"notiv.iv", "this is not an Inventor file\n", "notiv.iv"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const std::string path = writeFile(dir, c.name, c.text);
    for (const char* command : {"lut", "check"}) {
      const auto r = runShapetf({command, path});
      CHECK(r.exitCode == 2);
      CHECK(r.err.find(c.expected) != std::string::npos);
      CHECK(r.out.empty());
    }
  }
  const auto missing = runShapetf({"lut", dir + "/missing.iv"});
  CHECK(missing.exitCode == 2);
  CHECK(missing.err.find("missing.iv: cannot open: No such file or directory") != std::string::npos);
}

TEST_CASE("bad options exit 2 and --help documents every command", "[cli][errors]") {
  const std::string tf = shapetf::test::sourcePath("iv/tf/cta_01.iv");
  CHECK(runShapetf({"lut", tf, "--bits", "17"}).exitCode == 2);
  CHECK(runShapetf({"lut", tf, "--bits", "4x"}).err.find("--bits \"4x\"") != std::string::npos);
  CHECK(runShapetf({"lut", tf, "--format", "xml"}).exitCode == 2);
  CHECK(runShapetf({"lut", tf, "--frob"}).exitCode == 2);
  CHECK(runShapetf({"lut"}).exitCode == 2);
  CHECK(runShapetf({"check"}).exitCode == 2);
  CHECK(runShapetf({"transmogrify"}).exitCode == 2);
  CHECK(runShapetf({}).exitCode == 2);
  const auto help = runShapetf({"--help"});
  CHECK(help.exitCode == 0);
  CHECK(help.out.find("lut") != std::string::npos);
  for (const char* command : {"lut", "check"}) {
    const auto r = runShapetf({command, "--help"});
    CHECK(r.exitCode == 0);
    CHECK(r.out.find(std::string("usage: shapetf ") + command) != std::string::npos);
  }
}
