#include "support/TestSupport.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

struct Result {
  int exitCode = -1;
  std::string output; // stdout and stderr
};

Result runCli(const std::string& arguments) {
  const std::string command = std::string("\"") + SHAPETF_CLI + "\" volume " + arguments + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool has(const Result& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

} // namespace

TEST_CASE("shapetf volume: describes the phantom, voxels and histogram", "[cli][volume]") {
  const Result r = runCli("--phantom 32 --voxel 0,0,0 --voxel 16,16,16 --histogram 4");
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK(has(r, "format: PHANTOM"));
  CHECK(has(r, "dimensions: 32 32 32"));
  CHECK(has(r, "spacing: 7.8125 7.8125 7.8125 mm"));
  CHECK(has(r, "values: -1000 .. "));
  CHECK(has(r, " HU\n"));
  CHECK(has(r, "storage: value = -1024 + 1 * stored, bitsUsed 12"));
  CHECK(has(r, "voxel 0 0 0: -1000\n"));
  CHECK(has(r, "histogram: 4 bins over -1000 .. "));
}

TEST_CASE("shapetf volume: reads a raw file with the raw options", "[cli][volume]") {
  const std::string dir = shapetf::test::makeTempDir("cli-volume");
  std::vector<std::int16_t> values{-1024, -500, 0, 7, 100, 200, 300, 3071};
  std::ofstream(dir + "/v.raw", std::ios::binary).write(reinterpret_cast<const char*>(values.data()), 16);
  const Result r = runCli("\"" + dir + "/v.raw\" --type int16 --dims 2,2,2 --spacing 0.5,0.5,2 --voxel 1,1,1");
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK(has(r, "format: RAW"));
  CHECK(has(r, "spacing: 0.5 0.5 2 mm"));
  CHECK(has(r, "values: -1024 .. 3071\n"));
  CHECK(has(r, "voxel 1 1 1: 3071"));
  const Result big = runCli("\"" + dir + "/v.raw\" --type int16 --dims 2,2,2 --endian big --voxel 0,0,0");
  CHECK(big.exitCode == 0);
  CHECK(has(big, "voxel 0 0 0: 252\n")); // 0xfc00 read big-endian is 0x00fc
}

TEST_CASE("shapetf volume: bad input exits 2 with a message naming it", "[cli][volume][errors]") {
  const std::string dir = shapetf::test::makeTempDir("cli-volume-bad");
  std::ofstream(dir + "/short.raw", std::ios::binary) << "1234567";
  Result r = runCli("\"" + dir + "/short.raw\" --type uint8 --dims 2,2,2");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "short.raw: truncated"));
  r = runCli("\"" + dir + "/missing.nii\"");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "missing.nii: no such file"));
  r = runCli("--phantom 4");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "size 4"));
  r = runCli("--phantom 16 --voxel 1,2");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "needs three values"));
  r = runCli("--phantom 16 --voxel 99,0,0");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "outside the volume"));
  r = runCli("--phantom 16 --type double");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "--type \"double\""));
  r = runCli("");
  CHECK(r.exitCode == 2);
  CHECK(has(r, "either a FILE or --phantom"));
  r = runCli("--help");
  CHECK(r.exitCode == 0);
  CHECK(has(r, "usage: shapetf volume"));
}
