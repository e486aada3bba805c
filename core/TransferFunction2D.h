#pragma once
/// \file
/// A whole 2D transfer function (value x gradient magnitude) in plain C++: 2D primitives
/// (core/Trapezoid2D.h), the global colourbar, the data range and the gradient range they are
/// normalized against. SoTFParams2D is its Coin form.
///
/// The gradient range [gradientMin, gradientMax] is in data units per millimetre (HU/mm for CT):
/// the gradient magnitude of central differences in world units. It must be finite with
/// gradientMin < gradientMax (checkGradientRange()).
///
/// The parameter vector has Trapezoid2D::kParameterCount = 9 entries per primitive, primitives
/// in list order:
///   [lowerLeft, lowerRight, upperLeft, upperRight, height,
///    gradientLowerLeft, gradientLowerRight, gradientUpperLeft, gradientUpperRight]
/// i.e. the five of the 1D vector (core/TransferFunction.h), then the four gradient positions in
/// the same order. Flags, colours and tissue names are not part of it.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/ColorBar.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/Trapezoid2D.h>

#include <string>
#include <vector>

namespace shapetf {

/// Default gradient range in HU/mm: 0 to 1000 covers soft-tissue, vessel and most bone edges of
/// CT at about 0.5-1 mm spacing (a 1000 HU step across one voxel of 1 mm gives 500 HU/mm with
/// central differences).
constexpr float kDefaultGradientMin = 0.0f;
constexpr float kDefaultGradientMax = 1000.0f; ///< See kDefaultGradientMin.

/// A 2D transfer function: primitives over value x gradient magnitude, and both axes' ranges.
struct TransferFunction2D {
  std::vector<Trapezoid2D> primitives; ///< In file order; the LUT combines them (alpha = max).
  ColorBar globalColors;               ///< The global colourbar, as in 1D.
  /// Data values at p = 0 and p = 1, in data units (HU for CT). Default: 12-bit CT.
  float dataMin = -1024.0f;
  float dataMax = 3072.0f; ///< See dataMin.
  /// Bits of the data; the LUT has 2^bitsUsed value entries.
  int bitsUsed = 12;
  /// Gradient magnitudes at q = 0 and q = 1, in data units per mm (HU/mm).
  float gradientMin = kDefaultGradientMin;
  float gradientMax = kDefaultGradientMax; ///< See gradientMin.

  /// Gradient magnitude of normalized position q: gradientMin + q * (gradientMax - gradientMin).
  float toGradientValue(float q) const { return gradientMin + q * (gradientMax - gradientMin); }
  /// Normalized position of gradient magnitude g (not clamped).
  float toGradientPosition(float g) const { return (g - gradientMin) / (gradientMax - gradientMin); }
};

/// The lossless 2D form of a 1D TF: every trapezoid with the full gradient range, colourbar, data
/// range and bits as they are, the gradient range given (default kDefaultGradient*). Throws
/// shapetf::Error when the gradient range is not usable (see checkGradientRange()).
SHAPETF_EXPORT TransferFunction2D toTransferFunction2D(const TransferFunction& tf,
                                                       float gradientMin = kDefaultGradientMin,
                                                       float gradientMax = kDefaultGradientMax);

/// The value axis alone: a 1D TF with each primitive's value trapezoid (gradient axes dropped).
SHAPETF_EXPORT TransferFunction valueAxis(const TransferFunction2D& tf);

/// Empty when [min, max] is a usable gradient range; otherwise a sentence naming the values
/// ("gradient range 5 .. 5 is empty", "... is reversed", "... is not finite", "min -1 < 0").
/// A negative minimum is refused: gradient magnitudes are never negative.
SHAPETF_EXPORT std::string checkGradientRange(float min, float max);

/// The parameter vector, 9 * primitives.size() entries in the order above.
SHAPETF_EXPORT std::vector<float> parameterVector(const TransferFunction2D& tf);

/// Writes `params` into the primitives of `tf` (flags and colours stay). Throws shapetf::Error,
/// leaving `tf` untouched, when params.size() != 9 * tf.primitives.size() (the message names both
/// counts, and says when the count fits a 1D vector instead) or an entry is not finite.
SHAPETF_EXPORT void setParameterVector(TransferFunction2D& tf, const std::vector<float>& params);

/// The tissue name of each primitive, in list order (empty strings for unnamed ones).
SHAPETF_EXPORT std::vector<std::string> primitiveTissues(const TransferFunction2D& tf);

} // namespace shapetf
