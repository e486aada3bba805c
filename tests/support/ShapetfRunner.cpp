#include "support/ShapetfRunner.h"

#include "support/TestSupport.h"

#include <catch2/catch.hpp>

#include <utility>

namespace shapetf::test {

ShapetfRunner::ShapetfRunner(std::vector<std::string> common) : common_(std::move(common)) {}

std::string ShapetfRunner::operator()(const std::vector<std::string>& extra, const std::string& out) const {
  auto args = common_;
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"-o", out});
  const auto r = runShapetf(args);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  return readTextFile(out);
}

} // namespace shapetf::test
