#pragma once
/// \file
/// SoTFParams2D: the parametric description of a 2D transfer function over value x gradient
/// magnitude (issue 16; thesis 8.3), named after SoTFParams1D, whose fields it repeats for the
/// value axis. Editors, SoLUT2D and (later) SoPCA hold the same instance in an SoSFNode field and
/// edit it in place.
///
/// Fields:
///   - trapezoids (SoMFNode): SoTrapezoid2D nodes, in order. Entries of another type (including a
///     plain SoTrapezoid) are skipped by every reader of the description, with a warning, and
///     make readFile() refuse the file. Default empty.
///   - globalLUT (SoSFNode): an SoGlobalLUT, the global colourbar over the value axis; NULL means
///     none (black where a colour is taken from it). Default NULL.
///   - dataRange (SoSFVec2f): data values at normalized value positions 0 and 1, in data units
///     (HU for CT); finite with min < max. Default -1024 3072 (12-bit CT).
///   - bitsUsed (SoSFInt32): bits of the data, in [1, 16]; the 2D LUT has 2^bitsUsed value
///     entries. Default 12.
///   - units (SoSFEnum Units): how editors show values: HOUNSFIELD (data units), NORMALIZED (0..1)
///     or SCALAR (0 .. 2^bitsUsed - 1). Default HOUNSFIELD.
///   - gradientRange (SoSFVec2f): gradient magnitudes at normalized gradient positions 0 and 1, in
///     data units per millimetre (HU/mm for CT: central differences in world units); finite, with
///     0 <= min < max. Default 0 1000. Connect SoLut.gradientRange to it, so that the renderer
///     maps gradient magnitudes to the table's rows with the same range.
///   - gradientUnits (SoSFEnum GradientUnits): how editors show gradient magnitudes:
///     HOUNSFIELD_PER_MM (data units per mm) or NORMALIZED_GRADIENT (0..1; named apart from
///     Units::NORMALIZED, which shares the class scope). Default HOUNSFIELD_PER_MM.
///
/// Where a field is unusable (a trapezoids entry of another type, a non-finite, empty or reversed
/// dataRange or gradientRange, bitsUsed outside [1, 16]) toModel() skips it or falls back to the
/// default, naming it in `problems`; nothing is clamped silently.
///
/// The parameter vector has nine entries per primitive, primitives in list order:
/// [lowerLeft, lowerRight, upperLeft, upperRight, height, gradientLowerLeft, gradientLowerRight,
/// gradientUpperLeft, gradientUpperRight] (core/TransferFunction2D.h).
///
/// File format / defaults:
/// \code
/// SoTFParams2D {
///   trapezoids [ ]
///   globalLUT NULL
///   dataRange -1024 3072
///   bitsUsed 12
///   units HOUNSFIELD
///   gradientRange 0 1000
///   gradientUnits HOUNSFIELD_PER_MM
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/nodes/SoTFParams.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFVec2f.h>

#include <string>
#include <vector>

/// A 2D transfer-function description: 2D primitives, a colourbar, value and gradient ranges.
class SHAPETF_EXPORT SoTFParams2D : public SoTFParams {
  SO_NODE_HEADER(SoTFParams2D);

public:
  /// How editors show gradient magnitudes: data units per mm (HU/mm), or normalized 0..1.
  enum GradientUnits { HOUNSFIELD_PER_MM, NORMALIZED_GRADIENT };

  /// Registers the class with Coin, and SoTFParams first (ShapeTF::init() calls it).
  static void initClass();
  SoTFParams2D();

  // The fields trapezoids, globalLUT, dataRange, bitsUsed and units are SoTFParams's.

  /// Gradient magnitudes (HU/mm) at normalized gradient positions 0 and 1; finite, 0 <= min < max. Default 0 1000.
  SoSFVec2f gradientRange;
  /// How editors show gradient magnitudes (GradientUnits). Default HOUNSFIELD_PER_MM.
  SoSFEnum gradientUnits;

  /// Number of entries in `trapezoids` that are SoTrapezoid2D nodes.
  int getNumTrapezoids() const override;
  /// The i-th SoTrapezoid2D (entries of other types are not counted), NULL when out of range.
  SoTrapezoid2D* getTrapezoid(int index) const override;

  /// The description as a plain value, exactly as stored (invalid primitives are not repaired).
  /// Each unusable entry adds a sentence naming the field and value to `problems`; such entries
  /// are skipped, an unusable range or bitsUsed falls back to its default.
  shapetf::TransferFunction2D toModel(std::vector<std::string>* problems = nullptr) const;

  /// Makes the fields equal to `tf`. SoTrapezoid2D nodes already in the list are edited in place
  /// when the count matches (sensors on them stay attached), otherwise the list is rebuilt.
  void setFromModel(const shapetf::TransferFunction2D& tf);

  /// Every problem of toModel(), of the colourbar (shapetf::checkColorBar()) and every broken
  /// restriction of each primitive on each axis, one sentence each ("trapezoids[1]
  /// gradientUpperRight: gradientUpperLeft 0.6 > gradientUpperRight 0.4"); empty when the
  /// description is usable as it is.
  std::vector<std::string> check() const override;

  /// 9, the entries per primitive of the parameter vector.
  int getParametersPerPrimitive() const override;
  /// The parameter vector (see above).
  std::vector<float> getParameterVector() const override;
  /// Writes a parameter vector into the primitives in place. Refuses, changing nothing and
  /// returning false with a message in `error`, when the length is not 9 * getNumTrapezoids()
  /// or an entry is not finite.
  bool setParameterVector(const std::vector<float>& params, std::string* error = nullptr) override;
  /// isSimple, then gradientIsSimple of each primitive.
  std::vector<bool> getRampFlags() const override;

  /// toModel().
  shapetf::TransferFunction2D toModel2D(std::vector<std::string>* problems = nullptr) const override;
  /// setFromModel().
  void setFromModel2D(const shapetf::TransferFunction2D& tf) override;
  /// setFromModel() of shapetf::toTransferFunction2D(tf) over this node's gradientRange (the
  /// default range when gradientRange is unusable); gradientRange itself is not changed.
  void setFromModel1D(const shapetf::TransferFunction& tf) override;
  /// A 2D source as it is (with gradientRange and gradientUnits), a 1D one as setFromModel1D()
  /// of it; the colourbar, ranges and units in both cases.
  void copyValuesFrom(const SoTFParams& source) override;

  /// SoTFParams::readFile() for SoTFParams2D: the first SoTFParams2D of `path`, referenced,
  /// or NULL with `error` set (a 1D file is named as such, with the command that converts it).
  static SoTFParams2D* readFile(const std::string& path, std::string* error);

protected:
  ~SoTFParams2D() override;
  /// "a 2D TF".
  std::string describeKind() const override;
};
