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

/// The sample types a file may hold (names as in the SoLoadRaw enum; voxelTypeName() spells them).
enum class VoxelType {
  UNSIGNED_BYTE,  ///< 8-bit unsigned integers, 0..255.
  SIGNED_BYTE,    ///< 8-bit two's-complement integers, -128..127.
  UNSIGNED_SHORT, ///< 16-bit unsigned integers, 0..65535.
  SHORT,          ///< 16-bit two's-complement integers, -32768..32767 (signed CT).
  INT,            ///< 32-bit two's-complement integers.
  FLOAT           ///< 32-bit IEEE 754 floats; NaN and infinities are refused when read.
};

/// Byte order of multi-byte samples in a file.
enum class ByteOrder {
  LITTLE, ///< Least significant byte first (x86, most files).
  BIG     ///< Most significant byte first.
};

/// Which reader loadVolume() uses (volumeFormatName() spells them).
enum class VolumeFormat {
  AUTO,  ///< Detected from the path and its content (detectVolumeFormat(), io/VolumeLoader.h).
  RAW,   ///< Headerless samples described by the options (io/RawReader.h).
  NRRD,  ///< NRRD, attached or detached header (io/NrrdReader.h).
  NIFTI, ///< NIfTI-1, one file or a .hdr/.img pair (io/NiftiReader.h).
  DICOM  ///< A DICOM series directory or one DICOM file (io/DicomReader.h).
};

/// What to load and, for RAW, how the file is laid out. Plain data; the readers validate it.
struct VolumeLoadOptions {
  /// A file, or for DICOM a directory holding one series. Must not be empty (loadVolume() throws
  /// "loadVolume: no file name given"). Default "".
  std::string fileName;
  /// The reader; AUTO detects it. Default AUTO.
  VolumeFormat format = VolumeFormat::AUTO;
  // The fields below describe RAW files (headerless, optionally gzip-compressed: ".gz").
  /// Sample type of a RAW file. Default UNSIGNED_SHORT.
  VoxelType voxelType = VoxelType::UNSIGNED_SHORT;
  /// Byte order of a RAW file's samples (ignored for 8-bit types). Default LITTLE.
  ByteOrder byteOrder = ByteOrder::LITTLE;
  /// Bytes skipped before the voxels (counted in the uncompressed stream for .gz), >= 0 (a negative
  /// value is an error). Default 0.
  std::int64_t headerSize = 0;
  /// Voxels along x, y, z of a RAW file, each in [1, kMaxVolumeDimension], at most kMaxVolumeVoxels
  /// in all (checkVolumeDimensions()). Default 0 0 0: not given (AUTO then refuses a file that is
  /// not NRRD, NIfTI or DICOM with a message asking for the dimensions).
  std::array<std::int64_t, 3> dimensions{{0, 0, 0}};
  /// Voxel size in mm along x, y, z of a RAW file, each finite and > 0. Default 1 1 1.
  std::array<float, 3> spacing{{1.0f, 1.0f, 1.0f}};
  /// data value = rescaleSlope * sample + rescaleIntercept (to HU for CT), for RAW files. The slope
  /// must be finite and > 0 (negative slopes are refused). Default 1.
  float rescaleSlope = 1.0f;
  /// The intercept of that rescale, data units; must be finite. Default 0.
  float rescaleIntercept = 0.0f;
  /// 0: derived from the data (bits needed by the largest stored value, at least 8). Otherwise the
  /// bits the data claims to use, 1..16; a stored value that needs more is an error. Used by every
  /// format; outside [0, 16] is an error. Default 0.
  int bitsUsed = 0;
};

/// Called with the fraction done in [0, 1] while a volume loads; return false to cancel (the load
/// then throws shapetf::Error with "cancelled"). May be empty.
using ProgressCallback = std::function<bool(float fraction)>;

/// Limits checked on the header's numbers before any allocation: each dimension in
/// [1, kMaxVolumeDimension] and at most kMaxVolumeVoxels voxels in all (2^31 voxels, 4 GiB of
/// 16-bit storage).
constexpr std::int64_t kMaxVolumeDimension = 1 << 16;
constexpr std::int64_t kMaxVolumeVoxels = std::int64_t(1) << 31; ///< See kMaxVolumeDimension.

/// Bytes per sample: 1 for the byte types, 2 for the shorts, 4 for INT and FLOAT.
SHAPETF_EXPORT int voxelTypeSize(VoxelType type);
/// The enumerator's name as written in .iv files and messages ("UNSIGNED_SHORT"); "?" for a value
/// outside the enum.
SHAPETF_EXPORT const char* voxelTypeName(VoxelType type);
/// The enumerator's name ("AUTO", "RAW", "NRRD", "NIFTI", "DICOM"); "?" for a value outside the
/// enum.
SHAPETF_EXPORT const char* volumeFormatName(VolumeFormat format);

/// Throws shapetf::Error naming `file` and the offending dimension unless every dimension is in
/// [1, kMaxVolumeDimension] ("FILE: dimension y = 0 is outside [1, 65536]") and their product is
/// at most kMaxVolumeVoxels ("FILE: dimensions A x B x C = N voxels, more than the limit of ...";
/// no overflow possible).
SHAPETF_EXPORT void checkVolumeDimensions(const std::string& file, const std::array<std::int64_t, 3>& dims);

/// Throws shapetf::Error naming `file` and the axis unless every spacing is finite and > 0
/// ("FILE: spacing z = 0.000000 mm is not a positive finite number").
SHAPETF_EXPORT void checkVolumeSpacing(const std::string& file, const std::array<float, 3>& spacing);

} // namespace shapetf
