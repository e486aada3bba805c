#include <ShapeTF/io/VolumeLoadOptions.h>

#include <ShapeTF/core/Error.h>

#include <cmath>

namespace shapetf {

int voxelTypeSize(VoxelType type) {
  switch (type) {
  case VoxelType::UNSIGNED_BYTE:
  case VoxelType::SIGNED_BYTE: return 1;
  case VoxelType::UNSIGNED_SHORT:
  case VoxelType::SHORT: return 2;
  case VoxelType::INT:
  case VoxelType::FLOAT: return 4;
  }
  return 0;
}

const char* voxelTypeName(VoxelType type) {
  switch (type) {
  case VoxelType::UNSIGNED_BYTE: return "UNSIGNED_BYTE";
  case VoxelType::SIGNED_BYTE: return "SIGNED_BYTE";
  case VoxelType::UNSIGNED_SHORT: return "UNSIGNED_SHORT";
  case VoxelType::SHORT: return "SHORT";
  case VoxelType::INT: return "INT";
  case VoxelType::FLOAT: return "FLOAT";
  }
  return "?";
}

const char* volumeFormatName(VolumeFormat format) {
  switch (format) {
  case VolumeFormat::AUTO: return "AUTO";
  case VolumeFormat::RAW: return "RAW";
  case VolumeFormat::NRRD: return "NRRD";
  case VolumeFormat::NIFTI: return "NIFTI";
  case VolumeFormat::DICOM: return "DICOM";
  }
  return "?";
}

void checkVolumeDimensions(const std::string& file, const std::array<std::int64_t, 3>& dims) {
  static const char* const axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    if (dims[d] < 1 || dims[d] > kMaxVolumeDimension)
      throw Error(file + ": dimension " + axis[d] + " = " + std::to_string(dims[d]) + " is outside [1, " +
                  std::to_string(kMaxVolumeDimension) + "]");
  }
  // Each factor is at most 2^16, so the product of all three fits in 64 bits.
  const std::int64_t total = dims[0] * dims[1] * dims[2];
  if (total > kMaxVolumeVoxels)
    throw Error(file + ": dimensions " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                std::to_string(dims[2]) + " = " + std::to_string(total) + " voxels, more than the limit of " +
                std::to_string(kMaxVolumeVoxels));
}

void checkVolumeSpacing(const std::string& file, const std::array<float, 3>& spacing) {
  static const char* const axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(spacing[d]) || spacing[d] <= 0.0f)
      throw Error(file + ": spacing " + axis[d] + " = " + std::to_string(spacing[d]) +
                  " mm is not a positive finite number");
}

} // namespace shapetf
