#pragma once
/// \file
/// The thesis's restrictions (4.2.1) on a trapezoid, as plain functions for draggers, the PCA
/// output and file readers.
///
/// A trapezoid is valid when every position and the height are finite and
///   0 <= lowerLeft <= upperLeft <= upperRight <= lowerRight <= 1,   0 <= height <= 1,
/// and, for a ramp (isSimple), upperRight == lowerRight == 1.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid.h>

#include <string>
#include <vector>

namespace shapetf {

/// One broken restriction: the field it concerns (lowerLeft, upperLeft, upperRight, lowerRight,
/// height) and a sentence that gives the values.
struct Violation {
  std::string field;   ///< lowerLeft, upperLeft, upperRight, lowerRight or height
  std::string message; ///< the broken restriction, with the values
};

/// Every broken restriction of `t`, in field order; empty when `t` is valid.
SHAPETF_EXPORT std::vector<Violation> checkTrapezoid(const Trapezoid& t);

/// True when `t` breaks no restriction.
inline bool isValid(const Trapezoid& t) { return checkTrapezoid(t).empty(); }

/// The valid trapezoid nearest to `t` in the Euclidean norm of the four positions, with the height
/// clamped to [0,1]. Positions are projected onto the ordered set (an isotonic regression, then
/// clamped to [0,1]); a ramp's right points are set to 1 first. A non-finite position takes the
/// value of its nearest finite neighbour in edge order (0.5 when none is finite), a non-finite
/// height becomes 0. Colours and flags are kept. A valid trapezoid is returned unchanged.
SHAPETF_EXPORT Trapezoid repairTrapezoid(const Trapezoid& t);

/// One line naming all violations, for warnings ("upperLeft 0.6 > upperRight 0.5; height 1.2 > 1").
SHAPETF_EXPORT std::string describeViolations(const std::vector<Violation>& violations);

} // namespace shapetf
