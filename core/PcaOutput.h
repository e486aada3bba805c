#pragma once
/// \file
/// The output TF of a PCA model (thesis 6.2, 6.3, with the mean of 5.3.3 added back):
///   v_j = finalDataMins_j + s_j * (finalDataMaxs_j - finalDataMins_j)   for slider s_j in [0, 1],
///   t   = M + P v.
/// t is a parameter vector ([lowerLeft, lowerRight, upperLeft, upperRight, height] per trapezoid;
/// for a 2D model, PcaModel::stride 9, the four gradient positions follow each height).
/// Before it is used, each height is limited to [minHeight, maxHeight] of the stored TFs (6.2) and
/// each trapezoid's positions are replaced by the nearest valid ones (repairTrapezoid(); for 2D
/// repairTrapezoid2D() on both axes); every such change is listed in PcaOutput::adjustments so
/// that callers can show it.
///
/// The ramp flags (`ramps` below) are those of the description the output is for: one per
/// trapezoid (isSimple) for a 1D model, two per primitive (isSimple, then gradientIsSimple) for a
/// 2D model, primitives in order; rampFlagsPerPrimitive() gives the count.
///
/// The same limiting applies to reconstructions (projection onto the first k components), used
/// by the leave-one-out validation.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/PcaModel.h>

#include <string>
#include <vector>

namespace shapetf {

/// The output TF for a set of sliders (pcaOutput()), with every adjustment made to it.
struct PcaOutput {
  std::vector<double> coefficients; ///< v, numEigenvectors entries (the finalDataAdjust field)
  std::vector<float> parameters;    ///< t after limiting and repair, numParams entries
  std::vector<std::string> adjustments; ///< one sentence per limited height or repaired trapezoid
};

/// Ramp flags per primitive for a model of `stride` parameters per primitive: 1 for 5, 2 for 9.
SHAPETF_EXPORT int rampFlagsPerPrimitive(int stride);

/// Sliders that put v at the projection of the mean (v = 0): s_j = -min_j / (max_j - min_j).
SHAPETF_EXPORT std::vector<float> meanSliders(const PcaModel& model);

/// The output for `sliders`. `ramps` are the ramp flags of the description the output is for (see
/// above: numParams / 5 flags for 1D, 2 * numParams / 9 for 2D). Throws shapetf::Error, naming the
/// value, when the model has no components, the slider count differs from numEigenvectors, a
/// slider is NaN or outside [0, 1], or the ramp count does not fit.
SHAPETF_EXPORT PcaOutput pcaOutput(const PcaModel& model, const std::vector<float>& sliders,
                                   const std::vector<bool>& ramps);

/// The first k coefficients of `tf` in the model: v = P_k^T (tf - M). k <= the number of stored
/// eigenvectors. Throws shapetf::Error for a wrong length or k.
SHAPETF_EXPORT std::vector<double> projectOntoModel(const PcaModel& model, const std::vector<float>& tf, int k);

/// M + sum_c v_c * eigenvector_c over the first v.size() eigenvectors, limited and repaired as
/// described above (adjustments appended to `adjustments` when given).
SHAPETF_EXPORT std::vector<float> reconstructFromCoefficients(const PcaModel& model, const std::vector<double>& v,
                                                              const std::vector<bool>& ramps,
                                                              std::vector<std::string>* adjustments = nullptr);

} // namespace shapetf
