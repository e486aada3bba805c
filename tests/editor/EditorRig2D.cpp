#include "EditorRig2D.h"

#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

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

TransferFunction2D sampleTransferFunction2D() {
  TransferFunction2D tf;
  Trapezoid2D a;
  a.value.lowerLeft = 0.1f;
  a.value.upperLeft = 0.2f;
  a.value.upperRight = 0.3f;
  a.value.lowerRight = 0.4f;
  a.value.height = 0.6f;
  a.value.colors = {{{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}}};
  a.gradientLowerLeft = 0.1f;
  a.gradientUpperLeft = 0.2f;
  a.gradientUpperRight = 0.5f;
  a.gradientLowerRight = 0.7f;
  Trapezoid2D b;
  b.value.lowerLeft = 0.55f;
  b.value.upperLeft = 0.65f;
  b.value.upperRight = 0.75f;
  b.value.lowerRight = 0.85f;
  b.value.height = 0.8f;
  b.value.colors = {{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}};
  b.gradientLowerLeft = 0.0f;
  b.gradientUpperLeft = 0.0f;
  b.gradientUpperRight = 0.3f;
  b.gradientLowerRight = 0.45f;
  tf.primitives = {a, b};
  tf.globalColors.positions = {0.0f, 0.5f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {0.5f, 0.5f, 0.5f}, {1, 1, 1}};
  return tf;
}

} // namespace shapetf::test
