// bench_interpolation: LINEAR against CUBIC reconstruction (the interpolation field of
// SoVolumeSlicer and SoVolumeRaycaster; docs/rendering.md, "Voxel-grid rings").
//
// For the phantom (128^3, default coverage) at view 180,60 and the TotalSegmentator CTA at view
// 30,20 (skipped when missing), with iv/tf/cta_01.iv, at 384 x 384, for the slicer's 3D path and
// the CPU ray caster, all at their defaults otherwise:
//   - frame time (wall, and CPU of the process) LINEAR vs CUBIC, alternating frame by frame while
//     the camera turns by 1 degree a frame;
//   - PSNR of each against an 8x-sampled reference of the same interpolation (slicer: 8x one
//     slice per voxel with 3 slab samples; ray caster: sampleDistance 1/8);
//   - a ring measure: the standard deviation of a high-pass of the luminance (the pixel minus
//     the mean of its 9 x 9 neighbourhood) over the pixels where the 8x references of both
//     interpolations are lit and pink (the veil of cta_01's vessel band at the inner skull:
//     red clearly above green, not saturated), for the image and for its 8x reference.
// With an output folder the phantom images are written there (linear/cubic per renderer).
// Usage: bench_interpolation [FRAMES] [--only phantom|cta] [--out DIR]

#include "BenchScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kSize = 384;

using Image = std::vector<std::uint8_t>;

// Pixels lit and pink in both references (see the file comment).
std::vector<char> veilMask(const Image& a, const Image& b) {
  std::vector<char> mask(a.size() / 3, 0);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    bool pink = true;
    for (const Image* im : {&a, &b}) {
      const int r = (*im)[3 * i], g = (*im)[3 * i + 1];
      pink = pink && r >= 40 && r <= 250 && r >= g + 25;
    }
    mask[i] = pink ? 1 : 0;
  }
  return mask;
}

// Standard deviation of luminance minus its 9 x 9 box mean over the mask (pixels whose box
// stays inside the image).
double highPassDeviation(const Image& im, const std::vector<char>& mask) {
  const int n = kSize, r = 4;
  std::vector<double> y(static_cast<std::size_t>(n) * n);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = 0.299 * im[3 * i] + 0.587 * im[3 * i + 1] + 0.114 * im[3 * i + 2];
  double sum = 0.0, sum2 = 0.0;
  long count = 0;
  for (int py = r; py < n - r; ++py)
    for (int px = r; px < n - r; ++px) {
      const std::size_t i = static_cast<std::size_t>(py) * n + px;
      if (!mask[i]) continue;
      double box = 0.0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) box += y[static_cast<std::size_t>(py + dy) * n + px + dx];
      const double h = y[i] - box / ((2 * r + 1) * (2 * r + 1));
      sum += h;
      sum2 += h * h;
      ++count;
    }
  if (count < 2) return 0.0;
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sum2 / count - mean * mean));
}

long countMask(const std::vector<char>& m) { return static_cast<long>(std::count(m.begin(), m.end(), 1)); }

void bench(const char* name, std::shared_ptr<const shapetf::Volume> volume, float azimuth, float elevation, int frames,
           const std::string& out) {
  shapetf::bench::VolumeSource source{std::move(volume)};
  const std::string tfPath = std::string(SHAPETF_SOURCE_DIR) + "/iv/tf/cta_01.iv";
  SoSeparator* tfRoot = nullptr;
  SoTFParams1D* params = shapetf::bench::readTransferFunction(name, tfPath, tfRoot);
  if (!params) return;
  SoLUT1D* engine = nullptr;
  SoLut* sharedLut = shapetf::bench::sampledLut(params, engine);
  sharedLut->ref();
  const shapetf::Box box = shapetf::volumeBox(*source.volume);
  const auto& v = *source.volume;
  std::printf("%s: %dx%dx%d voxels, view %g,%g, %dx%d pixels\n", name, v.dims[0], v.dims[1], v.dims[2], azimuth, elevation, kSize, kSize);
  for (int kind = 0; kind < 2; ++kind) {
    auto* root = new SoSeparator;
    root->ref();
    root->addChild(ShapeTF::makeOrbitCamera(box, azimuth, elevation, kSize, kSize));
    root->addChild(source.makeNode());
    root->addChild(sharedLut);
    auto* slicer = kind == 0 ? new SoVolumeSlicer : nullptr;
    auto* caster = kind == 1 ? new SoVolumeRaycaster : nullptr;
    if (caster) caster->backend = SoVolumeRaycaster::CPU;
    root->addChild(slicer ? static_cast<SoNode*>(slicer) : caster);
    const char* renderer = slicer ? "slicer 3D" : "ray caster CPU";
    ShapeTF::OffscreenImageRenderer offscreen(kSize, kSize);
    auto setInterpolation = [&](int cubic) {
      if (slicer) slicer->interpolation = cubic ? SoVolumeSlicer::CUBIC : SoVolumeSlicer::LINEAR;
      else caster->interpolation = cubic ? SoVolumeRaycaster::CUBIC : SoVolumeRaycaster::LINEAR;
    };
    Image image[2], reference[2];
    for (int cubic = 0; cubic < 2; ++cubic) {
      setInterpolation(cubic);
      if (slicer) {
        slicer->numSlices = 0;
        slicer->slabSamples = 0;
        image[cubic] = offscreen.render(root);
        // One slice per voxel along the view is POST's automatic count.
        slicer->classification = SoVolumeSlicer::POST;
        offscreen.render(root);
        const int perVoxel = slicer->getStatistics().slices;
        slicer->classification = SoVolumeSlicer::PREINTEGRATED;
        slicer->numSlices = std::min(8 * perVoxel, 8192);
        slicer->slabSamples = 3;
        reference[cubic] = offscreen.render(root);
        slicer->numSlices = 0;
        slicer->slabSamples = 0;
      } else {
        caster->sampleDistance = 1.0f;
        image[cubic] = offscreen.render(root);
        caster->sampleDistance = 0.125f;
        reference[cubic] = offscreen.render(root);
        caster->sampleDistance = 1.0f;
      }
    }
    const auto mask = veilMask(reference[0], reference[1]);
    for (int cubic = 0; cubic < 2; ++cubic) {
      std::printf("  %-15s %-6s: PSNR %.1f dB against its 8x reference; rings (high-pass SD over %ld veil pixels) %.2f, "
                  "its reference %.2f\n",
                  renderer, cubic ? "CUBIC" : "LINEAR", shapetf::psnr(image[cubic], reference[cubic]), countMask(mask),
                  highPassDeviation(image[cubic], mask), highPassDeviation(reference[cubic], mask));
      if (!out.empty()) {
        const std::string file = out + "/" + name + "-" + (slicer ? "slicer" : "raycast") + (cubic ? "-cubic.png" : "-linear.png");
        shapetf::writePng(file, kSize, kSize, 3, image[cubic], true);
      }
    }
    // Frame time, alternating (the order too), the camera turning.
    double wall[2] = {0, 0}, cpu[2] = {0, 0};
    for (int i = 0; i < frames; ++i) {
      root->replaceChild(0, ShapeTF::makeOrbitCamera(box, azimuth + static_cast<float>(i), elevation, kSize, kSize));
      for (int k = 0; k < 2; ++k) {
        const int cubic = i % 2 ? 1 - k : k;
        setInterpolation(cubic);
        const auto t0 = Clock::now();
        const std::clock_t c0 = std::clock();
        offscreen.render(root);
        cpu[cubic] += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        wall[cubic] += std::chrono::duration<double>(Clock::now() - t0).count();
      }
    }
    std::printf("  %-15s frame: LINEAR %.3f s, CUBIC %.3f s (%.2fx); CPU per frame LINEAR %.3f s, CUBIC %.3f s (%.2fx)\n",
                renderer, wall[0] / frames, wall[1] / frames, wall[1] / wall[0], cpu[0] / frames, cpu[1] / frames,
                cpu[1] / cpu[0]);
    root->unref();
  }
  sharedLut->unref();
  engine->unref();
  tfRoot->unref();
}

} // namespace

int main(int argc, char** argv) {
  ShapeTF::init();
  SoDebugError::setHandlerCallback(shapetf::bench::quietCoinMessages, nullptr);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  int frames = 6;
  std::string only, out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (!a.empty() && std::isdigit(static_cast<unsigned char>(a[0]))) frames = std::max(1, std::atoi(a.c_str()));
    else {
      std::fprintf(stderr, "bench_interpolation: unknown argument '%s'; usage: bench_interpolation [FRAMES] [--only phantom|cta] [--out DIR]\n", argv[i]);
      return 2;
    }
  }
  if (!out.empty()) std::filesystem::create_directories(out);
  if (only.empty() || only == "phantom")
    bench("phantom", std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(128)), 180.0f, 60.0f, frames, out);
  if (only.empty() || only == "cta") {
    shapetf::VolumeLoadOptions cta;
    cta.fileName = std::string(SHAPETF_DATA_DIR) + "/totalseg/ct_cropped.nii.gz";
    if (std::filesystem::exists(cta.fileName)) {
      bench("cta", std::make_shared<const shapetf::Volume>(shapetf::loadVolume(cta)), 30.0f, 20.0f, frames, out);
    } else {
      std::printf("TotalSegmentator CTA: skipped, %s is not there\n", cta.fileName.c_str());
    }
  }
  return 0;
}
