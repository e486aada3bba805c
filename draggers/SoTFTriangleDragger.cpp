#include <ShapeTF/draggers/SoTFTriangleDragger.h>

#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <cstring>

namespace {
// draggers/geometry/SoTFTriangleDragger.iv, embedded at build time (cmake/EmbedIv.cmake).
const char kGeometry[] =
#include "SoTFTriangleDragger.ivh"
    ;
} // namespace

SO_KIT_SOURCE(SoTFTriangleDragger);

void SoTFTriangleDragger::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFDragger::initClass();
  SO_KIT_INIT_CLASS(SoTFTriangleDragger, SoTFDragger, "SoTFDragger");
}

SoTFTriangleDragger::SoTFTriangleDragger() {
  SO_KIT_CONSTRUCTOR(SoTFTriangleDragger);
  SO_KIT_ADD_CATALOG_ENTRY(handleSwitch, SoSwitch, TRUE, geomSeparator, "", TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handle, SoSeparator, TRUE, handleSwitch, handleActive, TRUE);
  SO_KIT_ADD_CATALOG_ENTRY(handleActive, SoSeparator, TRUE, handleSwitch, "", TRUE);
  if (SO_KIT_IS_FIRST_INSTANCE()) {
    readDefaultParts("SoTFTriangleDragger.iv", kGeometry, static_cast<int>(std::strlen(kGeometry)));
  }
  SO_KIT_INIT_INSTANCE();
  motion.setValue(HORIZONTAL);
  motion.setDefault(TRUE);
  setPartAsDefault("handle", "SoTFTriangleDraggerHandle");
  setPartAsDefault("handleActive", "SoTFTriangleDraggerHandleActive");
  showActivePart(false);
}

SoTFTriangleDragger::~SoTFTriangleDragger() = default;
