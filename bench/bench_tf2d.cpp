// bench_tf2d: the costs of 2D transfer functions (value x gradient magnitude), see
// docs/tf2d-rendering.md.
//   - gradient magnitude computation (core/GradientVolume.h, all cores) for the phantom at 256^3 and
//     a 512 x 512 x 400 volume (the phantom's 256^3 values repeated; the time depends on the size,
//     not the values), median of REPEATS runs;
//   - SoLut's rebuild of a 4096 x 256 2D table (the value envelope included) after a field change;
//   - frame time of SoVolumeSlicer at 512 x 512 on the phantom, 1D against 2D classification (both
//     POST, the same TF's vessel range; 2D adds a gradient band), frames alternating between the two
//     in one run while the camera turns 2 degrees a frame; medians. A frame is render() + getBuffer().
// Usage: bench_tf2d [FRAMES] [REPEATS]   (defaults 5 and 3)

#include "BenchScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// CPU seconds of this process (all threads): on a shared machine less load-dependent than wall time.
double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Vessels 150..500 HU red, bone above 900 HU a faint ramp; in 2D the vessel range only below
// `band` HU/mm (of `top`), over `rows` gradient rows.
void fillLut(SoLut* lut, int rows, float top, float band) {
  const int n = 4096;
  lut->arrayColor.setNum(n * rows);
  lut->arrayAlpha.setNum(n * rows);
  SbColor* c = lut->arrayColor.startEditing();
  float* a = lut->arrayAlpha.startEditing();
  for (int g = 0; g < rows; ++g) {
    const float m = (g + 0.5f) / rows * top;
    for (int v = 0; v < n; ++v) {
      const float hu = static_cast<float>(v - 1024);
      const int i = g * n + v;
      const bool vessel = hu >= 150.0f && hu <= 500.0f && (rows == 1 || m <= band);
      c[i].setValue(vessel ? 1.0f : 0.9f, vessel ? 0.2f : 0.9f, vessel ? 0.1f : 0.8f);
      a[i] = vessel ? 0.4f : (hu > 900.0f ? std::min(0.08f, (hu - 900.0f) / 6000.0f) : 0.0f);
    }
  }
  lut->arrayColor.finishEditing();
  lut->arrayAlpha.finishEditing();
  lut->bitsUsed = 12;
  lut->gradientEntries = rows;
  lut->gradientRange.setValue(0.0f, top);
}

} // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  ShapeTF::init();
  SoDebugError::setHandlerCallback(shapetf::bench::quietCoinMessages, nullptr);
  std::printf("threads: %u hardware\n", std::thread::hardware_concurrency());

  const shapetf::Volume phantom256 = shapetf::makeHeadPhantom(256);
  shapetf::Volume big;
  big.dims = {{512, 512, 400}};
  big.spacing = {{0.5f, 0.5f, 0.625f}};
  big.valueOffset = -1024.0f;
  big.voxels.resize(big.voxelCount());
  for (int z = 0; z < 400; ++z)
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x)
        big.voxels[(static_cast<std::size_t>(z) * 512 + y) * 512 + x] = phantom256.at(x / 2, y / 2, z * 256 / 400);
  for (const shapetf::Volume* v : {&phantom256, static_cast<const shapetf::Volume*>(&big)}) {
    std::vector<double> t, cpu;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = Clock::now();
      const double c0 = cpuSeconds();
      const shapetf::Volume g = shapetf::computeGradientMagnitude(*v);
      t.push_back(since(t0));
      cpu.push_back(cpuSeconds() - c0);
      if (g.voxelCount() != v->voxelCount()) return 1;
    }
    std::printf("gradient magnitude %d x %d x %d: wall median %.0f ms (min %.0f), CPU median %.0f ms (all threads), %d runs\n",
                v->dims[0], v->dims[1], v->dims[2], 1000 * median(t), 1000 * *std::min_element(t.begin(), t.end()),
                1000 * median(cpu), repeats);
  }
  big.voxels = {};

  {
    SoLut* lut = new SoLut;
    lut->ref();
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      fillLut(lut, 256, 600.0f, 100.0f + r);
      const auto t0 = Clock::now();
      const auto table = lut->getTable();
      t.push_back(since(t0));
      if (!table || !table->gradientTable) return 1;
    }
    std::printf("SoLut rebuild of a 4096 x 256 2D table (with the value envelope): median %.1f ms\n", 1000 * median(t));
    lut->unref();
  }

  constexpr int w = 512;
  shapetf::bench::VolumeSource source{std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(128))};
  const float top = shapetf::computeGradientMagnitude(*source.volume).maxValue;
  SoSeparator* roots[2];
  SoVolumeSlicer* slicers[2];
  SoOrthographicCamera* camera = ShapeTF::makeOrbitCamera(shapetf::volumeBox(*source.volume), 180.0f, 60.0f, w, w);
  camera->ref();
  for (int k = 0; k < 2; ++k) {
    roots[k] = new SoSeparator;
    roots[k]->ref();
    roots[k]->addChild(camera);
    roots[k]->addChild(source.makeNode());
    auto* lut = new SoLut;
    fillLut(lut, k == 0 ? 1 : 256, top, 0.15f * top);
    roots[k]->addChild(lut);
    slicers[k] = new SoVolumeSlicer;
    slicers[k]->classification = SoVolumeSlicer::POST;
    roots[k]->addChild(slicers[k]);
  }
  ShapeTF::OffscreenImageRenderer renderer(w, w);
  for (int k = 0; k < 2; ++k) renderer.render(roots[k]); // uploads
  std::vector<double> t[2];
  const SbVec3f centre(0, 0, 0);
  for (int f = 0; f < frames; ++f) {
    for (int k = 0; k < 2; ++k) {
      const auto t0 = Clock::now();
      renderer.render(roots[k]);
      t[k].push_back(since(t0));
    }
    SbRotation turn(SbVec3f(0, 0, 1), 2.0f * 3.14159265f / 180.0f);
    SbVec3f p;
    turn.multVec(camera->position.getValue(), p);
    camera->position = p;
    camera->pointAt(centre, SbVec3f(0, 0, 1));
  }
  std::printf("frames at %d x %d, phantom 128^3, %d slices, POST, alternating: 1D median %.0f ms, 2D median %.0f ms "
              "(%.2fx); 2D frames %llu, gradient uploads %llu\n",
              w, w, slicers[1]->getStatistics().slices, 1000 * median(t[0]), 1000 * median(t[1]), median(t[1]) / median(t[0]),
              static_cast<unsigned long long>(slicers[1]->getStatistics().frames2D),
              static_cast<unsigned long long>(slicers[1]->getStatistics().gradientUploads));
  for (auto* r : roots) r->unref();
  camera->unref();
  return 0;
}
