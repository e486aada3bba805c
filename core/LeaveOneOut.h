#pragma once
/// \file
/// Leave-one-out validation of the PCA model: how well does a model learned from expert TFs
/// reproduce the TF of a data set it has not seen?
///
/// For each stored TF i, a model is fitted to the other n - 1 TFs (fitPcaModel()), TF i is
/// projected onto its first k eigenvectors (v = P_k^T (t_i - M)) and reconstructed as
/// M + P_k v, limited and repaired exactly like the node's output (PcaOutput.h), for
/// k = 0 (the mean alone) .. K_i, K_i the rank of that model. The errors of one reconstruction
/// are the largest absolute difference over all edge points, in data units
/// (|delta p| * (dataMax - dataMin), HU for CT), and the largest height difference (opacity).
/// For 2D TFs (leaveOneOut2D(), nine parameters per primitive) the four gradient positions of each
/// primitive give a third error, in gradient units (|delta q| * (gradientMax - gradientMin), HU/mm).
/// The summary gives, per k, the mean and the largest error over the held-out TFs whose model
/// has at least k components.

#include <ShapeTF/ShapeTFExport.h>

#include <string>
#include <vector>

namespace shapetf {

/// The errors of one reconstruction of a held-out TF.
struct LooError {
  int components = 0;       ///< k, the number of components the reconstruction used
  double edgeError = 0.0;   ///< largest edge-point error on the value axis, data units
  double heightError = 0.0; ///< largest height error, opacity
  double gradientError = 0.0; ///< largest gradient-position error, gradient units (HU/mm); 0 for 1D TFs
};

/// The reconstructions of one held-out TF.
struct LooFold {
  int heldOut = 0;        ///< index of the held-out TF
  int rank = 0;           ///< non-zero eigenvalues of the model of the other TFs
  std::vector<LooError> errors; ///< k = 0 .. rank
};

/// One row of the summary: the errors for k components over the folds that have them.
struct LooSummaryRow {
  int components = 0; ///< k
  int folds = 0; ///< held-out TFs whose model has >= components components
  double meanEdgeError = 0.0;   ///< mean of LooError::edgeError over those folds, data units
  double maxEdgeError = 0.0;    ///< largest LooError::edgeError over those folds, data units
  double meanHeightError = 0.0; ///< mean of LooError::heightError over those folds, opacity
  double maxHeightError = 0.0;  ///< largest LooError::heightError over those folds, opacity
  double meanGradientError = 0.0; ///< mean of LooError::gradientError over those folds (0 for 1D)
  double maxGradientError = 0.0;  ///< largest LooError::gradientError over those folds (0 for 1D)
};

/// The whole validation: every fold, and the summary per number of components.
struct LooReport {
  std::vector<LooFold> folds;          ///< one per stored TF, in order
  std::vector<LooSummaryRow> summary; ///< k = 0 .. the largest rank of any fold
};

/// Runs the validation on `tfs` (each a parameter vector of the same length, a multiple of 5),
/// `ramps` the isSimple flags of the trapezoids (used for the repair), positions normalized to
/// [dataMin, dataMax]. Throws shapetf::Error for fewer than three TFs, mismatched lengths
/// (naming the TF), a ramp count that does not fit, or a non-finite entry.
SHAPETF_EXPORT LooReport leaveOneOut(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                                     double dataMin, double dataMax);

/// leaveOneOut() on 2D TFs: parameter vectors of nine entries per primitive
/// (core/TransferFunction2D.h), `ramps` two flags per primitive (isSimple, gradientIsSimple),
/// gradient positions normalized to [gradientMin, gradientMax] (HU/mm), which scales
/// LooError::gradientError. Throws shapetf::Error as leaveOneOut(), and for a gradient range that
/// is not finite with min < max.
SHAPETF_EXPORT LooReport leaveOneOut2D(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                                       double dataMin, double dataMax, double gradientMin, double gradientMax);

/// The summary rows of `folds` (k = 0 .. the largest rank), as leaveOneOut() computes them.
SHAPETF_EXPORT std::vector<LooSummaryRow> summarizeFolds(const std::vector<LooFold>& folds);

} // namespace shapetf
