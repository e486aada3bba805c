#pragma once
// The small Coin building blocks of SoTransferEditor's drawn geometry (lines, labels, colour
// strips, frames) and the label sizing shared by the axis, the read-out and the tissue labels.
// Internal, not installed.

#include <ShapeTF/core/Rgb.h>

#include <Inventor/SbColor.h>
#include <Inventor/SbLinear.h>
#include <Inventor/nodes/SoText2.h>

#include <string>
#include <vector>

class SoSeparator;

namespace shapetf::internal {

/// How the editor's world maps to the viewport's pixels (labels are placed in pixels).
struct ScreenMetrics {
  float pixelsPerUnit = 694.0f; ///< pixels per world unit (the same in x and y)
  float visibleLeft = -0.1f, visibleRight = 1.04f, visibleBottom = -0.32f, visibleTop = 0.56f; ///< world
};

/// Font size for a label: `nominal` scaled by the pixels per unit, kept in [minimum, maximum].
float labelFont(const ScreenMetrics& m, float nominal, float minimum, float maximum);
/// A conservative estimate of a label's width in pixels (DejaVu Sans, `font` pixels).
float labelWidth(const std::string& text, float font);
/// The largest font (whole pixels) at which `text` fits into `roomPx`.
float fittingFont(const std::string& text, float roomPx);

/// Line segments (pairs of points) in one colour and width, in a separator of their own.
void addLines(SoSeparator* root, const std::vector<SbVec3f>& points, const SbColor& color, float width);
/// A label of `size` pixels at world (x, y), in a separator of its own (colour, font, translation,
/// text).
void addText(SoSeparator* root, float x, float y, const std::string& text, SoText2::Justification j,
             const SbColor& color, float size = 13.0f);
/// A horizontal strip [xs.front(), xs.back()] x [y0, y1], coloured per vertex at the xs.
void addStrip(SoSeparator* root, const std::vector<float>& xs, const std::vector<SbColor>& colors, float y0, float y1);
/// A 1-pixel frame around [x0, x1] x [y0, y1].
void addFrame(SoSeparator* root, float x0, float x1, float y0, float y1);
/// Makes everything after it in `root` unpickable (decoration must not take presses).
void addUnpickable(SoSeparator* root);

inline SbColor toSb(const Rgb& c) { return SbColor(c.r, c.g, c.b); }

} // namespace shapetf::internal
