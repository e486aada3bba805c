// `shapetf render --tf FILE` with a 2D TF file (issue 16): the 2D CTA_1 (vessels only at low
// gradients) renders unlike the 1D CTA_1, a converted TF (every primitive over the whole gradient
// range) renders as the 1D one, the ray caster says that it draws the value envelope and does, and
// bad 2D files are refused with the file named.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/ReferenceCompositor.h>

#include <simage.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

using shapetf::test::runShapetf;

namespace {

std::vector<std::uint8_t> readRgb(const std::string& path) {
  int w = 0, h = 0, components = 0;
  unsigned char* data = simage_read_image(path.c_str(), &w, &h, &components);
  INFO(path);
  REQUIRE(data);
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3);
  for (int i = 0; i < w * h; ++i)
    for (int c = 0; c < 3; ++c) rgb[std::size_t(i) * 3 + c] = data[i * components + std::min(c, components - 1)];
  simage_free_image(data);
  return rgb;
}

// The phantom from above into the open skull, small. 128^3: at 64^3 the bone edges' gradient
// (about 4 mm voxels) falls into cta_01_2d's vessel band, at 128^3 only part of it does.
std::string renderTf(const std::string& tf, const std::string& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"render", "--phantom", "--phantom-size", "128", "--size", "96x96", "--tf", tf,
                                   "-o", out};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = runShapetf(args);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  return r.err;
}

} // namespace

TEST_CASE("shapetf render --tf renders a 2D TF: unlike 1D CTA_1, and as 1D once converted", "[cli][render][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("render-tf2d");
  const std::string tf1D = shapetf::test::sourcePath("iv/tf/cta_01.iv");
  const std::string tf2D = shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv");
  const std::string converted = dir + "/cta_01_full.iv";
  const auto c = runShapetf({"convert", "--to", "2d", tf1D, "-o", converted});
  INFO(c.err);
  REQUIRE(c.exitCode == 0);

  // The 1D TF post-classified; the 2D ones with the render default, which for a 2D TF is post
  // (pre-integration has no 2D table), so the slicer has no fallback to warn about.
  renderTf(tf1D, dir + "/1d.png", {"--classification", "post"});
  const std::string err2D = renderTf(tf2D, dir + "/2d.png");
  CHECK(err2D.find("PREINTEGRATED") == std::string::npos);
  renderTf(converted, dir + "/converted.png");
  const auto one = readRgb(dir + "/1d.png"), two = readRgb(dir + "/2d.png"), full = readRgb(dir + "/converted.png");
  REQUIRE(one.size() == std::size_t(96 * 96 * 3));
  REQUIRE(two.size() == one.size());
  REQUIRE(full.size() == one.size());
  const double dbBand = shapetf::psnr(one, two), dbFull = shapetf::psnr(one, full);
  INFO("PSNR 1D vs 2D band " << dbBand << " dB, 1D vs converted " << dbFull << " dB (images in " << dir << ")");
  // The vessel band removes red from the bone edges: a visible difference.
  CHECK(dbBand < 40.0);
  // Every row of the converted table is the 1D table.
  CHECK(dbFull >= 45.0);
}

TEST_CASE("shapetf render --renderer raycast with a 2D TF warns and draws the value envelope", "[cli][render][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("render-tf2d-raycast");
  const std::vector<std::string> raycast = {"--renderer", "raycast", "--backend", "cpu", "--phantom-size", "64",
                                            "--classification", "post"};
  const std::string err2D = renderTf(shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv"), dir + "/2d.png", raycast);
  CHECK(err2D.find("value envelope") != std::string::npos);
  const std::string err1D = renderTf(shapetf::test::sourcePath("iv/tf/cta_01.iv"), dir + "/1d.png", raycast);
  CHECK(err1D.find("value envelope") == std::string::npos);
  // cta_01_2d's vessel band starts at gradient 0 with full height, so its envelope is the 1D CTA_1.
  const double db = shapetf::psnr(readRgb(dir + "/1d.png"), readRgb(dir + "/2d.png"));
  INFO("PSNR " << db << " dB");
  CHECK(db >= 45.0);
  // The same for a network whose slicer --renderer replaces: iv/networks/tf2d.iv's SoLut is 2D.
  const std::string net = shapetf::test::sourcePath("iv/networks/tf2d.iv");
  const auto r = runShapetf({"render", "--network", net, "--renderer", "raycast", "--backend", "cpu", "--size", "16x16",
                             "-o", dir + "/net.png"});
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("value envelope") != std::string::npos);
}

TEST_CASE("shapetf render --tf refuses a broken 2D file or one with 1D and 2D, naming it", "[cli][render][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("render-tf2d-bad");
  const std::string out = dir + "/out.png";
  const std::string reversed = dir + "/reversed.iv";
  shapetf::writeFileAtomically(reversed, "#Inventor V2.1 ascii\nSoTFParams2D { gradientRange 500 100 }\n");
  const std::string both = dir + "/both.iv";
  shapetf::writeFileAtomically(both, "#Inventor V2.1 ascii\nSeparator { SoTFParams1D { } SoTFParams2D { } }\n");
  for (const auto& [file, words] : std::vector<std::pair<std::string, std::string>>{{reversed, "gradientRange"}, {both, "both"}}) {
    const auto r = runShapetf({"render", "--phantom", "--phantom-size", "16", "--size", "16x16", "--tf", file, "-o", out});
    INFO(r.err);
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(file) != std::string::npos);
    CHECK(r.err.find(words) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(out));
}
