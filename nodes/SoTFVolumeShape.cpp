#include <ShapeTF/nodes/SoTFVolumeShape.h>

#include <ShapeTF/internal/VolumeBoxOutline.h>

#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/core/VolumePick.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/elements/SoLutElement.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFVolumeDetail.h>

#include <Inventor/SbLine.h>
#include <Inventor/SbPlane.h>
#include <Inventor/SbXfBox3f.h>
#include <Inventor/SoPickedPoint.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoGetPrimitiveCountAction.h>
#include <Inventor/actions/SoRayPickAction.h>
#include <Inventor/bundles/SoMaterialBundle.h>
#include <Inventor/elements/SoCacheElement.h>
#include <Inventor/elements/SoClipPlaneElement.h>
#include <Inventor/elements/SoComplexityTypeElement.h>
#include <Inventor/elements/SoDrawStyleElement.h>
#include <Inventor/elements/SoLightModelElement.h>
#include <Inventor/elements/SoModelMatrixElement.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/misc/SoState.h>

#include <cmath>
#include <string>

SO_NODE_ABSTRACT_SOURCE(SoTFVolumeShape);

namespace {

SbMatrix toSbMatrix(const shapetf::Matrix4& m) {
  return SbMatrix(m[0][0], m[0][1], m[0][2], m[0][3], m[1][0], m[1][1], m[1][2], m[1][3], m[2][0], m[2][1], m[2][2],
                  m[2][3], m[3][0], m[3][1], m[3][2], m[3][3]);
}

std::shared_ptr<const shapetf::Volume> currentVolume(SoState* state) {
  if (!state || !state->isElementEnabled(SoLoadedVolumeElement::getClassStackIndex())) return nullptr;
  auto volume = SoLoadedVolumeElement::getVolume(state);
  return volume && !volume->empty() ? volume : nullptr;
}

} // namespace

void SoTFVolumeShape::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoLoadedVolumeElement::initClass();
  SoLutElement::initClass();
  SoLut::initClass();
  SoTFVolumeDetail::initClass();
  SO_NODE_INIT_ABSTRACT_CLASS(SoTFVolumeShape, SoShape, "Shape");
  SO_ENABLE(SoGLRenderAction, SoLoadedVolumeElement);
  SO_ENABLE(SoGLRenderAction, SoLutElement);
  SO_ENABLE(SoGetBoundingBoxAction, SoLoadedVolumeElement);
  SO_ENABLE(SoCallbackAction, SoLoadedVolumeElement);
  SO_ENABLE(SoCallbackAction, SoLutElement);
  SO_ENABLE(SoGetPrimitiveCountAction, SoLoadedVolumeElement);
  SO_ENABLE(SoRayPickAction, SoLoadedVolumeElement);
  SO_ENABLE(SoRayPickAction, SoLutElement);
}

SoTFVolumeShape::SoTFVolumeShape() {
  SO_NODE_CONSTRUCTOR(SoTFVolumeShape);
  SO_NODE_ADD_FIELD(pickThreshold, (0.1f));
}

SoTFVolumeShape::~SoTFVolumeShape() = default;

bool SoTFVolumeShape::getBoxCorners(SoState* state, std::array<SbVec3f, 8>& corners) {
  const auto volume = currentVolume(state);
  if (!volume) return false;
  const shapetf::Box box = shapetf::volumeBox(*volume);
  const SbMatrix orient = toSbMatrix(shapetf::volumeOrientationMatrix(*volume));
  for (int c = 0; c < 8; ++c) {
    const shapetf::Vec3 p = box.corner(c);
    orient.multVecMatrix(SbVec3f(p.x, p.y, p.z), corners[static_cast<std::size_t>(c)]);
  }
  return true;
}

void SoTFVolumeShape::computeBBox(SoAction* action, SbBox3f& box, SbVec3f& center) {
  box.makeEmpty();
  center.setValue(0.0f, 0.0f, 0.0f);
  std::array<SbVec3f, 8> corners;
  if (!getBoxCorners(action->getState(), corners)) return;
  for (const SbVec3f& c : corners) box.extendBy(c);
}

void SoTFVolumeShape::getBoundingBox(SoGetBoundingBoxAction* action) {
  const auto volume = currentVolume(action->getState());
  if (!volume) return;
  const shapetf::Box b = shapetf::volumeBox(*volume);
  SbXfBox3f box(SbVec3f(b.min.x, b.min.y, b.min.z), SbVec3f(b.max.x, b.max.y, b.max.z));
  box.setTransform(toSbMatrix(shapetf::volumeOrientationMatrix(*volume)));
  action->extendBy(box);
  action->setCenter(SbVec3f(0, 0, 0), TRUE);
}

void SoTFVolumeShape::generatePrimitives(SoAction* action) {
  std::array<SbVec3f, 8> corners;
  if (!getBoxCorners(action->getState(), corners)) return;
  // Faces as corner indices (bits: +x, +y, +z); the winding is fixed below from the real corners,
  // so that a mirrored patient orientation still gives counter-clockwise faces seen from outside.
  static const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  SbVec3f centre(0, 0, 0);
  for (const SbVec3f& c : corners) centre += c / 8.0f;
  SoPrimitiveVertex pv;
  pv.setMaterialIndex(0);
  beginShape(action, TRIANGLES);
  for (const auto& face : faces) {
    int order[4] = {face[0], face[1], face[2], face[3]};
    SbVec3f faceCentre(0, 0, 0);
    for (int v : order) faceCentre += corners[static_cast<std::size_t>(v)] / 4.0f;
    SbVec3f outward = faceCentre - centre;
    outward.normalize();
    const SbVec3f turn = (corners[static_cast<std::size_t>(order[1])] - corners[static_cast<std::size_t>(order[0])])
                             .cross(corners[static_cast<std::size_t>(order[2])] - corners[static_cast<std::size_t>(order[0])]);
    if (turn.dot(outward) < 0.0f) std::swap(order[1], order[3]);
    pv.setNormal(outward);
    const int triangles[2][3] = {{order[0], order[1], order[2]}, {order[0], order[2], order[3]}};
    for (const auto& tri : triangles)
      for (int v : tri) {
        pv.setPoint(corners[static_cast<std::size_t>(v)]);
        pv.setTextureCoords(SbVec4f(v & 1 ? 1.0f : 0.0f, v & 2 ? 1.0f : 0.0f, v & 4 ? 1.0f : 0.0f, 1.0f));
        shapeVertex(&pv);
      }
  }
  endShape();
}

float SoTFVolumeShape::checkedPickThreshold() {
  const float requested = pickThreshold.getValue();
  const float used = std::isnan(requested) ? 0.0f : std::min(1.0f, std::max(0.0f, requested));
  const bool bad = used != requested || std::isnan(requested);
  const bool same = std::isnan(requested) ? std::isnan(warnedThreshold_) : requested == warnedThreshold_;
  if (bad && !same)
    SoDebugError::postWarning("SoTFVolumeShape::rayPick", "%s.pickThreshold %g is outside [0, 1]; using %g",
                              getTypeId().getName().getString(), static_cast<double>(requested), static_cast<double>(used));
  warnedThreshold_ = requested;
  return used;
}

void SoTFVolumeShape::rayPick(SoRayPickAction* action) {
  if (!shouldRayPick(action)) return;
  SoState* state = action->getState();
  const auto volume = currentVolume(state);
  const auto table = SoLutElement::getTable(state);
  if (!volume || !table || table->empty()) return;

  computeObjectSpaceRay(action);
  const SbLine& line = action->getLine();
  // Object space of the node -> the unturned, centred box that core/VolumePick.h works in.
  const SbMatrix orient = toSbMatrix(shapetf::volumeOrientationMatrix(*volume));
  const SbMatrix unturn = orient.inverse();
  SbVec3f origin, direction;
  unturn.multVecMatrix(line.getPosition(), origin);
  unturn.multDirMatrix(line.getDirection(), direction);

  shapetf::VolumePickOptions options;
  options.opacityThreshold = checkedPickThreshold();
  const SbMatrix worldToBox = (orient * SoModelMatrixElement::get(state)).inverse();
  const SoClipPlaneElement* clips = SoClipPlaneElement::getInstance(state);
  for (int i = 0; clips && i < clips->getNum(); ++i) {
    SbPlane plane = clips->get(i, TRUE);
    plane.transform(worldToBox);
    const SbVec3f n = plane.getNormal();
    options.clipPlanes.push_back({{n[0], n[1], n[2], -plane.getDistanceFromOrigin()}});
  }
  const auto hit = shapetf::pickVolume(*volume, *table, {origin[0], origin[1], origin[2]},
                                       {direction[0], direction[1], direction[2]}, options);
  if (!hit) return;
  SbVec3f point;
  orient.multVecMatrix(SbVec3f(hit->position.x, hit->position.y, hit->position.z), point);
  if (!action->isBetweenPlanes(point)) return;
  SoPickedPoint* picked = action->addIntersection(point);
  if (!picked) return;
  SbVec3f normal = -line.getDirection();
  normal.normalize();
  picked->setObjectNormal(normal);
  const shapetf::Vec3 uvw = shapetf::textureCoordinate(shapetf::volumeBox(*volume), hit->position);
  picked->setObjectTextureCoords(SbVec4f(uvw.x, uvw.y, uvw.z, 1.0f));
  picked->setMaterialIndex(0);
  auto* detail = new SoTFVolumeDetail;
  detail->setPick(SbVec3i32(hit->voxel[0], hit->voxel[1], hit->voxel[2]), hit->value, hit->voxelValue,
                  volume->unit.c_str(), SbVec4f(hit->rgba.r, hit->rgba.g, hit->rgba.b, hit->rgba.a), point,
                  SbVec3f(hit->patientPosition.x, hit->patientPosition.y, hit->patientPosition.z));
  picked->setDetail(detail, this);
}

void SoTFVolumeShape::renderBox(SoGLRenderAction* action, bool points) {
  std::array<SbVec3f, 8> corners;
  if (!getBoxCorners(action->getState(), corners)) return;
  shapetf::internal::BoxCorners c;
  for (std::size_t i = 0; i < 8; ++i) c[i] = {{corners[i][0], corners[i][1], corners[i][2]}};
  SoState* state = action->getState();
  state->push();
  // Lines and points carry no normals: unlit, in the base colour, as Coin draws line sets.
  SoLightModelElement::set(state, SoLightModelElement::BASE_COLOR);
  SoMaterialBundle material(action);
  material.sendFirst();
  shapetf::internal::drawBoxOutline(c, points);
  state->pop();
}

bool SoTFVolumeShape::beginVolumeRender(SoGLRenderAction* action) {
  SoState* state = action->getState();
  // View-dependent every frame, and the transparent pass must see the node again each frame:
  // never let a separator cache this.
  SoCacheElement::invalidate(state);
  const SoDrawStyleElement::Style style = SoDrawStyleElement::get(state);
  if (style == SoDrawStyleElement::INVISIBLE) return false;
  if (style == SoDrawStyleElement::LINES || style == SoDrawStyleElement::POINTS ||
      SoComplexityTypeElement::get(state) == SoComplexityTypeElement::BOUNDING_BOX) {
    // Opaque geometry: drawn in the opaque pass only.
    if (!action->handleTransparency(FALSE)) renderBox(action, style == SoDrawStyleElement::POINTS);
    return false;
  }
  // The volume composites itself over what the frame holds, so it must come after every opaque
  // shape. Coin's own passes for transparent shapes (DELAYED_*, SORTED_OBJECT_*) and its delayed
  // paths come after the opaque pass: draw there.
  if (action->isRenderingTranspPaths() || action->isRenderingDelayedPaths()) {
    action->handleTransparency(TRUE); // the blending state Coin sets for transparent shapes
    return true;
  }
  if (action->handleTransparency(TRUE)) return false; // Coin delays it to its transparent pass
  // Depth peeling traverses the scene once per layer and draws no delayed paths; the volume is no
  // surface a layer could hold, so it is drawn in place into every layer (see the header).
  if (action->getTransparencyType() == SoGLRenderAction::SORTED_LAYERS_BLEND) return true;
  // Coin draws transparent shapes in place with this type: delay the volume ourselves. The path
  // must be a copy; the action's current path changes as the traversal goes on.
  action->addDelayedPath(action->getCurPath()->copy());
  return false;
}
