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

SHAPETF_EXPORT Volume readRawVolume(const VolumeLoadOptions& options, const ProgressCallback& progress = {});

} // namespace shapetf
