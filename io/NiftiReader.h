#pragma once
/// \file
/// NIfTI-1 volumes: ".nii" and ".nii.gz" (one file, magic "n+1"), and the ".hdr"/".img" pair (magic
/// "ni1", the image may be ".img.gz"), either byte order (detected from sizeof_hdr). Own small
/// reader on zlib (nifticlib prints to stderr and has no error objects).
///
/// Read: dim (1 to 3 spatial axes; more axes must have size 1), datatype (UINT8, INT8, UINT16,
/// INT16, INT32, FLOAT32; FLOAT64, 64-bit integers, UINT32 and RGB are refused), pixdim[1..3] as
/// the spacing in mm (absolute values, assuming xyzt_units mm), vox_offset, scl_slope/scl_inter
/// (value = scl_slope * sample + scl_inter; a slope of 0 or not finite means no scaling, as the
/// standard says). For CT stored this way the values are HU, but the header cannot say so: the unit
/// is left empty.
///
/// Orientation: the voxels keep the file's order (i fastest, then j, k); qform and sform are not
/// applied, so the volume is in index space and a file whose sform flips x and y (common for
/// RAS-stored CT) appears mirrored in x and y relative to patient space. Spacing comes from pixdim.
/// NIfTI-2 (sizeof_hdr 540) and Analyze 7.5 without a NIfTI magic are refused.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <string>

namespace shapetf {

SHAPETF_EXPORT Volume readNiftiVolume(const std::string& fileName, int bitsUsed = 0,
                                      const ProgressCallback& progress = {});

} // namespace shapetf
