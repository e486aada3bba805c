#include <ShapeTF/nodes/SoTransferEditor.h>

#include "../internal/TransferEditorController.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/draggers/SoTFTriangleDragger.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoFieldSensor.h>

#include <algorithm>

SO_KIT_SOURCE(SoTransferEditor);

namespace {
void fieldChangedCB(void* data, SoSensor* sensor) {
  auto* editor = static_cast<SoTransferEditor*>(data);
  SoField* field = static_cast<SoFieldSensor*>(sensor)->getAttachedField();
  editor->controller()->fieldChanged(field);
}
} // namespace

void SoTransferEditor::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams1D::initClass();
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
  SO_KIT_ADD_CATALOG_ENTRY(lightModel, SoLightModel, FALSE, topSeparator, histogramGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(histogramGroup, SoSeparator, FALSE, topSeparator, axisGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(axisGroup, SoSeparator, FALSE, topSeparator, colorBarGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(colorBarGroup, SoSeparator, FALSE, topSeparator, handleGroup, FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(handleGroup, SoSeparator, FALSE, topSeparator, "", FALSE);

  SO_KIT_ADD_FIELD(params, (nullptr));
  SO_KIT_ADD_FIELD(histogram, (0.0f));
  SO_KIT_ADD_FIELD(histogramRange, (0.0f, 0.0f));
  SO_KIT_ADD_FIELD(logHistogram, (FALSE));
  SO_KIT_ADD_FIELD(selected, (-1));
  SO_KIT_ADD_FIELD(isSimple, (FALSE));
  SO_KIT_ADD_FIELD(active, (FALSE));
  SO_KIT_ADD_FIELD(useGlobalColors, (FALSE));
  SO_KIT_ADD_FIELD(currentTrapezoidColors, (SbColor(1, 1, 1)));
  SO_KIT_ADD_FIELD(addTrapezoid, ());
  SO_KIT_ADD_FIELD(removeSelected, ());
  SO_KIT_ADD_FIELD(undo, ());
  SO_KIT_ADD_FIELD(redo, ());
  SO_KIT_ADD_FIELD(zoom, (1.0f));
  SO_KIT_ADD_FIELD(scroll, (0.0f));
  SO_KIT_ADD_FIELD(modulateLutByAlpha, (TRUE));
  SO_KIT_ADD_FIELD(showGlobalBar, (TRUE));
  histogram.setNum(0);
  histogram.setDefault(TRUE);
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
  SoField* watched[] = {&params, &histogram, &histogramRange, &logHistogram, &selected, &isSimple,
                        &active, &useGlobalColors, &currentTrapezoidColors, &addTrapezoid, &removeSelected,
                        &undo, &redo, &zoom, &scroll, &modulateLutByAlpha, &showGlobalBar};
  for (SoField* f : watched) {
    auto* sensor = new SoFieldSensor(&fieldChangedCB, this);
    // Synchronous: a command written by a script or a test has taken effect when the write returns.
    sensor->setPriority(0);
    sensor->attach(f);
    sensors_.push_back(sensor);
  }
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
  histogramGroup.setDefault(TRUE);
  axisGroup.setDefault(TRUE);
  colorBarGroup.setDefault(TRUE);
  handleGroup.setDefault(TRUE);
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

std::size_t SoTransferEditor::getUndoCount() const { return controller_->history().undoCount(); }
std::size_t SoTransferEditor::getRedoCount() const { return controller_->history().redoCount(); }

void SoTransferEditor::GLRender(SoGLRenderAction* action) {
  controller_->refreshIfStale();
  inherited::GLRender(action);
}

void SoTransferEditor::handleEvent(SoHandleEventAction* action) {
  controller_->refreshIfStale();
  const SoEvent* event = action->getEvent();
  if (event && event->isOfType(SoKeyboardEvent::getClassTypeId()) &&
      handleKey(static_cast<const SoKeyboardEvent*>(event))) {
    action->setHandled();
    return;
  }
  inherited::handleEvent(action);
}

void SoTransferEditor::rayPick(SoRayPickAction* action) {
  controller_->refreshIfStale();
  inherited::rayPick(action);
}

void SoTransferEditor::getBoundingBox(SoGetBoundingBoxAction* action) {
  controller_->refreshIfStale();
  inherited::getBoundingBox(action);
}

void SoTransferEditor::callback(SoCallbackAction* action) {
  controller_->refreshIfStale();
  inherited::callback(action);
}

bool SoTransferEditor::handleKey(const SoKeyboardEvent* event) {
  if (event->getState() != SoButtonEvent::DOWN) return false;
  const float z = zoom.getValue(), s = scroll.getValue();
  switch (event->getKey()) {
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
    case SoKeyboardEvent::LEFT_ARROW: scroll = std::max(0.0f, s - 0.1f); return true;
    case SoKeyboardEvent::RIGHT_ARROW: scroll = std::min(1.0f, s + 0.1f); return true;
    default: return false;
  }
}
