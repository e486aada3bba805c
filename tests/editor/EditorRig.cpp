#include "EditorRig.h"

#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

namespace shapetf::test {

EditorRig::EditorRig(const TransferFunction& tf) {
  root = new SoSeparator;
  root->ref();
  params = new SoTFParams1D;
  params->ref();
  params->setFromModel(tf);
  editor = new SoTransferEditor;
  editor->params = params;
  root->addChild(editor);
  lut = new SoLUT1D;
  lut->ref();
  lut->params = params;
  lut->bitsUsed = tf.bitsUsed;
  lutSink = new SoGlobalLUT;
  lutSink->ref();
  lutSink->colors.connectFrom(&lut->arrayColor);
  lutSink->positions.connectFrom(&lut->arrayAlpha);
  editor->update();
  events = std::make_unique<EventRig>(root, viewport);
}

EditorRig::~EditorRig() {
  events.reset();
  lutSink->unref();
  lut->unref();
  root->unref();
  params->unref();
}

SbVec2s EditorRig::toPixel(const SbVec3f& p) const {
  events->setViewport(viewport);
  return events->toPixel(p, editor->getCamera());
}

double EditorRig::worldPerPixel() const {
  return static_cast<double>(editor->getCamera()->height.getValue()) / viewport.getViewportSizePixels()[1];
}

void EditorRig::press(SbVec2s at) {
  events->setViewport(viewport);
  events->press(at);
}

void EditorRig::moveTo(SbVec2s at) {
  events->setViewport(viewport);
  events->moveTo(at);
}

void EditorRig::release(SbVec2s at) {
  events->setViewport(viewport);
  events->release(at);
}

void EditorRig::drag(SbVec2s from, SbVec2s offset, int steps) {
  events->setViewport(viewport);
  events->drag(from, offset, steps);
}

void EditorRig::key(SoKeyboardEvent::Key k, bool shift, bool ctrl) {
  events->setViewport(viewport);
  events->setShiftDown(shift);
  events->setCtrlDown(ctrl);
  events->keyPress(k);
  events->setShiftDown(false);
  events->setCtrlDown(false);
}

void EditorRig::dragPart(int trapezoid, TrapezoidPart part, SbVec2s offset, int steps) {
  drag(toPixel(editor->getPartGrabPoint(trapezoid, part)), offset, steps);
}

TransferFunction EditorRig::model() const { return params->toModel(); }

TransferFunction sampleTransferFunction() {
  TransferFunction tf;
  Trapezoid a;
  a.lowerLeft = 0.1f;
  a.upperLeft = 0.2f;
  a.upperRight = 0.3f;
  a.lowerRight = 0.4f;
  a.height = 0.6f;
  a.colors = {{{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}}};
  Trapezoid b;
  b.lowerLeft = 0.55f;
  b.upperLeft = 0.65f;
  b.upperRight = 0.75f;
  b.lowerRight = 0.85f;
  b.height = 0.8f;
  b.colors = {{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}};
  tf.trapezoids = {a, b};
  tf.globalColors.positions = {0.0f, 0.5f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {0.5f, 0.5f, 0.5f}, {1, 1, 1}};
  return tf;
}

} // namespace shapetf::test
