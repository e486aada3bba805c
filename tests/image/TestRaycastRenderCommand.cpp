// `shapetf render --renderer raycast`: the ray caster from the command line, the network's node
// replaced on request, and bad ray-caster options refused.
#include <catch2/catch.hpp>

#include "support/ShapetfRunner.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>

#include <filesystem>

using shapetf::test::runShapetf;

TEST_CASE("shapetf render --renderer raycast renders, repeatably, and replaces a network's slicer", "[image][raycaster][cli]") {
  const std::string dir = shapetf::test::makeTempDir("render-raycast");
  const shapetf::test::ShapetfRunner run({"render", "--phantom", "--phantom-size", "32", "--size", "64x48", "--view", "30,20"});
  const std::string a = run({"--renderer", "raycast", "--backend", "cpu"}, dir + "/a.png");
  CHECK(a.substr(1, 3) == "PNG");
  CHECK(a == run({"--renderer", "raycast", "--backend", "cpu"}, dir + "/b.png"));
  CHECK(a != run({"--renderer", "raycast", "--backend", "cpu", "--mode", "mip"}, dir + "/mip.png"));
  CHECK(a != run({"--renderer", "raycast", "--backend", "cpu", "--sample-distance", "4"}, dir + "/coarse.png"));
  CHECK(a != run({"--renderer", "slices"}, dir + "/slices.png"));

  // The network's SoVolumeSlicer is swapped for an SoVolumeRaycaster.
  const std::string net = shapetf::test::sourcePath("iv/networks/phantom_slicer.iv");
  const auto s = runShapetf({"render", "--network", net, "--size", "48x48", "-o", dir + "/net-slices.png"});
  const auto r = runShapetf({"render", "--network", net, "--size", "48x48", "--renderer", "raycast", "-o", dir + "/net-ray.png"});
  INFO(s.err << r.err);
  REQUIRE(s.exitCode == 0);
  REQUIRE(r.exitCode == 0);
  CHECK(shapetf::test::readTextFile(dir + "/net-slices.png") != shapetf::test::readTextFile(dir + "/net-ray.png"));
}

TEST_CASE("shapetf render refuses bad ray-caster options with exit 2", "[image][raycaster][cli]") {
  const std::string dir = shapetf::test::makeTempDir("render-raycast-bad");
  const std::string out = dir + "/out.png";
  for (const auto& args : std::vector<std::vector<std::string>>{{"render", "--renderer", "voxels", "-o", out},
                                                                 {"render", "--backend", "tpu", "-o", out},
                                                                 {"render", "--sample-distance", "0", "-o", out},
                                                                 {"render", "--sample-distance", "x", "-o", out}}) {
    const auto r = runShapetf(args);
    INFO(args[1] << " -> " << r.err);
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(args[1]) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(out));
}
