#include <ShapeTF/nodes/SoTFExaminer.h>

#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoOrthographicCamera.h>

#include <algorithm>
#include <cmath>

namespace {

constexpr float kMinExtent = 1e-4f;
constexpr float kMaxExtent = 1e6f;
constexpr float kDegrees = float(M_PI) / 180.0f;

float limited(float v) { return std::min(kMaxExtent, std::max(kMinExtent, v)); }

} // namespace

SO_NODE_SOURCE(SoTFExaminer);

void SoTFExaminer::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_NODE_INIT_CLASS(SoTFExaminer, SoNode, "Node");
}

SoTFExaminer::SoTFExaminer() {
  SO_NODE_CONSTRUCTOR(SoTFExaminer);
  SO_NODE_ADD_FIELD(camera, (nullptr));
  SO_NODE_ADD_FIELD(rotationStep, (10.0f));
  SO_NODE_ADD_FIELD(rotationSpeed, (0.5f));
  SO_NODE_ADD_FIELD(zoomFactor, (1.25f));
  SO_NODE_ADD_FIELD(enableMouse, (TRUE));
  SO_NODE_ADD_FIELD(enableKeys, (TRUE));
  SO_NODE_ADD_FIELD(interacting, (FALSE));
}

SoTFExaminer::~SoTFExaminer() = default;

void SoTFExaminer::warnOnce(const std::string& message) {
  if (warned_ == message) return;
  warned_ = message;
  SoDebugError::postWarning("SoTFExaminer", "%s", message.c_str());
}

SoCamera* SoTFExaminer::getCamera() {
  SoNode* n = camera.getValue();
  if (!n) return nullptr;
  if (!n->isOfType(SoCamera::getClassTypeId())) {
    warnOnce(std::string("SoTFExaminer.camera is ") + n->getTypeId().getName().getString() +
             ", not an SoCamera: events pass through");
    return nullptr;
  }
  return static_cast<SoCamera*>(n);
}

void SoTFExaminer::orbit(float yawDegrees, float pitchDegrees) {
  SoCamera* cam = getCamera();
  if (!cam || !std::isfinite(yawDegrees) || !std::isfinite(pitchDegrees)) return;
  const SbRotation orientation = cam->orientation.getValue();
  SbVec3f direction, up, right;
  orientation.multVec(SbVec3f(0, 0, -1), direction);
  orientation.multVec(SbVec3f(0, 1, 0), up);
  orientation.multVec(SbVec3f(1, 0, 0), right);
  const float distance = cam->focalDistance.getValue();
  const SbVec3f focal = cam->position.getValue() + direction * distance;
  // Dragging right turns the scene right, i.e. the camera left about the up axis.
  const SbRotation turn = SbRotation(up, -yawDegrees * kDegrees) * SbRotation(right, -pitchDegrees * kDegrees);
  SbVec3f newDirection;
  turn.multVec(direction, newDirection);
  cam->orientation.setValue(orientation * turn);
  cam->position.setValue(focal - newDirection * distance);
}

void SoTFExaminer::zoom(float factor) {
  SoCamera* cam = getCamera();
  if (!cam) return;
  if (!std::isfinite(factor) || factor <= 0.0f) return;
  if (cam->isOfType(SoOrthographicCamera::getClassTypeId())) {
    auto* ortho = static_cast<SoOrthographicCamera*>(cam);
    ortho->height.setValue(limited(ortho->height.getValue() / factor));
    return;
  }
  SbVec3f direction;
  cam->orientation.getValue().multVec(SbVec3f(0, 0, -1), direction);
  const float distance = cam->focalDistance.getValue();
  const SbVec3f focal = cam->position.getValue() + direction * distance;
  const float newDistance = limited(distance / factor);
  cam->focalDistance.setValue(newDistance);
  cam->position.setValue(focal - direction * newDistance);
}

void SoTFExaminer::handleEvent(SoHandleEventAction* action) {
  const SoEvent* event = action->getEvent();
  if (!event || action->isHandled() || !getCamera()) return;
  const float factor = zoomFactor.getValue();
  auto zoomBy = [&](bool in) {
    if (!(factor > 1.0f) || !std::isfinite(factor)) {
      warnOnce("SoTFExaminer.zoomFactor " + std::to_string(factor) + " is not > 1: no zoom");
      return;
    }
    zoom(in ? factor : 1.0f / factor);
  };
  if (enableMouse.getValue()) {
    if (SO_MOUSE_PRESS_EVENT(event, BUTTON1)) {
      dragging_ = true;
      lastPosition_ = event->getPosition();
      interacting.setValue(TRUE);
      action->setHandled();
      return;
    }
    if (dragging_ && SO_MOUSE_RELEASE_EVENT(event, BUTTON1)) {
      dragging_ = false;
      interacting.setValue(FALSE);
      action->setHandled();
      return;
    }
    if (dragging_ && event->isOfType(SoLocation2Event::getClassTypeId())) {
      const SbVec2s p = event->getPosition();
      const float speed = rotationSpeed.getValue();
      if (std::isfinite(speed)) orbit(float(p[0] - lastPosition_[0]) * speed, float(p[1] - lastPosition_[1]) * speed);
      lastPosition_ = p;
      action->setHandled();
      return;
    }
    if (SO_MOUSE_PRESS_EVENT(event, BUTTON4) || SO_MOUSE_PRESS_EVENT(event, BUTTON5)) {
      zoomBy(SO_MOUSE_PRESS_EVENT(event, BUTTON4));
      action->setHandled();
      return;
    }
  }
  if (enableKeys.getValue() && event->isOfType(SoKeyboardEvent::getClassTypeId())) {
    const auto* key = static_cast<const SoKeyboardEvent*>(event);
    if (key->getState() != SoButtonEvent::DOWN) return;
    const float step = std::isfinite(rotationStep.getValue()) ? rotationStep.getValue() : 0.0f;
    switch (key->getKey()) {
      case SoKeyboardEvent::LEFT_ARROW: orbit(-step, 0.0f); break;
      case SoKeyboardEvent::RIGHT_ARROW: orbit(step, 0.0f); break;
      case SoKeyboardEvent::UP_ARROW: orbit(0.0f, step); break;
      case SoKeyboardEvent::DOWN_ARROW: orbit(0.0f, -step); break;
      case SoKeyboardEvent::PAD_ADD:
      case SoKeyboardEvent::EQUAL: zoomBy(true); break;
      case SoKeyboardEvent::MINUS:
      case SoKeyboardEvent::PAD_SUBTRACT: zoomBy(false); break;
      default: return;
    }
    action->setHandled();
  }
}
