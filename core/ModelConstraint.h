#pragma once
/// \file
/// Keeping an edited TF inside what a PCA model (core/PcaModel.h) can produce: the nearest output
/// of the model's sliders. With the feature vector P (orthonormal columns) and mean M, the
/// coefficients v = P^T (t - M) of a parameter vector t are limited to the stored range
/// [finalDataMins, finalDataMaxs] (the slider range [0, 1]); because P is orthonormal this is the
/// point of the model's slider box nearest to t. The output is then made as for the sliders
/// (pcaOutput(): heights limited to the stored span, trapezoids repaired), each such change named.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/PcaModel.h>

#include <string>
#include <vector>

namespace shapetf {

/// The nearest model output to a parameter vector (constrainToModel()).
struct ModelConstraint {
  std::vector<float> parameters;         ///< the constrained parameter vector
  std::vector<float> sliders;            ///< the slider values that produce it, each in [0, 1]
  double distanceBefore = 0.0;           ///< of the input to the model's subspace M + span(P)
  double distanceAfter = 0.0;            ///< of the result to the subspace (0 up to rounding, unless repaired)
  double moved = 0.0;                    ///< |result - input|, Euclidean, parameter units
  std::vector<std::string> adjustments;  ///< limited coefficients, heights, repairs
};

/// Euclidean distance of `params` to M + span(P) (the first numEigenvectors eigenvectors), in
/// parameter units. Throws shapetf::Error for a wrong length.
SHAPETF_EXPORT double distanceToModelSubspace(const PcaModel& model, const std::vector<float>& params);

/// The nearest model output to `params` (see above). `ramps` as for pcaOutput(). Throws
/// shapetf::Error when the model keeps no components or a length does not fit.
SHAPETF_EXPORT ModelConstraint constrainToModel(const PcaModel& model, const std::vector<float>& params,
                                                const std::vector<bool>& ramps);

} // namespace shapetf
