#include <ShapeTF/testing/EventRig.h>

#include <ShapeTF/core/Error.h>

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoNode.h>

#include <algorithm>
#include <cmath>

namespace shapetf {

EventRig::EventRig(SoNode* root, const SbViewportRegion& viewport) : root_(root), viewport_(viewport) {
  if (!root_) throw Error("EventRig: the scene graph (root) is NULL");
  root_->ref();
}

EventRig::~EventRig() { root_->unref(); }

SbVec2s EventRig::toPixel(const SbVec3f& world, SoCamera* camera) const {
  if (!camera) {
    SoSearchAction search;
    search.setType(SoCamera::getClassTypeId());
    search.setInterest(SoSearchAction::FIRST);
    search.apply(root_);
    if (search.getPath()) camera = static_cast<SoCamera*>(search.getPath()->getTail());
  }
  if (!camera) throw Error("EventRig::toPixel: no camera in the scene graph and none given");
  const SbVec2s size = viewport_.getViewportSizePixels();
  const SbVec2s origin = viewport_.getViewportOriginPixels();
  SbVec3f screen;
  camera->getViewVolume(viewport_.getViewportAspectRatio()).projectToScreen(world, screen);
  return SbVec2s(static_cast<short>(origin[0] + std::lround(screen[0] * size[0])),
                 static_cast<short>(origin[1] + std::lround(screen[1] * size[1])));
}

bool EventRig::send(SoEvent& event, SbVec2s at) {
  event.setPosition(at);
  event.setShiftDown(shift_ ? TRUE : FALSE);
  event.setCtrlDown(ctrl_ ? TRUE : FALSE);
  event.setAltDown(alt_ ? TRUE : FALSE);
  last_ = at;
  SoHandleEventAction action(viewport_);
  action.setEvent(&event);
  action.apply(root_);
  return action.isHandled() != FALSE;
}

bool EventRig::press(SbVec2s at, SoMouseButtonEvent::Button button) {
  SoMouseButtonEvent e;
  e.setButton(button);
  e.setState(SoButtonEvent::DOWN);
  return send(e, at);
}

bool EventRig::moveTo(SbVec2s at) {
  SoLocation2Event e;
  return send(e, at);
}

bool EventRig::release(SbVec2s at, SoMouseButtonEvent::Button button) {
  SoMouseButtonEvent e;
  e.setButton(button);
  e.setState(SoButtonEvent::UP);
  return send(e, at);
}

bool EventRig::drag(SbVec2s from, SbVec2s offset, int steps) {
  steps = std::max(steps, 1);
  const bool grabbed = press(from);
  for (int i = 1; i <= steps; ++i) {
    moveTo(SbVec2s(static_cast<short>(from[0] + offset[0] * i / steps),
                   static_cast<short>(from[1] + offset[1] * i / steps)));
  }
  release(SbVec2s(static_cast<short>(from[0] + offset[0]), static_cast<short>(from[1] + offset[1])));
  return grabbed;
}

bool EventRig::keyPress(SoKeyboardEvent::Key key) {
  SoKeyboardEvent e;
  e.setKey(key);
  e.setState(SoButtonEvent::DOWN);
  return send(e, last_);
}

bool EventRig::keyRelease(SoKeyboardEvent::Key key) {
  SoKeyboardEvent e;
  e.setKey(key);
  e.setState(SoButtonEvent::UP);
  return send(e, last_);
}

} // namespace shapetf
