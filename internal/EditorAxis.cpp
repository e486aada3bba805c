#include "EditorAxis.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf::internal {
namespace {

const SbColor kTextColor(0.88f, 0.9f, 0.93f);
const SbColor kAxisColor(0.6f, 0.63f, 0.68f);

constexpr float kTitleGap = 3.0f;   // pixels between a label and what it labels
constexpr float kOpacityLabelX = -0.012f;

const char* const kBarLabels[3] = {"selected", "LUT", "global"};
const float kBarMid[3] = {0.5f * (layout::kBarABottom + layout::kBarATop), 0.5f * (layout::kBarBBottom + layout::kBarBTop),
                          0.5f * (layout::kBarCBottom + layout::kBarCTop)};

/// Baseline that centres a label of `font` pixels on world height y.
float centredBaseline(const ScreenMetrics& m, float y, float font) { return y - 0.36f * font / m.pixelsPerUnit; }

} // namespace

void buildAxis(SoSeparator* root, const TransferFunction& tf, AxisUnits units, const EditorView& view,
               const ScreenMetrics& m) {
  root->removeAllChildren();
  addUnpickable(root);
  const float ppu = m.pixelsPerUnit;
  std::vector<SbVec3f> frame = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, layout::kCurveHeight, 0}};
  std::vector<SbVec3f> grid;
  for (float h : {0.25f, 0.5f, 0.75f, 1.0f}) {
    grid.emplace_back(0.0f, h * layout::kCurveHeight, 0.0f);
    grid.emplace_back(1.0f, h * layout::kCurveHeight, 0.0f);
  }
  // Tick labels: as many as fit side by side with a gap of one em.
  const float font = labelFont(m, layout::kAxisFont, layout::kAxisFontMin, layout::kAxisFontMax);
  std::vector<AxisTick> ticks = axisTicks(tf, units, view);
  float widest = 0.0f;
  for (const AxisTick& t : ticks) widest = std::max(widest, labelWidth(t.label, font));
  const int fitting = static_cast<int>(ppu / (widest + font));
  if (fitting < static_cast<int>(ticks.size())) ticks = axisTicks(tf, units, view, std::clamp(fitting, 2, 9));
  const float tickBaseline = -layout::kTickLength - (kTitleGap + 0.8f * font) / ppu;
  // The units name goes left of the first label, or replaces it where the margin is too narrow.
  const std::string unitsText = unitsName(units);
  const float unitsWidth = labelWidth(unitsText, font) / ppu;
  const float leftmost = m.visibleLeft + 2.0f / ppu;
  float unitsRight = kOpacityLabelX;
  std::vector<SbVec3f> marks;
  bool first = true;
  for (const AxisTick& tick : ticks) {
    const float x = view.toView(tick.position);
    if (x < -1e-4f || x > 1.0f + 1e-4f) continue;
    marks.emplace_back(x, 0.0f, 0.0f);
    marks.emplace_back(x, -layout::kTickLength, 0.0f);
    grid.emplace_back(x, 0.0f, 0.0f);
    grid.emplace_back(x, layout::kCurveHeight, 0.0f);
    const float half = 0.5f * labelWidth(tick.label, font) / ppu;
    if (x + half > m.visibleRight - 1.0f / ppu) continue; // would be cut at the right edge
    if (first) {
      first = false;
      const float right = std::min(kOpacityLabelX, x - half - font / ppu);
      if (right - unitsWidth < leftmost) continue; // no room for both: the units win
      unitsRight = right;
    }
    addText(root, x, tickBaseline, tick.label, SoText2::CENTER, kTextColor, font);
  }
  addText(root, unitsRight, tickBaseline, unitsText, SoText2::RIGHT, SbColor(0.6f, 0.8f, 1.0f), font);
  addLines(root, grid, SbColor(0.2f, 0.22f, 0.26f), 1.0f);
  addLines(root, frame, kAxisColor, 1.5f);
  addLines(root, marks, kAxisColor, 1.5f);
  // Opacity scale: "0" sits just above the axis so that it keeps clear of the units name.
  const float small = labelFont(m, layout::kSmallFont, layout::kSmallFontMin, layout::kSmallFontMax);
  for (float h : {0.0f, 0.5f, 1.0f}) {
    char label[16];
    std::snprintf(label, sizeof label, h == 0.5f ? "%.1f" : "%.0f", h);
    const float y = h * layout::kCurveHeight;
    const float base = h == 0.0f ? y + 0.3f * font / ppu : centredBaseline(m, y, font);
    addText(root, kOpacityLabelX, std::min(base, layout::kCurveHeight - 0.8f * font / ppu), label, SoText2::RIGHT,
            kTextColor, font);
  }
  addText(root, 0.005f, layout::kCurveHeight + (kTitleGap + 0.3f * small) / ppu, "opacity", SoText2::LEFT, kTextColor,
          small);
  // Colourbar names in the left margin: as large as the margin and the bars' spacing allow.
  const float marginPx = (kOpacityLabelX - m.visibleLeft) * ppu - 3.0f;
  const float spacingPx = (layout::kBarATop - layout::kBarBTop) * ppu;
  float barFont = std::min(small, std::floor(spacingPx / 1.25f));
  for (const char* name : kBarLabels) barFont = std::min(barFont, fittingFont(name, marginPx));
  if (barFont >= 5.0f) {
    for (int i = 0; i < 3; ++i)
      addText(root, kOpacityLabelX, centredBaseline(m, kBarMid[i], barFont), kBarLabels[i], SoText2::RIGHT, kTextColor,
              barFont);
  }
  // Zoom read-out between the scroll track and the zoom track; the short form where space is tight.
  char zoom[32];
  std::snprintf(zoom, sizeof zoom, "zoom %.1fx", view.zoom);
  std::string zoomText = zoom;
  const float zoomRight = layout::kZoomTrackLeft - 0.02f;
  const float roomPx = (zoomRight - layout::kScrollTrackRight) * ppu - 6.0f;
  const float sliderMid = 0.5f * (layout::kSliderBottom + layout::kSliderTop);
  const float sliderPx = (layout::kSliderTop - layout::kSliderBottom) * ppu + 6.0f;
  float zoomFont = std::min(small, std::floor(sliderPx / 1.25f));
  if (labelWidth(zoomText, zoomFont) > roomPx) {
    std::snprintf(zoom, sizeof zoom, "%.1fx", view.zoom);
    zoomText = zoom;
  }
  zoomFont = std::min(zoomFont, fittingFont(zoomText, roomPx));
  if (zoomFont >= 5.0f)
    addText(root, zoomRight, centredBaseline(m, sliderMid, zoomFont), zoomText, SoText2::RIGHT, kTextColor, zoomFont);
  // Slider tracks.
  addFrame(root, layout::kScrollTrackLeft, layout::kScrollTrackRight, layout::kSliderBottom, layout::kSliderTop);
  addLines(root, {{layout::kZoomTrackLeft, sliderMid, 0}, {layout::kZoomTrackRight, sliderMid, 0}}, kAxisColor, 3.0f);
}

void buildReadout(SoSeparator* root, const std::string& text, const ScreenMetrics& m) {
  const float ppu = m.pixelsPerUnit;
  const float small = labelFont(m, layout::kSmallFont, layout::kSmallFontMin, layout::kSmallFontMax);
  // Room right of the "opacity" title, up to the right end of the curve area.
  const float roomPx = (1.0f - 0.005f) * ppu - labelWidth("opacity", small) - 12.0f;
  const float font = text.empty() ? 0.0f : std::min(small, fittingFont(text, roomPx));
  if (font < 5.0f) return root->removeAllChildren();
  const float y = layout::kCurveHeight + (kTitleGap + 0.3f * small) / ppu;
  // Updated in place while a drag changes it on every motion event.
  if (root->getNumChildren() == 2) {
    auto* sep = static_cast<SoSeparator*>(root->getChild(1));
    static_cast<SoFont*>(sep->getChild(1))->size = font;
    static_cast<SoTranslation*>(sep->getChild(2))->translation.setValue(1.0f, y, 0.0f);
    static_cast<SoText2*>(sep->getChild(3))->string = text.c_str();
    return;
  }
  root->removeAllChildren();
  addUnpickable(root);
  addText(root, 1.0f, y, text, SoText2::RIGHT, SbColor(1.0f, 0.85f, 0.45f), font);
}

} // namespace shapetf::internal
