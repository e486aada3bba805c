#pragma once
/// \file
/// A TransferFunction as points of piecewise-linear functions, the form VTK, Slicer and ParaView
/// store: the exact breakpoints of the opacity and a simplified polyline of the colours.
///
/// opacityBreakpoints(tf): the LUT opacity (the maximum over active primitives, core/LutSampler.h)
/// is piecewise linear in p. Its points are every primitive's four edges, p = 0 and p = 1, and
/// every crossing of two primitives' slopes between two such edges; linear interpolation between
/// the returned points equals the maximum everywhere on [0,1], up to double rounding. Collinear
/// points are dropped. A step (a zero-width slope) becomes two points: the value itself at the
/// edge and the value on the far side half a float step away (never at the same position, which
/// vtkPiecewiseFunction would merge), so that no float LUT position lies between them and every
/// entry of the LUT is reproduced. Positions are normalized, ascending, in [0,1].
///
/// colorPolyline(lut, tolerance): the fewest of the LUT's own entries (greedy, left to right) such
/// that linear interpolation between them is within `tolerance` of every entry's colour in each
/// channel. The first and the last entry are always kept. Positions are entry / size.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TransferFunction.h>

#include <vector>

namespace shapetf {

/// A point of the piecewise-linear opacity.
struct OpacityBreakpoint {
  double p = 0.0;     ///< normalized position in [0, 1]
  double alpha = 0.0; ///< the LUT opacity there
};

/// A point of the colour polyline.
struct ColorBreakpoint {
  double p = 0.0; ///< normalized position entry / size
  Rgb color;      ///< the LUT entry's colour
};

/// The exact breakpoints of the LUT opacity of `tf` (see the file description), ascending in p.
SHAPETF_EXPORT std::vector<OpacityBreakpoint> opacityBreakpoints(const TransferFunction& tf);

/// The fewest entries of `lut` whose linear interpolation is within `tolerance` of every entry's
/// colour in each channel (see the file description). Throws shapetf::Error for an empty LUT or a tolerance that is not a finite number >= 0.
SHAPETF_EXPORT std::vector<ColorBreakpoint> colorPolyline(const Lut& lut, double tolerance);

} // namespace shapetf
