#include <ShapeTF/nodes/SoTransferEditor.h>

#include "../internal/TransferEditorController.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/draggers/SoTFTriangleDragger.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/actions/SoRayPickAction.h>
#include <Inventor/elements/SoViewportRegionElement.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoFieldSensor.h>

#include <algorithm>
#include <string>

SO_KIT_SOURCE(SoTransferEditor);

namespace {
void takeViewport(shapetf::internal::TransferEditorController& c, SoAction* action) {
  if (action->getState()->isElementEnabled(SoViewportRegionElement::getClassStackIndex()))
    c.setViewport(SoViewportRegionElement::get(action->getState()));
}

void fieldChangedCB(void* data, SoSensor* sensor) {
  auto* editor = static_cast<SoTransferEditor*>(data);
  SoField* field = static_cast<SoFieldSensor*>(sensor)->getAttachedField();
  editor->controller()->fieldChanged(field);
}
} // namespace

void SoTransferEditor::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams1D::initClass();
  SoTFParams2D::initClass();
  SoTFPointDragger::initClass();
  SoTFLineDragger::initClass();
  SoTFTriangleDragger::initClass();
  SoTFScrollBarDragger::initClass();
  SO_KIT_INIT_CLASS(SoTransferEditor, SoBaseKit, "BaseKit");
}

SoTransferEditor::SoTransferEditor() {
  SO_KIT_CONSTRUCTOR(SoTransferEditor);
  SO_KIT_ADD_CATALOG_ENTRY(topSeparator, SoSeparator, FALSE, this, "", FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(camera, SoOrthographicCamera, FALSE, topSeparator, lightModel, TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(lightModel, SoLightModel, FALSE, topSeparator, planeGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(planeGroup, SoSeparator, FALSE, topSeparator, histogramGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(histogramGroup, SoSeparator, FALSE, topSeparator, axisGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(axisGroup, SoSeparator, FALSE, topSeparator, colorBarGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(colorBarGroup, SoSeparator, FALSE, topSeparator, tissueLabelGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(tissueLabelGroup, SoSeparator, FALSE, topSeparator, readoutGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(readoutGroup, SoSeparator, FALSE, topSeparator, handleGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(handleGroup, SoSeparator, FALSE, topSeparator, "", FALSE);

#define SHAPETF_ADD_KIT_FIELD(type, name, value) SO_KIT_ADD_FIELD(name, value);
  SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(SHAPETF_ADD_KIT_FIELD)
#undef SHAPETF_ADD_KIT_FIELD
  SO_KIT_ADD_FIELD(histogram, (0.0f));
  SO_KIT_ADD_FIELD(histogramRange, (0.0f, 0.0f));
  SO_KIT_ADD_FIELD(jointHistogram, (0.0f));
  SO_KIT_ADD_FIELD(jointSize, (0, 0));
  SO_KIT_ADD_FIELD(jointValueRange, (0.0f, 0.0f));
  SO_KIT_ADD_FIELD(jointGradientRange, (0.0f, 0.0f));
  SO_KIT_DEFINE_ENUM_VALUE(Part, LOWER_LEFT);
  SO_KIT_DEFINE_ENUM_VALUE(Part, UPPER_LEFT);
  SO_KIT_DEFINE_ENUM_VALUE(Part, UPPER_RIGHT);
  SO_KIT_DEFINE_ENUM_VALUE(Part, LOWER_RIGHT);
  SO_KIT_DEFINE_ENUM_VALUE(Part, LEFT_SLOPE);
  SO_KIT_DEFINE_ENUM_VALUE(Part, RIGHT_SLOPE);
  SO_KIT_DEFINE_ENUM_VALUE(Part, PLATEAU);
  SO_KIT_SET_SF_ENUM_TYPE(selectedPart, Part);
  histogram.setNum(0);
  histogram.setDefault(TRUE);
  jointHistogram.setNum(0);
  jointHistogram.setDefault(TRUE);
  currentTrapezoidColors.setNum(0);
  currentTrapezoidColors.setDefault(TRUE);
  SO_KIT_INIT_INSTANCE();

  namespace L = shapetf::layout;
  auto* cam = static_cast<SoOrthographicCamera*>(getAnyPart("camera", TRUE));
  cam->position.setValue(0.5f * (L::kViewLeft + L::kViewRight), 0.5f * (L::kViewBottom + L::kViewTop), 5.0f);
  cam->height = L::kViewTop - L::kViewBottom;
  cam->aspectRatio = L::kAspect;
  cam->nearDistance = 1.0f;
  cam->farDistance = 10.0f;
  static_cast<SoLightModel*>(getAnyPart("lightModel", TRUE))->model = SoLightModel::BASE_COLOR;

  controller_ = std::make_unique<shapetf::internal::TransferEditorController>(this);
  setDefaultOnNonWritingFields();
  SoField* watched[] = {&params, &histogram, &histogramRange, &jointHistogram, &jointSize, &jointValueRange,
                        &jointGradientRange, &logHistogram, &selected, &isSimple,
                        &active, &useGlobalColors, &currentTrapezoidColors, &addTrapezoid, &removeSelected,
                        &undo, &redo, &zoom, &scroll, &modulateLutByAlpha, &showGlobalBar, &selectedPart};
  for (SoField* f : watched) {
    auto* sensor = new SoFieldSensor(&fieldChangedCB, this);
    // Synchronous: a command written by a script or a test has taken effect when the write returns.
    sensor->setPriority(0);
    sensor->attach(f);
    sensors_.push_back(sensor);
  }
}

void SoTransferEditor::copyEnumNames(const char* name, SoSFEnum& field) {
  int num = 0;
  const int* values = nullptr;
  const SbName* names = nullptr;
  if (!fieldData) return;
  const char* type = std::string(name) == "selectedPart" ? "Part" : name; // the enum types of the fields
  fieldData->getEnumData(type, num, values, names);
  if (num == 0) {
    // The enum values are registered by the first instance's constructor.
    auto* first = new SoTransferEditor;
    first->ref();
    first->unref();
    fieldData->getEnumData(type, num, values, names);
  }
  if (num > 0) field.setEnums(num, values, names);
}

std::vector<std::pair<int, shapetf::TrapezoidPart>> SoTransferEditor::getLastPressCandidates() const {
  std::vector<std::pair<int, shapetf::TrapezoidPart>> out;
  for (const auto& c : controller_->handles().pressCandidates())
    out.emplace_back(c.id.kind == shapetf::internal::HandleId::Part ? c.id.index : -1, c.id.part);
  return out;
}

SoTransferEditor::~SoTransferEditor() {
  for (SoFieldSensor* s : sensors_) delete s;
  controller_.reset();
}

void SoTransferEditor::setDefaultOnNonWritingFields() {
  // The parts are rebuilt from the fields: files carry only the fields.
  topSeparator.setDefault(TRUE);
  camera.setDefault(TRUE);
  lightModel.setDefault(TRUE);
  planeGroup.setDefault(TRUE);
  histogramGroup.setDefault(TRUE);
  axisGroup.setDefault(TRUE);
  colorBarGroup.setDefault(TRUE);
  tissueLabelGroup.setDefault(TRUE);
  readoutGroup.setDefault(TRUE);
  handleGroup.setDefault(TRUE);
  for (SoField* f : {static_cast<SoField*>(&pointerInside), static_cast<SoField*>(&pointerValue),
                     static_cast<SoField*>(&pointerOpacity), static_cast<SoField*>(&readout)})
    f->setDefault(TRUE);
  inherited::setDefaultOnNonWritingFields();
}

void SoTransferEditor::copyContents(const SoFieldContainer* from, SbBool copyConnections) {
  controller_->setReading(true); // copied fields are state, not commands
  inherited::copyContents(from, copyConnections);
  setAnyPart("handleGroup", new SoSeparator);
  controller_ = std::make_unique<shapetf::internal::TransferEditorController>(this);
  controller_->setReading(false);
}

SbBool SoTransferEditor::readInstance(SoInput* in, unsigned short flags) {
  controller_->setReading(true);
  const SbBool ok = inherited::readInstance(in, flags);
  controller_->setReading(false);
  return ok;
}

void SoTransferEditor::update() { controller_->refresh(); }

SoOrthographicCamera* SoTransferEditor::getCamera() {
  return static_cast<SoOrthographicCamera*>(getAnyPart("camera", TRUE));
}

SbVec3f SoTransferEditor::getPartGrabPoint(int index, shapetf::TrapezoidPart part) {
  controller_->refreshIfStale();
  return controller_->handles().grabPoint({shapetf::internal::HandleId::Part, index, part});
}

SbVec3f SoTransferEditor::getPlaneGrabPoint(int index, const shapetf::PlaneHandle& handle) {
  controller_->refreshIfStale();
  const int number = shapetf::planeHandleIndex(handle);
  if (number < 0) return SbVec3f(0, 0, 0);
  return controller_->handles().grabPoint({shapetf::internal::HandleId::Plane, index, {}, number});
}

SbVec3f SoTransferEditor::getColorPositionGrabPoint(int index) {
  controller_->refreshIfStale();
  return controller_->handles().grabPoint({shapetf::internal::HandleId::ColorPosition, index, {}});
}

SbVec3f SoTransferEditor::getScrollGrabPoint() {
  controller_->refreshIfStale();
  return controller_->handles().grabPoint({shapetf::internal::HandleId::Scroll, 0, {}});
}

SbVec3f SoTransferEditor::getZoomGrabPoint() {
  controller_->refreshIfStale();
  return controller_->handles().grabPoint({shapetf::internal::HandleId::Zoom, 0, {}});
}

std::size_t SoTransferEditor::getUndoCount() const {
  controller_->flushOutsideChange();
  return controller_->history().undoCount();
}

std::size_t SoTransferEditor::getRedoCount() const {
  controller_->flushOutsideChange();
  return controller_->history().redoCount();
}

void SoTransferEditor::GLRender(SoGLRenderAction* action) {
  takeViewport(*controller_, action);
  controller_->refreshIfStale();
  inherited::GLRender(action);
}

void SoTransferEditor::handleEvent(SoHandleEventAction* action) {
  takeViewport(*controller_, action);
  controller_->refreshIfStale();
  const SoEvent* event = action->getEvent();
  if (event && event->isOfType(SoKeyboardEvent::getClassTypeId()) &&
      handleKey(static_cast<const SoKeyboardEvent*>(event))) {
    action->setHandled();
    return;
  }
  const SbViewportRegion& vp = SoViewportRegionElement::get(action->getState());
  if (event && trackPointer.getValue() && event->isOfType(SoLocation2Event::getClassTypeId())) {
    controller_->pointerMoved(event->getNormalizedPosition(vp));
  }
  if (event && SO_MOUSE_PRESS_EVENT(event, BUTTON1)) {
    // The nearest handle takes the press (Shift: the next one), not the first one traversed.
    controller_->beginPress(action, vp, event->wasShiftDown() != FALSE);
    inherited::handleEvent(action);
    controller_->endPress();
    return;
  }
  inherited::handleEvent(action);
}

void SoTransferEditor::rayPick(SoRayPickAction* action) {
  takeViewport(*controller_, action);
  controller_->refreshIfStale();
  inherited::rayPick(action);
}

void SoTransferEditor::getBoundingBox(SoGetBoundingBoxAction* action) {
  takeViewport(*controller_, action);
  controller_->refreshIfStale();
  inherited::getBoundingBox(action);
}

void SoTransferEditor::callback(SoCallbackAction* action) {
  takeViewport(*controller_, action);
  controller_->refreshIfStale();
  inherited::callback(action);
}

bool SoTransferEditor::handleKey(const SoKeyboardEvent* event) {
  if (event->getState() != SoButtonEvent::DOWN) return false;
  const float z = zoom.getValue(), s = scroll.getValue();
  const bool ctrl = event->wasCtrlDown() != FALSE;
  const int step = event->wasShiftDown() ? 10 : 1;
  switch (event->getKey()) {
    case SoKeyboardEvent::LEFT_ARROW:
      if (!ctrl && controller_->nudge(-step, 0)) return true;
      scroll = std::max(0.0f, s - 0.1f);
      return true;
    case SoKeyboardEvent::RIGHT_ARROW:
      if (!ctrl && controller_->nudge(step, 0)) return true;
      scroll = std::min(1.0f, s + 0.1f);
      return true;
    case SoKeyboardEvent::UP_ARROW: return controller_->nudge(0, step);
    case SoKeyboardEvent::DOWN_ARROW: return controller_->nudge(0, -step);
    case SoKeyboardEvent::TAB: return controller_->cycleFocus(!event->wasShiftDown());
    case SoKeyboardEvent::DELETE: removeSelected.touch(); return true;
    case SoKeyboardEvent::Z:
      if (!event->wasCtrlDown()) return false;
      undo.touch();
      return true;
    case SoKeyboardEvent::Y:
      if (!event->wasCtrlDown()) return false;
      redo.touch();
      return true;
    case SoKeyboardEvent::PAD_ADD:
    case SoKeyboardEvent::EQUAL: zoom = std::min(shapetf::kMaxZoom, z * 1.5f); return true;
    case SoKeyboardEvent::PAD_SUBTRACT:
    case SoKeyboardEvent::MINUS: zoom = std::max(shapetf::kMinZoom, z / 1.5f); return true;
    default: return false;
  }
}
