#pragma once
/// \file
/// Turning the samples of a file into the 16-bit storage of shapetf::Volume.
///
/// Mapping (s = a sample after byte swapping, v = rescaleSlope * s + rescaleIntercept the data value):
///   - integer samples (and float samples that are all whole numbers) whose range fits 16 bits are
///     kept exactly: stored = s + shift, with shift = 0 when every s is in 0..65535, else 1024 when
///     every s is in -1024..64511 (the CT convention: stored 0 is -1024 HU for slope 1), else -min;
///     valueScale = slope and valueOffset = intercept - slope * shift. So 8-, 12- and 16-bit data and
///     signed CT keep every value exactly;
///   - other INT and FLOAT data are quantized linearly over [min, max] to 0..65535 (rounded to the
///     nearest step): valueScale = slope * (max - min) / 65535, valueOffset = intercept + slope *
///     min. The error is at most half a step, (max - min) / 131070 in sample units (about 0.03 HU
///     for a 4000 HU range; 0.5 part in 65535 of the range in general). A constant volume on this
///     path (float, not a whole number) stores 0 everywhere, with valueScale 0.
/// minValue/maxValue are the data values of the smallest and largest stored value; bitsUsed is the
/// bits needed by the largest stored value (at least 8), or the caller's bitsUsed when that is
/// given (an error when a stored value does not fit it). NaN or infinite samples, and a slope that is
/// not finite and positive, are errors naming the file.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <cstddef>

namespace shapetf {

/// A reader's raw samples, not owned: the caller keeps the bytes alive during samplesToVolume().
struct SampleBuffer {
  /// Samples in file byte order; swapped in place when `order` is not the machine's (so the
  /// buffer is modified). Unaligned data is fine (samples are copied out byte-wise).
  unsigned char* data = nullptr;
  /// Number of samples (not bytes): data holds count * voxelTypeSize(type) bytes.
  std::size_t count = 0;
  /// Sample type. Default UNSIGNED_SHORT.
  VoxelType type = VoxelType::UNSIGNED_SHORT;
  /// Byte order of `data`. Default LITTLE.
  ByteOrder order = ByteOrder::LITTLE;
};

/// Fills out.voxels (out.dims must be set, out.voxelCount() equal to samples.count), valueOffset,
/// valueScale, minValue, maxValue and bitsUsed as documented above; out's other members are left
/// alone. Progress is reported from p0 (after the range scan: halfway) to p1, once per 2^20
/// samples, through reportProgress() (so a callback returning false throws "cancelled").
/// Throws shapetf::Error starting with `file` when: slope is not finite or <= 0 ("rescale slope S
/// is not a positive finite number"), intercept is not finite, bitsUsed is outside [0, 16], the
/// sample count differs from the voxel count ("N samples for M voxels"), a float sample is NaN or
/// infinite ("sample i is not a finite number"), the rescaled range overflows float, or a stored
/// value needs more than a given bitsUsed ("stored value V needs B bits, more than bitsUsed U").
/// On a throw `out` may be partly written.
SHAPETF_EXPORT void samplesToVolume(const std::string& file, SampleBuffer samples, float slope, float intercept,
                                    int bitsUsed, Volume& out, const ProgressCallback& progress = {},
                                    float p0 = 0.0f, float p1 = 1.0f);

/// The byte order of this machine (tested at run time).
SHAPETF_EXPORT ByteOrder nativeByteOrder();

/// Calls progress(fraction) with fraction clamped to [0, 1] and throws shapetf::Error "<file>:
/// loading cancelled" when it returns false. Does nothing when progress is empty.
SHAPETF_EXPORT void reportProgress(const std::string& file, const ProgressCallback& progress, float fraction);

} // namespace shapetf
