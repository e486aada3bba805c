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
/// The summary gives, per k, the mean and the largest error over the held-out TFs whose model
/// has at least k components.

#include <ShapeTF/ShapeTFExport.h>

#include <string>
#include <vector>

namespace shapetf {

struct LooError {
  int components = 0;
  double edgeError = 0.0;   ///< largest edge-point error, data units
  double heightError = 0.0; ///< largest height error, opacity
};

struct LooFold {
  int heldOut = 0;        ///< index of the held-out TF
  int rank = 0;           ///< non-zero eigenvalues of the model of the other TFs
  std::vector<LooError> errors; ///< k = 0 .. rank
};

struct LooSummaryRow {
  int components = 0;
  int folds = 0; ///< held-out TFs whose model has >= components components
  double meanEdgeError = 0.0, maxEdgeError = 0.0;
  double meanHeightError = 0.0, maxHeightError = 0.0;
};

struct LooReport {
  std::vector<LooFold> folds;
  std::vector<LooSummaryRow> summary; ///< k = 0 .. the largest rank of any fold
};

/// Runs the validation on `tfs` (each a parameter vector of the same length, a multiple of 5),
/// `ramps` the isSimple flags of the trapezoids (used for the repair), positions normalized to
/// [dataMin, dataMax]. Throws shapetf::Error for fewer than three TFs, mismatched lengths
/// (naming the TF), a ramp count that does not fit, or a non-finite entry.
SHAPETF_EXPORT LooReport leaveOneOut(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                                     double dataMin, double dataMax);

} // namespace shapetf
