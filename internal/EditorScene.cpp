#include "EditorScene.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoPickStyle.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoQuadMesh.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTransparencyType.h>

#include <algorithm>
#include <cmath>

namespace shapetf::internal {
namespace {
constexpr int kBarColumns = 512;
} // namespace

Rgb lutBarColor(const Lut& lut, float p, bool modulateByAlpha) {
  const int n = lut.size();
  if (n == 0) return {};
  const int i = std::clamp(static_cast<int>(std::floor(p * n)), 0, n - 1);
  Rgb c = lut.colors[i];
  if (modulateByAlpha) c = {c.r * lut.alpha[i], c.g * lut.alpha[i], c.b * lut.alpha[i]};
  return c;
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
  addUnpickable(root);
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
  addUnpickable(root);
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
