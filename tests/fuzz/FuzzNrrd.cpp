// Fuzz harness: NRRD headers, attached (.nrrd) and detached (.nhdr naming data files that exist).
#include "VolumeFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shapetf;
  const std::string dir = fuzz::scratchDir();
  static const bool dataFiles = [&] {
    // Files a detached header may name: one raw block and a numbered multi-file series.
    const std::string block(512, '\x11');
    std::ofstream(dir + "/data.raw", std::ios::binary) << block;
    for (int i = 1; i <= 3; ++i) std::ofstream(dir + "/slice." + std::to_string(i), std::ios::binary) << block;
    return true;
  }();
  (void)dataFiles;
  VolumeLoadOptions options;
  options.format = VolumeFormat::NRRD;
  options.fileName = fuzz::writeInput("input.nrrd", data, size);
  fuzz::loadExpectingVolumeOrError(options);
  options.fileName = fuzz::writeInput("input.nhdr", data, size);
  fuzz::loadExpectingVolumeOrError(options);
  return 0;
}
