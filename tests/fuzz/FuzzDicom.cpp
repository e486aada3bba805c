// Fuzz harness: one DICOM file through the loader (GDCM underneath).
#include "VolumeFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shapetf;
  VolumeLoadOptions options;
  options.format = VolumeFormat::DICOM;
  options.fileName = fuzz::writeInput("input.dcm", data, size);
  fuzz::loadExpectingVolumeOrError(options);
  return 0;
}
