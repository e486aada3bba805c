// Fuzz harness: NIfTI-1 files, plain (.nii) and the same bytes gzip-compressed (.nii.gz).
#include "VolumeFuzzing.h"

#include <zlib.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shapetf;
  VolumeLoadOptions options;
  options.format = VolumeFormat::NIFTI;
  options.fileName = fuzz::writeInput("input.nii", data, size);
  fuzz::loadExpectingVolumeOrError(options);
  const std::string gz = fuzz::scratchDir() + "/input.nii.gz";
  if (gzFile f = gzopen(gz.c_str(), "wb")) {
    if (size) gzwrite(f, data, static_cast<unsigned>(size));
    gzclose(f);
    options.fileName = gz;
    fuzz::loadExpectingVolumeOrError(options);
  }
  return 0;
}
