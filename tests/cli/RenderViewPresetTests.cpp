// `shapetf render --view NAME` (patient views) and the phantom's defaults; `shapetf volume`'s
// orientation line.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <string>
#include <vector>

using shapetf::test::runShapetf;

namespace {

std::string renderPng(const std::string& dir, const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> args = {"render", "--phantom", "--phantom-size", "32", "--size", "48x48", "--slices", "32",
                                   "-o", dir + "/" + name + ".png"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = runShapetf(args);
  INFO(name << ": " << r.err);
  REQUIRE(r.exitCode == 0);
  return shapetf::test::readTextFile(dir + "/" + name + ".png");
}

} // namespace

TEST_CASE("shapetf render: --view names are the LPS patient views, the phantom looks from above", "[cli][render]") {
  const std::string dir = shapetf::test::makeTempDir("render-views");
  CHECK(renderPng(dir, "anterior", {"--view", "anterior"}) == renderPng(dir, "a", {"--view", "0,0"}));
  CHECK(renderPng(dir, "posterior", {"--view", "posterior"}) == renderPng(dir, "p", {"--view", "180,0"}));
  CHECK(renderPng(dir, "left", {"--view", "left"}) == renderPng(dir, "l", {"--view", "-90,0"}));
  CHECK(renderPng(dir, "right", {"--view", "right"}) == renderPng(dir, "r", {"--view", "90,0"}));
  CHECK(renderPng(dir, "superior", {"--view", "superior"}) == renderPng(dir, "s", {"--view", "180,90"}));
  CHECK(renderPng(dir, "inferior", {"--view", "inferior"}) == renderPng(dir, "i", {"--view", "180,-90"}));
  const std::string standard = renderPng(dir, "default", {});
  CHECK(standard == renderPng(dir, "oblique", {"--view", "180,60"}));
  CHECK(standard != renderPng(dir, "full", {"--full-head"}));
  const auto bad = runShapetf({"render", "--view", "cranial", "-o", dir + "/x.png"});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("anterior, posterior, left, right") != std::string::npos);
}

TEST_CASE("shapetf volume prints the patient orientation", "[cli][volume]") {
  const auto r = runShapetf({"volume", "--phantom", "16"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("orientation (LPS): i 1 0 0, j 0 1 0, k 0 0 1; origin 0 0 0 mm\n") != std::string::npos);
}
