#include <ShapeTF/draggers/SoTFDragger.h>

#include <ShapeTF/nodes/IvFile.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <cstring>
#include <string>
#include <Inventor/sensors/SoFieldSensor.h>

SO_KIT_ABSTRACT_SOURCE(SoTFDragger);

void SoTFDragger::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_KIT_INIT_ABSTRACT_CLASS(SoTFDragger, SoDragger, "Dragger");
}

SoTFDragger::SoTFDragger() {
  SO_KIT_CONSTRUCTOR(SoTFDragger);
  SO_KIT_ADD_FIELD(translation, (0.0f, 0.0f, 0.0f));
  SO_KIT_ADD_FIELD(motion, (PLANE));
  SO_KIT_DEFINE_ENUM_VALUE(Motion, HORIZONTAL);
  SO_KIT_DEFINE_ENUM_VALUE(Motion, VERTICAL);
  SO_KIT_DEFINE_ENUM_VALUE(Motion, PLANE);
  SO_KIT_SET_SF_ENUM_TYPE(motion, Motion);
  SO_KIT_INIT_INSTANCE();

  addStartCallback(&SoTFDragger::startCB, this);
  addMotionCallback(&SoTFDragger::motionCB, this);
  addFinishCallback(&SoTFDragger::finishCB, this);
  // Priority 0: the geometry follows a written translation at once, also within a motion callback.
  translationSensor_ = new SoFieldSensor(&SoTFDragger::translationChangedCB, this);
  translationSensor_->setPriority(0);
  setUpConnections(TRUE, TRUE);
}

SoTFDragger::~SoTFDragger() { delete translationSensor_; }

SbBool SoTFDragger::setUpConnections(SbBool onoff, SbBool doitalways) {
  if (!translationSensor_) return inherited::setUpConnections(onoff, doitalways);
  if (!doitalways && connectionsSetUp == onoff) return onoff;
  if (onoff) {
    inherited::setUpConnections(onoff, doitalways);
    translationChangedCB(this, nullptr);
    if (translationSensor_->getAttachedField() != &translation) translationSensor_->attach(&translation);
  } else {
    if (translationSensor_->getAttachedField()) translationSensor_->detach();
    inherited::setUpConnections(onoff, doitalways);
  }
  return !(connectionsSetUp = onoff);
}

const SoPickedPoint* SoTFDragger::getPickedPointForStart(SoHandleEventAction* action) {
  if (pressChooser_) return pressChooser_(pressChooserData_, this, action);
  return inherited::getPickedPointForStart(action);
}

SoNode* SoTFDragger::findGeometry(SoNode* root, const char* name) {
  if (!root) return nullptr;
  SoSearchAction search;
  search.setName(name);
  search.setInterest(SoSearchAction::FIRST);
  search.setSearchingAll(TRUE);
  search.apply(root);
  return search.getPath() ? search.getPath()->getTail() : nullptr;
}

SoNode* SoTFDragger::readGeometry(const char* fileName, const char* compiledIn, const char* const* partNames,
                                  int partCount) {
  auto complete = [&](SoNode* root) {
    for (int i = 0; i < partCount; ++i)
      if (!findGeometry(root, partNames[i])) return false;
    return true;
  };
  SoInput file;
  if (file.openFile(fileName, TRUE)) {
    // Found on the search path; read through ShapeTF's checked reader, so that a file that is not
    // Inventor ASCII (a 3D Studio file would hang Coin's importer) is refused, not read.
    const std::string path = file.getCurFileName();
    file.closeFile();
    std::string error;
    SoSeparator* root = ShapeTF::readIvFile(path, &error);
    if (root) root->ref();
    if (root && complete(root)) return root;
    SoDebugError::postWarning("SoTFDragger::readGeometry", "%s: %s, using the compiled-in geometry", path.c_str(),
                              root ? "does not DEF every part the dragger needs" : error.c_str());
    if (root) root->unref();
  }
  SoInput buffer;
  buffer.setBuffer(compiledIn, std::strlen(compiledIn));
  SoSeparator* root = SoDB::readAll(&buffer);
  if (root) root->ref();
  return root;
}

void SoTFDragger::showActivePart(bool active) {
  SoInteractionKit::setSwitchValue(getAnyPart(switchPartName(), FALSE), active ? 1 : 0);
}

void SoTFDragger::translationChangedCB(void* data, SoSensor*) {
  auto* self = static_cast<SoTFDragger*>(data);
  SbMatrix m;
  m.setTranslate(self->translation.getValue());
  // Value-changed callbacks stay quiet: clients listen to the drag callbacks instead.
  const SbBool was = self->enableValueChangedCallbacks(FALSE);
  self->setMotionMatrix(m);
  self->enableValueChangedCallbacks(was);
}

void SoTFDragger::startCB(void* data, SoDragger*) { static_cast<SoTFDragger*>(data)->dragStart(); }
void SoTFDragger::motionCB(void* data, SoDragger*) { static_cast<SoTFDragger*>(data)->drag(); }
void SoTFDragger::finishCB(void* data, SoDragger*) { static_cast<SoTFDragger*>(data)->dragFinish(); }

void SoTFDragger::dragStart() {
  showActivePart(true);
  // The frame of the press stays the working space for the whole drag, so that translations the
  // client writes meanwhile do not move the projection plane.
  startLocalToWorld_ = getLocalToWorldMatrix();
  startLocal_ = getLocalStartingPoint();
  startTranslation_ = translation.getValue();
  dragDelta_ = SbVec3f(0, 0, 0);
  const int mode = motion.getValue();
  SbProjector* projector = nullptr;
  if (mode == PLANE) {
    planeProjector_.setPlane(SbPlane(SbVec3f(0, 0, 1), startLocal_));
    projector = &planeProjector_;
  } else {
    const SbVec3f dir = mode == VERTICAL ? SbVec3f(0, 1, 0) : SbVec3f(1, 0, 0);
    lineProjector_.setLine(SbLine(startLocal_, startLocal_ + dir));
    projector = &lineProjector_;
  }
  // The picked point of a line lies anywhere within the pick radius of the pointer; starting from
  // the pointer's own projection makes the motion follow the pointer exactly.
  projector->setViewVolume(getViewVolume());
  projector->setWorkingSpace(startLocalToWorld_);
  startLocal_ = projector->project(getNormalizedLocaterPosition());
}

void SoTFDragger::drag() {
  const int mode = motion.getValue();
  SbProjector* projector = mode == PLANE ? static_cast<SbProjector*>(&planeProjector_)
                                         : static_cast<SbProjector*>(&lineProjector_);
  projector->setViewVolume(getViewVolume());
  projector->setWorkingSpace(startLocalToWorld_);
  const SbVec3f hit = projector->project(getNormalizedLocaterPosition());
  SbVec3f delta = hit - startLocal_;
  delta[2] = 0.0f;
  if (mode == HORIZONTAL) delta[1] = 0.0f;
  if (mode == VERTICAL) delta[0] = 0.0f;
  dragDelta_ = delta;
  translation.setValue(startTranslation_ + delta);
}

void SoTFDragger::dragFinish() {
  showActivePart(false);
  dragDelta_ = SbVec3f(0, 0, 0);
}
