#pragma once
/// \file
/// Where SoTransferEditor draws each element, in its own 2D world units (the camera it contains
/// looks at this rectangle). x in [0,1] is the visible data window (EditorView), opacity h is drawn
/// at y = h * kCurveHeight; the colourbars, the scroll bar and the zoom slider lie below y = 0.
/// Plain numbers, shared by the editor, its tests and scripts that position clicks or read pixels.

namespace shapetf::layout {

/// World height of opacity 1: opacity h is drawn at y = h * kCurveHeight.
constexpr float kCurveHeight = 0.5f;

// Data-axis tick marks (the labels under them are placed in pixels, see kLabel* below).
constexpr float kTickLength = 0.012f; ///< World length of a data-axis tick.

// Colourbars, each [bottom, top]: (A) the selected primitive's colours, (B) the LUT, (C) the
// global colourbar; triangle draggers hang under (C) from its bottom edge.
constexpr float kBarABottom = -0.105f; ///< Bottom of colourbar A (the selected primitive's colours).
constexpr float kBarATop = -0.07f;     ///< Top of colourbar A.
constexpr float kBarBBottom = -0.155f; ///< Bottom of colourbar B (the LUT).
constexpr float kBarBTop = -0.115f;    ///< Top of colourbar B.
constexpr float kBarCBottom = -0.205f; ///< Bottom of colourbar C (the global colourbar).
constexpr float kBarCTop = -0.165f;    ///< Top of colourbar C.
constexpr float kTriangleDepth = 0.03f; ///< How far a colour-position triangle hangs below colourbar C.

// Scroll bar track and zoom slider track (x ranges; both at the same height).
constexpr float kScrollTrackLeft = 0.0f;   ///< Left end of the scroll bar's track.
constexpr float kScrollTrackRight = 0.70f; ///< Right end of the scroll bar's track.
constexpr float kSliderBottom = -0.29f;    ///< Bottom of the scroll bar and the zoom slider.
constexpr float kSliderTop = -0.26f;       ///< Top of the scroll bar and the zoom slider.
constexpr float kZoomTrackLeft = 0.84f;    ///< Left end of the zoom slider's track (zoom kMinZoom).
constexpr float kZoomTrackRight = 1.0f;    ///< Right end of the zoom slider's track (zoom kMaxZoom).

// The rectangle the camera shows (a viewport of aspect >= kAspect shows all of it).
constexpr float kViewLeft = -0.1f;  ///< Left edge of the rectangle the camera shows.
constexpr float kViewRight = 1.04f; ///< Right edge of the rectangle the camera shows.
constexpr float kViewBottom = -0.32f; ///< Bottom edge of the rectangle the camera shows.
/// Top edge of the rectangle the camera shows for a 1D description (a 2D one: kView2DTop of
/// core/Editor2DLayout.h).
constexpr float kViewTop = 0.56f;
/// Width over height of the 1D rectangle.
constexpr float kAspect = (kViewRight - kViewLeft) / (kViewTop - kViewBottom);
// A viewport narrower than kAspect shows the whole rectangle too: the camera then shows more
// height instead of cropping the sides (SoTransferEditor adjusts its camera's height).

// Labels are SoText2 (pixel-sized fonts) placed in pixels: their font sizes follow the pixels per
// world unit, relative to kReferencePixelsPerUnit (a 600-pixel-high viewport), between a
// minimum and a maximum, so a small editor gets smaller labels instead of overlapping ones.
constexpr float kReferencePixelsPerUnit = 600.0f / (kViewTop - kViewBottom); ///< Pixels per unit of the nominal fonts.
constexpr float kAxisFont = 13.0f;     ///< Nominal font (pixels) of the axis labels.
constexpr float kAxisFontMin = 8.0f;   ///< Smallest font of the axis labels.
constexpr float kAxisFontMax = 16.0f;  ///< Largest font of the axis labels.
constexpr float kSmallFont = 11.0f;    ///< Nominal font of the small labels (bar names, read-out, tissues).
constexpr float kSmallFontMin = 7.0f;  ///< Smallest font of the small labels.
constexpr float kSmallFontMax = 14.0f; ///< Largest font of the small labels.

// Depth order (the camera looks down -z): lines, then points above them, the selected
// primitive's draggers above the others'.
constexpr float kPointZ = 0.002f;    ///< Depth of the point draggers above the lines.
constexpr float kSelectedZ = 0.004f; ///< Depth of the selected primitive's draggers above the others'.

} // namespace shapetf::layout
