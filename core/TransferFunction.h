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

/// A 1D transfer function as a plain value. The type checks nothing; dataMin < dataMax (both
/// finite) and bitsUsed in [1, 16] are what the samplers and exporters expect.
struct TransferFunction {
  /// The primitives in file order; the LUT takes the largest opacity of the active ones at each
  /// entry (core/LutSampler.h). Default none.
  std::vector<Trapezoid> trapezoids;
  /// The global colourbar, used by primitives with useGlobalColors. Default empty.
  ColorBar globalColors;
  /// Data values at p = 0 and p = 1, in data units (HU for CT). Default: 12-bit CT.
  float dataMin = -1024.0f;
  float dataMax = 3072.0f; ///< See dataMin.
  /// Bits of the data; the LUT has 2^bitsUsed entries. Default 12.
  int bitsUsed = 12;

  /// Data value of normalized position p: dataMin + p * (dataMax - dataMin).
  float toDataValue(float p) const { return dataMin + p * (dataMax - dataMin); }
  /// Normalized position of data value v (inverse of toDataValue; p is not clamped).
  float toPosition(float v) const { return (v - dataMin) / (dataMax - dataMin); }
};

/// The parameter vector, 5 * trapezoids.size() entries in the order above (inactive trapezoids
/// included).
SHAPETF_EXPORT std::vector<float> parameterVector(const TransferFunction& tf);

/// Writes `params` into the trapezoids of `tf` (flags and colours stay). Throws shapetf::Error,
/// leaving `tf` untouched, when params.size() != 5 * tf.trapezoids.size() ("parameter vector has N
/// entries, the transfer function with T trapezoids needs 5T") or an entry is not finite ("parameter
/// vector entry i is not a finite number"). The values are written as they are: no clamping and no
/// validity check (core/TrapezoidValidity.h).
SHAPETF_EXPORT void setParameterVector(TransferFunction& tf, const std::vector<float>& params);

/// The distinct non-empty tissue names of `tf`'s trapezoids, in order of first appearance.
SHAPETF_EXPORT std::vector<std::string> tissueNames(const TransferFunction& tf);

/// The tissue name of each trapezoid, in list order (empty strings for unnamed ones).
SHAPETF_EXPORT std::vector<std::string> trapezoidTissues(const TransferFunction& tf);

/// Indices of the trapezoids named `tissue` (none for an empty name).
SHAPETF_EXPORT std::vector<int> trapezoidsOfTissue(const TransferFunction& tf, const std::string& tissue);

} // namespace shapetf
