#include <ShapeTF/io/RawReader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/VoxelConversion.h>
#include <ShapeTF/io/VoxelFile.h>

#include <filesystem>
#include <vector>

namespace shapetf {

Volume readRawVolume(const VolumeLoadOptions& o, const ProgressCallback& progress) {
  const std::string& file = o.fileName;
  if (!std::filesystem::exists(file)) throw Error(file + ": no such file");
  checkVolumeDimensions(file, o.dimensions);
  checkVolumeSpacing(file, o.spacing);
  if (o.headerSize < 0)
    throw Error(file + ": headerSize " + std::to_string(o.headerSize) + " is negative");
  const std::size_t count = static_cast<std::size_t>(o.dimensions[0] * o.dimensions[1] * o.dimensions[2]);
  const std::size_t size = static_cast<std::size_t>(voxelTypeSize(o.voxelType));
  const bool gzip = isGzipFile(file);

  checkVoxelFileSize(file, gzip, o.headerSize, count * size);
  Volume vol;
  vol.dims = {{static_cast<int>(o.dimensions[0]), static_cast<int>(o.dimensions[1]),
               static_cast<int>(o.dimensions[2])}};
  vol.spacing = o.spacing;
  std::vector<unsigned char> bytes(count * size);
  readVoxelFile(file, gzip, o.headerSize, bytes.size(), bytes.data(), progress, 0.0f, 0.7f);
  samplesToVolume(file, {bytes.data(), count, o.voxelType, o.byteOrder}, o.rescaleSlope, o.rescaleIntercept,
                  o.bitsUsed, vol, progress, 0.7f, 1.0f);
  return vol;
}

} // namespace shapetf
