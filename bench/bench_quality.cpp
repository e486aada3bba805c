// bench_quality: image quality of texture slicing at the default slice count, and its cost (see
// docs/rendering.md, "Quality").
//
// For the phantom (128^3) and the TotalSegmentator CTA with iv/tf/cta_01.iv and the aneurism with
// iv/tf/aneurism_vessels.iv, at 384 x 384 from azimuth 30, elevation 20, on each texture path:
// the PSNR of POST, the default PREINTEGRATED (numSlices 0, slabSamples 0: on TEXTURE_3D half the
// slices with 6 samples each), the same with jitter, and the earlier default (one slice per voxel,
// slabSamples 3), each against 8x the slices of one per voxel of its classification
// (pre-integrated: 3 slab samples, no jitter); then their frame time (wall and process CPU),
// alternating frame by frame while
// the camera turns 3 degrees a frame; then the pre-integrated table's build (CPU) and a TF change
// to the finished frame for table sizes 256, 512, 1024. Volumes that are missing are skipped.
// Usage: bench_quality [FRAMES] [--only phantom|cta|aneurism] [--no-tables] [--no-quality]

#include "BenchScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/ReferenceCompositor.h>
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

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kSize = 384;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

const char* pathName(int path) { return path == SoVolumeSlicer::TEXTURE_3D ? "3D" : "2D"; }

void bench(const char* name, std::shared_ptr<const shapetf::Volume> volume, const std::string& tfPath, int frames, bool tables, bool quality) {
  shapetf::bench::VolumeSource source{std::move(volume)};
  SoSeparator* tfRoot = nullptr;
  SoTFParams1D* params = shapetf::bench::readTransferFunction(name, tfPath, tfRoot);
  if (!params) return;
  SoLUT1D* engine = nullptr;
  SoLut* lut = shapetf::bench::sampledLut(params, engine);
  auto* root = new SoSeparator;
  root->ref();
  const shapetf::Box box = shapetf::volumeBox(*source.volume);
  root->addChild(ShapeTF::makeOrbitCamera(box, 30.0f, 20.0f, kSize, kSize));
  root->addChild(source.makeNode());
  root->addChild(lut);
  auto* slicer = new SoVolumeSlicer;
  root->addChild(slicer);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto& stats = slicer->getStatistics();
  const auto& v = *source.volume;
  std::printf("%s: %dx%dx%d voxels, %s\n", name, v.dims[0], v.dims[1], v.dims[2], tfPath.substr(tfPath.rfind('/') + 1).c_str());

  // Quality: each setting against 8x the slices of one per voxel along the view (POST's automatic
  // count) of its classification (pre-integrated with 3 slab samples, no jitter: the closest to
  // the exact integral), the reference first. The default is numSlices 0 and slabSamples 0: on
  // TEXTURE_3D half the slices with 6 samples each, on TEXTURE_2D one per voxel with 3.
  struct Setting {
    const char* name;
    int classification, samples; // samples 0: automatic (the default)
    bool jitter;
    bool voxelSlices; // one slice per voxel (POST's count) instead of numSlices 0
  };
  const Setting settings[] = {{"post", SoVolumeSlicer::POST, 0, false, false},
                              {"pre-int. default", SoVolumeSlicer::PREINTEGRATED, 0, false, false},
                              {"pre-int. jitter", SoVolumeSlicer::PREINTEGRATED, 0, true, false},
                              {"1/voxel 3 smp.", SoVolumeSlicer::PREINTEGRATED, 3, false, true}};
  constexpr int kSettings = 4;
  int voxelSlices = 0;
  auto apply = [&](const Setting& s) {
    slicer->classification = s.classification;
    slicer->slabSamples = s.samples;
    slicer->jitter = s.jitter;
    slicer->numSlices = s.voxelSlices ? std::max(1, voxelSlices) : 0;
  };
  for (int path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    if (!quality) break;
    slicer->textureMode = path;
    std::vector<std::uint8_t> reference[2];
    for (const Setting& s : settings) {
      apply(s);
      const auto image = renderer.render(root);
      const int slices = stats.slices;
      if (&s == settings) voxelSlices = slices; // POST: one per voxel
      const int samples = slicer->getSlabSamples();
      auto& ref = reference[s.classification == SoVolumeSlicer::POST ? 0 : 1];
      if (ref.empty()) {
        slicer->jitter = FALSE;
        slicer->slabSamples = 3;
        slicer->numSlices = std::min(8 * voxelSlices, 8192);
        ref = renderer.render(root);
        apply(s);
      }
      const std::string sampled = s.classification == SoVolumeSlicer::POST ? "post" : "slabSamples " + std::to_string(samples);
      std::printf("  %s %-16s %4d slices, %-14s: PSNR %.1f dB against %d slices\n", pathName(path), s.name, slices,
                  sampled.c_str(), shapetf::psnr(image, ref), std::min(8 * voxelSlices, 8192));
    }
    // The image test's cheaper reference: the default slices with 8x the default slab samples.
    apply(settings[1]);
    const int samples = slicer->getSlabSamples();
    renderer.render(root);
    const int slices = stats.slices;
    slicer->slabSamples = 8 * samples;
    std::printf("    %d slab samples at %d slices: PSNR %.1f dB against %d slices\n", 8 * samples, slices,
                shapetf::psnr(renderer.render(root), reference[1]), std::min(8 * voxelSlices, 8192));
  }
  slicer->numSlices = 0;

  // Frame time at the default slice count, the settings alternating frame by frame.
  for (int path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    slicer->textureMode = path;
    double total[kSettings] = {}, cpu[kSettings] = {};
    voxelSlices = 0;
    apply(settings[0]);
    renderer.render(root);
    voxelSlices = stats.slices;
    for (const Setting& s : settings) {
      apply(s);
      renderer.render(root); // uploads of this setting
    }
    for (int i = 0; i < frames; ++i) {
      root->replaceChild(0, ShapeTF::makeOrbitCamera(box, 30.0f + 3.0f * i, 20.0f, kSize, kSize));
      for (int k = 0; k < kSettings; ++k) {
        // Alternate the order too, so that no setting always follows the same one.
        const Setting& s = settings[i % 2 ? kSettings - 1 - k : k];
        apply(s);
        const auto t0 = Clock::now();
        const std::clock_t c0 = std::clock();
        renderer.render(root);
        cpu[&s - settings] += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        total[&s - settings] += seconds(t0, Clock::now());
      }
    }
    std::printf("  %s frame (%d slices per voxel count):", pathName(path), voxelSlices);
    for (int k = 0; k < kSettings; ++k)
      std::printf(" %s %.3f s (%.2fx)%s", settings[k].name, total[k] / frames, total[k] / total[0], k + 1 < kSettings ? "," : "\n");
    // CPU time of the process (all llvmpipe threads): the cost, less disturbed by other load.
    std::printf("  %s CPU per frame:", pathName(path));
    for (int k = 0; k < kSettings; ++k)
      std::printf(" %s %.3f s (%.2fx)%s", settings[k].name, cpu[k] / frames, cpu[k] / cpu[0], k + 1 < kSettings ? "," : "\n");
  }
  apply(settings[1]);
  if (!tables) {
    root->unref();
    engine->unref();
    tfRoot->unref();
    return;
  }
  root->replaceChild(0, ShapeTF::makeOrbitCamera(box, 30.0f, 20.0f, kSize, kSize));
  slicer->textureMode = SoVolumeSlicer::TEXTURE_3D;
  slicer->classification = SoVolumeSlicer::PREINTEGRATED;

  // Table sizes: CPU build, and a TF change (LUT sampling, both table builds and uploads) to the
  // finished frame against a frame without a change.
  const auto table = lut->getTable();
  const shapetf::PositionRange range = shapetf::storedValuePositions(*table, v);
  for (float quality : {0.0f, 0.5f, 1.0f}) {
    slicer->preIntegrationQuality = quality;
    renderer.render(root);
    const int size = stats.preIntegrationSize;
    const auto b0 = Clock::now();
    const shapetf::PreIntegratedTable built(*table, range.min, range.max, size);
    const double build = seconds(b0, Clock::now());
    const auto f0 = Clock::now();
    renderer.render(root);
    const double frame = seconds(f0, Clock::now());
    SoTrapezoid* first = params->getTrapezoid(0);
    const auto c0 = Clock::now();
    first->height = first->height.getValue() * 0.9f;
    renderer.render(root);
    const double change = seconds(c0, Clock::now());
    std::printf("  quality %.1f: table %d x %d, built in %.4f s; frame %.3f s, TF change to finished frame %.3f s\n",
                quality, size, size, build, frame, change);
  }
  root->unref();
  engine->unref();
  tfRoot->unref();
}

std::shared_ptr<const shapetf::Volume> load(const shapetf::VolumeLoadOptions& options) {
  if (!std::filesystem::exists(options.fileName)) return nullptr;
  return std::make_shared<const shapetf::Volume>(shapetf::loadVolume(options));
}

} // namespace

int main(int argc, char** argv) {
  ShapeTF::init();
  SoDebugError::setHandlerCallback(shapetf::bench::quietCoinMessages, nullptr);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  int frames = 6;
  bool tables = true, quality = true;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-tables") tables = false;
    else if (a == "--no-quality") quality = false;
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (std::atoi(argv[i]) > 0) frames = std::atoi(argv[i]);
    else {
      std::fprintf(stderr, "bench_quality: unknown argument '%s'; usage: bench_quality [FRAMES] [--only phantom|cta|aneurism] [--no-tables] [--no-quality]\n", argv[i]);
      return 2;
    }
  }
  const std::string data = SHAPETF_DATA_DIR, src = SHAPETF_SOURCE_DIR;
  std::printf("bench_quality: %dx%d, azimuth 30, elevation 20, %d alternating frames per setting\n", kSize, kSize, frames);
  try {
    if (only.empty() || only == "phantom")
      bench("phantom", std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(128)), src + "/iv/tf/cta_01.iv", frames, tables, quality);
    shapetf::VolumeLoadOptions cta;
    cta.fileName = data + "/totalseg/ct_cropped.nii.gz";
    if (!only.empty() && only != "cta") {
    } else if (auto v = load(cta)) {
      bench("TotalSegmentator CTA", v, src + "/iv/tf/cta_01.iv", frames, tables, quality);
    } else {
      std::printf("TotalSegmentator CTA: skipped, %s is not there\n", cta.fileName.c_str());
    }
    shapetf::VolumeLoadOptions aneurism;
    aneurism.fileName = data + "/aneurism/aneurism.raw.gz";
    aneurism.format = shapetf::VolumeFormat::RAW;
    aneurism.voxelType = shapetf::VoxelType::UNSIGNED_BYTE;
    aneurism.dimensions = {{256, 256, 256}};
    if (!only.empty() && only != "aneurism") {
    } else if (auto v = load(aneurism)) {
      bench("aneurism", v, src + "/iv/tf/aneurism_vessels.iv", frames, tables, quality);
    } else {
      std::printf("aneurism: skipped, %s is not there\n", aneurism.fileName.c_str());
    }
  } catch (const shapetf::Error& e) {
    std::fprintf(stderr, "bench_quality: %s\n", e.what());
    return 1;
  }
  return 0;
}
