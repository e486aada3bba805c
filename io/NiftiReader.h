#pragma once
/// \file
/// NIfTI-1 volumes: ".nii" and ".nii.gz" (one file, magic "n+1"), and the ".hdr"/".img" pair (magic
/// "ni1", the image may be ".img.gz"), either byte order (detected from sizeof_hdr). Own small
/// reader on zlib (nifticlib prints to stderr and has no error objects).
///
/// Read: dim (1 to 3 spatial axes; more axes, up to dim[0] = 7, must have size 1; missing axes have
/// size 1 and spacing 1 mm), datatype (UINT8, INT8, UINT16, INT16, INT32, FLOAT32; FLOAT64, 64-bit
/// integers, UINT32, complex and RGB are refused, the message naming the type), pixdim[1..3] as the
/// spacing in mm (absolute values, assuming xyzt_units mm; each must then be > 0), vox_offset
/// (finite, at most 1e12, at least 348 for a single file; cut to whole bytes), scl_slope/scl_inter
/// (value = scl_slope * sample + scl_inter; a slope of 0 or not finite means no scaling, the
/// intercept then ignored too, as the standard says; a non-finite intercept is taken as 0; a
/// negative slope is refused). For CT stored this way the values are HU, but the header cannot say
/// so: the unit is left empty.
///
/// Orientation: the voxels keep the file's order (i fastest, then j, k); they are not resampled.
/// The patient orientation is recorded in Volume::direction and Volume::origin from the sform
/// (srow_x, srow_y, srow_z) when sform_code > 0, else from the qform (quaternion, qfac from the sign
/// of pixdim[0], qoffset) when qform_code > 0, else left the identity with origin 0 0 0; NIfTI's
/// RAS is converted to ShapeTF's LPS (x and y negated), the axis vectors normalized (the spacing
/// stays pixdim's, not the sform's column lengths). A zero, non-finite or (nearly) coplanar axis is
/// an error naming the sform or qform. NIfTI-2 (sizeof_hdr 540) and Analyze 7.5 without a NIfTI
/// magic are refused.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <string>

namespace shapetf {

/// Reads `fileName` (.nii, .nii.gz, or the .hdr of a pair: the image is the .img or .img.gz beside
/// it, else "FILE: two-file NIfTI (magic ni1) but no X.img or .img.gz beside it") as described
/// above. `bitsUsed` as in VolumeLoadOptions (0 = from the data). Progress: 0 .. 0.7 while the
/// voxel bytes are read, 0.7 .. 1 while they are converted; a callback returning false cancels
/// ("FILE: loading cancelled"). Throws shapetf::Error naming the file for every refusal above,
/// a truncated header or data, and the errors of io/VoxelFile.h and samplesToVolume(); the
/// dimensions and the data size are checked before the voxels are allocated.
SHAPETF_EXPORT Volume readNiftiVolume(const std::string& fileName, int bitsUsed = 0,
                                      const ProgressCallback& progress = {});

} // namespace shapetf
