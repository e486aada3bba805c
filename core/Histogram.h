#pragma once
/// \file
/// A 1D histogram of a volume's data values, the backdrop of the TF editor.
///
/// Bin b of N counts the voxels whose data value v (valueOffset + valueScale * stored) lies in
/// [lo + b * w, lo + (b + 1) * w), w = (hi - lo) / N; the last bin also takes v == hi. Values outside
/// [lo, hi] are not counted (`outside` says how many). Counts are floats so that the vector can go
/// straight into an SoMFFloat; they are exact up to 2^24 voxels per bin.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <vector>

namespace shapetf {

/// Voxel counts per data-value bin; see the file description.
struct Histogram {
  float lo = 0.0f;            ///< data value where bin 0 starts
  float hi = 0.0f;            ///< data value where the last bin ends (included)
  std::vector<float> counts;  ///< voxels per bin
  std::uint64_t outside = 0;  ///< voxels with values outside [lo, hi], not counted
};

/// Most bins a histogram may have.
constexpr int kMaxHistogramBins = 1 << 16;

/// Histogram over [lo, hi]. Throws shapetf::Error when bins is outside [1, kMaxHistogramBins], when
/// lo or hi is not finite, or when hi <= lo. An empty volume gives all-zero counts.
SHAPETF_EXPORT Histogram computeHistogram(const Volume& volume, int bins, float lo, float hi);

/// Histogram over the volume's own [minValue, maxValue] (a constant or empty volume spans
/// [minValue, minValue + 1]).
SHAPETF_EXPORT Histogram computeHistogram(const Volume& volume, int bins);

} // namespace shapetf
