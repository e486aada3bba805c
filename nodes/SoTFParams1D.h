#pragma once
/// \file
/// SoTFParams1D: the parametric description of a 1D transfer function (thesis 4.1.2, 4.2.1,
/// SoRadTFEParams1D). Editors, SoLUT1D and SoPCA all hold the same instance in an SoSFNode field
/// and edit it in place, so that a change by one reaches the others through Coin notification.
///
/// Fields:
///   - trapezoids (SoMFNode): SoTrapezoid nodes, in order. Entries of another type are skipped by
///     every reader of the description, with a warning. Default empty.
///   - globalLUT (SoSFNode): an SoGlobalLUT, the global colourbar; NULL means none (black where a
///     colour is taken from it). Default NULL.
///   - dataRange (SoSFVec2f): data values at normalized positions 0 and 1, in data units (HU for
///     CT). Default -1024 3072, the span of 12-bit CT, so p maps to HU = -1024 + p * 4096 (thesis
///     7.2). Must be finite with min < max.
///   - bitsUsed (SoSFInt32): bits of the data, in [1, 16]; LUTs made from this description have
///     2^bitsUsed entries. Default 12.
///   - units (SoSFEnum Units): how editors show values: HOUNSFIELD (data units), NORMALIZED (0..1)
///     or SCALAR (0 .. 2^bitsUsed - 1). Default HOUNSFIELD.
///
/// The parameter vector has five entries per trapezoid, [lowerLeft, lowerRight, upperLeft,
/// upperRight, height], trapezoids in list order (thesis 7.2).
///
/// File format / defaults:
/// \code
/// SoTFParams1D {
///   trapezoids [ ]
///   globalLUT NULL
///   dataRange -1024 3072
///   bitsUsed 12
///   units HOUNSFIELD
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/nodes/SoTFParams.h>

#include <string>
#include <vector>

class SoTrapezoid;

/// A 1D transfer-function description: trapezoids and a global colourbar; see the file description.
class SHAPETF_EXPORT SoTFParams1D : public SoTFParams {
  SO_NODE_HEADER(SoTFParams1D);

public:
  /// Registers the class with Coin, and SoTFParams first (ShapeTF::init() calls it).
  static void initClass();
  SoTFParams1D();

  // The fields trapezoids, globalLUT, dataRange, bitsUsed and units are SoTFParams's.

  /// Number of entries in `trapezoids` that are SoTrapezoid nodes.
  int getNumTrapezoids() const override;
  /// The i-th SoTrapezoid (entries of other types are not counted), NULL when out of range.
  SoTrapezoid* getTrapezoid(int index) const override;

  /// The description as a plain value, exactly as stored (invalid trapezoids are not repaired).
  /// Each entry that cannot be used (a non-SoTrapezoid in the list, a globalLUT of another type,
  /// a non-finite or empty dataRange, bitsUsed outside [1,16]) adds a sentence to `problems`;
  /// such entries are skipped, an unusable dataRange or bitsUsed falls back to the default.
  shapetf::TransferFunction toModel(std::vector<std::string>* problems = nullptr) const;

  /// Makes the fields equal to `tf`. SoTrapezoid nodes already in the list are edited in place
  /// when the count matches (so that sensors on them stay attached), otherwise the list is rebuilt.
  void setFromModel(const shapetf::TransferFunction& tf);

  /// 5, the entries per trapezoid of the parameter vector.
  int getParametersPerPrimitive() const override;
  /// The parameter vector (see above).
  std::vector<float> getParameterVector() const override;
  /// Writes a parameter vector into the trapezoids in place. Refuses, changing nothing and
  /// returning false with a message in `error`, when the length is not 5 * getNumTrapezoids()
  /// or an entry is not finite.
  bool setParameterVector(const std::vector<float>& params, std::string* error = nullptr) override;
  /// SoTrapezoid::isSimple of each trapezoid.
  std::vector<bool> getRampFlags() const override;

  /// toModel() in its lossless 2D form (shapetf::toTransferFunction2D(), default gradient range).
  shapetf::TransferFunction2D toModel2D(std::vector<std::string>* problems = nullptr) const override;
  /// setFromModel() of the value axis of `tf`.
  void setFromModel2D(const shapetf::TransferFunction2D& tf) override;
  /// setFromModel().
  void setFromModel1D(const shapetf::TransferFunction& tf) override;
  /// Every problem of toModel(), of the colourbar and every broken restriction of each trapezoid
  /// ("SoTFParams1D.trapezoids[1] upperRight: upperLeft 0.6 > upperRight 0.4"); empty when usable.
  std::vector<std::string> check() const override;
  /// The value axis of `source`, its colourbar, ranges and units.
  void copyValuesFrom(const SoTFParams& source) override;

protected:
  ~SoTFParams1D() override;
  /// "a 1D TF: `shapetf convert --to 2d` makes a 2D one".
  std::string describeKind() const override;
};
