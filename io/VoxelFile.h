#pragma once
/// \file
/// Reading the voxel bytes of one file, plain or gzip-compressed, with exact size checks.
///
/// Plain files: the file must hold exactly `skip + byteCount` bytes (`skip < 0`: the data is the
/// last byteCount bytes, as NRRD's "byte skip: -1"); a shorter file is "truncated", a longer one
/// "has N bytes more than" the header says, both errors naming the file and the numbers.
/// Gzip files (`gzip` true): `skip` bytes of the uncompressed stream are skipped, then exactly
/// byteCount bytes must follow and the stream must end there; a corrupt stream is an error with
/// zlib's message.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace shapetf {

/// Reads into dst (byteCount bytes). For gzip, the compressed stream starts `gzipStart` bytes into
/// the file (an attached NRRD header before it). Progress goes from p0 to p1.
SHAPETF_EXPORT void readVoxelFile(const std::string& path, bool gzip, std::int64_t skip, std::size_t byteCount,
                                  unsigned char* dst, const ProgressCallback& progress = {}, float p0 = 0.0f,
                                  float p1 = 1.0f, std::uint64_t gzipStart = 0);

/// Checks, before any allocation, that the file can hold the data: a plain file's size must be
/// exactly skip + byteCount (as readVoxelFile); a gzip file cannot expand to more than 1032 times
/// its size (deflate's limit), so a header claiming more is refused at once.
SHAPETF_EXPORT void checkVoxelFileSize(const std::string& path, bool gzip, std::int64_t skip, std::size_t byteCount,
                                       std::uint64_t gzipStart = 0);

/// True when the file starts with the gzip magic bytes 1f 8b.
SHAPETF_EXPORT bool isGzipFile(const std::string& path);

} // namespace shapetf
