#include "PeerScene.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OrbitCamera.h>
#if PEER_HAVE_RAYCASTER
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#endif

#include <Inventor/SoOutput.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/fields/SoField.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace peers {
namespace {

shapetf::VoxelType rawType(const std::string& name) {
  static const std::pair<const char*, shapetf::VoxelType> kTypes[] = {
      {"uint8", shapetf::VoxelType::UNSIGNED_BYTE}, {"int8", shapetf::VoxelType::SIGNED_BYTE},
      {"uint16", shapetf::VoxelType::UNSIGNED_SHORT}, {"int16", shapetf::VoxelType::SHORT},
      {"int32", shapetf::VoxelType::INT},           {"float32", shapetf::VoxelType::FLOAT}};
  for (const auto& t : kTypes)
    if (name == t.first) return t.second;
  throw shapetf::Error("--raw-type \"" + name + "\" is not uint8, int8, uint16, int16, int32 or float32");
}

shapetf::Volume load(const SceneOptions& o) {
  if (o.volume.empty()) return shapetf::makeHeadPhantom(o.phantomSize);
  shapetf::VolumeLoadOptions load;
  load.fileName = o.volume;
  if (o.rawDims[0] > 0) {
    load.format = shapetf::VolumeFormat::RAW;
    load.voxelType = rawType(o.rawType);
    load.dimensions = o.rawDims;
    load.spacing = o.rawSpacing;
  }
  return shapetf::loadVolume(load);
}

float smallestSpacing(const shapetf::Volume& v) { return std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2])); }

// Samples of spacing `distance` voxels across the box along the unit view direction n: the
// slicer's slice count, and the step count of a ray through the box's full depth.
int samplesAcross(const shapetf::Volume& v, shapetf::Vec3 n, float distance) {
  const shapetf::Vec3 s = shapetf::volumeBox(v).size();
  const float extent = std::fabs(n.x) * s.x + std::fabs(n.y) * s.y + std::fabs(n.z) * s.z;
  return std::clamp(static_cast<int>(std::lround(extent / (distance * smallestSpacing(v)))), 1, 8192);
}

SoNode* makeRenderer(const SceneOptions& o) {
  if (o.renderer == "slicer" || o.renderer == "slicer-post") {
    auto* slicer = new SoVolumeSlicer;
    slicer->shading = o.shading ? TRUE : FALSE;
    // By name, so that the bench builds with and without the pre-integrated slicer; without that
    // field the slicer only classifies after interpolation anyway.
    if (o.renderer == "slicer-post")
      if (SoField* classification = slicer->getField("classification")) classification->set("POST");
    return slicer;
  }
#if PEER_HAVE_RAYCASTER
  if (o.renderer.rfind("raycast", 0) == 0) {
    auto* caster = new SoVolumeRaycaster;
    caster->shading = o.shading ? TRUE : FALSE;
    caster->sampleDistance = o.sampleDistance;
    if (o.renderer == "raycast-cpu") caster->backend = SoVolumeRaycaster::CPU;
    if (o.renderer == "raycast-gpu") caster->backend = SoVolumeRaycaster::GPU;
    // One sample per step everywhere, as VTK's mappers: the node without its edge refinement.
    if (o.renderer == "raycast-unrefined") caster->edgeRefinement = 1;
    return caster;
  }
#endif
  throw shapetf::Error("renderer \"" + o.renderer + "\" is not one of " PEER_RENDERER_NAMES);
}

} // namespace

bool knownRenderer(const std::string& name) {
  return name == "slicer" || name == "slicer-post" || (PEER_HAVE_RAYCASTER && (name == "raycast" || name == "raycast-cpu" || name == "raycast-gpu" ||
                                                                         name == "raycast-unrefined"));
}

PeerScene::PeerScene(const SceneOptions& options) : options_(options) {
  const auto t0 = std::chrono::steady_clock::now();
  shapetf::Volume loaded = load(options_);
  if (options_.valueOffsetGiven) {
    const float shift = options_.valueOffset - loaded.valueOffset;
    loaded.valueOffset = options_.valueOffset;
    loaded.minValue += shift;
    loaded.maxValue += shift;
  }
  volume_ = std::make_shared<const shapetf::Volume>(std::move(loaded));
  loadMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  std::string error;
  tfRoot_ = ShapeTF::readIvFile(options_.tf, &error);
  if (!tfRoot_) throw shapetf::Error(error);
  tfRoot_->ref();
  params_ = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(tfRoot_, SoTFParams1D::getClassTypeId()));
  if (!params_) throw shapetf::Error(options_.tf + ": holds no SoTFParams1D node");
  engine_ = new SoLUT1D;
  engine_->ref();
  engine_->params.setValue(params_);
  engine_->bitsUsed.connectFrom(&params_->bitsUsed);

  root_ = new SoSeparator;
  root_->ref();
  root_->addChild(ShapeTF::makeOrbitCamera(shapetf::volumeBox(*volume_), 0.0f, 0.0f, 1, 1));
  auto* callback = new SoCallback;
  callback->setCallback(perFrame, this);
  root_->addChild(callback);
  auto* lut = new SoLut;
  lut->arrayColor.connectFrom(&engine_->arrayColor);
  lut->arrayAlpha.connectFrom(&engine_->arrayAlpha);
  lut->bitsUsed.connectFrom(&params_->bitsUsed);
  lut->dataRange.connectFrom(&params_->dataRange);
  root_->addChild(lut);
  renderer_ = makeRenderer(options_);
  root_->addChild(renderer_);
}

PeerScene::~PeerScene() {
  if (root_) root_->unref();
  if (engine_) engine_->unref();
  if (tfRoot_) tfRoot_->unref();
}

SoNode* PeerScene::root() const { return root_; }

void PeerScene::perFrame(void* data, SoAction* action) {
  auto* self = static_cast<PeerScene*>(data);
  const bool gl = action->isOfType(SoGLRenderAction::getClassTypeId());
  if (!gl && !action->isOfType(SoGetBoundingBoxAction::getClassTypeId()) && !action->isOfType(SoCallbackAction::getClassTypeId()))
    return;
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(), self->volume_, 1);
  if (gl && self->glRenderer_.empty()) {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    self->glRenderer_ = name ? name : "unknown";
  }
}

void PeerScene::setView(float azimuthDegrees, float elevationDegrees, int width, int height) {
  root_->replaceChild(0, ShapeTF::makeOrbitCamera(shapetf::volumeBox(*volume_), azimuthDegrees, elevationDegrees, width, height));
  // No transform above the volume: the world view direction is the object-space one.
  samples_ = samplesAcross(*volume_, ShapeTF::orbitDirection(azimuthDegrees, elevationDegrees), options_.sampleDistance);
  if (options_.renderer.rfind("slicer", 0) == 0) static_cast<SoVolumeSlicer*>(renderer_)->numSlices = samples_;
}

void PeerScene::changeTf() {
  if (params_->getNumTrapezoids() < 1) throw shapetf::Error(options_.tf + ": the TF has no trapezoid to change");
  SoTrapezoid* first = params_->getTrapezoid(0);
  first->height = first->height.getValue() * 0.8f;
}

std::string PeerScene::writeTf() const {
  SoOutput out;
  out.setBuffer(std::malloc(4096), 4096, std::realloc);
  SoWriteAction writer(&out);
  writer.apply(params_);
  void* buffer = nullptr;
  std::size_t size = 0;
  out.getBuffer(buffer, size);
  std::string text(static_cast<const char*>(buffer), size);
  std::free(buffer);
  return text;
}

std::string PeerScene::nodeName() const {
  std::string name = renderer_->getTypeId().getName().getString();
#if PEER_HAVE_RAYCASTER
  if (renderer_->isOfType(SoVolumeRaycaster::getClassTypeId())) {
    const auto backend = static_cast<SoVolumeRaycaster*>(renderer_)->getLastBackend();
    name += backend == SoVolumeRaycaster::CPU ? " (CPU backend)" : backend == SoVolumeRaycaster::GPU ? " (GPU backend)" : "";
  }
#endif
  return name;
}

} // namespace peers
