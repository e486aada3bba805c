#include <ShapeTF/draggers/SoTFPointDragger.h>

#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <cstring>

namespace {
// draggers/geometry/SoTFPointDragger.iv, embedded at build time (cmake/EmbedIv.cmake).
const char kGeometry[] =
#include "SoTFPointDragger.ivh"
    ;
} // namespace

SO_KIT_SOURCE(SoTFPointDragger);

void SoTFPointDragger::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFDragger::initClass();
  SO_KIT_INIT_CLASS(SoTFPointDragger, SoTFDragger, "SoTFDragger");
}

SoTFPointDragger::SoTFPointDragger() {
  SO_KIT_CONSTRUCTOR(SoTFPointDragger);
  SO_KIT_ADD_CATALOG_ENTRY(handleSwitch, SoSwitch, TRUE, geomSeparator, "", TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handle, SoSeparator, TRUE, handleSwitch, handleActive, TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handleActive, SoSeparator, TRUE, handleSwitch, "", TRUE);
  if (SO_KIT_IS_FIRST_INSTANCE()) {
    readDefaultParts("SoTFPointDragger.iv", kGeometry, static_cast<int>(std::strlen(kGeometry)));
  }
  SO_KIT_INIT_INSTANCE();
  motion.setValue(PLANE);
  motion.setDefault(TRUE);
  setPartAsDefault("handle", "SoTFPointDraggerHandle");
  setPartAsDefault("handleActive", "SoTFPointDraggerHandleActive");
  showActivePart(false);
}

SoTFPointDragger::~SoTFPointDragger() = default;
