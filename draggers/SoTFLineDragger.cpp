#include <ShapeTF/draggers/SoTFLineDragger.h>

#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/sensors/SoFieldSensor.h>


namespace {
// draggers/geometry/SoTFLineDragger.iv, embedded at build time (cmake/EmbedIv.cmake).
const char kGeometry[] =
#include "SoTFLineDragger.ivh"
    ;
} // namespace

SO_KIT_SOURCE(SoTFLineDragger);

void SoTFLineDragger::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFDragger::initClass();
  SO_KIT_INIT_CLASS(SoTFLineDragger, SoTFDragger, "SoTFDragger");
}

SoTFLineDragger::SoTFLineDragger() {
  SO_KIT_CONSTRUCTOR(SoTFLineDragger);
  SO_KIT_ADD_CATALOG_ENTRY(lineCoords, SoCoordinate3, TRUE, geomSeparator, "", FALSE);
  SO_KIT_ADD_CATALOG_ENTRY(handleSwitch, SoSwitch, TRUE, geomSeparator, "", TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handle, SoSeparator, TRUE, handleSwitch, handleActive, TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handleActive, SoSeparator, TRUE, handleSwitch, "", TRUE);
  SO_KIT_ADD_FIELD(point0, (0.0f, 0.0f, 0.0f));
  SO_KIT_ADD_FIELD(point1, (1.0f, 0.0f, 0.0f));
  // Read once per class; kept for the process like Coin's own dragger geometry.
  static SoNode* const geometry = [] {
    const char* const names[] = {"SoTFLineDraggerHandle", "SoTFLineDraggerHandleActive"};
    return readGeometry("SoTFLineDragger.iv", kGeometry, names, 2);
  }();
  SO_KIT_INIT_INSTANCE();
  setPartAsDefault("handle", findGeometry(geometry, "SoTFLineDraggerHandle"));
  setPartAsDefault("handleActive", findGeometry(geometry, "SoTFLineDraggerHandleActive"));
  showActivePart(false);
  point0Sensor_ = new SoFieldSensor(&SoTFLineDragger::pointsChangedCB, this);
  point1Sensor_ = new SoFieldSensor(&SoTFLineDragger::pointsChangedCB, this);
  point0Sensor_->setPriority(0);
  point1Sensor_->setPriority(0);
  setUpConnections(TRUE, TRUE);
}

SoTFLineDragger::~SoTFLineDragger() {
  delete point0Sensor_;
  delete point1Sensor_;
}

SbBool SoTFLineDragger::setUpConnections(SbBool onoff, SbBool doitalways) {
  if (!point0Sensor_) return inherited::setUpConnections(onoff, doitalways);
  if (!doitalways && connectionsSetUp == onoff) return onoff;
  if (onoff) {
    inherited::setUpConnections(onoff, doitalways);
    pointsChangedCB(this, nullptr);
    if (point0Sensor_->getAttachedField() != &point0) point0Sensor_->attach(&point0);
    if (point1Sensor_->getAttachedField() != &point1) point1Sensor_->attach(&point1);
  } else {
    if (point0Sensor_->getAttachedField()) point0Sensor_->detach();
    if (point1Sensor_->getAttachedField()) point1Sensor_->detach();
    inherited::setUpConnections(onoff, doitalways);
  }
  return !(connectionsSetUp = onoff);
}

void SoTFLineDragger::pointsChangedCB(void* data, SoSensor*) {
  auto* self = static_cast<SoTFLineDragger*>(data);
  auto* coords = static_cast<SoCoordinate3*>(self->getAnyPart("lineCoords", TRUE));
  const SbVec3f ends[2] = {self->point0.getValue(), self->point1.getValue()};
  coords->point.setValues(0, 2, ends);
  coords->point.setNum(2);
}
