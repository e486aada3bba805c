#pragma once
/// \file
/// Per-tissue PCA models (issue 17): besides the global model over whole parameter vectors
/// (core/PcaModel.h), one model per tissue name over that tissue's parameters alone, so that a
/// slider can move the vessels without touching the bone.
///
/// The stored TFs name their trapezoids (Trapezoid::tissue); `tissues` holds numTFs * T names
/// (T = numParams / stride, stride 5 for 1D and 9 for 2D TFs), TF after TF. The naming must be consistent: trapezoid i carries the same
/// name in every stored TF; otherwise fitting is refused with an Error naming the TF, the
/// trapezoid and both names. A tissue may own several trapezoids; unnamed trapezoids belong to no
/// tissue model. Tissue j's model is fitPcaModel() over the 5 * |trapezoids_j| entries of its
/// trapezoids, in trapezoid order, with the same informationPercentage.
///
/// Each tissue with at least one component gets one slider s in [0, 1] that moves its first
/// component: v_1 = min_1 + s (max_1 - min_1), the other components at the mean's projection
/// (v = 0), written only into that tissue's trapezoids (heights limited and trapezoids repaired
/// as for the global output, core/PcaOutput.h).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/LeaveOneOut.h>
#include <ShapeTF/core/PcaModel.h>

#include <string>
#include <vector>

namespace shapetf {

/// The PCA model of one tissue's trapezoids.
struct TissueModel {
  std::string tissue;          ///< the tissue name (SoTrapezoid::tissue)
  std::vector<int> trapezoids; ///< indices of its trapezoids in the TF
  PcaModel model;              ///< over model.stride * trapezoids.size() parameters
};

/// The per-tissue models, tissues in order of first appearance among trapezoids. Throws
/// shapetf::Error for a size mismatch (data, tissues), inconsistent names, or no named trapezoid.
/// `stride`: parameters per primitive, 5 (1D) or 9 (2D).
SHAPETF_EXPORT std::vector<TissueModel> fitTissueModels(const std::vector<float>& data, int numTFs, int numParams,
                                                        const std::vector<std::string>& tissues,
                                                        double informationPercentage, int stride = 5);

/// The entries of `trapezoids` in parameter vector `tf` (`stride` entries per primitive), in order.
SHAPETF_EXPORT std::vector<float> tissueParameters(const std::vector<float>& tf, const std::vector<int>& trapezoids,
                                                   int stride = 5);

/// The slider value of `tf`'s tissue on its first component (its projection, not limited to
/// [0, 1]); 0 when the model has no component.
SHAPETF_EXPORT double tissueSliderOf(const TissueModel& model, const std::vector<float>& tf);

/// Writes tissue `model`'s output for slider `s` into its trapezoids of parameter vector `tf`;
/// `ramps` are the ramp flags of all trapezoids of the TF (core/PcaOutput.h: one per trapezoid for
/// 1D, isSimple and gradientIsSimple per primitive for 2D). Other entries stay. Throws
/// shapetf::Error when the model has no component, s is outside [0, 1] or a size does not fit.
SHAPETF_EXPORT void applyTissueSlider(const TissueModel& model, float s, const std::vector<bool>& ramps,
                                      std::vector<float>& tf, std::vector<std::string>* adjustments = nullptr);

/// Leave-one-out with per-tissue models: for each held-out TF, every tissue's model is fitted to
/// the others and each tissue is reconstructed from min(k, rank of that tissue's model)
/// components; the errors are the largest over all tissues (as in leaveOneOut()). A fold's
/// `rank` is its tissues' largest rank. Every trapezoid must be named (`tissues`: T names).
/// Throws shapetf::Error as leaveOneOut() and for unnamed trapezoids.
SHAPETF_EXPORT LooReport leaveOneOutPerTissue(const std::vector<std::vector<float>>& tfs, const std::vector<bool>& ramps,
                                              const std::vector<std::string>& tissues, double dataMin,
                                              double dataMax);

/// leaveOneOutPerTissue() on 2D TFs (nine parameters and two ramp flags per primitive, as
/// leaveOneOut2D()); the gradient errors combine like the others.
SHAPETF_EXPORT LooReport leaveOneOutPerTissue2D(const std::vector<std::vector<float>>& tfs,
                                                const std::vector<bool>& ramps, const std::vector<std::string>& tissues,
                                                double dataMin, double dataMax, double gradientMin,
                                                double gradientMax);

} // namespace shapetf
