// `shapetf render --interpolation linear|cubic`: cubic is the command's default on both renderers,
// linear draws a different image, a network's node takes the option only when given, and a bad
// value is refused by name.
#include <catch2/catch.hpp>

#include "support/ShapetfRunner.h"
#include "support/TestSupport.h"

#include <filesystem>

using shapetf::test::runShapetf;

TEST_CASE("shapetf render --interpolation: cubic by default, linear differs, bad values refused", "[image][cli][cubic]") {
  const std::string dir = shapetf::test::makeTempDir("render-interpolation");
  const shapetf::test::ShapetfRunner run({"render", "--phantom", "--phantom-size", "32", "--size", "48x48", "--view", "30,20"});
  for (const std::vector<std::string>& renderer : {std::vector<std::string>{"--renderer", "slices"},
                                                  std::vector<std::string>{"--renderer", "raycast", "--backend", "cpu"}}) {
    auto with = [&](const char* value) {
      auto extra = renderer;
      if (value) extra.insert(extra.end(), {"--interpolation", value});
      return extra;
    };
    const std::string plain = run(with(nullptr), dir + "/default.png");
    CHECK(plain == run(with("cubic"), dir + "/cubic.png"));
    CHECK(plain != run(with("linear"), dir + "/linear.png"));
  }
  // A network's SoVolumeRaycaster (pca.iv asks CUBIC) keeps its own value unless the option is given.
  const std::string net = shapetf::test::sourcePath("iv/networks/pca.iv");
  const auto own = runShapetf({"render", "--network", net, "--size", "48x48", "--backend", "cpu", "-o", dir + "/net.png"});
  const auto linear = runShapetf({"render", "--network", net, "--size", "48x48", "--backend", "cpu", "--interpolation", "linear",
                                  "-o", dir + "/net-linear.png"});
  INFO(own.err << linear.err);
  REQUIRE(own.exitCode == 0);
  REQUIRE(linear.exitCode == 0);
  CHECK(shapetf::test::readTextFile(dir + "/net.png") != shapetf::test::readTextFile(dir + "/net-linear.png"));
  const std::string out = dir + "/bad.png";
  const auto bad = runShapetf({"render", "--phantom", "--interpolation", "bicubic", "-o", out});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("--interpolation") != std::string::npos);
  CHECK(bad.err.find("bicubic") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}
