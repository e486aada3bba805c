#include <ShapeTF/draggers/SoTFTriangleDragger.h>

#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>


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
  // Read once per class; kept for the process like Coin's own dragger geometry.
  static SoNode* const geometry = [] {
    const char* const names[] = {"SoTFTriangleDraggerHandle", "SoTFTriangleDraggerHandleActive"};
    return readGeometry("SoTFTriangleDragger.iv", kGeometry, names, 2);
  }();
  SO_KIT_INIT_INSTANCE();
  motion.setValue(HORIZONTAL);
  motion.setDefault(TRUE);
  setPartAsDefault("handle", findGeometry(geometry, "SoTFTriangleDraggerHandle"));
  setPartAsDefault("handleActive", findGeometry(geometry, "SoTFTriangleDraggerHandleActive"));
  showActivePart(false);
}

SoTFTriangleDragger::~SoTFTriangleDragger() = default;
