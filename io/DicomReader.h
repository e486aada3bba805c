#pragma once
/// \file
/// DICOM through GDCM: a series from a directory (every regular file in it, not recursive; files
/// that are not DICOM images, such as DICOMDIR or notes, are skipped), or a single file (one slice
/// or a multi-frame image). Only DICOM Part 10 files (the "DICM" preamble at byte 128) are read;
/// their File Meta Information is checked here before GDCM sees it, because GDCM aborts on some
/// malformed meta groups. GDCM decodes every transfer syntax it knows, including JPEG 2000,
/// JPEG lossless, JPEG-LS and RLE.
///
/// Slices are ordered by ImagePositionPatient projected on the slice normal (the cross product of
/// the ImageOrientationPatient row and column directions), or by InstanceNumber where positions are
/// missing; the z spacing is the step between positions (a single slice: SliceThickness or 1 mm),
/// x and y come from PixelSpacing (x = column spacing). Values are RescaleSlope * stored +
/// RescaleIntercept; the unit is "HU" for Modality CT. Voxels keep the image's row order (x along
/// a row, y down the columns) and z increases along the normal; the patient orientation is not
/// applied otherwise.
///
/// Refused, each with the file and the reason: a directory with no DICOM image, images of more
/// than one SeriesInstanceUID (the message names two of them), different sizes, orientations or
/// pixel formats across slices, two slices at the same position, positions not evenly spaced
/// (more than 1% + 0.01 mm off the mean step), colour images, 64-bit or unsigned 32-bit pixels, and
/// pixel data GDCM cannot decode (the message names the transfer syntax).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <string>

namespace shapetf {

SHAPETF_EXPORT Volume readDicomVolume(const std::string& path, int bitsUsed = 0,
                                      const ProgressCallback& progress = {});

/// True when the file has the DICOM preamble magic "DICM" at byte 128.
SHAPETF_EXPORT bool hasDicomMagic(const std::string& file);

} // namespace shapetf
