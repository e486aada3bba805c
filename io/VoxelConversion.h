#pragma once
/// \file
/// Turning the samples of a file into the 16-bit storage of shapetf::Volume.
///
/// Mapping (s = a sample after byte swapping, v = rescaleSlope * s + rescaleIntercept the data value):
///   - integer samples (and float samples that are all whole numbers) whose range fits 16 bits are
///     kept exactly: stored = s when 0 <= s <= 65535; otherwise stored = s + 1024 when
///     s >= -1024 (the CT convention: stored 0 is -1024 HU for slope 1); otherwise stored = s - min.
///     valueScale = slope and valueOffset = intercept - slope * shift. So 8-, 12- and 16-bit data and
///     signed CT keep every value exactly;
///   - other INT and FLOAT data are quantized linearly over [min, max] to 0..65535:
///     valueScale = slope * (max - min) / 65535, valueOffset = intercept + slope * min. The error is
///     at most half a step, (max - min) / 131070 in sample units (about 0.03 HU for a 4000 HU range;
///     0.5 part in 65535 of the range in general). A constant volume stores 0 everywhere.
/// minValue/maxValue are the data values of the smallest and largest stored value; bitsUsed is the
/// bits needed by the largest stored value (at least 8), or the caller's bitsUsed when that is
/// given (an error when a stored value does not fit it). NaN or infinite samples, and a slope that is
/// not finite and positive, are errors naming the file.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <cstddef>

namespace shapetf {

struct SampleBuffer {
  /// Samples in file byte order; swapped in place when `order` is not the machine's.
  unsigned char* data = nullptr;
  std::size_t count = 0;
  VoxelType type = VoxelType::UNSIGNED_SHORT;
  ByteOrder order = ByteOrder::LITTLE;
};

/// Fills out.voxels (out.voxelCount() must equal samples.count), valueOffset, valueScale,
/// minValue, maxValue and bitsUsed as documented above. Progress is reported from p0 to p1.
SHAPETF_EXPORT void samplesToVolume(const std::string& file, SampleBuffer samples, float slope, float intercept,
                                    int bitsUsed, Volume& out, const ProgressCallback& progress = {},
                                    float p0 = 0.0f, float p1 = 1.0f);

SHAPETF_EXPORT ByteOrder nativeByteOrder();

/// Calls progress(fraction) and throws shapetf::Error "<file>: loading cancelled" when it returns
/// false. Does nothing when progress is empty.
SHAPETF_EXPORT void reportProgress(const std::string& file, const ProgressCallback& progress, float fraction);

} // namespace shapetf
