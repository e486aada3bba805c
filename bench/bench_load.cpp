// Load times of the real volumes in SHAPETF_DATA_DIR (missing ones are skipped) and of the
// built-in phantom. Each load runs `repeats` times (argument 1, default 5); the median and the
// minimum wall-clock times are printed with the volume size and the throughput in voxels/s.
// Usage: bench_load [repeats] [data-dir]

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/Histogram.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace {

struct Case {
  std::string name;
  std::string path; // empty: not a file
  std::function<shapetf::Volume()> load;
};

void run(const Case& c, int repeats) {
  if (!c.path.empty() && !std::filesystem::exists(c.path)) {
    std::printf("%-34s skipped (%s not found)\n", c.name.c_str(), c.path.c_str());
    return;
  }
  std::vector<double> ms;
  shapetf::Volume v;
  try {
    for (int i = 0; i < repeats; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      v = c.load();
      const auto t1 = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
  } catch (const std::exception& e) {
    std::printf("%-34s FAILED: %s\n", c.name.c_str(), e.what());
    return;
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  const auto t0 = std::chrono::steady_clock::now();
  const shapetf::Histogram h = shapetf::computeHistogram(v, 256);
  const double histMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-34s %4dx%4dx%4d %8.1f ms median %8.1f ms min %7.1f Mvoxel/s  histogram %5.1f ms (%zu bins)\n",
              c.name.c_str(), v.dims[0], v.dims[1], v.dims[2], median, ms.front(),
              static_cast<double>(v.voxelCount()) / (median * 1e3), histMs, h.counts.size());
}

} // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string data = argc > 2 ? argv[2] : SHAPETF_DATA_DIR;
  const auto file = [&](const std::string& rel) { return data + "/" + rel; };
  const auto loader = [](std::string path, shapetf::VolumeLoadOptions o = {}) {
    o.fileName = std::move(path);
    return [o] { return shapetf::loadVolume(o); };
  };
  shapetf::VolumeLoadOptions aneurism;
  aneurism.voxelType = shapetf::VoxelType::UNSIGNED_BYTE;
  aneurism.dimensions = {{256, 256, 256}};
  const std::vector<Case> cases = {
      {"headsq (NRRD, 93 files)", file("headsq/quarter.nhdr"), loader(file("headsq/quarter.nhdr"))},
      {"aneurism (raw.gz uint8)", file("aneurism/aneurism.raw.gz"), loader(file("aneurism/aneurism.raw.gz"), aneurism)},
      {"ct_cropped (NIfTI gz int16)", file("totalseg/ct_cropped.nii.gz"), loader(file("totalseg/ct_cropped.nii.gz"))},
      {"example_ct_sm (NIfTI gz int16)", file("totalseg/example_ct_sm.nii.gz"), loader(file("totalseg/example_ct_sm.nii.gz"))},
      {"siemens-j2k (DICOM JPEG 2000)", file("dicom/siemens-j2k"), loader(file("dicom/siemens-j2k"))},
      {"CT_small.dcm (DICOM)", file("dicom/CT_small.dcm"), loader(file("dicom/CT_small.dcm"))},
      {"phantom 128", "", [] { return shapetf::makeHeadPhantom(128); }},
      {"phantom 256", "", [] { return shapetf::makeHeadPhantom(256); }},
  };
  std::printf("bench_load: %d repeats each, data from %s\n", repeats, data.c_str());
  for (const Case& c : cases) run(c, repeats);
  return 0;
}
