#pragma once
/// \file
/// NRRD volumes (teem's format, versions NRRD0001..NRRD0005): ".nrrd" with the data attached after
/// the header's blank line, or ".nhdr" with detached data named by "data file:", including the
/// LIST form and the multi-file form "data file: quarter.%d 1 93 1 [subdim]" (one file per slice by
/// default, names relative to the header's folder).
///
/// Read: type (all 8/16/32-bit integer spellings and float; 64-bit types and uint32 are refused),
/// dimension (2 or 3; a 2D image is one slice), sizes, spacings or else the lengths of the "space
/// directions" vectors (an axis with neither gets 1 mm), endian, encoding (raw, gzip/gz,
/// ascii/text; bzip2 and hex are refused), byte skip (-1 for raw: the data are the last bytes),
/// line skip (raw only). Ignored: space, space origin, kinds, content, key/value pairs. The voxels
/// keep the file's order (no reorientation). The unit is left empty.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <string>

namespace shapetf {

/// Throws shapetf::Error naming the header (or data) file and the field or problem. `bitsUsed` as
/// in VolumeLoadOptions (0 = from the data).
SHAPETF_EXPORT Volume readNrrdVolume(const std::string& fileName, int bitsUsed = 0,
                                     const ProgressCallback& progress = {});

} // namespace shapetf
