#pragma once
/// \file
/// SoTrapezoid: one trapezoid or ramp of a transfer function (thesis 4.2.1, SoRadTrapezoid2D).
///
/// A data node: it is held in SoTFParams1D::trapezoids, never traversed. Its fields mirror
/// shapetf::Trapezoid, whose header defines the opacity and colour exactly.
///
/// Fields (positions normalized to [0,1] of SoTFParams1D::dataRange):
///   - lowerLeft, upperLeft, upperRight, lowerRight (SoSFFloat): the four edge points; valid when
///     0 <= lowerLeft <= upperLeft <= upperRight <= lowerRight <= 1. Defaults 0.25, 0.375, 0.625, 0.75.
///   - height (SoSFFloat): opacity of the plateau, in [0,1]. Default 1.
///   - isSimple (SoSFBool): a ramp; its upperRight and lowerRight sit at 1. Default FALSE.
///   - active (SoSFBool): inactive primitives do not enter the LUT. Default TRUE.
///   - colors (SoMFColor): six colours at lowerLeft, the middle of the left slope, upperLeft,
///     upperRight, the middle of the right slope, lowerRight. Default six times white. With fewer
///     than six the last one is repeated (black when empty); extra ones are ignored.
///   - useGlobalColors (SoSFBool): take colours from SoTFParams1D::globalLUT instead. Default FALSE.
///   - tissue (SoSFString): what the primitive shows, e.g. "bone" or "vessels" (lower case by
///     convention; synonyms are resolved by SoTFCommand's vocabulary, not here). A label, not a PCA
///     parameter. Default "" (unnamed), so files written before the field existed read unchanged.
///
/// Invalid values are not clamped on write: the LUT and editors repair them (with a warning), and
/// `shapetf check` lists them.
///
/// File format / defaults:
/// \code
/// SoTrapezoid {
///   lowerLeft 0.25
///   lowerRight 0.75
///   upperLeft 0.375
///   upperRight 0.625
///   height 1
///   isSimple FALSE
///   active TRUE
///   colors [ 1 1 1, 1 1 1, 1 1 1, 1 1 1, 1 1 1, 1 1 1 ]
///   useGlobalColors FALSE
///   tissue ""
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid.h>

#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

/// One primitive of a 1D transfer function as a Coin data node; see the file description.
class SHAPETF_EXPORT SoTrapezoid : public SoNode {
  SO_NODE_HEADER(SoTrapezoid);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it; further calls return at once).
  static void initClass();
  /// A node with the defaults of the File format block (those of shapetf::Trapezoid).
  SoTrapezoid();

  /// Start of the rising slope (opacity 0), normalized position; valid in [0, upperLeft]. Not
  /// clamped. Default 0.25.
  SoSFFloat lowerLeft;
  /// End of the falling slope (opacity 0); valid in [upperRight, 1] (1 for a ramp). Not clamped.
  /// Default 0.75.
  SoSFFloat lowerRight;
  /// Start of the plateau; valid in [lowerLeft, upperRight]. Not clamped. Default 0.375.
  SoSFFloat upperLeft;
  /// End of the plateau; valid in [upperLeft, lowerRight] (1 for a ramp). Not clamped. Default
  /// 0.625.
  SoSFFloat upperRight;
  /// Opacity of the plateau (per unit distance, as the LUT's), valid in [0, 1]. Not clamped.
  /// Default 1.
  SoSFFloat height;
  /// TRUE: a ramp, valid only with upperRight = lowerRight = 1. Default FALSE.
  SoSFBool isSimple;
  /// FALSE: the primitive does not enter the LUT (it stays in the description and the parameter
  /// vector). Default TRUE.
  SoSFBool active;
  /// Six colours (RGB in [0, 1]) at lowerLeft, the middle of the left slope, upperLeft,
  /// upperRight, the middle of the right slope and lowerRight. Fewer: the last one repeats (black
  /// when empty); more: the extra ones are ignored. Default six times white.
  SoMFColor colors;
  /// TRUE: the colour comes from SoTFParams1D::globalLUT instead of `colors`. Default FALSE.
  SoSFBool useGlobalColors;
  /// What the primitive shows ("bone", "vessels"); a label, not a PCA parameter. Default "".
  SoSFString tissue;

  /// The fields as a plain value (colours completed to six as documented above; values copied as
  /// they are, invalid ones included).
  shapetf::Trapezoid toModel() const;
  /// Writes every field from `t`; fields whose value is unchanged (exact comparison, so a NaN
  /// always counts as changed) do not notify. `colors` is written as exactly six entries when any
  /// differs or its count is not six.
  void setFromModel(const shapetf::Trapezoid& t);

protected:
  /// Nodes are reference-counted: unref() destroys them.
  ~SoTrapezoid() override;
};
