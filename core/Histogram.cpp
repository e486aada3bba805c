#include <ShapeTF/core/Histogram.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shapetf {

Histogram computeHistogram(const Volume& volume, int bins, float lo, float hi) {
  if (bins < 1 || bins > kMaxHistogramBins)
    throw Error("histogram: bins " + std::to_string(bins) + " is outside [1, " + std::to_string(kMaxHistogramBins) + "]");
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo)
    throw Error("histogram: range [" + std::to_string(lo) + ", " + std::to_string(hi) + "] is empty or not finite");
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(static_cast<std::size_t>(bins), 0.0f);
  // Count stored values first (at most 65536 of them), then place each in its bin once.
  std::vector<std::uint64_t> perStored(65536, 0);
  for (std::uint16_t s : volume.voxels) ++perStored[s];
  const double w = (static_cast<double>(hi) - lo) / bins;
  std::vector<std::uint64_t> exact(static_cast<std::size_t>(bins), 0);
  for (std::size_t s = 0; s < perStored.size(); ++s) {
    if (!perStored[s]) continue;
    const double v = static_cast<double>(volume.valueOffset) + static_cast<double>(volume.valueScale) * double(s);
    if (v < lo || v > hi) {
      h.outside += perStored[s];
      continue;
    }
    const auto b = std::min(static_cast<std::size_t>((v - lo) / w), static_cast<std::size_t>(bins - 1));
    exact[b] += perStored[s];
  }
  for (int b = 0; b < bins; ++b) h.counts[b] = static_cast<float>(exact[b]);
  return h;
}

Histogram computeHistogram(const Volume& volume, int bins) {
  const float lo = volume.minValue;
  const float hi = volume.maxValue > volume.minValue ? volume.maxValue : volume.minValue + 1.0f;
  return computeHistogram(volume, bins, lo, hi);
}

} // namespace shapetf
