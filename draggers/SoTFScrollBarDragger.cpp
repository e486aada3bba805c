#include <ShapeTF/draggers/SoTFScrollBarDragger.h>

#include <Inventor/nodes/SoScale.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/sensors/SoFieldSensor.h>


namespace {
// draggers/geometry/SoTFScrollBarDragger.iv, embedded at build time (cmake/EmbedIv.cmake).
const char kGeometry[] =
#include "SoTFScrollBarDragger.ivh"
    ;
} // namespace

SO_KIT_SOURCE(SoTFScrollBarDragger);

void SoTFScrollBarDragger::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFDragger::initClass();
  SO_KIT_INIT_CLASS(SoTFScrollBarDragger, SoTFDragger, "SoTFDragger");
}

SoTFScrollBarDragger::SoTFScrollBarDragger() {
  SO_KIT_CONSTRUCTOR(SoTFScrollBarDragger);
  SO_KIT_ADD_CATALOG_ENTRY(thumbScale, SoScale, TRUE, geomSeparator, "", FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(handleSwitch, SoSwitch, TRUE, geomSeparator, "", TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handle, SoSeparator, TRUE, handleSwitch, handleActive, TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handleActive, SoSeparator, TRUE, handleSwitch, "", TRUE);
  SO_KIT_ADD_FIELD(thumbSize, (1.0f, 0.03f));
  // Read once per class; kept for the process like Coin's own dragger geometry.
  static SoNode* const geometry = [] {
    const char* const names[] = {"SoTFScrollBarDraggerHandle", "SoTFScrollBarDraggerHandleActive"};
    return readGeometry("SoTFScrollBarDragger.iv", kGeometry, names, 2);
  }();
  SO_KIT_INIT_INSTANCE();
  motion.setValue(HORIZONTAL);
  motion.setDefault(TRUE);
  setPartAsDefault("handle", findGeometry(geometry, "SoTFScrollBarDraggerHandle"));
  setPartAsDefault("handleActive", findGeometry(geometry, "SoTFScrollBarDraggerHandleActive"));
  showActivePart(false);
  sizeSensor_ = new SoFieldSensor(&SoTFScrollBarDragger::sizeChangedCB, this);
  sizeSensor_->setPriority(0);
  setUpConnections(TRUE, TRUE);
}

SoTFScrollBarDragger::~SoTFScrollBarDragger() { delete sizeSensor_; }

SbBool SoTFScrollBarDragger::setUpConnections(SbBool onoff, SbBool doitalways) {
  if (!sizeSensor_) return inherited::setUpConnections(onoff, doitalways);
  if (!doitalways && connectionsSetUp == onoff) return onoff;
  if (onoff) {
    inherited::setUpConnections(onoff, doitalways);
    sizeChangedCB(this, nullptr);
    if (sizeSensor_->getAttachedField() != &thumbSize) sizeSensor_->attach(&thumbSize);
  } else {
    if (sizeSensor_->getAttachedField()) sizeSensor_->detach();
    inherited::setUpConnections(onoff, doitalways);
  }
  return !(connectionsSetUp = onoff);
}

void SoTFScrollBarDragger::sizeChangedCB(void* data, SoSensor*) {
  auto* self = static_cast<SoTFScrollBarDragger*>(data);
  auto* scale = static_cast<SoScale*>(self->getAnyPart("thumbScale", TRUE));
  const SbVec2f s = self->thumbSize.getValue();
  scale->scaleFactor.setValue(s[0], s[1], 1.0f);
}
