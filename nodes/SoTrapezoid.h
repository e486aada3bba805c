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

class SHAPETF_EXPORT SoTrapezoid : public SoNode {
  SO_NODE_HEADER(SoTrapezoid);

public:
  static void initClass();
  SoTrapezoid();

  SoSFFloat lowerLeft;
  SoSFFloat lowerRight;
  SoSFFloat upperLeft;
  SoSFFloat upperRight;
  SoSFFloat height;
  SoSFBool isSimple;
  SoSFBool active;
  SoMFColor colors;
  SoSFBool useGlobalColors;
  SoSFString tissue;

  /// The fields as a plain value (colours completed to six as documented above).
  shapetf::Trapezoid toModel() const;
  /// Writes every field from `t`; fields whose value is unchanged do not notify.
  void setFromModel(const shapetf::Trapezoid& t);

protected:
  ~SoTrapezoid() override;
};
