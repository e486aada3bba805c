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
/// missing (that is, missing in any slice); the z spacing is the mean step between positions (by
/// InstanceNumber, a single slice: SliceThickness or 1 mm; a multi-frame file: GDCM's frame
/// spacing), x and y come from PixelSpacing (x = column spacing); every spacing must be > 0. Values are RescaleSlope * stored +
/// RescaleIntercept; the unit is "HU" for Modality CT. Slices whose rescale differs from the
/// others' are converted to data values first and then stored as float data (quantized, see
/// io/VoxelConversion.h); 16-bit samples keep only their BitsStored low bits (sign-extended for
/// PixelRepresentation 1). Voxels keep the image's row order (x along a row, y down the columns)
/// and z increases along the normal; they are not resampled. The patient orientation is recorded:
/// Volume::direction is (row direction, column direction, their normal) of the first slice's
/// ImageOrientationPatient and Volume::origin its ImagePositionPatient (LPS, as DICOM's; the
/// renderers apply the rotation, core/VolumeGeometry.h); without ImageOrientationPatient both stay
/// the identity and 0 0 0.
///
/// Refused, each with the file and the reason (one bad file refuses the whole series; only files
/// without the preamble or without an image are skipped): a directory with no DICOM image, a file
/// whose element structure is broken (io/DicomPreflight.h), pixel-module values out of range
/// (SamplesPerPixel other than 1, BitsAllocated other than 8, 16 or 32, BitsStored or HighBit
/// beyond BitsAllocated, PixelRepresentation other than 0 or 1), images of more than one
/// SeriesInstanceUID (the message names two of them), different sizes, orientations or pixel
/// formats across slices, a multi-frame file inside a series of several files, two slices at the
/// same position (or InstanceNumber), positions not evenly spaced (a step more than 1% + 0.01 mm
/// off the mean step), colour images, 64-bit or unsigned 32-bit pixels, pixel data shorter than
/// Rows x Columns say, and pixel data GDCM cannot decode (the message names the transfer syntax).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <string>

namespace shapetf {

/// Reads the series in directory `path`, or the single file `path`, as described above. `bitsUsed`
/// as in VolumeLoadOptions (0 = from the data). Progress: 0 .. 0.05 while the headers are scanned
/// (one report per file), 0.05 .. 0.8 while the slices are decoded, 0.8 .. 1 while the values are
/// converted; a callback returning false cancels ("PATH: loading cancelled"). Every failure is a
/// shapetf::Error naming the file or directory; exceptions from GDCM become "PATH: GDCM failed:
/// ...". Slices are read one after another on the calling thread.
SHAPETF_EXPORT Volume readDicomVolume(const std::string& path, int bitsUsed = 0,
                                      const ProgressCallback& progress = {});

/// True when the file has the DICOM preamble magic "DICM" at byte 128; false when it cannot be
/// opened or is shorter than 132 bytes.
SHAPETF_EXPORT bool hasDicomMagic(const std::string& file);

} // namespace shapetf
