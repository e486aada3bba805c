#include <ShapeTF/nodes/SoVolumeRaycaster.h>

#include <ShapeTF/internal/RaycastContexts.h>
#include <ShapeTF/internal/RaycastRenderer.h>

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/elements/SoLutElement.h>
#include <ShapeTF/elements/SoVolumeOrientationScope.h>

#include <Inventor/SbPlane.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/elements/SoCacheElement.h>
#include <Inventor/elements/SoClipPlaneElement.h>
#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/elements/SoModelMatrixElement.h>
#include <Inventor/elements/SoProjectionMatrixElement.h>
#include <Inventor/elements/SoViewingMatrixElement.h>
#include <Inventor/elements/SoViewportRegionElement.h>
#include <Inventor/errors/SoDebugError.h>

#include <algorithm>
#include <cmath>

SO_NODE_SOURCE(SoVolumeRaycaster);

namespace {

// The largest single 3D texture of the GPU path (the slicer's default brick limit).
constexpr std::size_t kMaxTextureBytes = std::size_t{512} << 20;

shapetf::Matrix4 toMatrix4(const SbMatrix& m) {
  shapetf::Matrix4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = m[i][j];
  return r;
}

} // namespace

void SoVolumeRaycaster::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFVolumeShape::initClass(); // the shape: bounding box, primitives, pick, draw styles
  SO_NODE_INIT_CLASS(SoVolumeRaycaster, SoTFVolumeShape, "SoTFVolumeShape");
}

SoVolumeRaycaster::SoVolumeRaycaster() : contexts_(std::make_unique<shapetf::internal::RaycastContexts>()) {
  SO_NODE_CONSTRUCTOR(SoVolumeRaycaster);
  SO_NODE_ADD_FIELD(compositing, (ALPHA));
  SO_NODE_ADD_FIELD(sampleDistance, (1.0f));
  SO_NODE_ADD_FIELD(terminationThreshold, (0.99f));
  SO_NODE_ADD_FIELD(skipEmptySpace, (TRUE));
  SO_NODE_ADD_FIELD(shading, (FALSE));
  SO_NODE_ADD_FIELD(classification, (PREINTEGRATED));
  SO_NODE_ADD_FIELD(preIntegrationQuality, (0.5f));
  SO_NODE_ADD_FIELD(jitter, (FALSE));
  SO_NODE_ADD_FIELD(interacting, (FALSE));
  SO_NODE_ADD_FIELD(interactiveSampleDistance, (2.0f));
  SO_NODE_ADD_FIELD(interactiveHalfResolution, (TRUE));
  SO_NODE_ADD_FIELD(backend, (AUTO));
  SO_NODE_ADD_FIELD(interpolation, (LINEAR));
  SO_NODE_ADD_FIELD(edgeRefinement, (kDefaultEdgeRefinement));
  SO_NODE_ADD_FIELD(edgeThreshold, (kDefaultEdgeThreshold));
  SO_NODE_DEFINE_ENUM_VALUE(Compositing, ALPHA);
  SO_NODE_DEFINE_ENUM_VALUE(Compositing, MIP);
  SO_NODE_DEFINE_ENUM_VALUE(Compositing, AIP);
  SO_NODE_SET_SF_ENUM_TYPE(compositing, Compositing);
  SO_NODE_DEFINE_ENUM_VALUE(Backend, AUTO);
  SO_NODE_DEFINE_ENUM_VALUE(Backend, GPU);
  SO_NODE_DEFINE_ENUM_VALUE(Backend, CPU);
  SO_NODE_SET_SF_ENUM_TYPE(backend, Backend);
  SO_NODE_DEFINE_ENUM_VALUE(Classification, POST);
  SO_NODE_DEFINE_ENUM_VALUE(Classification, PREINTEGRATED);
  SO_NODE_SET_SF_ENUM_TYPE(classification, Classification);
  SO_NODE_DEFINE_ENUM_VALUE(Interpolation, LINEAR);
  SO_NODE_DEFINE_ENUM_VALUE(Interpolation, CUBIC);
  SO_NODE_SET_SF_ENUM_TYPE(interpolation, Interpolation);
}

SoVolumeRaycaster::~SoVolumeRaycaster() = default;

int SoVolumeRaycaster::getContextCount() const { return static_cast<int>(contexts_->contextCount()); }

shapetf::RayCasterStatistics SoVolumeRaycaster::getCasterStatistics() const {
  return caster_ ? caster_->statistics() : shapetf::RayCasterStatistics{};
}

void SoVolumeRaycaster::warn(const std::string& message) {
  if (!message.empty()) frameWarnings_ += message + ". ";
}

void SoVolumeRaycaster::postFrameWarnings() {
  if (frameWarnings_ != lastWarning_ && !frameWarnings_.empty())
    SoDebugError::postWarning("SoVolumeRaycaster", "%s", frameWarnings_.c_str());
  lastWarning_ = frameWarnings_;
  frameWarnings_.clear();
}

void SoVolumeRaycaster::warnTwoDimensionalTable(const shapetf::Classification& table, std::uint64_t revision) {
  // SoLut hands a 2D table on with its value envelope in the 1D entries, which is what the rays
  // classify with; said once per LUT change (a new revision), not per frame.
  const shapetf::Classification2D* twoD = table.gradientTable.get();
  if (!twoD || twoD->empty() || revision == warned2DRevision_) return;
  warned2DRevision_ = revision;
  const SbName& name = getName();
  SoDebugError::postWarning("SoVolumeRaycaster",
                            "SoVolumeRaycaster%s%s%s: the SoLut above it holds a 2D table (gradientEntries %d, %d value "
                            "entries); the ray caster has no 2D classification and draws the table's value envelope "
                            "(per value the largest opacity over all gradient magnitudes, as a 1D TF). Use "
                            "SoVolumeSlicer for a 2D TF",
                            name.getLength() ? " '" : "", name.getString(), name.getLength() ? "'" : "",
                            twoD->gradientEntries, twoD->valueEntries);
}

float SoVolumeRaycaster::checkedField(const SoSFFloat& field, const char* name, float lo, float hi, float fallback) {
  const float v = field.getValue();
  const float used = std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
  if (used != v)
    warn(std::string(name) + " " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
         "]; using " + std::to_string(used));
  return used;
}

void SoVolumeRaycaster::GLRender(SoGLRenderAction* action) {
  if (!beginVolumeRender(action)) return; // draw style, transparency pass (SoTFVolumeShape)
  SoState* state = action->getState();
  const SoVolumeOrientationScope patientFrame(state, this); // the file's orientation (LPS), popped on return
  // View-dependent every frame: never let a separator cache this.
  SoCacheElement::invalidate(state);
  const auto volume = SoLoadedVolumeElement::getVolume(state);
  const auto table = SoLutElement::getTable(state);
  if (!volume || volume->empty() || !table || table->empty()) return;
  warnTwoDimensionalTable(*table, SoLutElement::getRevision(state));

  shapetf::internal::RaycastRequest request;
  request.volume = volume;
  request.volumeRevision = SoLoadedVolumeElement::getRevision(state);
  request.table = table;
  request.tableRevision = SoLutElement::getRevision(state);
  shapetf::RayCastParameters& p = request.parameters;
  const int mode = compositing.getValue();
  p.mode = mode == MIP ? shapetf::CompositingMode::Mip : (mode == AIP ? shapetf::CompositingMode::Aip : shapetf::CompositingMode::Alpha);
  p.shading.enabled = shading.getValue() != FALSE;
  p.skipEmptySpace = skipEmptySpace.getValue() != FALSE;
  p.jitter = jitter.getValue() != FALSE;
  p.terminationThreshold = checkedField(terminationThreshold, "terminationThreshold", 0.5f, 1.0f, 0.99f);
  if (classification.getValue() == PREINTEGRATED && p.mode == shapetf::CompositingMode::Alpha) {
    p.classification = shapetf::ClassificationMode::PreIntegrated;
    const float requested = preIntegrationQuality.getValue();
    p.preIntegrationQuality = std::isnan(requested) ? 0.5f : std::clamp(requested, 0.0f, 1.0f);
    if (p.preIntegrationQuality != requested)
      warn("preIntegrationQuality " + std::to_string(requested) + " is outside [0, 1]; using " +
           std::to_string(p.preIntegrationQuality));
  }
  const bool moving = interacting.getValue() != FALSE;
  // Dragging draws linear samples: the coarse frames stay as cheap as before (see the header).
  p.interpolation = interpolation.getValue() == CUBIC && !moving ? shapetf::Interpolation::Cubic : shapetf::Interpolation::Linear;
  // Edge refinement (core/RayCastView.h) on still ALPHA frames; dragging stays as cheap as before.
  const int steps = edgeRefinement.getValue();
  const int usedSteps = std::clamp(steps, 1, shapetf::kMaxEdgeRefinement);
  if (usedSteps != steps)
    warn("edgeRefinement " + std::to_string(steps) + " is outside [1, " + std::to_string(shapetf::kMaxEdgeRefinement) +
         "]; using " + std::to_string(usedSteps));
  p.edgeThreshold = checkedField(edgeThreshold, "edgeThreshold", 0.0f, 1.0f, kDefaultEdgeThreshold);
  p.edgeRefinement = moving ? 1 : usedSteps;
  p.sampleDistance = moving ? checkedField(interactiveSampleDistance, "interactiveSampleDistance", 0.05f, 16.0f, 2.0f)
                            : checkedField(sampleDistance, "sampleDistance", 0.05f, 16.0f, 1.0f);

  const SbViewportRegion& region = SoViewportRegionElement::get(state);
  const SbVec2s origin = region.getViewportOriginPixels(), size = region.getViewportSizePixels();
  request.viewport = {{origin[0], origin[1], size[0], size[1]}};
  if (size[0] <= 0 || size[1] <= 0) return;
  const SbMatrix& model = SoModelMatrixElement::get(state);
  const SbMatrix mvp = model * SoViewingMatrixElement::get(state) * SoProjectionMatrixElement::get(state);
  shapetf::RayCastView& view = request.view;
  if (!shapetf::invertMatrix(toMatrix4(mvp), view.ndcToObject)) {
    warn("the model-view-projection matrix is singular; nothing drawn");
    postFrameWarnings();
    return;
  }
  const SoClipPlaneElement* clips = SoClipPlaneElement::getInstance(state);
  const SbMatrix worldToObject = model.inverse();
  for (int i = 0; i < clips->getNum(); ++i) {
    SbPlane plane = clips->get(i, TRUE);
    plane.transform(worldToObject);
    const SbVec3f n = plane.getNormal();
    // SoClipPlane keeps the side its normal points to: n.p - distance >= 0.
    view.clipPlanes.push_back({n[0], n[1], n[2], -plane.getDistanceFromOrigin()});
  }

  if (!caster_) caster_ = std::make_unique<shapetf::RayCaster>();
  caster_->setVolume(volume, request.volumeRevision);
  caster_->setTable(table, request.tableRevision);
  request.caster = caster_.get();
  request.maxTextureBytes = kMaxTextureBytes;
  request.statistics = &statistics_;

  auto& renderer = contexts_->renderer(SoGLCacheContextElement::get(state));
  const int choice = backend.getValue();
  lastRenderer_ = shapetf::internal::RaycastRenderer::rendererName();
  bool gpu = choice == GPU || (choice == AUTO && !shapetf::internal::RaycastRenderer::softwareRenderer());
  std::string error;
  if (gpu) {
    view.width = size[0];
    view.height = size[1];
    view.depth = renderer.readDepth(request.viewport, 1);
    if (renderer.renderGpu(request, error)) {
      lastBackend_ = GPU;
    } else {
      warn(error + "; drawing on the CPU");
      gpu = false;
    }
  }
  if (!gpu) {
    const int factor = moving && interactiveHalfResolution.getValue() ? 2 : 1;
    view.width = (size[0] + factor - 1) / factor;
    view.height = (size[1] + factor - 1) / factor;
    view.depth = renderer.readDepth(request.viewport, factor);
    caster_->render(view, p, image_);
    error.clear();
    if (!renderer.drawImage(image_, view.width, view.height, error)) warn(error);
    ++statistics_.frames;
    lastBackend_ = CPU;
  }
  postFrameWarnings();
}
