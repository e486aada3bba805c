#pragma once
// Shared by the volume-reader harnesses: writes the fuzz input to a file of a given name in a
// per-process folder and loads it through the loader's front door, which must either return a
// volume or throw shapetf::Error: anything else (a crash, a sanitizer report, another exception)
// is a finding.
#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace shapetf::fuzz {

inline std::string scratchDir() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("shapetf-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline void loadExpectingVolumeOrError(const VolumeLoadOptions& options) {
  try {
    const Volume v = loadVolume(options);
    // A returned volume must be self-consistent.
    if (v.voxels.size() != v.voxelCount()) std::abort();
  } catch (const shapetf::Error&) {
  }
}

} // namespace shapetf::fuzz
