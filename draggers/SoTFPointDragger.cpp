#include <ShapeTF/draggers/SoTFPointDragger.h>

#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>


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
  // Read once per class; kept for the process like Coin's own dragger geometry.
  static SoNode* const geometry = [] {
    const char* const names[] = {"SoTFPointDraggerHandle", "SoTFPointDraggerHandleActive"};
    return readGeometry("SoTFPointDragger.iv", kGeometry, names, 2);
  }();
  SO_KIT_INIT_INSTANCE();
  motion.setValue(PLANE);
  motion.setDefault(TRUE);
  setPartAsDefault("handle", findGeometry(geometry, "SoTFPointDraggerHandle"));
  setPartAsDefault("handleActive", findGeometry(geometry, "SoTFPointDraggerHandleActive"));
  showActivePart(false);
}

SoTFPointDragger::~SoTFPointDragger() = default;
