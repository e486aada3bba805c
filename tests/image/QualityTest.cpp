// Image quality at the default slice count (issue 11): the default render against the same
// renderer sampling each ray 8x as densely, 384 x 384, on the phantom, the TotalSegmentator CTA and
// the aneurism, both texture paths. Real-data cases skip without the data. The reference is the
// default slices with 8x the slab samples: pre-integrated slabs tile each ray, so that samples
// each ray at exactly the points of 8x the slices (bench/bench_quality renders both and reports
// how closely they agree) at a fraction of the cost. The bench also gives the post figures.
// Also: jittered slabs (SoVolumeSlicer::jitter) against the CPU reference with the same jitter.
#include <catch2/catch.hpp>

#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>

namespace {

constexpr int kSize = 384;

void checkQuality(std::shared_ptr<const shapetf::Volume> volume, const std::string& tfFile) {
  std::string error;
  SoTFParams1D* params = shapetf::test::loadTransferFunction(shapetf::test::sourcePath(tfFile), &error);
  REQUIRE(params);
  auto* engine = new SoLUT1D;
  engine->ref();
  engine->params.setValue(params);
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  shapetf::test::SliceScene scene(std::move(volume), 30.0f, 20.0f, kSize, kSize);
  scene.lut->arrayColor.connectFrom(&engine->arrayColor);
  scene.lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  scene.lut->bitsUsed.connectFrom(&params->bitsUsed);
  scene.lut->dataRange.connectFrom(&params->dataRange);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    scene.slicer->textureMode = path;
    // The default: numSlices 0, slabSamples 0 (on TEXTURE_3D one slab per two voxels with 6
    // samples, on TEXTURE_2D one per voxel with 3).
    scene.slicer->numSlices = 0;
    scene.slicer->slabSamples = 0;
    const int samples = scene.slicer->getSlabSamples();
    const auto image = renderer.render(scene.root);
    const int slices = scene.slicer->getStatistics().slices;
    scene.slicer->slabSamples = 8 * samples;
    const auto fine = renderer.render(scene.root);
    const double p = shapetf::psnr(image, fine);
    INFO(tfFile << (path == SoVolumeSlicer::TEXTURE_3D ? ", 3D: " : ", 2D: ") << slices << " slices, PSNR " << p
                << " dB against 8x the samples along each ray");
    CHECK(p >= 38.0);
    scene.slicer->slabSamples = 0;
  }
  engine->unref();
  params->unref();
}

} // namespace

TEST_CASE("quality: jittered slabs match the CPU reference with the same jitter on both paths", "[image][quality][jitter]") {
  // Small and cheap: the 48^3 test phantom at 128 x 128, 60 slices. The jitter must move the
  // samples (the image differs from the unjittered one) and the GL must move them exactly as
  // the reference does.
  constexpr int size = 128;
  ShapeTF::OffscreenImageRenderer renderer(size, size);
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    shapetf::test::SliceScene scene(shapetf::test::phantom(48), 30.0f, 20.0f, size, size);
    scene.setTable(shapetf::test::phantomTable());
    scene.slicer->textureMode = path;
    scene.slicer->numSlices = 60;
    const auto plain = renderer.render(scene.root);
    scene.slicer->jitter = TRUE;
    const auto jittered = renderer.render(scene.root);
    const double moved = shapetf::psnr(plain, jittered);
    const double p = shapetf::psnr(jittered, scene.reference());
    INFO((path == SoVolumeSlicer::TEXTURE_3D ? "3D" : "2D") << ": jittered against unjittered " << moved
                                                            << " dB, GL against the jittered reference " << p << " dB");
    CHECK(moved < 62.0); // measured 55 (3D), 58 (2D) dB
    CHECK(p >= 40.0);
    CHECK(p > moved + 10.0); // measured 73 (3D), 75 (2D) dB
  }
}

TEST_CASE("quality: the phantom with cta_01 is within 38 dB of 8x the samples per ray", "[image][quality]") {
  checkQuality(std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(128)), "iv/tf/cta_01.iv");
}

TEST_CASE("quality: the TotalSegmentator CTA with cta_01 is within 38 dB of 8x the samples per ray", "[image][quality][data]") {
  const std::string path = shapetf::test::dataPath("totalseg/ct_cropped.nii.gz");
  shapetf::test::requireDataOrSkip(path);
  shapetf::VolumeLoadOptions options;
  options.fileName = path;
  checkQuality(std::make_shared<const shapetf::Volume>(shapetf::loadVolume(options)), "iv/tf/cta_01.iv");
}

TEST_CASE("quality: the aneurism with aneurism_vessels is within 38 dB of 8x the samples per ray", "[image][quality][data]") {
  const std::string path = shapetf::test::dataPath("aneurism/aneurism.raw.gz");
  shapetf::test::requireDataOrSkip(path);
  shapetf::VolumeLoadOptions options;
  options.fileName = path;
  options.format = shapetf::VolumeFormat::RAW;
  options.voxelType = shapetf::VoxelType::UNSIGNED_BYTE;
  options.dimensions = {{256, 256, 256}};
  checkQuality(std::make_shared<const shapetf::Volume>(shapetf::loadVolume(options)), "iv/tf/aneurism_vessels.iv");
}
