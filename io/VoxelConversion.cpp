#include <ShapeTF/io/VoxelConversion.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace shapetf {
namespace {

bool machineIsLittle() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void swapInPlace(unsigned char* data, std::size_t count, int size) {
  if (size == 1) return;
  for (std::size_t i = 0; i < count; ++i) std::reverse(data + i * size, data + (i + 1) * size);
}

template <typename T> T sampleAt(const unsigned char* data, std::size_t i) {
  T v;
  std::memcpy(&v, data + i * sizeof(T), sizeof(T));
  return v;
}

constexpr std::size_t kChunk = std::size_t(1) << 20;

struct Range {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  bool integral = true;
};

template <typename T>
Range scan(const std::string& file, const unsigned char* data, std::size_t count, const ProgressCallback& progress,
           float p0, float p1) {
  Range r;
  T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
  for (std::size_t start = 0; start < count; start += kChunk) {
    const std::size_t end = std::min(count, start + kChunk);
    for (std::size_t i = start; i < end; ++i) {
      const T v = sampleAt<T>(data, i);
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(v))
          throw Error(file + ": sample " + std::to_string(i) + " is not a finite number");
        if (r.integral && v != std::floor(v)) r.integral = false;
      }
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    reportProgress(file, progress, p0 + (p1 - p0) * static_cast<float>(end) / static_cast<float>(count));
  }
  r.min = static_cast<double>(lo);
  r.max = static_cast<double>(hi);
  return r;
}

template <typename T>
void store(const std::string& file, const unsigned char* data, std::size_t count, bool exact, double shift,
           double min, double step, std::uint16_t* out, const ProgressCallback& progress, float p0, float p1) {
  // The exact path adds an integer shift to values already known to land in 0..65535.
  const auto ishift = static_cast<std::int64_t>(shift);
  for (std::size_t start = 0; start < count; start += kChunk) {
    const std::size_t end = std::min(count, start + kChunk);
    if (exact) {
      for (std::size_t i = start; i < end; ++i)
        out[i] = static_cast<std::uint16_t>(static_cast<std::int64_t>(sampleAt<T>(data, i)) + ishift);
    } else {
      for (std::size_t i = start; i < end; ++i) {
        const double v = static_cast<double>(sampleAt<T>(data, i));
        const double s = step > 0.0 ? std::round((v - min) / step) : 0.0;
        out[i] = static_cast<std::uint16_t>(std::clamp(s, 0.0, 65535.0));
      }
    }
    reportProgress(file, progress, p0 + (p1 - p0) * static_cast<float>(end) / static_cast<float>(count));
  }
}

template <typename T>
void convert(const std::string& file, const SampleBuffer& in, float slope, float intercept, Volume& out,
             const ProgressCallback& progress, float p0, float p1) {
  const float mid = 0.5f * (p0 + p1);
  const Range r = in.count ? scan<T>(file, in.data, in.count, progress, p0, mid) : Range{0.0, 0.0, true};
  // Whole numbers beyond 2^31 (large floats) take the quantized path, so that no cast overflows.
  const bool exact = r.integral && r.max - r.min <= 65535.0 && r.min >= -2147483648.0 && r.max <= 2147483647.0;
  double shift = 0.0, step = 0.0;
  if (exact) {
    if (r.min >= 0.0 && r.max <= 65535.0) shift = 0.0;
    else if (r.min >= -1024.0 && r.max + 1024.0 <= 65535.0) shift = 1024.0;
    else shift = -r.min;
    out.valueScale = slope;
    out.valueOffset = static_cast<float>(intercept - static_cast<double>(slope) * shift);
  } else {
    step = (r.max - r.min) / 65535.0;
    out.valueScale = static_cast<float>(slope * step);
    out.valueOffset = static_cast<float>(intercept + static_cast<double>(slope) * r.min);
  }
  out.voxels.resize(in.count);
  store<T>(file, in.data, in.count, exact, shift, r.min, step, out.voxels.data(), progress, mid, p1);
}

} // namespace

ByteOrder nativeByteOrder() { return machineIsLittle() ? ByteOrder::LITTLE : ByteOrder::BIG; }

void reportProgress(const std::string& file, const ProgressCallback& progress, float fraction) {
  if (progress && !progress(std::clamp(fraction, 0.0f, 1.0f))) throw Error(file + ": loading cancelled");
}

void samplesToVolume(const std::string& file, SampleBuffer in, float slope, float intercept, int bitsUsed,
                     Volume& out, const ProgressCallback& progress, float p0, float p1) {
  if (!std::isfinite(slope) || slope <= 0.0f)
    throw Error(file + ": rescale slope " + std::to_string(slope) + " is not a positive finite number");
  if (!std::isfinite(intercept))
    throw Error(file + ": rescale intercept is not a finite number");
  if (bitsUsed < 0 || bitsUsed > 16)
    throw Error(file + ": bitsUsed " + std::to_string(bitsUsed) + " is outside [0, 16] (0 = from the data)");
  if (out.voxelCount() != in.count)
    throw Error(file + ": " + std::to_string(in.count) + " samples for " + std::to_string(out.voxelCount()) +
                " voxels");
  if ((in.order == ByteOrder::LITTLE) != machineIsLittle()) swapInPlace(in.data, in.count, voxelTypeSize(in.type));
  switch (in.type) {
  case VoxelType::UNSIGNED_BYTE: convert<std::uint8_t>(file, in, slope, intercept, out, progress, p0, p1); break;
  case VoxelType::SIGNED_BYTE: convert<std::int8_t>(file, in, slope, intercept, out, progress, p0, p1); break;
  case VoxelType::UNSIGNED_SHORT: convert<std::uint16_t>(file, in, slope, intercept, out, progress, p0, p1); break;
  case VoxelType::SHORT: convert<std::int16_t>(file, in, slope, intercept, out, progress, p0, p1); break;
  case VoxelType::INT: convert<std::int32_t>(file, in, slope, intercept, out, progress, p0, p1); break;
  case VoxelType::FLOAT: convert<float>(file, in, slope, intercept, out, progress, p0, p1); break;
  }
  std::uint16_t lo = 0, hi = 0;
  if (!out.voxels.empty()) {
    const auto [mn, mx] = std::minmax_element(out.voxels.begin(), out.voxels.end());
    lo = *mn;
    hi = *mx;
  }
  out.minValue = out.valueOffset + out.valueScale * static_cast<float>(lo);
  out.maxValue = out.valueOffset + out.valueScale * static_cast<float>(hi);
  if (!std::isfinite(out.minValue) || !std::isfinite(out.maxValue) || !std::isfinite(out.valueScale) ||
      !std::isfinite(out.valueOffset))
    throw Error(file + ": the rescaled values overflow single precision (slope " + std::to_string(slope) +
                ", intercept " + std::to_string(intercept) + ")");
  int needed = 8;
  while (needed < 16 && (hi >> needed) != 0) ++needed;
  if (bitsUsed > 0 && needed > bitsUsed && (hi >> bitsUsed) != 0)
    throw Error(file + ": stored value " + std::to_string(hi) + " needs " + std::to_string(needed) +
                " bits, more than bitsUsed " + std::to_string(bitsUsed));
  out.bitsUsed = bitsUsed > 0 ? bitsUsed : needed;
}

} // namespace shapetf
