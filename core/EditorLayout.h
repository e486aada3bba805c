#pragma once
/// \file
/// Where SoTransferEditor draws each element, in its own 2D world units (the camera it contains
/// looks at this rectangle). x in [0,1] is the visible data window (EditorView), opacity h is drawn
/// at y = h * kCurveHeight; the colourbars, the scroll bar and the zoom slider lie below y = 0.
/// Plain numbers, shared by the editor, its tests and scripts that position clicks or read pixels.

namespace shapetf::layout {

constexpr float kCurveHeight = 0.5f;

// Data-axis tick marks (the labels under them are placed in pixels, see kLabel* below).
constexpr float kTickLength = 0.012f;

// Colourbars, each [bottom, top]: (A) the selected primitive's colours, (B) the LUT, (C) the
// global colourbar; triangle draggers hang under (C) from its bottom edge.
constexpr float kBarABottom = -0.105f, kBarATop = -0.07f;
constexpr float kBarBBottom = -0.155f, kBarBTop = -0.115f;
constexpr float kBarCBottom = -0.205f, kBarCTop = -0.165f;
constexpr float kTriangleDepth = 0.03f;

// Scroll bar track and zoom slider track (x ranges; both at the same height).
constexpr float kScrollTrackLeft = 0.0f, kScrollTrackRight = 0.70f;
constexpr float kSliderBottom = -0.29f, kSliderTop = -0.26f;
constexpr float kZoomTrackLeft = 0.84f, kZoomTrackRight = 1.0f;

// The rectangle the camera shows (a viewport of aspect >= kAspect shows all of it).
constexpr float kViewLeft = -0.1f, kViewRight = 1.04f;
constexpr float kViewBottom = -0.32f, kViewTop = 0.56f;
constexpr float kAspect = (kViewRight - kViewLeft) / (kViewTop - kViewBottom);
// A viewport narrower than kAspect shows the whole rectangle too: the camera then shows more
// height instead of cropping the sides (SoTransferEditor adjusts its camera's height).

// Labels are SoText2 (pixel-sized fonts) placed in pixels: their font sizes follow the pixels per
// world unit, relative to kReferencePixelsPerUnit (a 600-pixel-high viewport), between a
// minimum and a maximum, so a small editor gets smaller labels instead of overlapping ones.
constexpr float kReferencePixelsPerUnit = 600.0f / (kViewTop - kViewBottom);
constexpr float kAxisFont = 13.0f, kAxisFontMin = 8.0f, kAxisFontMax = 16.0f;
constexpr float kSmallFont = 11.0f, kSmallFontMin = 7.0f, kSmallFontMax = 14.0f;

// Depth order (the camera looks down -z): lines, then points above them, the selected
// primitive's draggers above the others'.
constexpr float kPointZ = 0.002f;
constexpr float kSelectedZ = 0.004f;

} // namespace shapetf::layout
