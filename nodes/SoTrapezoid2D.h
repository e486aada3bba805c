#pragma once
/// \file
/// SoTrapezoid2D: one primitive of a 2D transfer function (value x gradient magnitude, issue 16):
/// an SoTrapezoid over the value axis times a trapezoid over the gradient-magnitude axis.
///
/// (Not the thesis's SoRadTrapezoid2D, which is the 1D primitive, 2D only as a shape in the
/// value-opacity plane; that one is SoTrapezoid here. "2D" in this name is the domain.)
///
/// A data node: it is held in SoTFParams2D::trapezoids, never traversed. It derives from
/// SoTrapezoid, whose fields it keeps unchanged as the value axis (positions normalized to
/// SoTFParams2D::dataRange, height, isSimple, active, colors, useGlobalColors, tissue), so code
/// written for SoTrapezoid reads its value profile. shapetf::Trapezoid2D (core/Trapezoid2D.h)
/// defines opacity and colour exactly: opacity(p, q) = value opacity(p) * gradient shape(q),
/// colour along the value axis only.
///
/// Gradient fields (positions normalized to [0,1] of SoTFParams2D::gradientRange):
///   - gradientLowerLeft, gradientUpperLeft, gradientUpperRight, gradientLowerRight (SoSFFloat):
///     the four edge points of the gradient trapezoid (shape 1 on its plateau, a zero-width slope
///     is a step); valid when 0 <= gradientLowerLeft <= gradientUpperLeft <= gradientUpperRight
///     <= gradientLowerRight <= 1. Defaults 0, 0, 1, 1: the whole gradient range, so a primitive
///     with the defaults is exactly its 1D trapezoid.
///   - gradientIsSimple (SoSFBool): a ramp on the gradient axis; gradientUpperRight and
///     gradientLowerRight sit at 1. Default FALSE.
///
/// Invalid values are not clamped on write: SoLUT2D repairs them (with a warning), and the 2D
/// file readers (SoTFParams2D::readFile(), `shapetf check`) refuse or list them.
///
/// File format / defaults:
/// \code
/// SoTrapezoid2D {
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
///   gradientLowerLeft 0
///   gradientLowerRight 1
///   gradientUpperLeft 0
///   gradientUpperRight 1
///   gradientIsSimple FALSE
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid2D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

/// A 2D primitive: SoTrapezoid's value axis times a gradient trapezoid; see the file description.
class SHAPETF_EXPORT SoTrapezoid2D : public SoTrapezoid {
  SO_NODE_HEADER(SoTrapezoid2D);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoTrapezoid2D();

  /// Gradient lower left point, normalized to the gradient range, in [0,1]. Default 0.
  SoSFFloat gradientLowerLeft;
  /// Gradient lower right point, in [0,1], >= gradientUpperRight. Default 1.
  SoSFFloat gradientLowerRight;
  /// Gradient upper left point (start of the plateau), in [0,1], >= gradientLowerLeft. Default 0.
  SoSFFloat gradientUpperLeft;
  /// Gradient upper right point (end of the plateau), in [0,1], >= gradientUpperLeft. Default 1.
  SoSFFloat gradientUpperRight;
  /// A ramp on the gradient axis (gradientUpperRight = gradientLowerRight = 1). Default FALSE.
  SoSFBool gradientIsSimple;

  /// Both axes as a plain value (colours completed to six as SoTrapezoid documents).
  shapetf::Trapezoid2D toModel2D() const;
  /// Writes every field from `t`; fields whose value is unchanged do not notify.
  void setFromModel2D(const shapetf::Trapezoid2D& t);

protected:
  ~SoTrapezoid2D() override;
};
