#include "EditorRig.h"

#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>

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
}

EditorRig::~EditorRig() {
  lutSink->unref();
  lut->unref();
  root->unref();
  params->unref();
}

SbVec2s EditorRig::toPixel(const SbVec3f& p) const {
  const SbVec2s size = viewport.getViewportSizePixels();
  const SbViewVolume vv = editor->getCamera()->getViewVolume(float(size[0]) / float(size[1]));
  SbVec3f screen;
  vv.projectToScreen(p, screen);
  return SbVec2s(static_cast<short>(std::lround(screen[0] * size[0])),
                 static_cast<short>(std::lround(screen[1] * size[1])));
}

double EditorRig::worldPerPixel() const {
  return static_cast<double>(editor->getCamera()->height.getValue()) / viewport.getViewportSizePixels()[1];
}

namespace {
void send(SoNode* root, const SbViewportRegion& vp, SoEvent& event, SbVec2s at) {
  event.setPosition(at);
  SoHandleEventAction action(vp);
  action.setEvent(&event);
  action.apply(root);
}
} // namespace

void EditorRig::press(SbVec2s at) {
  SoMouseButtonEvent e;
  e.setButton(SoMouseButtonEvent::BUTTON1);
  e.setState(SoButtonEvent::DOWN);
  send(root, viewport, e, at);
}

void EditorRig::moveTo(SbVec2s at) {
  SoLocation2Event e;
  send(root, viewport, e, at);
}

void EditorRig::release(SbVec2s at) {
  SoMouseButtonEvent e;
  e.setButton(SoMouseButtonEvent::BUTTON1);
  e.setState(SoButtonEvent::UP);
  send(root, viewport, e, at);
}

void EditorRig::drag(SbVec2s from, SbVec2s offset, int steps) {
  press(from);
  for (int i = 1; i <= steps; ++i) {
    moveTo(SbVec2s(static_cast<short>(from[0] + offset[0] * i / steps),
                   static_cast<short>(from[1] + offset[1] * i / steps)));
  }
  release(SbVec2s(from[0] + offset[0], from[1] + offset[1]));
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
