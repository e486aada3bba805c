#include "EditorSceneNodes.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoPickStyle.h>
#include <Inventor/nodes/SoQuadMesh.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <cmath>

namespace shapetf::internal {

float labelFont(const ScreenMetrics& m, float nominal, float minimum, float maximum) {
  return std::clamp(std::round(nominal * m.pixelsPerUnit / layout::kReferencePixelsPerUnit), minimum, maximum);
}

float labelWidth(const std::string& text, float font) {
  float em = 0.0f;
  for (char c : text) em += (c == '.' || c == ' ' || c == '-') ? 0.4f : (c == 'm' || c == 'w') ? 1.0f : 0.66f;
  return em * font + 2.0f;
}

float fittingFont(const std::string& text, float roomPx) {
  return std::floor((roomPx - 2.0f) / (labelWidth(text, 1.0f) - 2.0f));
}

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
             const SbColor& color, float size) {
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
           SbColor(0.35f, 0.37f, 0.42f), 1.0f);
}

void addUnpickable(SoSeparator* root) {
  auto* pick = new SoPickStyle;
  pick->style = SoPickStyle::UNPICKABLE;
  root->addChild(pick);
}

} // namespace shapetf::internal
