#include "EditorRig2D.h"

#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <array>

namespace shapetf::test {

EditorRig2D::EditorRig2D(const TransferFunction2D& tf) {
  root = new SoSeparator;
  root->ref();
  params = new SoTFParams2D;
  params->ref();
  params->setFromModel(tf);
  editor = new SoTransferEditor;
  editor->params = params;
  root->addChild(editor);
  editor->update();
  events = std::make_unique<EventRig>(root, viewport);
}

EditorRig2D::~EditorRig2D() {
  events.reset();
  root->unref();
  params->unref();
}

SbVec2s EditorRig2D::toPixel(const SbVec3f& p) const {
  events->setViewport(viewport);
  return events->toPixel(p, editor->getCamera());
}

double EditorRig2D::worldPerPixel() const {
  return static_cast<double>(editor->getCamera()->height.getValue()) / viewport.getViewportSizePixels()[1];
}

void EditorRig2D::drag(SbVec2s from, SbVec2s offset, int steps) {
  events->setViewport(viewport);
  events->drag(from, offset, steps);
}

void EditorRig2D::dragPlane(int index, const PlaneHandle& h, SbVec2s offset, int steps) {
  drag(toPixel(editor->getPlaneGrabPoint(index, h)), offset, steps);
}

void EditorRig2D::dragPart(int index, TrapezoidPart part, SbVec2s offset, int steps) {
  drag(toPixel(editor->getPartGrabPoint(index, part)), offset, steps);
}

void EditorRig2D::hover(const SbVec3f& p) {
  events->setViewport(viewport);
  events->moveTo(toPixel(p));
}

TransferFunction2D EditorRig2D::model() const { return params->toModel(); }

namespace {

// A primitive of one colour: its value trapezoid (corners left to right, peak height) over its
// gradient trapezoid (corners left to right).
Trapezoid2D primitive(const std::array<float, 4>& value, float height, const Rgb& colour,
                      const std::array<float, 4>& gradient) {
  Trapezoid2D t;
  t.value.lowerLeft = value[0];
  t.value.upperLeft = value[1];
  t.value.upperRight = value[2];
  t.value.lowerRight = value[3];
  t.value.height = height;
  t.value.colors.fill(colour);
  t.gradientLowerLeft = gradient[0];
  t.gradientUpperLeft = gradient[1];
  t.gradientUpperRight = gradient[2];
  t.gradientLowerRight = gradient[3];
  return t;
}

} // namespace

TransferFunction2D sampleTransferFunction2D() {
  TransferFunction2D tf;
  const Trapezoid2D a = primitive({0.1f, 0.2f, 0.3f, 0.4f}, 0.6f, {1, 0, 0}, {0.1f, 0.2f, 0.5f, 0.7f});
  const Trapezoid2D b = primitive({0.55f, 0.65f, 0.75f, 0.85f}, 0.8f, {0, 0, 1}, {0.0f, 0.0f, 0.3f, 0.45f});
  tf.primitives = {a, b};
  tf.globalColors.positions = {0.0f, 0.5f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {0.5f, 0.5f, 0.5f}, {1, 1, 1}};
  return tf;
}

} // namespace shapetf::test
