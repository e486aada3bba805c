#pragma once
/// \file
/// What loadVolume() and the readers need to know about a file, the limits every reader enforces
/// before it allocates, and the progress callback.
///
/// Header formats (NRRD, NIfTI, DICOM) bring their own type, order, dimensions and spacing: there
/// only `fileName`, `format` and (when > 0) `bitsUsed` are used, and the header's rescale is applied
/// (NIfTI scl_slope/scl_inter, DICOM RescaleSlope/RescaleIntercept). For RAW every field is used.

#include <ShapeTF/ShapeTFExport.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace shapetf {

/// The sample types a file may hold (names as in the SoLoadRaw enum).
enum class VoxelType { UNSIGNED_BYTE, SIGNED_BYTE, UNSIGNED_SHORT, SHORT, INT, FLOAT };

enum class ByteOrder { LITTLE, BIG };

enum class VolumeFormat { AUTO, RAW, NRRD, NIFTI, DICOM };

struct VolumeLoadOptions {
  /// A file, or for DICOM a directory holding one series.
  std::string fileName;
  VolumeFormat format = VolumeFormat::AUTO;
  // The fields below describe RAW files (headerless, optionally gzip-compressed: ".gz").
  VoxelType voxelType = VoxelType::UNSIGNED_SHORT;
  ByteOrder byteOrder = ByteOrder::LITTLE;
  /// Bytes skipped before the voxels (counted in the uncompressed stream for .gz).
  std::int64_t headerSize = 0;
  std::array<std::int64_t, 3> dimensions{{0, 0, 0}};
  /// Voxel size in mm along x, y, z.
  std::array<float, 3> spacing{{1.0f, 1.0f, 1.0f}};
  /// data value = rescaleSlope * sample + rescaleIntercept (to HU for CT).
  float rescaleSlope = 1.0f;
  float rescaleIntercept = 0.0f;
  /// 0: derived from the data (bits needed by the largest stored value, at least 8). Otherwise the
  /// bits the data claims to use, 1..16; a stored value that needs more is an error.
  int bitsUsed = 0;
};

/// Called with the fraction done in [0, 1] while a volume loads; return false to cancel (the load
/// then throws shapetf::Error with "cancelled"). May be empty.
using ProgressCallback = std::function<bool(float fraction)>;

/// Limits checked on the header's numbers before any allocation: each dimension in
/// [1, kMaxVolumeDimension] and at most kMaxVolumeVoxels voxels in all (2^31 voxels, 4 GiB of
/// 16-bit storage).
constexpr std::int64_t kMaxVolumeDimension = 1 << 16;
constexpr std::int64_t kMaxVolumeVoxels = std::int64_t(1) << 31;

SHAPETF_EXPORT int voxelTypeSize(VoxelType type);
SHAPETF_EXPORT const char* voxelTypeName(VoxelType type);
SHAPETF_EXPORT const char* volumeFormatName(VolumeFormat format);

/// Throws shapetf::Error naming `file` and the offending dimension unless every dimension is in
/// [1, kMaxVolumeDimension] and their product is at most kMaxVolumeVoxels (no overflow possible).
SHAPETF_EXPORT void checkVolumeDimensions(const std::string& file, const std::array<std::int64_t, 3>& dims);

/// Throws shapetf::Error naming `file` unless every spacing is finite and > 0.
SHAPETF_EXPORT void checkVolumeSpacing(const std::string& file, const std::array<float, 3>& spacing);

} // namespace shapetf
