// Lean written networks (issue 14): SoWriteAction writes connections without their values and no
// derived outputs, and a written network re-reads to the same state.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <string>
#include <vector>

using shapetf::test::readTextFile;
using shapetf::test::sourcePath;

namespace {

SoSeparator* readNetwork(const std::string& text, const std::string& name) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, name, &error);
  INFO(name << ": " << error);
  REQUIRE(root);
  root->ref();
  return root;
}

template <class T> T* first(SoNode* root) {
  return static_cast<T*>(ShapeTF::findFirstNode(root, T::getClassTypeId()));
}

std::vector<float> alphas(SoLut* lut) { return {lut->arrayAlpha.getValues(0), lut->arrayAlpha.getValues(0) + lut->arrayAlpha.getNum()}; }

std::vector<float> colorComponents(SoLut* lut) {
  std::vector<float> out;
  for (int i = 0; i < lut->arrayColor.getNum(); ++i)
    for (int c = 0; c < 3; ++c) out.push_back(lut->arrayColor[i][c]);
  return out;
}

void requireClose(const std::vector<float>& a, const std::vector<float>& b, float tolerance) {
  REQUIRE(a.size() == b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  INFO("largest difference " << worst);
  REQUIRE(worst <= tolerance);
}

std::size_t fieldHeadersSize(const std::string& text) {
  std::size_t total = 0;
  for (std::size_t at = text.find("fields ["); at != std::string::npos; at = text.find("fields [", at + 1)) {
    const std::size_t end = text.find('\n', at);
    total += (end == std::string::npos ? text.size() : end) - at;
  }
  return total;
}

// The network file, read, written with SoWriteAction (ShapeTF::writeIvString) and read again.
struct RoundTrip {
  explicit RoundTrip(const std::string& network) : path(sourcePath("iv/networks/" + network)) {
    original = readNetwork(readTextFile(path), path);
  }
  ~RoundTrip() {
    original->unref();
    if (reread) reread->unref();
  }
  RoundTrip(const RoundTrip&) = delete;
  RoundTrip& operator=(const RoundTrip&) = delete;

  void writeAndReread() {
    written = ShapeTF::writeIvString(original);
    reread = readNetwork(written, path + " (written)");
  }

  std::string path;
  SoSeparator* original = nullptr;
  SoSeparator* reread = nullptr;
  std::string written;
};

} // namespace

TEST_CASE("every shipped network writes within 2x of its file (beside field headers), without LUT arrays, and re-reads to the same LUT",
          "[lean][network]") {
  for (const char* network : {"basic.iv", "advanced.iv", "pca.iv", "phantom_slicer.iv"}) {
    INFO(network);
    RoundTrip trip(network);
    SoLut* lut = first<SoLut>(trip.original);
    REQUIRE(lut);
    REQUIRE(lut->arrayAlpha.getNum() == 4096); // evaluated through SoLUT1D before writing
    trip.writeAndReread();
    const std::size_t fileSize = readTextFile(trip.path).size();
    // The `fields [ ... ]` line Coin writes for each extension node (so that programs without
    // ShapeTF read the file) is not counted: for the small networks it alone is about the file's size.
    const std::size_t withoutHeaders = trip.written.size() - fieldHeadersSize(trip.written);
    INFO("file " << fileSize << " bytes, written " << trip.written.size() << " bytes, " << withoutHeaders
                 << " without field headers");
    CHECK(withoutHeaders <= 2 * fileSize);
    // The connections are written, their 4096-entry values are not.
    CHECK(trip.written.find("arrayColor [") == std::string::npos);
    CHECK(trip.written.find("arrayAlpha [") == std::string::npos);
    CHECK(trip.written.find(". arrayAlpha") != std::string::npos);
    SoLut* again = first<SoLut>(trip.reread);
    REQUIRE(again);
    requireClose(alphas(again), alphas(lut), 1e-6f);
    requireClose(colorComponents(again), colorComponents(lut), 1e-6f);
    REQUIRE(again->getTable());
    CHECK(again->bitsUsed.getValue() == lut->bitsUsed.getValue());
    CHECK(again->dataRange.getValue() == lut->dataRange.getValue());
  }
}

TEST_CASE("written pca.iv keeps a moved slider, the TF it wrote and the LUT, refitted from the stored set",
          "[lean][network][pca]") {
  RoundTrip trip("pca.iv");
  SoPCA* pca = first<SoPCA>(trip.original);
  REQUIRE(pca);
  REQUIRE(pca->numEigenvectors.getValue() == 1);
  const std::vector<float> atFile = first<SoTFParams1D>(trip.original)->getParameterVector();
  pca->sliders.set1Value(0, 0.8f);
  auto* tf = first<SoTFParams1D>(trip.original);
  const std::vector<float> moved = tf->getParameterVector();
  REQUIRE(moved != atFile); // the slider wrote a different TF into the description
  // The loaded volume feeds the editor's histogram through a connection: not written either.
  first<SoLoadRaw>(trip.original)->update();
  REQUIRE(first<SoTransferEditor>(trip.original)->histogram.getNum() > 0);
  const std::vector<float> lutAlpha = alphas(first<SoLut>(trip.original));
  trip.writeAndReread();

  const std::size_t fileSize = readTextFile(trip.path).size();
  INFO("file " << fileSize << " bytes, written " << trip.written.size() << " bytes");
  CHECK(trip.written.size() <= 2 * fileSize);
  CHECK(trip.written.find("histogram [") == std::string::npos);
  for (const char* derived : {"eigenvectors", "featureVector", "dataAdjust", "finalDataMins", "percentages"}) {
    INFO(derived);
    CHECK(trip.written.find(std::string("\n    ") + derived + " ") == std::string::npos);
  }

  SoPCA* again = first<SoPCA>(trip.reread);
  REQUIRE(again);
  CHECK(again->numEigenvectors.getValue() == 1);
  REQUIRE(again->sliders.getNum() == 1);
  CHECK(again->sliders[0] == Approx(0.8f).margin(1e-6));
  requireClose(first<SoTFParams1D>(trip.reread)->getParameterVector(), moved, 1e-6f);
  requireClose({again->eigenvalues.getValues(0), again->eigenvalues.getValues(0) + again->eigenvalues.getNum()},
               {pca->eigenvalues.getValues(0), pca->eigenvalues.getValues(0) + pca->eigenvalues.getNum()}, 1e-6f);
  requireClose(alphas(first<SoLut>(trip.reread)), lutAlpha, 1e-6f);
  // Still connected after the re-read: the slider drives the description and the LUT.
  again->sliders.set1Value(0, 0.2f);
  CHECK(first<SoTFParams1D>(trip.reread)->getParameterVector() != moved);
  CHECK(alphas(first<SoLut>(trip.reread)) != lutAlpha);
}
