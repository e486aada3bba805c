#include "NetworkFixture.h"

#include "support/TestSupport.h"

#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <simage.h>

#include <algorithm>

namespace shapetf::test {
namespace {

// RGB rows bottom to top, as OffscreenImageRenderer returns them; empty when unreadable.
std::vector<std::uint8_t> readPng(const std::string& path, int& w, int& h) {
  int components = 0;
  unsigned char* data = simage_read_image(path.c_str(), &w, &h, &components);
  if (!data) return {};
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3);
  for (int i = 0; i < w * h; ++i) {
    for (int c = 0; c < 3; ++c) rgb[std::size_t(i) * 3 + c] = data[i * components + std::min(c, components - 1)];
  }
  simage_free_image(data);
  return rgb;
}

} // namespace

NetworkFixture::NetworkFixture(const std::string& name) {
  std::string error;
  std::vector<std::string> warnings;
  root = ShapeTF::readIvFile(sourcePath("iv/networks/" + name + ".iv"), &error, &warnings);
  INFO(error);
  REQUIRE(root);
  root->ref();
  std::string all;
  for (const auto& w : warnings) all += w + "\n";
  INFO(all);
  CHECK(warnings.empty());
}

NetworkFixture::~NetworkFixture() {
  if (root) root->unref();
}

std::vector<std::uint8_t> renderNetwork(SoNode* root) {
  ShapeTF::OffscreenImageRenderer renderer(kNetworkWidth, kNetworkHeight);
  return renderer.render(root);
}

std::string checkAgainstReference(const std::vector<std::uint8_t>& image, const std::string& name) {
  const std::string dir = makeTempDir("network-" + name);
  const std::string actual = dir + "/network-" + name + ".png";
  shapetf::writePng(actual, kNetworkWidth, kNetworkHeight, 3, image, true);
  int w = 0, h = 0;
  const std::string reference = sourcePath("tests/reference/network-" + name + ".png");
  const std::vector<std::uint8_t> expected = readPng(reference, w, h);
  INFO("reference " << reference << ", this run's image " << actual);
  REQUIRE(!expected.empty());
  REQUIRE(w == kNetworkWidth);
  REQUIRE(h == kNetworkHeight);
  const double db = shapetf::psnr(image, expected);
  INFO("PSNR " << db << " dB");
  CHECK(db > 30.0);
  return dir;
}

} // namespace shapetf::test
