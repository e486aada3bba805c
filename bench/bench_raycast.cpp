// bench_raycast: SoVolumeSlicer against SoVolumeRaycaster (CPU and GPU backends) at 512 x 512 on
// the phantom and the real volumes (see docs/raycasting.md).
//
// Per volume and shading setting the renderers take turns frame by frame (slicer, ray caster
// CPU, ray caster GPU, slicer, ...) while the camera turns 2 degrees a frame, so machine-load
// swings hit all of them alike; it prints median, min and max frame times. Then, per renderer:
// the time from a TF change to the finished frame, frames/s while `interacting`, and for the
// CPU caster the cost of its occupancy rebuild and frame time without empty-space leaping.
// A frame is render() + getBuffer() (SoOffscreenRenderer reads pixels lazily).
//
// Usage: bench_raycast [--frames N] [--size N] [--only phantom|cta|aneurism|headsq]
//                      [--volume FILE [--raw-dims XxYxZ --raw-type uint8|uint16|int16] --tf TF.iv]
// Missing data files are skipped with a note.

#include "BenchScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

struct Stats {
  double median = 0, min = 0, max = 0;
};

Stats stats(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.front(), v.back()};
}

struct Config {
  int frames = 7;
  int size = 512;
};

void bench(const char* name, std::shared_ptr<const shapetf::Volume> volume, const std::string& tfPath, const Config& cfg) {
  shapetf::bench::VolumeSource source{std::move(volume)};
  SoSeparator* tfRoot = nullptr;
  SoTFParams1D* params = shapetf::bench::readTransferFunction(name, tfPath, tfRoot);
  if (!params) return;
  SoLUT1D* engine = nullptr;
  SoLut* lut = shapetf::bench::sampledLut(params, engine);

  const shapetf::Box box = shapetf::volumeBox(*source.volume);
  auto* root = new SoSeparator;
  root->ref();
  root->addChild(ShapeTF::makeOrbitCamera(box, 20.0f, 15.0f, cfg.size, cfg.size));
  root->addChild(source.makeNode());
  root->addChild(lut);
  auto* which = new SoSwitch;
  root->addChild(which);
  auto* slicer = new SoVolumeSlicer;
  auto* cpu = new SoVolumeRaycaster;
  cpu->backend = SoVolumeRaycaster::CPU;
  auto* gpu = new SoVolumeRaycaster;
  gpu->backend = SoVolumeRaycaster::GPU;
  which->addChild(slicer);
  which->addChild(cpu);
  which->addChild(gpu);
  const char* names[3] = {"slicer", "raycast CPU", "raycast GPU"};

  ShapeTF::OffscreenImageRenderer renderer(cfg.size, cfg.size);
  auto turn = [&](int frame) {
    root->replaceChild(0, ShapeTF::makeOrbitCamera(box, 20.0f + 2.0f * frame, 15.0f, cfg.size, cfg.size));
  };
  auto frameMs = [&]() {
    const auto t = Clock::now();
    renderer.render(root);
    return ms(t, Clock::now());
  };
  auto shade = [&](bool on) {
    slicer->shading = on;
    cpu->shading = on;
    gpu->shading = on;
  };
  const auto& v = *source.volume;
  std::printf("\n%s: %dx%dx%d voxels, spacing %.2f %.2f %.2f mm, %s, %dx%d pixels\n", name, v.dims[0], v.dims[1], v.dims[2],
              v.spacing[0], v.spacing[1], v.spacing[2], tfPath.substr(tfPath.rfind('/') + 1).c_str(), cfg.size, cfg.size);
  for (int r = 0; r < 3; ++r) { // first frames: uploads and preparations
    which->whichChild = r;
    const double first = frameMs();
    std::printf("  first frame %-12s %8.1f ms\n", names[r], first);
  }
  std::printf("  caster: volume preparation %.1f ms, occupancy %d of %d cells (4^3) after %.2f ms, %d threads, GL %s\n",
              cpu->getCasterStatistics().volumeSeconds * 1e3, cpu->getCasterStatistics().occupiedCells,
              cpu->getCasterStatistics().cells, cpu->getCasterStatistics().tableSeconds * 1e3,
              static_cast<int>(std::thread::hardware_concurrency()), cpu->getLastRendererName().c_str());
  std::printf("  | setting | renderer | median ms | min | max |\n  |---|---|---|---|---|\n");
  for (int shaded = 0; shaded < 2; ++shaded) {
    shade(shaded != 0);
    std::vector<double> times[3];
    for (int f = 0; f < cfg.frames; ++f) {
      turn(f);
      for (int r = 0; r < 3; ++r) {
        which->whichChild = r;
        times[r].push_back(frameMs());
      }
    }
    for (int r = 0; r < 3; ++r) {
      const Stats s = stats(times[r]);
      std::printf("  | %s | %s | %.1f | %.1f | %.1f |\n", shaded ? "shaded" : "unshaded", names[r], s.median, s.min, s.max);
    }
  }
  shade(false);
  // Leaping off (CPU caster), alternating with leaping on.
  {
    std::vector<double> on, off;
    which->whichChild = 1;
    for (int f = 0; f < cfg.frames; ++f) {
      turn(f);
      cpu->skipEmptySpace = TRUE;
      on.push_back(frameMs());
      cpu->skipEmptySpace = FALSE;
      off.push_back(frameMs());
    }
    cpu->skipEmptySpace = TRUE;
    std::printf("  raycast CPU unshaded: %.1f ms with empty-space leaping, %.1f ms without (medians)\n", stats(on).median,
                stats(off).median);
  }
  // TF change to finished frame, per renderer; the trapezoid height goes down and back up.
  SoTrapezoid* first = params->getTrapezoid(0);
  for (int r = 0; r < 3; ++r) {
    which->whichChild = r;
    turn(0);
    std::vector<double> change, still;
    for (int i = 0; i < 3; ++i) {
      still.push_back(frameMs());
      const auto t = Clock::now();
      first->height = first->height.getValue() * (i % 2 ? 1.25f : 0.8f);
      renderer.render(root);
      change.push_back(ms(t, Clock::now()));
    }
    std::printf("  TF change to finished frame, %-12s %.1f ms (a still frame %.1f ms)%s\n", names[r], stats(change).median,
                stats(still).median,
                r == 1 ? (" occupancy rebuild " + std::to_string(cpu->getCasterStatistics().tableSeconds * 1e3) + " ms").c_str() : "");
  }
  // Interaction.
  slicer->interacting = TRUE;
  cpu->interacting = TRUE;
  gpu->interacting = TRUE;
  for (int r = 0; r < 3; ++r) {
    which->whichChild = r;
    std::vector<double> t;
    for (int f = 0; f < cfg.frames; ++f) {
      turn(f);
      t.push_back(frameMs());
    }
    std::printf("  interacting %-12s %.1f ms median = %.1f frames/s\n", names[r], stats(t).median, 1000.0 / stats(t).median);
  }
  // A slider drag (a PCA slider, an editor handle): interacting, and the TF changes every frame
  // (the trapezoid's height here, as a PCA weight moves the trapezoids), the camera still.
  for (int r = 0; r < 3; ++r) {
    which->whichChild = r;
    turn(0);
    std::vector<double> t;
    const auto tables = cpu->getCasterStatistics().preIntegrations;
    for (int f = 0; f < cfg.frames; ++f) {
      const auto start = Clock::now();
      first->height = first->height.getValue() * (f % 2 ? 1.25f : 0.8f);
      renderer.render(root);
      t.push_back(ms(start, Clock::now()));
    }
    std::printf("  interacting, TF change every frame %-12s %.1f ms median = %.1f frames/s%s\n", names[r], stats(t).median,
                1000.0 / stats(t).median,
                r == 1 ? (" (" + std::to_string(cpu->getCasterStatistics().preIntegrations - tables) + " pre-integrated tables built)").c_str()
                       : "");
  }
  root->unref();
  engine->unref();
  tfRoot->unref();
}

std::shared_ptr<const shapetf::Volume> load(const shapetf::VolumeLoadOptions& o, const char* name) {
  if (!std::filesystem::exists(o.fileName)) {
    std::printf("\n%s: skipped, %s is not there\n", name, o.fileName.c_str());
    return nullptr;
  }
  return std::make_shared<const shapetf::Volume>(shapetf::loadVolume(o));
}

} // namespace

int main(int argc, char** argv) {
  ShapeTF::init();
  SoDebugError::setHandlerCallback(shapetf::bench::quietCoinMessages, nullptr);
  Config cfg;
  std::string only, volumeFile, tfFile, rawType = "uint16";
  std::array<std::int64_t, 3> rawDims{{0, 0, 0}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!next) {
      std::fprintf(stderr, "bench_raycast: %s needs a value\n", a.c_str());
      return 2;
    }
    ++i;
    if (a == "--frames") cfg.frames = std::max(1, std::atoi(next));
    else if (a == "--size") cfg.size = std::clamp(std::atoi(next), 16, 4096);
    else if (a == "--only") only = next;
    else if (a == "--volume") volumeFile = next;
    else if (a == "--tf") tfFile = next;
    else if (a == "--raw-type") rawType = next;
    else if (a == "--raw-dims") {
      if (std::sscanf(next, "%ldx%ldx%ld", &rawDims[0], &rawDims[1], &rawDims[2]) != 3) {
        std::fprintf(stderr, "bench_raycast: --raw-dims \"%s\" is not XxYxZ\n", next);
        return 2;
      }
    } else {
      std::fprintf(stderr, "bench_raycast: unknown argument \"%s\"\n", a.c_str());
      return 2;
    }
  }
  const std::string data = SHAPETF_DATA_DIR, src = SHAPETF_SOURCE_DIR;
  std::printf("bench_raycast: %dx%d, %d frames per setting, renderers alternating, camera turning 2 degrees a frame\n",
              cfg.size, cfg.size, cfg.frames);
  try {
    if (!volumeFile.empty()) {
      shapetf::VolumeLoadOptions o;
      o.fileName = volumeFile;
      if (rawDims[0] > 0) {
        o.format = shapetf::VolumeFormat::RAW;
        o.dimensions = rawDims;
        o.voxelType = rawType == "uint8" ? shapetf::VoxelType::UNSIGNED_BYTE
                                         : (rawType == "int16" ? shapetf::VoxelType::SHORT : shapetf::VoxelType::UNSIGNED_SHORT);
      }
      if (auto v = load(o, volumeFile.c_str())) bench(volumeFile.c_str(), v, tfFile.empty() ? src + "/iv/tf/cta_01.iv" : tfFile, cfg);
      return 0;
    }
    if (only.empty() || only == "phantom")
      bench("phantom 256^3", std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(256)), src + "/iv/tf/cta_01.iv", cfg);
    if (only.empty() || only == "cta") {
      shapetf::VolumeLoadOptions o;
      o.fileName = data + "/totalseg/ct_cropped.nii.gz";
      if (auto v = load(o, "TotalSegmentator CTA")) bench("TotalSegmentator CTA", v, src + "/iv/tf/cta_01.iv", cfg);
    }
    if (only.empty() || only == "aneurism") {
      shapetf::VolumeLoadOptions o;
      o.fileName = data + "/aneurism/aneurism.raw.gz";
      o.format = shapetf::VolumeFormat::RAW;
      o.voxelType = shapetf::VoxelType::UNSIGNED_BYTE;
      o.dimensions = {{256, 256, 256}};
      if (auto v = load(o, "aneurism")) bench("aneurism", v, src + "/iv/tf/aneurism_vessels.iv", cfg);
    }
    if (only.empty() || only == "headsq") {
      shapetf::VolumeLoadOptions o;
      o.fileName = data + "/headsq/quarter.nhdr";
      if (auto v = load(o, "headsq")) bench("headsq", v, src + "/iv/tf/cta_01.iv", cfg);
    }
  } catch (const shapetf::Error& e) {
    std::fprintf(stderr, "bench_raycast: %s\n", e.what());
    return 1;
  }
  return 0;
}
