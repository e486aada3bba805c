#include "EditorPlaneScene.h"

#include <ShapeTF/core/Editor2DLayout.h>
#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoComplexity.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTexture2.h>
#include <Inventor/nodes/SoTextureCoordinate2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf::internal {
namespace {

void addClip(SoSeparator* sep, const SbVec3f& normal, float distance) {
  auto* c = new SoClipPlane;
  c->plane = SbPlane(normal, distance);
  sep->addChild(c);
}

void addHistogram(SoSeparator* root, const PlaneInput& in, const EditorView& view) {
  const std::vector<std::uint8_t> grey = jointHistogramGrey(in.counts, in.valueBins, in.gradientBins);
  const TransferFunction2D& tf = *in.tf;
  if (grey.empty() || !(in.valueMax > in.valueMin) || !(in.gradientMax > in.gradientMin)) return;
  auto* sep = new SoSeparator;
  // Only the plane's rectangle of the visible window shows the image.
  addClip(sep, SbVec3f(1, 0, 0), 0.0f);
  addClip(sep, SbVec3f(-1, 0, 0), -1.0f);
  addClip(sep, SbVec3f(0, 1, 0), layout::kPlaneBottom);
  addClip(sep, SbVec3f(0, -1, 0), -layout::kPlaneTop);
  auto* quality = new SoComplexity; // below 0.5: GL_LINEAR without mipmaps
  quality->textureQuality = 0.3f;
  auto* texture = new SoTexture2;
  texture->image.setValue(SbVec2s(static_cast<short>(in.valueBins), static_cast<short>(in.gradientBins)), 1,
                          grey.data());
  texture->wrapS = SoTexture2::CLAMP;
  texture->wrapT = SoTexture2::CLAMP;
  auto* color = new SoBaseColor; // modulates the grey: the brightest bin a light grey, not white
  color->rgb.setValue(0.8f, 0.8f, 0.8f);
  const float x0 = view.toView((in.valueMin - tf.dataMin) / (tf.dataMax - tf.dataMin));
  const float x1 = view.toView((in.valueMax - tf.dataMin) / (tf.dataMax - tf.dataMin));
  const float y0 = layout::planeY(tf.toGradientPosition(in.gradientMin));
  const float y1 = layout::planeY(tf.toGradientPosition(in.gradientMax));
  auto* coords = new SoCoordinate3;
  const SbVec3f corners[4] = {{x0, y0, -0.002f}, {x1, y0, -0.002f}, {x1, y1, -0.002f}, {x0, y1, -0.002f}};
  coords->point.setValues(0, 4, corners);
  auto* uv = new SoTextureCoordinate2;
  const SbVec2f st[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  uv->point.setValues(0, 4, st);
  sep->addChild(quality);
  sep->addChild(texture);
  sep->addChild(color);
  sep->addChild(uv);
  sep->addChild(coords);
  sep->addChild(new SoFaceSet);
  root->addChild(sep);
}

void rectLines(std::vector<SbVec3f>& out, const PlaneRect& r, float z) {
  const SbVec3f a(r.x0, r.y0, z), b(r.x1, r.y0, z), c(r.x1, r.y1, z), d(r.x0, r.y1, z);
  for (const SbVec3f& p : {a, b, b, c, c, d, d, a}) out.push_back(p);
}

std::string format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, std::fabs(v) >= 10.0 || v == 0.0 ? "%.0f" : "%.3g", v);
  return buffer;
}

} // namespace

void buildPlaneBackdrop(SoSeparator* root, const PlaneInput& in, const EditorView& view, const ScreenMetrics& metrics) {
  root->removeAllChildren();
  if (!in.tf) return;
  const TransferFunction2D& tf = *in.tf;
  addUnpickable(root);
  addHistogram(root, in, view);
  addFrame(root, 0.0f, 1.0f, layout::kPlaneBottom, layout::kPlaneTop);
  // The gradient axis: ticks on the left edge, labels left of them, the unit above.
  TransferFunction axis;
  axis.dataMin = tf.gradientMin;
  axis.dataMax = tf.gradientMax;
  const AxisUnits units = in.normalizedGradient ? AxisUnits::Normalized : AxisUnits::Hounsfield;
  const float font = labelFont(metrics, layout::kSmallFont, layout::kSmallFontMin, layout::kSmallFontMax);
  const SbColor labelColor(0.75f, 0.78f, 0.84f);
  std::vector<SbVec3f> ticks;
  for (const AxisTick& t : axisTicks(axis, units, EditorView{}, 6)) {
    const float y = layout::planeY(t.position);
    ticks.emplace_back(-layout::kTickLength, y, 0.0f);
    ticks.emplace_back(0.0f, y, 0.0f);
    addText(root, -layout::kTickLength - 3.0f / metrics.pixelsPerUnit, y - 0.35f * font / metrics.pixelsPerUnit,
            t.label, SoText2::RIGHT, labelColor, font);
  }
  addLines(root, ticks, labelColor, 1.0f);
  addText(root, 0.0f, layout::kPlaneTop + 0.4f * font / metrics.pixelsPerUnit,
          in.normalizedGradient ? "gradient (normalized)" : "gradient HU/mm", SoText2::LEFT, labelColor, font);
}

void buildPlaneFootprints(SoSeparator* root, const PlaneInput& in, const EditorView& view,
                          const ScreenMetrics& metrics) {
  root->removeAllChildren();
  if (!in.tf) return;
  const TransferFunction2D& tf = *in.tf;
  addUnpickable(root);
  // Footprints, clipped to the visible value window: others first, the selected one on top.
  auto* clipped = new SoSeparator;
  addClip(clipped, SbVec3f(1, 0, 0), 0.0f);
  addClip(clipped, SbVec3f(-1, 0, 0), -1.0f);
  for (int which = 0; which < 2; ++which) {
    for (int i = 0; i < static_cast<int>(tf.primitives.size()); ++i) {
      const bool isSelected = i == in.selected;
      if (isSelected != (which == 1)) continue;
      const Trapezoid2D& t = tf.primitives[i];
      SbColor c = isSelected ? SbColor(1.0f, 0.8f, 0.2f) : SbColor(0.55f, 0.7f, 0.95f);
      if (!t.value.active) c = isSelected ? SbColor(0.85f, 0.72f, 0.45f) : SbColor(0.5f, 0.52f, 0.56f);
      const Footprint f = footprint(t, view);
      std::vector<SbVec3f> outer, inner;
      rectLines(outer, f.outer, 0.001f * (1 + which));
      rectLines(inner, f.inner, 0.001f * (1 + which));
      addLines(clipped, outer, c, 1.0f);
      addLines(clipped, inner, c, isSelected ? 2.0f : 1.5f);
    }
  }
  if (in.profileAt >= 0.0f) {
    // Where the 1D view's profile is taken: dashes across the plane.
    const float y = layout::planeY(in.profileAt), on = 5.0f / metrics.pixelsPerUnit, period = 9.0f / metrics.pixelsPerUnit;
    std::vector<SbVec3f> dashes;
    for (float x = 0.0f; x < 1.0f; x += period) {
      dashes.emplace_back(x, y, 0.0005f);
      dashes.emplace_back(std::min(x + on, 1.0f), y, 0.0005f);
    }
    addLines(clipped, dashes, SbColor(0.95f, 0.9f, 0.7f), 1.0f);
  }
  root->addChild(clipped);
}

std::string describePrimitive2D(const TransferFunction2D& tf, int index, bool normalizedValue, bool scalarValue,
                                bool normalizedGradient) {
  if (index < 0 || index >= static_cast<int>(tf.primitives.size())) return {};
  const Trapezoid2D& t = tf.primitives[index];
  auto value = [&](float p) {
    if (normalizedValue) return format(p);
    if (scalarValue) return format(std::ldexp(static_cast<double>(p), tf.bitsUsed));
    return format(tf.dataMin + p * (tf.dataMax - tf.dataMin));
  };
  auto gradient = [&](float q) { return normalizedGradient ? format(q) : format(tf.toGradientValue(q)); };
  const char* vUnit = normalizedValue || scalarValue ? "" : " HU";
  const char* gUnit = normalizedGradient ? "" : " HU/mm";
  std::string text = t.value.tissue.empty() ? "primitive " + std::to_string(index) : t.value.tissue;
  text += ": " + value(t.value.lowerLeft) + " .. " + value(t.value.lowerRight) + vUnit;
  text += ", gradient " + gradient(t.gradientLowerLeft) + " .. " + gradient(t.gradientLowerRight) + gUnit;
  return text;
}

} // namespace shapetf::internal
