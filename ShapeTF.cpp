#include <ShapeTF/ShapeTF.h>

#include <ShapeTF/draggers/SoTFDragger.h>
#include <ShapeTF/draggers/SoTFLineDragger.h>
#include <ShapeTF/draggers/SoTFPointDragger.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/draggers/SoTFTriangleDragger.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/elements/SoLutElement.h>
#include <ShapeTF/elements/SoGradientVolumeElement.h>
#include <ShapeTF/nodes/SoGradientVolume.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/engines/SoLUT2D.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFCommand.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFExaminer.h>
#include <ShapeTF/nodes/SoTFParams.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTFViewportGroup.h>
#include <ShapeTF/nodes/SoTransferEditor.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/render/HeadlessGL.h>

#include <ShapeTF/internal/LeanWrite.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInteraction.h>
#include <Inventor/nodekits/SoNodeKit.h>

#include <algorithm>
#include <string>

namespace ShapeTF {

void init() {
  SoDB::init();
  SoNodeKit::init();
  SoInteraction::init();
  // Each initClass() returns at once when its type is already registered, which makes init()
  // idempotent without a flag of its own.
  SoLoadedVolumeElement::initClass();
  SoLutElement::initClass();
  SoTrapezoid::initClass();
  SoGlobalLUT::initClass();
  SoTFParams::initClass();
  SoTFParams1D::initClass();
  SoLUT1D::initClass();
  SoTFViewportGroup::initClass();
  SoTFDragger::initClass();
  SoTFPointDragger::initClass();
  SoTFLineDragger::initClass();
  SoTFTriangleDragger::initClass();
  SoTFScrollBarDragger::initClass();
  SoTransferEditor::initClass();
  SoLut::initClass();
  SoVolumeSlicer::initClass();
  SoVolumeRaycaster::initClass();
  SoPCA::initClass();
  SoTFEditorGUI::initClass();
  SoTFExaminer::initClass();
  SoLoadRaw::initClass();
  SoTFCommand::initClass();
  // 2D transfer functions (issue 16).
  SoTrapezoid2D::initClass();
  SoTFParams2D::initClass();
  SoLUT2D::initClass();
  SoGradientVolumeElement::initClass();
  SoGradientVolume::initClass();
  // Connected fields are written as their connections only (issue 14: lean written networks).
  for (SoType type : {SoGlobalLUT::getClassTypeId(), SoTFParams1D::getClassTypeId(), SoTFViewportGroup::getClassTypeId(),
                      SoTransferEditor::getClassTypeId(), SoLut::getClassTypeId(), SoVolumeSlicer::getClassTypeId(),
                      SoVolumeRaycaster::getClassTypeId(), SoPCA::getClassTypeId(), SoTFEditorGUI::getClassTypeId(),
                      SoTFExaminer::getClassTypeId(), SoLoadRaw::getClassTypeId(), SoTFCommand::getClassTypeId(),
                      SoTrapezoid::getClassTypeId(), SoTFParams2D::getClassTypeId(),
                      SoGradientVolume::getClassTypeId()}) {
    ShapeTF::internal::writeConnectedFieldsLean(type);
  }
}

bool isInitialized() { return SoLUT1D::getClassTypeId() != SoType::badType(); }

} // namespace ShapeTF

extern "C" void shapetf_init(void) { ShapeTF::init(); }

extern "C" int shapetf_enable_headless_rendering(char* error, int errorSize) {
  std::string message;
  const bool ok = ShapeTF::enableHeadlessRendering(&message);
  if (error && errorSize > 0) {
    const std::size_t n = std::min<std::size_t>(message.size(), std::size_t(errorSize - 1));
    message.copy(error, n);
    error[n] = '\0';
  }
  return ok ? 1 : 0;
}
