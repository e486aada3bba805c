#pragma once
/// \file
/// The statistical TF model of the thesis (5.3, 6.2): a principal component analysis of n
/// parameter vectors of p entries each (the "matrix of observations" X, p x n, one column a TF).
///
/// fitPcaModel() computes, in double precision:
///   - mean M (p), the mean-deviated matrix D = X - M (p x n);
///   - the eigenpairs of the covariance C = D D^T / (n - 1), eigenvalues descending. With n >= p
///     they come from a symmetric eigensolver on C (p pairs); with n < p from a thin SVD of D
///     (eigenvalue = sigma^2 / (n - 1), n pairs), which avoids forming the rank-deficient p x p C.
///     Eigenvalues below 1e-10 times the largest (solver noise, including negative ones) are 0.
///   - each eigenvector has unit length and the sign that makes its largest-magnitude component
///     positive; components whose magnitude is within 1e-6 (relative, above float noise) of the
///     largest count as tied and the one with the highest index decides. This makes the slider directions
///     reproducible: refitting the same data (after a reload, on another machine) gives the same
///     signs.
///   - percentages = eigenvalue / sum * 100.
/// selectComponents() then keeps the smallest k whose cumulated percentage reaches
/// informationPercentage * 100 (never a zero-eigenvalue component), builds the feature vector
/// P = the first k eigenvectors (p x k), Y = P^T D (k x n) and each row's min and max.
///
/// Degenerate input is not an error: fewer than two TFs, or TFs that are all identical (zero
/// total variance), give a model with no eigenpairs, k = 0 and a `status` saying why. No field
/// of a model ever holds NaN.
///
/// Matrices are stored as flat vectors, column after column: `data` and `dataAdjust` TF after TF
/// (entry [j * p + i] is parameter i of TF j), `eigenvectors` and `featureVector` eigenvector
/// after eigenvector (entry [c * p + i] is component i of eigenvector c).

#include <ShapeTF/ShapeTFExport.h>

#include <string>
#include <vector>

namespace shapetf {

/// A PCA model of stored parameter vectors and its component selection; see the file description.
struct SHAPETF_EXPORT PcaModel {
  int numTFs = 0;    ///< n, stored TFs
  int numParams = 0; ///< p, parameters per TF
  /// Parameters per primitive of the description the vectors come from: 5 for a 1D TF
  /// (core/TransferFunction.h), 9 for a 2D TF (core/TransferFunction2D.h: the 1D five, then the
  /// four gradient positions). The height is entry 4 of each primitive in both.
  int stride = 5;
  std::vector<double> data;        ///< numTFs * numParams, TF after TF
  std::vector<double> mean;        ///< numParams (empty when numTFs == 0)
  std::vector<double> dataAdjust;  ///< numTFs * numParams, D
  std::vector<double> eigenvalues; ///< descending, >= 0; empty when there is no variance
  std::vector<double> eigenvectors; ///< eigenvalues.size() * numParams, unit length, sign fixed
  std::vector<double> percentages; ///< eigenvalues.size(), sum 100
  /// Smallest and largest height (entry stride * i + 4) over the stored TFs when numParams is a
  /// multiple of stride, in opacity units; 0 and 1 otherwise or with no TFs.
  double minHeight = 0.0;
  double maxHeight = 1.0; ///< see minHeight

  double informationPercentage = 0.95; ///< fraction of the variance the selection keeps, (0, 1]
  int numEigenvectors = 0;          ///< k
  std::vector<double> featureVector; ///< k * numParams
  std::vector<double> finalDataMins; ///< k, row minima of Y = P^T D
  std::vector<double> finalDataMaxs; ///< k, row maxima of Y

  /// One sentence on the model: "k of r components keep 95.62% of the variance", or why there
  /// are none.
  std::string status;

  /// Number of non-zero eigenvalues (the rank of D).
  int rank() const;
};

/// Fits mean, D, eigenpairs and percentages, then selectComponents(model, informationPercentage).
/// `data` holds numTFs parameter vectors of numParams entries, TF after TF. Throws shapetf::Error
/// naming the value for a negative count, numParams == 0 with TFs present, data.size() !=
/// numTFs * numParams, or a non-finite entry (naming TF and parameter). `stride` is the number of
/// parameters per primitive (5 for 1D, 9 for 2D TFs; another value is refused, naming it); it only
/// decides where the heights are (minHeight, maxHeight) and how outputs are repaired.
SHAPETF_EXPORT PcaModel fitPcaModel(const std::vector<float>& data, int numTFs, int numParams,
                                    double informationPercentage = 0.95, int stride = 5);

/// Re-selects k, the feature vector and the row ranges of Y for a new informationPercentage
/// (the eigenpairs stay). A value outside (0, 1] or NaN keeps no components (k = 0) and says so
/// in `status`; nothing is guessed.
SHAPETF_EXPORT void selectComponents(PcaModel& model, double informationPercentage);

/// eigenvalue / sum * 100 for each eigenvalue; all 0 when the sum is not positive.
SHAPETF_EXPORT std::vector<double> variancePercentages(const std::vector<double>& eigenvalues);

/// The smallest k such that percentages[0] + ... + percentages[k-1] >= informationPercentage * 100
/// (within 1e-9 points, so that 1.0 reaches a sum that rounds to 99.9999...), counting only
/// non-zero percentages. 0 when informationPercentage is outside (0, 1] or there are none.
SHAPETF_EXPORT int componentsToKeep(const std::vector<double>& percentages, double informationPercentage);

} // namespace shapetf
