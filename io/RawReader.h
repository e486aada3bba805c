#pragma once
/// \file
/// Headerless raw volumes (".raw", or gzip-compressed ".raw.gz" / any file starting with the gzip
/// magic), described entirely by VolumeLoadOptions: voxelType, byteOrder, headerSize, dimensions,
/// spacing, rescaleSlope/rescaleIntercept, bitsUsed. The file must hold exactly headerSize +
/// dimensions * type size bytes (uncompressed), otherwise the error says by how much it differs.
/// The unit is left empty (a raw file does not say what its values mean).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

namespace shapetf {

/// Reads options.fileName as a RAW volume. Gzip is recognised by the magic bytes 1f 8b, whatever
/// the name. The volume has options.dimensions and options.spacing, the identity orientation and
/// origin 0 0 0, and the values of io/VoxelConversion.h with options.rescaleSlope,
/// rescaleIntercept and bitsUsed. Progress: 0 .. 0.7 while the bytes are read, 0.7 .. 1 while they
/// are converted; a callback returning false cancels (shapetf::Error "FILE: loading cancelled").
/// Throws shapetf::Error starting with the file name, before anything is allocated for the voxels,
/// when the file does not exist ("no such file"), the dimensions or spacing are out of range
/// (checkVolumeDimensions(), checkVolumeSpacing()), headerSize is negative, a plain file's size is
/// not exactly headerSize + voxels * type size ("truncated: ..." or "the file has N bytes more than
/// ..."), or a gzip file is too small to expand to that size (deflate expands at most 1032 times);
/// then while reading when a gzip stream is corrupt, ends early or holds more bytes, and for the
/// errors of samplesToVolume(). The reader keeps no state: calls on different threads are
/// independent, and `progress` is called on the calling thread.
SHAPETF_EXPORT Volume readRawVolume(const VolumeLoadOptions& options, const ProgressCallback& progress = {});

} // namespace shapetf
