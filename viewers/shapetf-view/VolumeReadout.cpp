#include "VolumeReadout.h"

#include <ShapeTF/nodes/SoTFViewportGroup.h>
#include <ShapeTF/nodes/SoTFVolumeDetail.h>

#include <Inventor/SoPath.h>
#include <Inventor/SoPickedPoint.h>
#include <Inventor/actions/SoRayPickAction.h>
#include <Inventor/actions/SoSearchAction.h>

#include <cmath>
#include <cstdio>

namespace shapetf::view {

std::string volumeReadoutAt(SoNode* root, const SbViewportRegion& viewport, const SbVec2s& pixel) {
  if (!root) return {};
  SoRayPickAction pick(viewport);
  pick.setPoint(pixel);
  pick.setRadius(1);
  SoSearchAction search;
  search.setType(SoTFViewportGroup::getClassTypeId());
  search.setInterest(SoSearchAction::FIRST);
  search.apply(root);
  if (SoPath* found = search.getPath()) {
    // Along a path the group traverses only the child on it, in that child's region.
    auto* group = static_cast<SoTFViewportGroup*>(found->getTail());
    const int child = group->getChildAt(pixel, viewport);
    if (child < 0) return {};
    SoPath* path = found->copy();
    path->ref();
    path->append(child);
    pick.apply(path);
    path->unref();
  } else {
    pick.apply(root);
  }
  const SoPickedPoint* picked = pick.getPickedPoint();
  if (!picked || !picked->getDetail() || !picked->getDetail()->isOfType(SoTFVolumeDetail::getClassTypeId())) return {};
  const auto* d = static_cast<const SoTFVolumeDetail*>(picked->getDetail());
  const SbVec3f p = d->getPatientPosition();
  const SbVec3i32 v = d->getVoxel();
  const char* unit = d->getUnit()[0] ? d->getUnit() : "(no unit)";
  // LPS: +x left, +y posterior, +z superior; negative values are right, anterior, inferior.
  char text[200];
  std::snprintf(text, sizeof text, "%.0f %s  voxel (%d, %d, %d)  %c %.1f  %c %.1f  %c %.1f mm", double(d->getValue()), unit,
                int(v[0]), int(v[1]), int(v[2]), p[0] < 0 ? 'R' : 'L', std::fabs(double(p[0])), p[1] < 0 ? 'A' : 'P',
                std::fabs(double(p[1])), p[2] < 0 ? 'I' : 'S', std::fabs(double(p[2])));
  return text;
}

} // namespace shapetf::view
