// bench_render: texture-slicing speed on the real volumes at 512 x 512 (see docs/rendering.md).
//
// For each volume: the first frame (volume upload, timed separately through the renderer's
// statistics), frames per second with and without empty-space skipping while the camera turns
// 3 degrees a frame, the time from a TF change to the finished frame, and texture bytes against
// voxel bytes. A frame is render() + getBuffer() (SoOffscreenRenderer reads pixels lazily).
// Volumes that are missing are skipped with a note. Usage: bench_render [FRAMES]

#include "BenchScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

void bench(const char* name, const shapetf::VolumeLoadOptions& load, const std::string& tfPath, int frames) {
  if (!std::filesystem::exists(load.fileName)) {
    std::printf("%s: skipped, %s is not there\n", name, load.fileName.c_str());
    return;
  }
  shapetf::bench::VolumeSource source;
  const auto t0 = Clock::now();
  source.volume = std::make_shared<const shapetf::Volume>(shapetf::loadVolume(load));
  const double loadSeconds = seconds(t0, Clock::now());
  SoSeparator* tfRoot = nullptr;
  SoTFParams1D* params = shapetf::bench::readTransferFunction(name, tfPath, tfRoot);
  if (!params) return;
  SoLUT1D* engine = nullptr;
  SoLut* lut = shapetf::bench::sampledLut(params, engine);

  auto* root = new SoSeparator;
  root->ref();
  auto* camera = ShapeTF::makeOrbitCamera(shapetf::volumeBox(*source.volume), 20.0f, 15.0f, 512, 512);
  root->addChild(camera);
  root->addChild(source.makeNode());
  root->addChild(lut);
  auto* slicer = new SoVolumeSlicer;
  root->addChild(slicer);

  ShapeTF::OffscreenImageRenderer renderer(512, 512);
  const auto f0 = Clock::now();
  renderer.render(root);
  const double firstFrame = seconds(f0, Clock::now());
  const auto& stats = slicer->getStatistics();

  auto turn = [&](int frame) {
    const auto& d = source.volume->dims;
    (void)d;
    auto* fresh = ShapeTF::makeOrbitCamera(shapetf::volumeBox(*source.volume), 20.0f + 3.0f * frame, 15.0f, 512, 512);
    root->replaceChild(0, fresh);
  };
  double fps[2] = {0, 0};
  int skipped[2] = {0, 0}, drawn[2] = {0, 0};
  for (int skip = 1; skip >= 0; --skip) {
    slicer->skipEmptySpace = skip ? TRUE : FALSE;
    turn(0);
    renderer.render(root); // warm-up of this setting
    const auto s = Clock::now();
    for (int i = 1; i <= frames; ++i) {
      turn(i);
      renderer.render(root);
    }
    fps[skip] = frames / seconds(s, Clock::now());
    skipped[skip] = stats.bricksSkipped;
    drawn[skip] = stats.bricksDrawn;
  }
  slicer->skipEmptySpace = TRUE;
  turn(0);
  renderer.render(root);
  const auto frameStart = Clock::now();
  renderer.render(root);
  const double frameTime = seconds(frameStart, Clock::now());
  // TF change: move the first trapezoid's height, then the finished frame (LUT sampling, LUT
  // upload, brick visibility, drawing, read-back).
  const auto uploadsBefore = stats.volumeUploads;
  SoTrapezoid* first = params->getTrapezoid(0);
  const auto c0 = Clock::now();
  first->height = first->height.getValue() * 0.8f;
  renderer.render(root);
  const double tfChange = seconds(c0, Clock::now());

  const auto& v = *source.volume;
  std::printf("%s: %dx%dx%d voxels, %s, slices %d, loaded in %.2f s\n", name, v.dims[0], v.dims[1], v.dims[2],
              tfPath.substr(tfPath.rfind('/') + 1).c_str(), stats.slices, loadSeconds);
  std::printf("  first frame %.3f s, of which volume upload %.3f s (%zu texture bytes for %zu voxel bytes, %d brick(s))\n",
              firstFrame, stats.lastUploadSeconds, stats.textureBytes, stats.voxelBytes, stats.textureBricks);
  std::printf("  with empty-space skipping:    %.2f frames/s (%d bricks drawn, %d skipped)\n", fps[1], drawn[1], skipped[1]);
  std::printf("  without empty-space skipping: %.2f frames/s (%d bricks drawn)\n", fps[0], drawn[0]);
  std::printf("  speed-up %.2fx; frame %.3f s; TF change to finished frame %.3f s (volume uploads during it: %llu)\n",
              fps[1] / fps[0], frameTime, tfChange, static_cast<unsigned long long>(stats.volumeUploads - uploadsBefore));
  root->unref();
  engine->unref();
  tfRoot->unref();
}

} // namespace

int main(int argc, char** argv) {
  ShapeTF::init();
  SoDebugError::setHandlerCallback(shapetf::bench::quietCoinMessages, nullptr);
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 8;
  const std::string data = SHAPETF_DATA_DIR, src = SHAPETF_SOURCE_DIR;
  std::printf("bench_render: 512x512, %d frames per setting, camera turning 3 degrees a frame\n", frames);
  try {
    shapetf::VolumeLoadOptions cta;
    cta.fileName = data + "/totalseg/ct_cropped.nii.gz";
    bench("TotalSegmentator CTA", cta, src + "/iv/tf/cta_01.iv", frames);
    shapetf::VolumeLoadOptions aneurism;
    aneurism.fileName = data + "/aneurism/aneurism.raw.gz";
    aneurism.format = shapetf::VolumeFormat::RAW;
    aneurism.voxelType = shapetf::VoxelType::UNSIGNED_BYTE;
    aneurism.dimensions = {{256, 256, 256}};
    bench("aneurism", aneurism, src + "/iv/tf/aneurism_vessels.iv", frames);
  } catch (const shapetf::Error& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
