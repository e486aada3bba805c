#include "EditorScene.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoPickStyle.h>
#include <Inventor/nodes/SoQuadMesh.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTranslation.h>
#include <Inventor/nodes/SoTransparencyType.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf::internal {
namespace {

constexpr int kBarColumns = 512;
const SbColor kTextColor(0.88f, 0.9f, 0.93f);
const SbColor kAxisColor(0.6f, 0.63f, 0.68f);
const SbColor kFrameColor(0.35f, 0.37f, 0.42f);

void addLines(SoSeparator* root, const std::vector<SbVec3f>& points, const SbColor& color, float width) {
  if (points.empty()) return;
  auto* sep = new SoSeparator;
  auto* c = new SoBaseColor;
  c->rgb = color;
  auto* style = new SoDrawStyle;
  style->lineWidth = width;
  auto* coords = new SoCoordinate3;
  coords->point.setValues(0, static_cast<int>(points.size()), points.data());
  auto* lines = new SoLineSet;
  const int segments = static_cast<int>(points.size()) / 2;
  lines->numVertices.setNum(segments);
  for (int i = 0; i < segments; ++i) lines->numVertices.set1Value(i, 2);
  sep->addChild(c);
  sep->addChild(style);
  sep->addChild(coords);
  sep->addChild(lines);
  root->addChild(sep);
}

void addText(SoSeparator* root, float x, float y, const std::string& text, SoText2::Justification j,
             const SbColor& color, float size = 13.0f) {
  auto* sep = new SoSeparator;
  auto* c = new SoBaseColor;
  c->rgb = color;
  auto* font = new SoFont;
  font->name = "DejaVu Sans";
  font->size = size;
  auto* at = new SoTranslation;
  at->translation.setValue(x, y, 0.0f);
  auto* t = new SoText2;
  t->string = text.c_str();
  t->justification = j;
  sep->addChild(c);
  sep->addChild(font);
  sep->addChild(at);
  sep->addChild(t);
  root->addChild(sep);
}

/// A horizontal strip [x0,x1] x [y0,y1] with per-vertex colours at `columns`+1 x positions.
void addStrip(SoSeparator* root, const std::vector<float>& xs, const std::vector<SbColor>& colors, float y0,
              float y1) {
  if (xs.size() < 2) return;
  auto* sep = new SoSeparator;
  auto* binding = new SoMaterialBinding;
  binding->value = SoMaterialBinding::PER_VERTEX;
  auto* c = new SoBaseColor;
  auto* coords = new SoCoordinate3;
  const int n = static_cast<int>(xs.size());
  std::vector<SbVec3f> pts;
  std::vector<SbColor> cols;
  pts.reserve(2 * n);
  for (int row = 0; row < 2; ++row) {
    for (int i = 0; i < n; ++i) {
      pts.emplace_back(xs[i], row == 0 ? y0 : y1, 0.0f);
      cols.push_back(colors[i]);
    }
  }
  coords->point.setValues(0, 2 * n, pts.data());
  c->rgb.setValues(0, 2 * n, cols.data());
  auto* mesh = new SoQuadMesh;
  mesh->verticesPerRow = n;
  mesh->verticesPerColumn = 2;
  sep->addChild(binding);
  sep->addChild(c);
  sep->addChild(coords);
  sep->addChild(mesh);
  root->addChild(sep);
}

void addFrame(SoSeparator* root, float x0, float x1, float y0, float y1) {
  addLines(root, {{x0, y0, 0}, {x1, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x1, y1, 0}, {x0, y1, 0}, {x0, y1, 0}, {x0, y0, 0}},
           kFrameColor, 1.0f);
}

SbColor toSb(const Rgb& c) { return SbColor(c.r, c.g, c.b); }

} // namespace

Rgb lutBarColor(const Lut& lut, float p, bool modulateByAlpha) {
  const int n = lut.size();
  if (n == 0) return {};
  const int i = std::clamp(static_cast<int>(std::floor(p * n)), 0, n - 1);
  Rgb c = lut.colors[i];
  if (modulateByAlpha) c = {c.r * lut.alpha[i], c.g * lut.alpha[i], c.b * lut.alpha[i]};
  return c;
}

float labelFont(const ScreenMetrics& m, float nominal, float minimum, float maximum) {
  return std::clamp(std::round(nominal * m.pixelsPerUnit / layout::kReferencePixelsPerUnit), minimum, maximum);
}

float labelWidth(const std::string& text, float font) {
  float em = 0.0f;
  for (char c : text) em += (c == '.' || c == ' ' || c == '-') ? 0.4f : (c == 'm' || c == 'w') ? 1.0f : 0.66f;
  return em * font + 2.0f;
}

namespace {

/// The largest font (whole pixels) at which `text` fits into `roomPx`.
float fittingFont(const std::string& text, float roomPx) {
  return std::floor((roomPx - 2.0f) / (labelWidth(text, 1.0f) - 2.0f));
}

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
  auto* pick = new SoPickStyle;
  pick->style = SoPickStyle::UNPICKABLE;
  root->addChild(pick);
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
  auto* pick = new SoPickStyle;
  pick->style = SoPickStyle::UNPICKABLE;
  root->addChild(pick);
  addText(root, 1.0f, y, text, SoText2::RIGHT, SbColor(1.0f, 0.85f, 0.45f), font);
}

void buildInactiveShapes(SoSeparator* root, const TransferFunction& tf, const EditorView& view, int selected,
                         float pixelsPerUnit) {
  root->removeAllChildren();
  std::vector<SbVec3f> pts;
  for (const Trapezoid& t : tf.trapezoids) {
    if (t.active) continue;
    const float y = t.height * layout::kCurveHeight;
    for (const SbVec3f& p : {SbVec3f(view.toView(t.lowerLeft), 0, -0.0008f), SbVec3f(view.toView(t.lowerRight), 0, -0.0008f),
                             SbVec3f(view.toView(t.upperRight), y, -0.0008f), SbVec3f(view.toView(t.upperLeft), y, -0.0008f)})
      pts.push_back(p);
  }
  if (pts.empty()) return;
  auto* pick = new SoPickStyle;
  pick->style = SoPickStyle::UNPICKABLE;
  root->addChild(pick);
  auto* fill = new SoSeparator;
  auto* blend = new SoTransparencyType;
  blend->value = SoTransparencyType::BLEND;
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(0.7f, 0.72f, 0.76f);
  material->transparency = 0.82f;
  auto* coords = new SoCoordinate3;
  coords->point.setValues(0, static_cast<int>(pts.size()), pts.data());
  auto* faces = new SoFaceSet;
  const int quads = static_cast<int>(pts.size()) / 4;
  faces->numVertices.setNum(quads);
  for (int i = 0; i < quads; ++i) faces->numVertices.set1Value(i, 4);
  fill->addChild(blend);
  fill->addChild(material);
  fill->addChild(coords);
  fill->addChild(faces);
  root->addChild(fill);
  // Dashed outlines, clipped to the visible window.
  const float on = 6.0f / pixelsPerUnit, period = 10.0f / pixelsPerUnit;
  for (int which = 0; which < 2; ++which) { // others, then the selected one
    std::vector<SbVec3f> dashes;
    for (int i = 0; i < static_cast<int>(tf.trapezoids.size()); ++i) {
      const Trapezoid& t = tf.trapezoids[i];
      if (t.active || (i == selected) != (which == 1)) continue;
      const float y = t.height * layout::kCurveHeight;
      const SbVec3f corner[4] = {{view.toView(t.lowerLeft), 0, 0.001f}, {view.toView(t.upperLeft), y, 0.001f},
                                 {view.toView(t.upperRight), y, 0.001f}, {view.toView(t.lowerRight), 0, 0.001f}};
      for (int k = 0; k < (t.isSimple ? 2 : 3); ++k) {
        const SbVec3f a = corner[k], b = corner[k + 1];
        const float length = (b - a).length();
        for (float s = 0.0f; s < length; s += period) {
          SbVec3f p = a + (b - a) * (s / length), q = a + (b - a) * (std::min(s + on, length) / length);
          if (std::max(p[0], q[0]) < 0.0f || std::min(p[0], q[0]) > 1.0f) continue;
          p[0] = std::clamp(p[0], 0.0f, 1.0f);
          q[0] = std::clamp(q[0], 0.0f, 1.0f);
          dashes.push_back(p);
          dashes.push_back(q);
        }
      }
    }
    addLines(root, dashes, which == 1 ? SbColor(0.85f, 0.72f, 0.45f) : SbColor(0.7f, 0.72f, 0.76f), 1.0f);
  }
}

void buildHistogram(SoSeparator* root, const HistogramInput& h, const TransferFunction& tf, const EditorView& view) {
  root->removeAllChildren();
  if (!h.counts || h.bins <= 0 || !(h.rangeMax > h.rangeMin)) return;
  float peak = 0.0f;
  for (int i = 0; i < h.bins; ++i) {
    const float c = std::isfinite(h.counts[i]) ? std::max(0.0f, h.counts[i]) : 0.0f;
    peak = std::max(peak, h.logScale ? std::log1p(c) : c);
  }
  if (peak <= 0.0f) return;
  auto* pick = new SoPickStyle;
  pick->style = SoPickStyle::UNPICKABLE;
  auto* color = new SoBaseColor;
  color->rgb.setValue(0.26f, 0.29f, 0.36f);
  auto* coords = new SoCoordinate3;
  auto* faces = new SoFaceSet;
  std::vector<SbVec3f> pts;
  const float binWidth = (h.rangeMax - h.rangeMin) / h.bins;
  for (int i = 0; i < h.bins; ++i) {
    float c = std::isfinite(h.counts[i]) ? std::max(0.0f, h.counts[i]) : 0.0f;
    if (h.logScale) c = std::log1p(c);
    if (c <= 0.0f) continue;
    float x0 = view.toView(tf.toPosition(h.rangeMin + i * binWidth));
    float x1 = view.toView(tf.toPosition(h.rangeMin + (i + 1) * binWidth));
    if (x1 < 0.0f || x0 > 1.0f) continue;
    x0 = std::max(x0, 0.0f);
    x1 = std::min(x1, 1.0f);
    const float y = c / peak * layout::kCurveHeight;
    for (const SbVec3f& p : {SbVec3f(x0, 0, -0.001f), SbVec3f(x1, 0, -0.001f), SbVec3f(x1, y, -0.001f), SbVec3f(x0, y, -0.001f)})
      pts.push_back(p);
  }
  if (pts.empty()) return;
  coords->point.setValues(0, static_cast<int>(pts.size()), pts.data());
  const int quads = static_cast<int>(pts.size()) / 4;
  faces->numVertices.setNum(quads);
  for (int i = 0; i < quads; ++i) faces->numVertices.set1Value(i, 4);
  root->addChild(pick);
  root->addChild(color);
  root->addChild(coords);
  root->addChild(faces);
}

void buildColorBars(SoSeparator* root, const ColorBarInput& in, const EditorView& view) {
  root->removeAllChildren();
  auto* pick = new SoPickStyle;
  pick->style = SoPickStyle::UNPICKABLE;
  root->addChild(pick);
  const TransferFunction& tf = *in.tf;
  std::vector<float> xs(kBarColumns + 1);
  std::vector<float> ps(kBarColumns + 1);
  for (int i = 0; i <= kBarColumns; ++i) {
    xs[i] = static_cast<float>(i) / kBarColumns;
    ps[i] = view.toPosition(xs[i]);
  }
  std::vector<SbColor> colors(kBarColumns + 1);
  auto* inactive = new SoSeparator;
  buildInactiveShapes(inactive, tf, view, in.selected, in.pixelsPerUnit);
  root->addChild(inactive);
  // The resulting opacity curve, filled with the LUT's colours, translucent over the histogram.
  if (in.lut && in.lut->size() > 0) {
    auto* fill = new SoSeparator;
    auto* blend = new SoTransparencyType;
    blend->value = SoTransparencyType::BLEND;
    auto* material = new SoMaterial;
    auto* binding = new SoMaterialBinding;
    binding->value = SoMaterialBinding::PER_VERTEX;
    auto* coords = new SoCoordinate3;
    std::vector<SbVec3f> pts;
    std::vector<SbColor> cols;
    for (int row = 0; row < 2; ++row) {
      for (int i = 0; i <= kBarColumns; ++i) {
        const int e = std::clamp(static_cast<int>(std::floor(ps[i] * in.lut->size())), 0, in.lut->size() - 1);
        pts.emplace_back(xs[i], row == 0 ? 0.0f : in.lut->alpha[e] * layout::kCurveHeight, -0.0005f);
        cols.push_back(toSb(in.lut->colors[e]));
      }
    }
    coords->point.setValues(0, static_cast<int>(pts.size()), pts.data());
    material->diffuseColor.setValues(0, static_cast<int>(cols.size()), cols.data());
    std::vector<float> transparency(cols.size(), 0.55f);
    material->transparency.setValues(0, static_cast<int>(transparency.size()), transparency.data());
    auto* mesh = new SoQuadMesh;
    mesh->verticesPerRow = kBarColumns + 1;
    mesh->verticesPerColumn = 2;
    fill->addChild(blend);
    fill->addChild(binding);
    fill->addChild(material);
    fill->addChild(coords);
    fill->addChild(mesh);
    root->addChild(fill);
  }
  // (B) the LUT.
  if (in.lut) {
    for (int i = 0; i <= kBarColumns; ++i) colors[i] = toSb(lutBarColor(*in.lut, ps[i], in.modulateByAlpha));
    addStrip(root, xs, colors, layout::kBarBBottom, layout::kBarBTop);
  }
  addFrame(root, 0.0f, 1.0f, layout::kBarBBottom, layout::kBarBTop);
  // (A) the selected primitive, over its base only.
  if (in.selected >= 0 && in.selected < static_cast<int>(tf.trapezoids.size())) {
    const Trapezoid& t = tf.trapezoids[in.selected];
    const float x0 = std::max(0.0f, view.toView(t.lowerLeft));
    const float x1 = std::min(1.0f, view.toView(t.lowerRight));
    if (x1 > x0) {
      std::vector<float> axs, aps;
      for (int i = 0; i <= kBarColumns; ++i) {
        axs.push_back(x0 + (x1 - x0) * i / kBarColumns);
        aps.push_back(view.toPosition(axs.back()));
      }
      std::vector<SbColor> acols;
      for (float p : aps) acols.push_back(toSb(t.useGlobalColors ? colorAt(tf.globalColors, p) : trapezoidColor(t, p)));
      addStrip(root, axs, acols, layout::kBarABottom, layout::kBarATop);
      addFrame(root, x0, x1, layout::kBarABottom, layout::kBarATop);
    }
  }
  // (C) the global colourbar.
  if (in.showGlobalBar) {
    for (int i = 0; i <= kBarColumns; ++i) colors[i] = toSb(colorAt(tf.globalColors, ps[i]));
    addStrip(root, xs, colors, layout::kBarCBottom, layout::kBarCTop);
    addFrame(root, 0.0f, 1.0f, layout::kBarCBottom, layout::kBarCTop);
  }
}

} // namespace shapetf::internal
