#pragma once
/// \file
/// SoTFParams: the abstract base of the parametric transfer-function descriptions SoTFParams1D
/// (trapezoids over the data value) and SoTFParams2D (primitives over value x gradient
/// magnitude). Code that handles "a description" (SoPCA, SoTFEditorGUI, the app) holds an
/// SoTFParams and asks it, through the virtual functions below, for what differs between the two:
/// the stride of the parameter vector, the 2D model, a 1D TF applied to it, its file check.
///
/// An abstract node: it cannot be created or read from a file; the file format of each node is
/// that of SoTFParams1D or SoTFParams2D. The fields below are theirs, declared once here and
/// written first, in this order, by both.
///
/// Fields:
///   - trapezoids (SoMFNode): the primitives, in order: SoTrapezoid nodes (SoTFParams1D) or
///     SoTrapezoid2D nodes (SoTFParams2D). Entries of another type are skipped by every reader of
///     the description, with a warning. Default empty.
///   - globalLUT (SoSFNode): an SoGlobalLUT, the global colourbar over the value axis; NULL means
///     none (black where a colour is taken from it). Default NULL.
///   - dataRange (SoSFVec2f): data values at normalized value positions 0 and 1, in data units (HU
///     for CT). Must be finite with min < max. Default -1024 3072, the span of 12-bit CT.
///   - bitsUsed (SoSFInt32): bits of the data, in [1, 16]; LUTs made from the description have
///     2^bitsUsed value entries. Default 12.
///   - units (SoSFEnum Units): how editors show values: HOUNSFIELD (data units), NORMALIZED (0..1)
///     or SCALAR (0 .. 2^bitsUsed - 1). Default HOUNSFIELD.
///
/// An unusable globalLUT (another node type), dataRange (not finite, empty or reversed) or
/// bitsUsed (outside [1, 16]) is named in the problems of toModel2D() and replaced by the default;
/// nothing is clamped silently.
///
/// File format / defaults (the shared part of both nodes' files):
/// \code
///   trapezoids [ ]
///   globalLUT NULL
///   dataRange -1024 3072
///   bitsUsed 12
///   units HOUNSFIELD
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/ColorBar.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <Inventor/fields/SoMFNode.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/fields/SoSFVec2f.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <string>
#include <vector>

class SoTrapezoid;

/// The abstract base of SoTFParams1D and SoTFParams2D; see the file description.
class SHAPETF_EXPORT SoTFParams : public SoNode {
  SO_NODE_ABSTRACT_HEADER(SoTFParams);

public:
  /// How editors show values: data units (HU), normalized 0..1, or scalars 0 .. 2^bitsUsed - 1.
  enum Units { HOUNSFIELD, NORMALIZED, SCALAR };

  /// Registers the abstract class with Coin (SoTFParams1D::initClass() and
  /// SoTFParams2D::initClass() call it first; further calls return at once).
  static void initClass();

  /// The primitives in order (SoTrapezoid or SoTrapezoid2D, by the node); others are skipped with a warning. Default empty.
  SoMFNode trapezoids;
  /// An SoGlobalLUT, the colourbar along the value axis; NULL means none (black). Default NULL.
  SoSFNode globalLUT;
  /// Data values (HU for CT) at normalized value positions 0 and 1; finite, min < max. Default -1024 3072.
  SoSFVec2f dataRange;
  /// Bits of the data, in [1, 16]; LUTs from the description have 2^bitsUsed value entries. Default 12.
  SoSFInt32 bitsUsed;
  /// How editors show values (Units). Default HOUNSFIELD.
  SoSFEnum units;

  /// Entries of the parameter vector per primitive: 5 (SoTFParams1D) or 9 (SoTFParams2D).
  virtual int getParametersPerPrimitive() const = 0;
  /// Number of entries in `trapezoids` that are primitives of this node's kind.
  virtual int getNumTrapezoids() const = 0;
  /// The i-th primitive (entries of other types are not counted), NULL when out of range.
  virtual SoTrapezoid* getTrapezoid(int index) const = 0;
  /// The parameter vector, getParametersPerPrimitive() entries per primitive in list order.
  virtual std::vector<float> getParameterVector() const = 0;
  /// Writes a parameter vector into the primitives in place. Refuses, changing nothing and
  /// returning false with a message naming the node in `error`, when the length is not
  /// getParametersPerPrimitive() * getNumTrapezoids() or an entry is not finite.
  virtual bool setParameterVector(const std::vector<float>& params, std::string* error = nullptr) = 0;
  /// One flag per ramp of the parameter vector, primitives in order: SoTrapezoid::isSimple (1D);
  /// isSimple, then SoTrapezoid2D::gradientIsSimple (2D).
  virtual std::vector<bool> getRampFlags() const = 0;

  /// The description as a 2D model, exactly as stored: a 2D description as it is, a 1D one in its
  /// lossless 2D form (each trapezoid over the whole default gradient range,
  /// shapetf::toTransferFunction2D()). Unusable entries add a sentence each to `problems`
  /// (naming the node, field and value) and are skipped or replaced by the default.
  virtual shapetf::TransferFunction2D toModel2D(std::vector<std::string>* problems = nullptr) const = 0;
  /// Makes the fields equal to `tf`; a 1D description takes the value axis (shapetf::valueAxis()).
  /// Primitive nodes are edited in place when the count matches (their sensors stay attached).
  virtual void setFromModel2D(const shapetf::TransferFunction2D& tf) = 0;
  /// Makes the description equal to the 1D TF `tf` (a preset, an import): a 1D description as
  /// SoTFParams1D::setFromModel(); a 2D one takes its lossless 2D form over its own gradientRange,
  /// as `shapetf convert --to 2d` makes it (every primitive over the whole gradient axis).
  virtual void setFromModel1D(const shapetf::TransferFunction& tf) = 0;
  /// The value axis as a 1D TF (shapetf::valueAxis() of toModel2D()): lossless for a 1D
  /// description; a 2D one loses its gradient axes (getNumGradientRestricted() counts those that
  /// are not the whole gradient range).
  shapetf::TransferFunction toModel1D(std::vector<std::string>* problems = nullptr) const;
  /// The number of primitives whose gradient trapezoid is not the whole axis (0 0 1 1), i.e. that
  /// toModel1D() changes; always 0 for a 1D description.
  int getNumGradientRestricted() const;
  /// The number of primitives that break the editing restrictions (core/TrapezoidValidity.h,
  /// core/Trapezoid2D.h for both axes).
  int getNumInvalidPrimitives() const;

  /// Every problem of toModel2D(), of the colourbar (shapetf::checkColorBar()) and every broken
  /// restriction of each primitive, one sentence each, naming the node, the trapezoids index and
  /// the field; empty when the description is usable as it is.
  virtual std::vector<std::string> check() const = 0;

  /// Makes this description's values those of `source` (another description of either kind):
  /// primitives, colourbar, dataRange, bitsUsed and units (2D: also gradientRange and
  /// gradientUnits from a 2D source). Into a 1D description a 2D source gives its value axis;
  /// into a 2D one a 1D source gives its 2D form over this node's gradientRange. The unit fields
  /// are written only where they differ (a sensor on them sees no change otherwise).
  virtual void copyValuesFrom(const SoTFParams& source) = 0;

  /// Reads the first description of `type` (SoTFParams1D or SoTFParams2D, or a type derived from
  /// them) in the .iv file `path` and returns it referenced (unref it when done). Returns NULL with
  /// `error` set ("FILE: ...") when the file does not read (Coin's message with the line), holds
  /// none of that type (a description of the other kind is named), or check() finds a problem
  /// (all of them are listed).
  static SoTFParams* readFile(const std::string& path, SoType type, std::string* error);
  /// readFile() of this node's own type, then copyValuesFrom() what it read; on any error returns
  /// false and this description is left exactly as it was.
  bool loadFile(const std::string& path, std::string* error);

protected:
  /// Adds the shared fields with their defaults and registers Units by name.
  SoTFParams();
  ~SoTFParams() override;

  /// A phrase naming this node's kind for messages about a file of the other kind (SoTFParams1D:
  /// "a 1D TF: `shapetf convert --to 2d` makes a 2D one").
  virtual std::string describeKind() const = 0;

  /// Reads globalLUT, dataRange and bitsUsed into the arguments; an unusable value keeps the
  /// argument's value (the model's default) and adds a sentence naming the field to `problems`.
  void readSharedFields(shapetf::ColorBar& colors, float& dataMin, float& dataMax, int& bits,
                        std::vector<std::string>* problems) const;
  /// Writes globalLUT (removed for an empty colourbar, an SoGlobalLUT made where there is none),
  /// dataRange and bitsUsed, touching only the fields whose value changes.
  void writeSharedFields(const shapetf::ColorBar& colors, float dataMin, float dataMax, int bits);
};
