// Fuzz harness: raw volumes with fuzzed field values. The first 24 bytes of the input choose the
// fields (dimensions, voxel type, byte order, header size, rescale, bitsUsed, gzip or not); the
// rest is the file.
#include "VolumeFuzzing.h"

#include <cstring>
#include <zlib.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shapetf;
  if (size < 24) return 0;
  auto i16 = [&](int at) { std::int16_t v; std::memcpy(&v, data + at, 2); return v; };
  float slope, intercept;
  std::memcpy(&slope, data + 12, 4);
  std::memcpy(&intercept, data + 16, 4);
  VolumeLoadOptions options;
  options.format = VolumeFormat::RAW;
  options.dimensions = {i16(0), i16(2), i16(4)};
  options.voxelType = static_cast<VoxelType>(data[6] % 6);
  options.byteOrder = data[7] & 1 ? ByteOrder::BIG : ByteOrder::LITTLE;
  options.headerSize = i16(8);
  options.bitsUsed = data[10] % 20;
  options.spacing = {0.5f + (data[11] & 3), 1.0f, static_cast<float>(i16(20))};
  options.rescaleSlope = slope;
  options.rescaleIntercept = intercept;
  const bool gzip = data[7] & 2;
  const std::uint8_t* body = data + 24;
  const std::size_t bodySize = size - 24;
  if (gzip) {
    options.fileName = fuzz::scratchDir() + "/input.raw.gz";
    gzFile f = gzopen(options.fileName.c_str(), "wb");
    if (!f) return 0;
    if (bodySize) gzwrite(f, body, static_cast<unsigned>(bodySize));
    gzclose(f);
  } else {
    options.fileName = fuzz::writeInput("input.raw", body, bodySize);
  }
  fuzz::loadExpectingVolumeOrError(options);
  return 0;
}
