#include "SliceScene.h"

#include "core/RayCasterFixture.h"

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>

namespace shapetf::test {
namespace {

void setVolume(void* data, SoAction* action) {
  if (!action->isOfType(SoGLRenderAction::getClassTypeId()) && !action->isOfType(SoGetBoundingBoxAction::getClassTypeId()) &&
      !action->isOfType(SoCallbackAction::getClassTypeId()))
    return;
  auto* scene = static_cast<SliceScene*>(data);
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(), scene->volume, scene->revision);
}

} // namespace

std::shared_ptr<const Volume> phantom(int size) { return std::make_shared<const Volume>(makeHeadPhantom(size)); }

// The core ray caster tests' table, its bone ramp shallower (opacity 0.08 from 1380 HU on).
Classification phantomTable(float vesselAlpha) { return vesselBoneTable(vesselAlpha, 0.08f, 6000.0f); }

SliceScene::SliceScene(std::shared_ptr<const Volume> v, float azimuth, float elevation, int w, int h)
    : volume(std::move(v)), width(w), height(h) {
  root = new SoSeparator;
  root->ref();
  camera = ShapeTF::makeOrbitCamera(volumeBox(*volume), azimuth, elevation, w, h);
  root->addChild(camera);
  source = new SoCallback;
  source->setCallback(setVolume, this);
  root->addChild(source);
  lut = new SoLut;
  root->addChild(lut);
  slicer = new SoVolumeSlicer;
  root->addChild(slicer);
}

SliceScene::~SliceScene() { root->unref(); }

void SliceScene::setTable(const Classification& table) {
  const int n = table.size();
  lut->arrayColor.setNum(n);
  lut->arrayAlpha.setNum(n);
  SbColor* c = lut->arrayColor.startEditing();
  float* a = lut->arrayAlpha.startEditing();
  for (int i = 0; i < n; ++i) {
    c[i].setValue(table.rgba[4 * static_cast<std::size_t>(i)], table.rgba[4 * static_cast<std::size_t>(i) + 1],
                  table.rgba[4 * static_cast<std::size_t>(i) + 2]);
    a[i] = table.rgba[4 * static_cast<std::size_t>(i) + 3];
  }
  lut->arrayColor.finishEditing();
  lut->arrayAlpha.finishEditing();
  lut->dataRange.setValue(table.dataMin, table.dataMax);
  int bits = 0;
  while ((1 << bits) < n) ++bits;
  lut->bitsUsed = bits;
}

std::vector<std::uint8_t> SliceScene::reference() const { return reference({}, nullptr, nullptr); }

std::vector<std::uint8_t> SliceScene::reference(ReferenceOptions options, const ReferenceView* view,
                                                const Vec3* viewDirection) const {
  const auto table = lut->getTable();
  Vec3 dir;
  if (viewDirection) {
    dir = *viewDirection;
  } else {
    const SbVec3f d = camera->getViewVolume(static_cast<float>(width) / static_cast<float>(height)).getProjectionDirection();
    dir = {d[0], d[1], d[2]};
  }
  // numSlices 0 (automatic): the count of the slicer's last frame.
  const int slices = slicer->numSlices.getValue() > 0 ? slicer->numSlices.getValue() : slicer->getStatistics().slices;
  const SlicePlanes planes = slicer->textureMode.getValue() == SoVolumeSlicer::TEXTURE_2D
                                 ? objectAlignedPlanes(volumeBox(*volume), dir, slices)
                                 : viewAlignedPlanes(volumeBox(*volume), dir, slices);
  const int m = slicer->compositing.getValue();
  const CompositingMode mode =
      m == SoVolumeSlicer::MIP ? CompositingMode::Mip : (m == SoVolumeSlicer::AIP ? CompositingMode::Aip : CompositingMode::Alpha);
  ShadingParameters shading;
  shading.enabled = slicer->shading.getValue() && slicer->textureMode.getValue() == SoVolumeSlicer::TEXTURE_3D;
  options.classification = slicer->classification.getValue() == SoVolumeSlicer::PREINTEGRATED ? ClassificationMode::PreIntegrated
                                                                                               : ClassificationMode::Post;
  options.referenceThickness = slicer->opacityUnitDistance.getValue();
  options.subSlabs = slicer->getSlabSamples();
  options.jitter = slicer->jitter.getValue() != FALSE;
  options.interpolation = slicer->interpolation.getValue() == SoVolumeSlicer::CUBIC && !slicer->interacting.getValue() &&
                                  slicer->textureMode.getValue() == SoVolumeSlicer::TEXTURE_3D
                              ? Interpolation::Cubic
                              : Interpolation::Linear;
  return compositeReference(*volume, table ? *table : Classification{}, planes, mode, shading,
                            view ? *view : ShapeTF::referenceView(*camera, width, height), {0, 0, 0}, options);
}

} // namespace shapetf::test
