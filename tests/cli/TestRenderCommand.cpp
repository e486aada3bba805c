// `shapetf render`: a PNG of the phantom, repeatable bytes, and bad input refused with exit 2.
#include <catch2/catch.hpp>

#include "support/ShapetfRunner.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/AtomicFile.h>

#include <filesystem>

using shapetf::test::runShapetf;

TEST_CASE("shapetf render writes a PNG of the phantom, the same bytes twice", "[cli][render]") {
  const std::string dir = shapetf::test::makeTempDir("render");
  const shapetf::test::ShapetfRunner run({"render", "--phantom", "--phantom-size", "32", "--size", "64x48", "--view", "30,20",
                                          "--slices", "40"});
  const std::string png = run({}, dir + "/a.png");
  REQUIRE(png.size() > 33);
  CHECK(png.substr(1, 3) == "PNG");
  CHECK(static_cast<unsigned char>(png[19]) == 64); // width
  CHECK(static_cast<unsigned char>(png[23]) == 48); // height
  CHECK(png == run({}, dir + "/b.png"));
  CHECK(run({"--mode", "mip"}, dir + "/mip.png") != png);
  // --phantom-psf: 1 is the default's phantom, 2 another one.
  CHECK(run({"--phantom-psf", "1"}, dir + "/psf1.png") == png);
  CHECK(run({"--phantom-psf", "2"}, dir + "/psf2.png") != png);
}

TEST_CASE("shapetf render refuses bad input with exit 2 and writes nothing", "[cli][render]") {
  const std::string dir = shapetf::test::makeTempDir("render-bad");
  const std::string out = dir + "/out.png";
  const std::vector<std::vector<std::string>> bad = {
      {"render", "--mode", "xray", "-o", out},
      {"render", "--size", "64", "-o", out},
      {"render", "--view", "north", "-o", out},
      {"render", "--phantom-size", "2", "-o", out},
      {"render", "--phantom-psf", "4.5", "-o", out},
      {"render", "--phantom-psf", "nan", "-o", out},
      {"render", "--phantom-psf", "2mm", "-o", out},
      {"render", "--volume", dir + "/missing.nrrd", "-o", out},
      {"render", "--tf", dir + "/missing.iv", "-o", out},
      {"render", "--phantom"},
      {"render", "--phantom", "--volume", "x.nii", "-o", out},
  };
  for (const auto& args : bad) {
    const auto r = runShapetf(args);
    INFO(args[1] << " -> " << r.err);
    CHECK(r.exitCode == 2);
    CHECK(!r.err.empty());
    if (args[1] == "--phantom-psf") CHECK(r.err.find("--phantom-psf \"" + args[2] + "\" is not a FWHM in voxels in [0, 4]") != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("shapetf render --network renders the network's own loader and TF", "[cli][render]") {
  const std::string dir = shapetf::test::makeTempDir("render-network");
  const std::string out = dir + "/net.png";
  const shapetf::test::ShapetfRunner run(
      {"render", "--network", shapetf::test::sourcePath("iv/networks/phantom_slicer.iv"), "--size", "48x48", "--slices", "32"});
  CHECK(run({}, out).substr(1, 3) == "PNG");
  // A network without a volume renderer is refused.
  const std::string empty = dir + "/empty.iv";
  shapetf::writeFileAtomically(empty, "#Inventor V2.1 ascii\nSeparator { }\n");
  const auto bad = runShapetf({"render", "--network", empty, "-o", dir + "/x.png"});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("holds no SoVolumeSlicer") != std::string::npos);
}
