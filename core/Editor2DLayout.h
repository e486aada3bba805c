#pragma once
/// \file
/// Where SoTransferEditor draws the 2D plane of a 2D transfer function (value x gradient
/// magnitude, issue 16), in the same world units as core/EditorLayout.h: the plane lies above the
/// 1D view, x in [0, 1] is the same visible value window (EditorView: zoom and scroll act on
/// both), y from kPlaneBottom (gradient position q = 0) to kPlaneTop (q = 1). The gradient axis
/// has its own ticks on the left. With a 1D description nothing of this is drawn and the camera
/// shows the 1D rectangle of core/EditorLayout.h alone.
///
/// Also the plain geometry of the plane: a primitive's footprint, the log-grey backdrop of the
/// joint histogram, and the 1D profile the lower view shows (the 2D TF along the value axis at
/// the selected primitive's gradient band).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <cstdint>
#include <vector>

namespace shapetf::layout {

/// Bottom of the 2D plane (gradient position 0), world units.
constexpr float kPlaneBottom = 0.66f;
/// Top of the 2D plane (gradient position 1), world units.
constexpr float kPlaneTop = 1.16f;
/// Top of the rectangle the camera shows with a 2D description (the bottom, left and right stay
/// those of core/EditorLayout.h).
constexpr float kView2DTop = 1.24f;

/// World y of normalized gradient position q.
constexpr float planeY(float q) { return kPlaneBottom + q * (kPlaneTop - kPlaneBottom); }
/// Normalized gradient position of world y (inverse of planeY(), not clamped).
constexpr float planeQ(float y) { return (y - kPlaneBottom) / (kPlaneTop - kPlaneBottom); }

} // namespace shapetf::layout

namespace shapetf {

/// An axis-aligned rectangle in editor world units.
struct PlaneRect {
  float x0 = 0.0f; ///< left
  float x1 = 0.0f; ///< right
  float y0 = 0.0f; ///< bottom
  float y1 = 0.0f; ///< top
};

/// The footprint of a 2D primitive in the plane: the outer rectangle (lowerLeft..lowerRight x
/// gradientLowerLeft..gradientLowerRight, where its opacity is above 0) and the inner one
/// (upperLeft..upperRight x gradientUpperLeft..gradientUpperRight, where both shapes are 1), at
/// view x (outside [0, 1] where not visible).
struct Footprint {
  PlaneRect outer; ///< the support of the primitive
  PlaneRect inner; ///< both plateaus
};

/// Footprint of `t` in `view`.
SHAPETF_EXPORT Footprint footprint(const Trapezoid2D& t, const EditorView& view);

/// Normalized gradient position of the middle of the primitive's gradient plateau: where the
/// 1D profile is taken when it is selected.
SHAPETF_EXPORT float gradientBandCentre(const Trapezoid2D& t);

/// The 1D profile of `tf` at gradient position q: each primitive's value trapezoid with its
/// height times its gradient shape s(q) (core/Trapezoid2D.h), so that sampleLut() of it is the row
/// q of the 2D LUT (same combination rule). Colours, flags and ranges as in valueAxis().
SHAPETF_EXPORT TransferFunction profileAtGradient(const TransferFunction2D& tf, float q);

/// The backdrop image of a joint histogram: `valueBins` x `gradientBins` grey levels (row g is
/// gradient bin g, index g * valueBins + v as the histogram), grey = 255 * log(1 + c) /
/// log(1 + max c), so that sparse bins stay visible beside the dominant air and soft-tissue
/// peaks. Non-finite or negative counts count as 0. Empty when the sizes are not positive, the
/// count of entries is not valueBins * gradientBins, or every count is 0.
SHAPETF_EXPORT std::vector<std::uint8_t> jointHistogramGrey(const std::vector<float>& counts, int valueBins,
                                                            int gradientBins);

} // namespace shapetf
