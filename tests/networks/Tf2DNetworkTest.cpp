// iv/networks/tf2d.iv (issue 16) end to end: SoLoadRaw -> SoGradientVolume -> SoTFParams2D ->
// SoLUT2D -> SoLut -> SoVolumeSlicer. The table that reaches the renderer is core's sampleLut2D of
// the description; the render matches its reference; and against the 1D CTA_1 at the same camera
// the bone surfaces lose their red veil while the vessels stay red.
#include <catch2/catch.hpp>

#include "NetworkFixture.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/LutSampler2D.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/engines/SoLUT2D.h>
#include <ShapeTF/nodes/SoGradientVolume.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/SoDB.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdint>
#include <string>
#include <vector>

namespace {

using shapetf::test::NetworkFixture;

// Pixels a viewer calls red: red clearly above green and blue (vessels, or the veil of bone edges
// classified as vessel). White bone and grey shades are not.
int redPixels(const std::vector<std::uint8_t>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    const int r = rgb[i], g = rgb[i + 1], b = rgb[i + 2];
    if (r >= 60 && r >= g + 40 && r >= b + 40) ++n;
  }
  return n;
}

// The 1D CTA_1 (iv/tf/cta_01.iv) through SoLUT1D -> SoLut -> the same slicer settings, at the
// network's camera and loader (the same nodes, so the phantom is made once).
SoSeparator* oneDimensionalScene(SoNode* camera, SoNode* loader) {
  std::string error;
  SoTFParams1D* tf = shapetf::test::loadTransferFunction(shapetf::test::sourcePath("iv/tf/cta_01.iv"), &error);
  INFO(error);
  REQUIRE(tf);
  auto* root = new SoSeparator;
  root->ref();
  root->addChild(camera);
  root->addChild(loader);
  auto* engine = new SoLUT1D;
  engine->params.setValue(tf);
  engine->bitsUsed.connectFrom(&tf->bitsUsed);
  auto* lut = new SoLut;
  lut->inputMode = SoLut::ARRAY;
  lut->arrayColor.connectFrom(&engine->arrayColor);
  lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  lut->bitsUsed.connectFrom(&tf->bitsUsed);
  lut->dataRange.connectFrom(&tf->dataRange);
  root->addChild(lut);
  auto* slicer = new SoVolumeSlicer;
  slicer->classification = SoVolumeSlicer::POST;
  root->addChild(slicer);
  tf->unref();
  return root;
}

} // namespace

TEST_CASE("networks: tf2d.iv connects SoTFParams2D through SoLUT2D to SoLut as core's sampleLut2D", "[networks][tf2d]") {
  NetworkFixture net("tf2d");
  auto* tf = NetworkFixture::get<SoTFParams2D>("TF");
  auto* lut = NetworkFixture::get<SoLut>("Lut");
  auto* engine = static_cast<SoLUT2D*>(SoBase::getNamedBase("LUT2D", SoLUT2D::getClassTypeId()));
  REQUIRE(engine);

  // The inline description is iv/tf/2d/cta_01_2d.iv.
  std::string error;
  SoTFParams2D* file = SoTFParams2D::readFile(shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv"), &error);
  INFO(error);
  REQUIRE(file);
  CHECK(file->getParameterVector() == tf->getParameterVector());
  CHECK(file->gradientRange.getValue() == tf->gradientRange.getValue());
  file->unref();

  const shapetf::Lut2D expected = shapetf::sampleLut2D(tf->toModel(), 256);
  REQUIRE(expected.valueEntries == 4096);
  CHECK(lut->bitsUsed.getValue() == 12);
  CHECK(lut->gradientEntries.getValue() == 256);
  CHECK(lut->gradientRange.getValue() == SbVec2f(0, 1000));
  CHECK(lut->dataRange.getValue() == SbVec2f(-1024, 3072));
  REQUIRE(lut->arrayAlpha.getNum() == expected.size());
  REQUIRE(lut->arrayColor.getNum() == expected.size());
  int alphaDiffer = 0, colorDiffer = 0;
  for (int i = 0; i < expected.size(); ++i) {
    if (lut->arrayAlpha[i] != expected.alpha[i]) ++alphaDiffer;
    const SbColor& c = lut->arrayColor[i];
    if (c[0] != expected.colors[i].r || c[1] != expected.colors[i].g || c[2] != expected.colors[i].b) ++colorDiffer;
  }
  CHECK(alphaDiffer == 0);
  CHECK(colorDiffer == 0);
  // The vessel primitive is present in a low gradient row and gone in a high one.
  const int vessel = int(0.295f * 4096);
  CHECK(lut->arrayAlpha[expected.index(vessel, 10)] > 0.2f);
  CHECK(lut->arrayAlpha[expected.index(vessel, 200)] == 0.0f);

  // A change at either end arrives: fewer gradient rows, then 10 value bits.
  engine->gradientEntries = 64;
  CHECK(lut->gradientEntries.getValue() == 64);
  CHECK(lut->arrayAlpha.getNum() == 4096 * 64);
  tf->bitsUsed = 10;
  CHECK(lut->bitsUsed.getValue() == 10);
  CHECK(lut->arrayColor.getNum() == 1024 * 64);
  tf->gradientRange = SbVec2f(0, 800);
  CHECK(lut->gradientRange.getValue() == SbVec2f(0, 800));
}

TEST_CASE("networks: tf2d.iv renders like its reference, without the red veil of 1D CTA_1 on the bone",
          "[networks][tf2d]") {
  NetworkFixture net("tf2d");
  const std::vector<std::uint8_t> image2D = shapetf::test::renderNetwork(net.root);
  const std::string dir = shapetf::test::checkAgainstReference(image2D, "tf2d");

  // The gradient the slicer used is SoGradientVolume's, of the loader's phantom.
  auto* gradient = NetworkFixture::get<SoGradientVolume>("Gradient");
  auto* loader = NetworkFixture::get<SoLoadRaw>("Loader");
  REQUIRE(gradient->getGradient());
  REQUIRE(loader->getVolume());
  CHECK(gradient->getGradient()->dims == loader->getVolume()->dims);
  CHECK(gradient->gradientUnit.getValue() == "HU/mm");

  SoSeparator* scene1D = oneDimensionalScene(NetworkFixture::get<SoPerspectiveCamera>("Camera3D"), loader);
  const std::vector<std::uint8_t> image1D = shapetf::test::renderNetwork(scene1D);
  shapetf::writePng(dir + "/network-tf2d-1d.png", shapetf::test::kNetworkWidth, shapetf::test::kNetworkHeight, 3,
                    image1D, true);
  scene1D->unref();

  const int red1D = redPixels(image1D), red2D = redPixels(image2D);
  INFO("red pixels: 1D " << red1D << ", 2D " << red2D << " (images in " << dir << ")");
  // The 1D TF paints the bone surfaces red; the 2D one keeps red for the vessels only.
  CHECK(red2D * 3 < red1D);
  CHECK(red2D > 50);
}
