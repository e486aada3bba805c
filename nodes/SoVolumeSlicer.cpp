#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <ShapeTF/internal/SlicerContexts.h>
#include <ShapeTF/internal/SlicerGradient.h>
#include <ShapeTF/elements/SoGradientVolumeElement.h>

#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/elements/SoVolumeOrientationScope.h>
#include <ShapeTF/elements/SoLutElement.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/SbPlane.h>
#include <Inventor/elements/SoCacheElement.h>
#include <Inventor/elements/SoClipPlaneElement.h>
#include <Inventor/elements/SoComplexityElement.h>
#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/elements/SoModelMatrixElement.h>
#include <Inventor/elements/SoViewVolumeElement.h>
#include <Inventor/errors/SoDebugError.h>

#include <algorithm>
#include <cmath>

SO_NODE_SOURCE(SoVolumeSlicer);

namespace {

// `visible` grown by one brick in each of the 26 directions, into `out`.
const std::vector<char>& dilatedVisibility(const shapetf::BrickGrid& grid, const std::vector<char>& visible, std::vector<char>& out) {
  const auto n = grid.counts();
  out.assign(visible.size(), 0);
  if (visible.size() != static_cast<std::size_t>(n[0]) * n[1] * n[2]) return out;
  auto index = [&n](int x, int y, int z) { return (static_cast<std::size_t>(z) * n[1] + y) * n[0] + x; };
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        if (!visible[index(x, y, z)]) continue;
        for (int k = std::max(0, z - 1); k <= std::min(n[2] - 1, z + 1); ++k)
          for (int j = std::max(0, y - 1); j <= std::min(n[1] - 1, y + 1); ++j)
            for (int i = std::max(0, x - 1); i <= std::min(n[0] - 1, x + 1); ++i) out[index(i, j, k)] = 1;
      }
  return out;
}

} // namespace

void SoVolumeSlicer::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFVolumeShape::initClass(); // the shape: bounding box, primitives, pick, draw styles
  SoGradientVolumeElement::initClass();
  SO_NODE_INIT_CLASS(SoVolumeSlicer, SoTFVolumeShape, "SoTFVolumeShape");
}

SoVolumeSlicer::SoVolumeSlicer()
    : contexts_(std::make_unique<shapetf::internal::SlicerContexts>()),
      gradient2D_(std::make_unique<shapetf::internal::SlicerGradient>()) {
  SO_NODE_CONSTRUCTOR(SoVolumeSlicer);
  SO_NODE_ADD_FIELD(compositing, (ALPHA));
  SO_NODE_ADD_FIELD(textureMode, (TEXTURE_3D));
  SO_NODE_ADD_FIELD(numSlices, (0));
  SO_NODE_ADD_FIELD(interacting, (FALSE));
  SO_NODE_ADD_FIELD(interactiveSlices, (64));
  SO_NODE_ADD_FIELD(shading, (FALSE));
  SO_NODE_ADD_FIELD(classification, (PREINTEGRATED));
  SO_NODE_ADD_FIELD(preIntegrationQuality, (0.5f));
  SO_NODE_ADD_FIELD(slabSamples, (0));
  SO_NODE_ADD_FIELD(jitter, (FALSE));
  SO_NODE_ADD_FIELD(opacityUnitDistance, (0.0f));
  SO_NODE_ADD_FIELD(skipEmptySpace, (TRUE));
  SO_NODE_ADD_FIELD(brickSize, (16));
  SO_NODE_ADD_FIELD(maxBrickMegabytes, (512.0f));
  SO_NODE_ADD_FIELD(interpolation, (LINEAR));
  SO_NODE_DEFINE_ENUM_VALUE(Compositing, ALPHA);
  SO_NODE_DEFINE_ENUM_VALUE(Compositing, MIP);
  SO_NODE_DEFINE_ENUM_VALUE(Compositing, AIP);
  SO_NODE_SET_SF_ENUM_TYPE(compositing, Compositing);
  SO_NODE_DEFINE_ENUM_VALUE(TextureMode, TEXTURE_3D);
  SO_NODE_DEFINE_ENUM_VALUE(TextureMode, TEXTURE_2D);
  SO_NODE_SET_SF_ENUM_TYPE(textureMode, TextureMode);
  SO_NODE_DEFINE_ENUM_VALUE(Classification, POST);
  SO_NODE_DEFINE_ENUM_VALUE(Classification, PREINTEGRATED);
  SO_NODE_SET_SF_ENUM_TYPE(classification, Classification);
  SO_NODE_DEFINE_ENUM_VALUE(Interpolation, LINEAR);
  SO_NODE_DEFINE_ENUM_VALUE(Interpolation, CUBIC);
  SO_NODE_SET_SF_ENUM_TYPE(interpolation, Interpolation);
}

SoVolumeSlicer::~SoVolumeSlicer() = default;

int SoVolumeSlicer::getSlabSamples() const {
  const int requested = slabSamples.getValue();
  if (requested <= 0) // 0 = automatic (below 0: warned in GLRender)
    return numSlices.getValue() <= 0 && textureMode.getValue() == TEXTURE_3D ? 6 : 3;
  return std::clamp(requested, 1, shapetf::internal::kMaxSubSlabs);
}

int SoVolumeSlicer::getContextCount() const { return static_cast<int>(contexts_->contextCount()); }

void SoVolumeSlicer::warn(const std::string& message) {
  if (!message.empty()) frameWarnings_ += message + ". ";
}

void SoVolumeSlicer::postFrameWarnings() {
  // The frame's problems as one message, posted when they differ from the last frame's: a field
  // that stays out of range does not warn on every frame.
  if (frameWarnings_ != lastWarning_ && !frameWarnings_.empty())
    SoDebugError::postWarning("SoVolumeSlicer", "%s", frameWarnings_.c_str());
  lastWarning_ = frameWarnings_;
  frameWarnings_.clear();
}

void SoVolumeSlicer::updateBricks(const std::shared_ptr<const shapetf::Volume>& volume, std::uint64_t volumeRevision,
                                  const std::shared_ptr<const shapetf::Classification>& table,
                                  std::uint64_t tableRevision) {
  const int size = std::clamp(brickSize.getValue(), 4, 256);
  if (size != brickSize.getValue()) warn("brickSize " + std::to_string(brickSize.getValue()) + " is outside [4, 256]; using " + std::to_string(size));
  bool gridChanged = false;
  const bool sameVolume = !gridVolume_.expired() && !gridVolume_.owner_before(volume) && !volume.owner_before(gridVolume_);
  if (!sameVolume || gridRevision_ != volumeRevision || gridBrickSize_ != size) {
    grid_ = shapetf::BrickGrid(*volume, size);
    gridVolume_ = volume;
    ++gridGeneration_;
    gridRevision_ = volumeRevision;
    gridBrickSize_ = size;
    gridChanged = true;
  }
  // Only the LUT pass and one range query per brick: cheap on every TF change.
  if (gridChanged || visibleTable_ != table.get() || visibleTableRevision_ != tableRevision) {
    grid_.visibility(*table, *volume, visible_);
    visibleTable_ = table.get();
    visibleTableRevision_ = tableRevision;
  }
}

std::shared_ptr<const shapetf::PreIntegratedTable>
SoVolumeSlicer::preIntegratedTable(const std::shared_ptr<const shapetf::Volume>& volume,
                                   const std::shared_ptr<const shapetf::Classification>& table, std::uint64_t tableRevision) {
  const float requested = preIntegrationQuality.getValue();
  const float quality = std::isnan(requested) ? 0.5f : std::clamp(requested, 0.0f, 1.0f);
  if (quality != requested) warn("preIntegrationQuality " + std::to_string(requested) + " is outside [0, 1]; using " + std::to_string(quality));
  // The values present, from the bricks' ranges (already computed for empty-space skipping).
  double lo = 65535.0, hi = 0.0;
  for (const shapetf::Brick& b : grid_.bricks()) {
    lo = std::min<double>(lo, b.minValue);
    hi = std::max<double>(hi, b.maxValue);
  }
  if (lo > hi) lo = hi = 0.0;
  const shapetf::PositionRange range = shapetf::storedValuePositions(*table, *volume, lo, hi);
  const int size = shapetf::PreIntegratedTable::chooseSize(range.max - range.min, quality);
  if (!preTable_ || preTableSource_ != table.get() || preTableSourceRevision_ != tableRevision ||
      preTableGridGeneration_ != gridGeneration_ || preTableSize_ != size) {
    preTable_ = std::make_shared<const shapetf::PreIntegratedTable>(*table, range.min, range.max, size);
    preTableSource_ = table.get();
    preTableSourceRevision_ = tableRevision;
    preTableGridGeneration_ = gridGeneration_;
    preTableSize_ = size;
    ++preTableRevision_;
  }
  return preTable_;
}

bool SoVolumeSlicer::cubicFrame(const shapetf::internal::SliceRequest& request) {
  if (interpolation.getValue() != CUBIC || interacting.getValue()) return false;
  if (request.path == shapetf::internal::TexturePath::Texture2D) {
    // Bilinear 2D layers blended along the stack cannot give a cubic B-spline.
    warn("interpolation CUBIC needs textureMode TEXTURE_3D; TEXTURE_2D samples linearly");
    return false;
  }
  return true;
}

void SoVolumeSlicer::GLRender(SoGLRenderAction* action) {
  if (!beginVolumeRender(action)) return; // draw style, transparency pass (SoTFVolumeShape)
  SoState* state = action->getState();
  const SoVolumeOrientationScope patientFrame(state, this); // the file's orientation (LPS), popped on return
  // View-dependent every frame: never let a separator cache this.
  SoCacheElement::invalidate(state);
  const auto volume = SoLoadedVolumeElement::getVolume(state);
  const auto table = SoLutElement::getTable(state);
  if (!volume || volume->empty() || !table || table->empty()) return;

  shapetf::internal::SliceRequest request;
  request.volume = volume;
  request.volumeRevision = SoLoadedVolumeElement::getRevision(state);
  request.table = table;
  request.tableRevision = SoLutElement::getRevision(state);
  const int mode = compositing.getValue();
  request.mode = mode == MIP ? shapetf::CompositingMode::Mip
                             : (mode == AIP ? shapetf::CompositingMode::Aip : shapetf::CompositingMode::Alpha);
  request.path = textureMode.getValue() == TEXTURE_2D ? shapetf::internal::TexturePath::Texture2D
                                                       : shapetf::internal::TexturePath::Texture3D;
  request.shading.enabled = shading.getValue() != FALSE;
  const float unit = opacityUnitDistance.getValue();
  if (!(unit >= 0.0f) || !std::isfinite(unit))
    warn("opacityUnitDistance " + std::to_string(unit) + " is not a finite value >= 0; using 0 (the smallest voxel spacing)");
  request.referenceThickness = unit > 0.0f && std::isfinite(unit) ? unit : 0.0f;

  // Viewing direction in the volume's object space.
  const SbViewVolume& vv = SoViewVolumeElement::get(state);
  SbVec3f worldDir = vv.getProjectionDirection();
  SbVec3f objectDir;
  SoModelMatrixElement::get(state).inverse().multDirMatrix(worldDir, objectDir);
  request.viewDirection = {objectDir[0], objectDir[1], objectDir[2]};
  if (shapetf::length(request.viewDirection) == 0.0f) return;
  const SbMatrix toObject = SoModelMatrixElement::get(state).inverse();
  if (vv.getProjectionType() == SbViewVolume::PERSPECTIVE) {
    SbVec3f eye;
    toObject.multVecMatrix(vv.getProjectionPoint(), eye);
    request.perspective = true;
    request.eye = {eye[0], eye[1], eye[2]};
  }
  // Clip planes in object space, in GL's form (kept where a x + b y + c z + d >= 0).
  const SoClipPlaneElement* clips = SoClipPlaneElement::getInstance(state);
  const int clipCount = clips ? clips->getNum() : 0;
  if (clipCount > shapetf::internal::kMaxClipPlanes)
    warn(std::to_string(clipCount) + " clip planes are active; the volume is clipped by the first " +
         std::to_string(shapetf::internal::kMaxClipPlanes));
  for (int i = 0; i < std::min(clipCount, shapetf::internal::kMaxClipPlanes); ++i) {
    SbPlane plane = clips->get(i, TRUE);
    plane.transform(toObject);
    const SbVec3f normal = plane.getNormal();
    request.clipPlanes.push_back({{normal[0], normal[1], normal[2], -plane.getDistanceFromOrigin()}});
  }

  const float requested = maxBrickMegabytes.getValue();
  const float megabytes = std::isfinite(requested) ? std::clamp(requested, 0.01f, 1048576.0f) : 512.0f;
  if (megabytes != requested)
    warn("maxBrickMegabytes " + std::to_string(requested) + " is outside [0.01, 1048576]; using " + std::to_string(megabytes));
  request.maxBrickBytes = static_cast<std::size_t>(static_cast<double>(megabytes) * 1048576.0);
  updateBricks(volume, request.volumeRevision, table, request.tableRevision);
  request.brickAlign = grid_.brickSize();
  request.bricksGeneration = gridGeneration_;
  request.interpolation = cubicFrame(request) ? shapetf::Interpolation::Cubic : shapetf::Interpolation::Linear;
  if (skipEmptySpace.getValue()) {
    // A cubic sample reads two voxels beyond its brick, the bricks' ranges hold one: a brick is
    // drawn when it or a neighbour is visible.
    const std::vector<char>& shownBricks =
        request.interpolation == shapetf::Interpolation::Cubic ? dilatedVisibility(grid_, visible_, dilated_) : visible_;
    // Cutting slices into many brick pieces costs triangle set-up; when the LUT leaves over 90%
    // of the bricks visible, drawing the whole box is faster and gives the same image.
    const auto shown = static_cast<std::size_t>(std::count(shownBricks.begin(), shownBricks.end(), 1));
    if (shown * 10 < shownBricks.size() * 9) {
      request.bricks = &grid_;
      request.visible = &shownBricks;
    }
  }
  const bool twoD = gradient2D_->prepare(request, SoGradientVolumeElement::getGradientOf(state, volume, request.volumeRevision),
                                          classification.getValue() == PREINTEGRATED, [this](const std::string& m) { warn(m); });
  const bool preIntegrated = !twoD && classification.getValue() == PREINTEGRATED && request.mode == shapetf::CompositingMode::Alpha;
  if (preIntegrated) {
    request.classification = shapetf::ClassificationMode::PreIntegrated;
    request.preIntegrated = preIntegratedTable(volume, table, request.tableRevision);
    request.preIntegratedRevision = preTableRevision_;
    request.subSlabs = getSlabSamples();
    if (slabSamples.getValue() < 0 || slabSamples.getValue() > shapetf::internal::kMaxSubSlabs)
      warn("slabSamples " + std::to_string(slabSamples.getValue()) + " is outside [0, " + std::to_string(shapetf::internal::kMaxSubSlabs) +
           "]; using " + std::to_string(request.subSlabs));
    request.jitter = jitter.getValue() != FALSE;
  }

  if (numSlices.getValue() < 0 || numSlices.getValue() > 8192)
    warn("numSlices " + std::to_string(numSlices.getValue()) + " is outside [0, 8192]; using " +
             (numSlices.getValue() < 0 ? std::string("0 (automatic)") : std::string("8192")));
  int slices = std::min(numSlices.getValue(), 8192);
  if (slices <= 0) {
    const shapetf::Vec3 n = shapetf::normalize(request.viewDirection);
    const shapetf::Box box = shapetf::volumeBox(*volume);
    const shapetf::Vec3 s = box.size();
    const float extent = std::fabs(n.x) * s.x + std::fabs(n.y) * s.y + std::fabs(n.z) * s.z;
    const float voxel = std::min(volume->spacing[0], std::min(volume->spacing[1], volume->spacing[2]));
    const float complexity = std::clamp(SoComplexityElement::get(state), 0.0f, 1.0f);
    // Pre-integrated 3D slabs two voxels long with (automatically) 6 samples each sample every ray
    // as often as one-voxel slabs with 3, from half the fragments (see the header).
    const float perVoxel = preIntegrated && request.path == shapetf::internal::TexturePath::Texture3D ? 1.0f : 2.0f;
    slices = std::clamp(static_cast<int>(std::lround(perVoxel * complexity * extent / voxel)), 1, 8192);
  }
  if (interacting.getValue()) slices = std::min(slices, std::max(1, interactiveSlices.getValue()));
  request.slices = slices;
  request.statistics = &statistics_;

  std::string error;
  contexts_->render(SoGLCacheContextElement::get(state), request, error);
  warn(error); // a failure, or why a 2D table was not used
  postFrameWarnings();
}
