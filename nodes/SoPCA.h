#pragma once
/// \file
/// SoPCA: the statistical TF model learned from expert TFs (thesis 5.3, 6.2-6.4, SoRadPCA). It
/// stores parameter vectors read from a connected description, an SoTFParams1D or an SoTFParams2D
/// (2D TFs over value x gradient magnitude, issue 16), fits a PCA model to them
/// (shapetf::fitPcaModel(), core/PcaModel.h) and turns a few sliders back into a whole TF, which
/// it writes into the same description in place, so that editors and an SoLUT1D or SoLUT2D
/// holding that description follow at once.
///
/// A data node: it is never traversed for rendering; put it anywhere (or nowhere) in the graph.
/// Every action is a field change: one SoFieldSensor per input, slider and trigger field runs the
/// action of that field. The sensors have priority 0 (immediate), so an action has run when the
/// setValue() or touch() that caused it returns, with no main loop and no processing of the delay
/// queue (tests, the `shapetf` command, Python scripts). Inside another immediate sensor's callback
/// Coin runs them when that callback returns. Writes the node makes itself (into `params` or its
/// own fields) do not re-trigger it.
///
/// Notation: n = numTFs, p = numParamsPerTF, k = numEigenvectors, r = min(n, p) (0 without a
/// model). Parameter vectors have five entries per trapezoid, [lowerLeft, lowerRight, upperLeft,
/// upperRight, height], positions normalized to SoTFParams1D::dataRange, heights in opacity. With
/// an SoTFParams2D they have nine per primitive: those five, then [gradientLowerLeft,
/// gradientLowerRight, gradientUpperLeft, gradientUpperRight] normalized to its gradientRange
/// (core/TransferFunction2D.h).
///
/// The stride (parameters per primitive, getParametersPerPrimitive()) comes from the description
/// node: 5 for an SoTFParams1D, 9 for an SoTFParams2D. With no description (or another node) in
/// `params` it is 5, unless numParamsPerTF is a multiple of 9 and not of 5. Heights are entry 4 of
/// each primitive in both forms. A stored set whose numParamsPerTF is not a multiple of the stride
/// fits no model, and `status` names numParamsPerTF and both counts; a description connected later
/// with another stride is noticed at the next action or slider change, which refits first.
///
/// Input fields (the stored set; the model is refitted whenever one changes):
///   - params (SoSFNode): the SoTFParams1D or SoTFParams2D read by `save` and written by
///     `applySaved`, `perform` and slider changes. Default NULL.
///   - numTFs (SoSFInt32): n, the number of stored TFs (columns of the matrix of observations).
///     Default 0.
///   - numParamsPerTF (SoSFInt32): p, parameters per stored TF, a multiple of the stride (5 per
///     trapezoid of an SoTFParams1D, 9 per primitive of an SoTFParams2D). Default 0.
///   - data (SoMFFloat): the stored parameter vectors, n * p values, TF after TF. Default [ ].
///   - tfNames (SoMFString): n unique names, one per stored TF. Default [ ].
///   - informationPercentage (SoSFFloat): fraction of the variance to keep, in (0, 1]; decides k.
///     Outside that range no components are kept (status says why). Default 0.95.
/// Output fields (derived; recomputed by the node, edits by others are overwritten; not written to
/// files by SoWriteAction, since reading refits them from the stored set):
///   - percentages (SoMFFloat): r values, each eigenvalue's share of the total variance in percent,
///     descending.
///   - numEigenvectors (SoSFInt32): k, the smallest count whose cumulated percentage reaches
///     informationPercentage * 100. 0 with fewer than two TFs or zero variance.
///   - minHeight, maxHeight (SoSFFloat): smallest and largest stored height; output heights are
///     limited to them. 0 and 1 without TFs.
///   - mean (SoMFFloat): M, p values.
///   - dataAdjust (SoMFFloat): D = data - M, n * p values, TF after TF.
///   - eigenvalues (SoMFFloat): r eigenvalues of C = D D^T / (n - 1), descending, >= 0, in squared
///     parameter units.
///   - eigenvectors (SoMFFloat): r * p values, unit eigenvectors one after the other, each signed
///     so that its largest-magnitude component is positive (sliders mean the same after a reload).
///   - featureVector (SoMFFloat): P, the first k eigenvectors, k * p values.
///   - finalDataMins, finalDataMaxs (SoMFFloat): k values, row minima and maxima of Y = P^T D.
///   - finalDataAdjust (SoMFFloat): v, k values, v_j = min_j + s_j * (max_j - min_j).
///   - status (SoSFString): the last message: the model summary, what an output adjusted (limited
///     heights, repaired trapezoids), or why an action was refused. Refusals, and unusable stored
///     sets read from a file, are also posted with SoDebugError::postWarning.
/// Slider and action fields:
///   - sliders (SoMFFloat): k values in [0, 1], one per kept eigenvector. Set to the projection of
///     the mean (v = 0) whenever the model is refitted; a change writes the output TF
///     t = M + P v (heights limited, trapezoids repaired) into `params`. A value outside [0, 1] or
///     a count other than k writes nothing and says so in `status`.
///   - save (SoSFTrigger): stores the parameter vector of `params` as "TF 1", "TF 2", ... (the
///     first unused). Refused, changing nothing, when `params` is not an SoTFParams1D or
///     SoTFParams2D with valid primitives (both axes for 2D), when its parameter count differs from
///     p (the message names both counts), or when an identical TF is stored.
///   - clearAll (SoSFTrigger): removes every stored TF.
///   - remove (SoSFTrigger): removes stored TF `selected`.
///   - rename (SoSFTrigger): renames stored TF `selected` to `newName` (non-empty, unused).
///   - applySaved (SoSFTrigger): writes stored TF `selected` into `params`.
///   - perform (SoSFTrigger): writes the output TF for the current sliders into `params`.
///   - selected (SoSFInt32): index (0-based) of the stored TF for remove/rename/applySaved.
///     Default 0.
///   - newName (SoSFString): the name `rename` gives. Default "".
/// Per-tissue models (core/TissuePca.h; the global model above is unaffected by them):
///   - primitiveTissues (SoMFString): input, the tissue name (SoTrapezoid::tissue) of each trapezoid
///     of each stored TF, n * p / stride names, TF after TF; `save` appends the saved description's
///     names, `remove` and `clearAll` drop them. Empty (files written before it existed) means no
///     names: TFs saved later pad the older ones with "". Default [ ].
///   - perTissue (SoSFBool): also fit one model per tissue name over that tissue's parameters.
///     Refused, with the reason in tissueStatus, when the stored TFs do not name their trapezoids
///     consistently (or name none). Default FALSE.
///   - tissues (SoMFString): output (not written to files), the tissues whose model has at least one component, in order
///     of their first trapezoid. Empty with perTissue off.
///   - tissuePercentages (SoMFFloat): output (not written to files), per entry of `tissues`, the share of that tissue's
///     variance its first component keeps, in percent.
///   - tissueSliders (SoMFFloat): one value in [0, 1] per entry of `tissues`, moving that tissue's
///     first component over the stored range (its other components at the mean). Set to the mean's
///     projection whenever the tissue models are refitted; a change writes only the tissues whose
///     value changed, into their own trapezoids of `params`. A count other than tissues' or a value
///     outside [0, 1] writes nothing and says so in tissueStatus.
///   - tissueStatus (SoSFString): output (not written to files), the per-tissue summary ("vessels: 2 of 5 components keep
///     ...; bone: constant in the stored TFs, no slider") or why there are no tissue models.
///
/// Reading a file refits the model from the stored set and keeps the file's sliders when they fit
/// it, so the same file gives the same output TF. A stored set that does not fit together (data
/// size not n * p, names not n, NaN) is kept as read, fits no model and is named in `status` and a
/// warning.
///
/// File format / defaults:
/// \code
/// SoPCA {
///   params NULL
///   numTFs 0
///   numParamsPerTF 0
///   informationPercentage 0.95
///   percentages [ ]
///   numEigenvectors 0
///   data [ ]
///   minHeight 0
///   maxHeight 1
///   mean [ ]
///   dataAdjust [ ]
///   eigenvalues [ ]
///   eigenvectors [ ]
///   featureVector [ ]
///   finalDataMins [ ]
///   finalDataMaxs [ ]
///   finalDataAdjust [ ]
///   tfNames [ ]
///   sliders [ ]
///   selected 0
///   newName ""
///   status ""
///   primitiveTissues [ ]
///   perTissue FALSE
///   tissues [ ]
///   tissuePercentages [ ]
///   tissueSliders [ ]
///   tissueStatus ""
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/PcaModel.h>
#include <ShapeTF/core/TissuePca.h>

#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoMFString.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/fields/SoSFTrigger.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <memory>
#include <string>
#include <vector>

class SoFieldSensor;
class SoSensor;
class SoTFParams;

/// The statistical TF model learned from expert TFs (thesis 5.3, 6.2-6.4); see the file description.
class SHAPETF_EXPORT SoPCA : public SoNode {
  SO_NODE_HEADER(SoPCA);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  /// An empty model: no stored TFs, no params.
  SoPCA();
  SoPCA(const SoPCA&) = delete;
  SoPCA& operator=(const SoPCA&) = delete;

  /// The SoTFParams1D or SoTFParams2D read by `save` and written by the actions and the sliders.
  /// Default NULL.
  SoSFNode params;
  /// n, the number of stored TFs. Default 0.
  SoSFInt32 numTFs;
  /// p, parameters per stored TF, a multiple of the stride (5 for 1D, 9 for 2D). Default 0.
  SoSFInt32 numParamsPerTF;
  /// Fraction of the variance to keep, in (0, 1]; decides k. Default 0.95.
  SoSFFloat informationPercentage;
  /// Output: r values, each eigenvalue's share of the variance in percent, descending.
  SoMFFloat percentages;
  /// Output: k, the number of kept components (0 with fewer than two TFs).
  SoSFInt32 numEigenvectors;
  /// The stored parameter vectors, n * p values, TF after TF. Default [ ].
  SoMFFloat data;
  /// Output: smallest stored height (0 without TFs); output heights are limited to it.
  SoSFFloat minHeight;
  /// Output: largest stored height (1 without TFs); output heights are limited to it.
  SoSFFloat maxHeight;
  /// Output: M, the mean parameter vector, p values.
  SoMFFloat mean;
  /// Output: D = data - M, n * p values.
  SoMFFloat dataAdjust;
  /// Output: r eigenvalues of the covariance, descending, in squared parameter units.
  SoMFFloat eigenvalues;
  /// Output: r unit eigenvectors of p values each, signed so the largest component is positive.
  SoMFFloat eigenvectors;
  /// Output: P, the first k eigenvectors, k * p values.
  SoMFFloat featureVector;
  /// Output: k row minima of Y = P^T D (slider value 0).
  SoMFFloat finalDataMins;
  /// Output: k row maxima of Y = P^T D (slider value 1).
  SoMFFloat finalDataMaxs;
  /// Output: v, the k coefficients the sliders stand for.
  SoMFFloat finalDataAdjust;
  /// n unique names, one per stored TF. Default [ ].
  SoMFString tfNames;
  /// k values in [0, 1]; a change writes the output TF into `params`. Default [ ].
  SoMFFloat sliders;
  /// Stores the TF of `params` as "TF 1", "TF 2", ... (refused with a reason in `status`).
  SoSFTrigger save;
  /// Removes every stored TF.
  SoSFTrigger clearAll;
  /// Removes stored TF `selected`.
  SoSFTrigger remove;
  /// Renames stored TF `selected` to `newName` (non-empty, unused).
  SoSFTrigger rename;
  /// Writes stored TF `selected` into `params`.
  SoSFTrigger applySaved;
  /// Writes the output TF for the current sliders into `params`.
  SoSFTrigger perform;
  /// 0-based index of the stored TF for remove, rename and applySaved. Default 0.
  SoSFInt32 selected;
  /// The name `rename` gives. Default "".
  SoSFString newName;
  /// Output: the last message (model summary, adjustment or refusal).
  SoSFString status;
  /// Tissue name of each primitive of each stored TF, n * p / stride names (may be empty). Default [ ].
  SoMFString primitiveTissues;
  /// Also fit one model per tissue name. Default FALSE.
  SoSFBool perTissue;
  /// Output: the tissues whose model has a component, in order of their first trapezoid.
  SoMFString tissues;
  /// Output: per entry of `tissues`, the variance share of its first component in percent.
  SoMFFloat tissuePercentages;
  /// One value in [0, 1] per entry of `tissues`; a change writes that tissue's trapezoids.
  SoMFFloat tissueSliders;
  /// Output: the per-tissue summary, or why there are no tissue models.
  SoSFString tissueStatus;

  /// The fitted model in double precision (what the output fields hold as floats).
  const shapetf::PcaModel& getModel() const { return model_; }

  /// The per-tissue models (empty with perTissue off or when refused), all tissues including those
  /// without a component.
  const std::vector<shapetf::TissueModel>& getTissueModels() const { return tissueModels_; }
  /// The model behind tissues[index] (NULL when out of range).
  const shapetf::TissueModel* getTissueModel(int index) const;

  /// Stored TF `index` as a parameter vector (empty when out of range or the set is inconsistent).
  std::vector<float> getStoredTF(int index) const;

  /// The stride: 9 when `params` holds an SoTFParams2D, 5 when it holds an SoTFParams1D; otherwise
  /// 5, or 9 when numParamsPerTF is a positive multiple of 9 and not of 5.
  int getParametersPerPrimitive() const;

protected:
  ~SoPCA() override;
  /// Reads the fields, then refits the model and keeps the file's sliders when they fit it.
  SbBool readInstance(SoInput* in, unsigned short flags) override;
  /// Writes the inputs only: the derived output fields are marked default first (a written model
  /// re-reads to the same state, refitted from `data`).
  void writeInstance(SoOutput* out) override;
  /// Copies the fields, then refits the model from the copied stored set.
  void copyContents(const SoFieldContainer* from, SbBool copyConnections) override;

private:
  // Marks the node as writing its own fields (or the connected description) for its lifetime, so
  // that the sensor callbacks those writes cause are not taken as user actions: a callback that
  // runs meanwhile returns at once, and one that Coin deferred (writes made inside a sensor
  // callback) is unscheduled when the outermost Busy ends.
  class Busy {
  public:
    explicit Busy(SoPCA* node) : node_(node) { node_->beginBusy(); }
    ~Busy() { node_->endBusy(); }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

  private:
    SoPCA* node_;
  };

  void beginBusy();
  void endBusy();
  void watchFields();
  static void fieldChanged(void* data, SoSensor* sensor);
  void react(const SoField* field);
  // The description in params, either kind; NULL for none or another node type.
  SoTFParams* connectedDescription() const;
  // The connected description (SoPCADescription.cpp): its parameter vector, ramp flags (one per
  // trapezoid for 1D, isSimple and gradientIsSimple per primitive for 2D), primitive tissue
  // names and every problem that keeps it from being saved. False, with `problems` saying why,
  // when neither kind is connected.
  bool readDescription(std::vector<float>& vec, std::vector<bool>& ramps, std::vector<std::string>& tissueNames,
                       std::vector<std::string>& problems) const;
  // Writes a parameter vector into the connected description in place; false with `error` set
  // when none is connected or it refuses the vector.
  bool writeDescription(const std::vector<float>& vec, std::string& error);
  // The ramp flags of the connected description (empty when none).
  std::vector<bool> descriptionRamps() const;
  // "SoTFParams1D" or "SoTFParams2D" for messages.
  std::string descriptionKind() const;
  // Refits when the description's stride differs from the one the model was fitted with.
  void followStride();
  void refuse(const std::string& message);
  void doSave();
  void doClearAll();
  void doRemove();
  void doRename();
  void doApplySaved();
  void writeOutput();
  /// Refits the model from the stored set and rewrites every output field. Keeps the sliders when
  /// `keepSliders` and they fit the new model, else puts them at the mean's projection.
  void refit(bool keepSliders, bool warnOnProblem);
  void reselect();
  void writeModelFields();
  void writeCoefficients();
  std::string storedSetProblem() const;
  // Per-tissue models (SoPCATissues.cpp).
  void refitTissues(bool keepSliders);
  void writeTissueOutput();
  void appendTissuesOf(const std::vector<std::string>& names, int storedBefore, int trapezoidCount);
  void removeTissuesOf(int index, int storedBefore, int trapezoidCount);

  shapetf::PcaModel model_;
  std::vector<shapetf::TissueModel> tissueModels_;
  std::vector<int> sliderTissues_;      // index into tissueModels_ of each entry of `tissues`
  std::vector<float> appliedTissueSliders_; // the tissueSliders last written or set by a refit
  int busyDepth_ = 0;
  int fittedStride_ = 5; // the stride model_ and tissueModels_ were fitted with
  // One immediate sensor per watched field, and whether it was already scheduled (a pending user
  // change) when the outermost Busy began. Declared after the fields, so destroyed before them.
  std::vector<std::unique_ptr<SoFieldSensor>> sensors_;
  std::vector<bool> scheduledBeforeBusy_;
};
