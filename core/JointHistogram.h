#pragma once
/// \file
/// Histograms of the gradient magnitude and of value x gradient magnitude: the backdrops of a 2D
/// transfer function editor (which applies its own log scaling; the counts here are plain).
///
/// The joint histogram has valueBins x gradientBins bins, counts[g * valueBins + v] (value
/// fastest, the layout of a 2D LUT). Value bin v covers data values [vLo + v w, vLo + (v + 1) w),
/// w = (vHi - vLo) / valueBins; gradient bin g covers magnitudes [gLo + g u, gLo + (g + 1) u),
/// u = (gHi - gLo) / gradientBins; the last bin of each axis also takes its upper end. Voxels with
/// a value or a magnitude outside the ranges are not counted (`outside`). Counts are floats (exact
/// up to 2^24 voxels per bin), so that they go straight into an SoMFFloat.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Histogram.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <vector>

namespace shapetf {

/// Voxel counts over value x gradient-magnitude bins, value fastest (as a 2D LUT).
struct JointHistogram {
  int valueBins = 0;    ///< Bins along the value axis.
  int gradientBins = 0; ///< Bins along the gradient axis.
  float valueLo = 0.0f;    ///< Value at the start of bin 0, in data units.
  float valueHi = 0.0f;    ///< Value at the end of the last bin, in data units.
  float gradientLo = 0.0f; ///< Gradient at the start of bin 0, in data units per mm.
  float gradientHi = 0.0f; ///< Gradient at the end of the last bin, in data units per mm.
  std::vector<float> counts; ///< valueBins * gradientBins counts, index g * valueBins + v.
  std::uint64_t outside = 0; ///< Voxels outside both ranges' bins (not counted in `counts`).
  /// The count of value bin v and gradient bin g (no range check).
  float at(int v, int g) const { return counts[static_cast<std::size_t>(g) * valueBins + v]; }
};

/// The histogram of a gradient magnitude volume (core/GradientVolume.h) over [0, its maxValue]
/// ([0, 1] when every magnitude is 0), bins as in core/Histogram.h. Throws shapetf::Error for a bin
/// count outside [1, kMaxHistogramBins].
SHAPETF_EXPORT Histogram computeGradientHistogram(const Volume& gradient, int bins);

/// The joint histogram over the given ranges. Throws shapetf::Error naming the problem when a bin
/// count is outside [1, 4096], a range is not finite with lo < hi, or the two volumes' dims differ.
SHAPETF_EXPORT JointHistogram computeJointHistogram(const Volume& values, const Volume& gradient, int valueBins,
                                                    int gradientBins, float valueLo, float valueHi, float gradientLo,
                                                    float gradientHi);

/// The same over the value volume's [minValue, maxValue] and the gradient's [0, maxValue] (a
/// constant axis spans [min, min + 1]).
SHAPETF_EXPORT JointHistogram computeJointHistogram(const Volume& values, const Volume& gradient, int valueBins,
                                                    int gradientBins);

} // namespace shapetf
