#pragma once
/// \file
/// A whole 1D transfer function in plain C++: the trapezoids and ramps, the global colourbar and
/// the data range they are normalized against. SoTFParams1D is its Coin form.
///
/// The parameter vector (thesis 6.2, 7.2) has five numbers per trapezoid, in list order:
/// [lowerLeft, lowerRight, upperLeft, upperRight, height]. Flags, colours and tissue names are not
/// part of it.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/ColorBar.h>
#include <ShapeTF/core/Trapezoid.h>

#include <string>
#include <vector>

namespace shapetf {

struct TransferFunction {
  std::vector<Trapezoid> trapezoids;
  ColorBar globalColors;
  /// Data values at p = 0 and p = 1, in data units (HU for CT). Default: 12-bit CT.
  float dataMin = -1024.0f;
  float dataMax = 3072.0f;
  /// Bits of the data; the LUT has 2^bitsUsed entries.
  int bitsUsed = 12;

  /// Data value of normalized position p: dataMin + p * (dataMax - dataMin).
  float toDataValue(float p) const { return dataMin + p * (dataMax - dataMin); }
  /// Normalized position of data value v (inverse of toDataValue; p is not clamped).
  float toPosition(float v) const { return (v - dataMin) / (dataMax - dataMin); }
};

/// The parameter vector, 5 * trapezoids.size() entries.
SHAPETF_EXPORT std::vector<float> parameterVector(const TransferFunction& tf);

/// Writes `params` into the trapezoids of `tf` (flags and colours stay). Throws shapetf::Error,
/// leaving `tf` untouched, when params.size() != 5 * tf.trapezoids.size() or an entry is not finite.
SHAPETF_EXPORT void setParameterVector(TransferFunction& tf, const std::vector<float>& params);

/// The distinct non-empty tissue names of `tf`'s trapezoids, in order of first appearance.
SHAPETF_EXPORT std::vector<std::string> tissueNames(const TransferFunction& tf);

/// The tissue name of each trapezoid, in list order (empty strings for unnamed ones).
SHAPETF_EXPORT std::vector<std::string> trapezoidTissues(const TransferFunction& tf);

/// Indices of the trapezoids named `tissue` (none for an empty name).
SHAPETF_EXPORT std::vector<int> trapezoidsOfTissue(const TransferFunction& tf, const std::string& tissue);

} // namespace shapetf
