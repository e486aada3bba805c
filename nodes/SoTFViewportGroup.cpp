#include <ShapeTF/nodes/SoTFViewportGroup.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoGetMatrixAction.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/actions/SoRayPickAction.h>
#include <Inventor/elements/SoViewportRegionElement.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/events/SoEvent.h>
#include <Inventor/misc/SoChildList.h>
#include <Inventor/misc/SoState.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace {

constexpr float kTolerance = 1e-6f;

bool regionIsValid(const SbVec4f& r) {
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(r[k])) return false;
  }
  return r[0] >= -kTolerance && r[1] >= -kTolerance && r[2] > 0.0f && r[3] > 0.0f &&
         r[0] + r[2] <= 1.0f + kTolerance && r[1] + r[3] <= 1.0f + kTolerance;
}

} // namespace

SO_NODE_SOURCE(SoTFViewportGroup);

void SoTFViewportGroup::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_NODE_INIT_CLASS(SoTFViewportGroup, SoGroup, "Group");
}

SoTFViewportGroup::SoTFViewportGroup() {
  SO_NODE_CONSTRUCTOR(SoTFViewportGroup);
  SO_NODE_ADD_FIELD(regions, (SbVec4f(0.0f, 0.0f, 1.0f, 1.0f)));
  regions.setNum(0);
  regions.setDefault(TRUE);
}

SoTFViewportGroup::~SoTFViewportGroup() = default;

bool SoTFViewportGroup::getChildViewport(int index, const SbViewportRegion& viewport, SbViewportRegion& result,
                                         std::string* problem) const {
  const int count = getNumChildren();
  if (index < 0 || index >= count) {
    if (problem) *problem = "child " + std::to_string(index) + " does not exist";
    return false;
  }
  SbVec4f r;
  if (regions.getNum() == 0) {
    r.setValue(float(index) / float(count), 0.0f, 1.0f / float(count), 1.0f);
  } else if (index < regions.getNum()) {
    r = regions[index];
    if (!regionIsValid(r)) {
      if (problem) {
        std::ostringstream s;
        s << "SoTFViewportGroup.regions[" << index << "] = (" << r[0] << ", " << r[1] << ", " << r[2] << ", "
          << r[3] << ") is not a part of the viewport (needs x, y >= 0, width, height > 0, x + width <= 1, "
          << "y + height <= 1): child " << index << " is not shown";
        *problem = s.str();
      }
      return false;
    }
  } else {
    if (problem) {
      *problem = "SoTFViewportGroup.regions has " + std::to_string(regions.getNum()) + " entries, no region for child " +
                 std::to_string(index) + ": child " + std::to_string(index) + " is not shown";
    }
    return false;
  }
  const SbVec2s origin = viewport.getViewportOriginPixels();
  const SbVec2s size = viewport.getViewportSizePixels();
  // Edges are rounded, not sizes, so that adjacent regions share their border pixel exactly.
  auto edge = [](short o, short s, float f) { return int(o) + int(std::lround(double(f) * s)); };
  const int x0 = edge(origin[0], size[0], r[0]);
  const int y0 = edge(origin[1], size[1], r[1]);
  const int x1 = edge(origin[0], size[0], std::min(1.0f, r[0] + r[2]));
  const int y1 = edge(origin[1], size[1], std::min(1.0f, r[1] + r[3]));
  result = viewport;
  result.setViewportPixels(short(x0), short(y0), short(std::max(1, x1 - x0)), short(std::max(1, y1 - y0)));
  return true;
}

int SoTFViewportGroup::getChildAt(const SbVec2s& pixel, const SbViewportRegion& viewport) const {
  for (int i = getNumChildren() - 1; i >= 0; --i) {
    SbViewportRegion r;
    if (!getChildViewport(i, viewport, r)) continue;
    const SbVec2s o = r.getViewportOriginPixels();
    const SbVec2s s = r.getViewportSizePixels();
    if (pixel[0] >= o[0] && pixel[0] < o[0] + s[0] && pixel[1] >= o[1] && pixel[1] < o[1] + s[1]) return i;
  }
  return -1;
}

void SoTFViewportGroup::warnOnce(const std::string& message) const {
  if (!warned_.insert(message).second) return;
  SoDebugError::postWarning("SoTFViewportGroup", "%s", message.c_str());
}

void SoTFViewportGroup::traverseInRegions(SoAction* action, int onlyChild) {
  SoState* state = action->getState();
  if (!state->isElementEnabled(SoViewportRegionElement::getClassStackIndex())) {
    SoGroup::doAction(action);
    return;
  }
  int numIndices = 0;
  const int* indices = nullptr;
  const SoAction::PathCode code = action->getPathCode(numIndices, indices);
  if (code == SoAction::OFF_PATH) return; // children of a group off the path cannot affect it
  const SbViewportRegion full = SoViewportRegionElement::get(state);
  const int count = getNumChildren();
  for (int i = 0; i < count && !action->hasTerminated(); ++i) {
    if (onlyChild >= 0 && i != onlyChild) continue;
    if (code == SoAction::IN_PATH && std::find(indices, indices + numIndices, i) == indices + numIndices) continue;
    SbViewportRegion region;
    std::string problem;
    if (!getChildViewport(i, full, region, &problem)) {
      warnOnce(problem);
      continue;
    }
    state->push();
    SoViewportRegionElement::set(state, region);
    children->traverse(action, i);
    state->pop();
  }
}

void SoTFViewportGroup::GLRender(SoGLRenderAction* action) { traverseInRegions(action, -1); }
void SoTFViewportGroup::GLRenderBelowPath(SoGLRenderAction* action) { traverseInRegions(action, -1); }
void SoTFViewportGroup::GLRenderInPath(SoGLRenderAction* action) { traverseInRegions(action, -1); }
void SoTFViewportGroup::GLRenderOffPath(SoGLRenderAction* action) { traverseInRegions(action, -1); }
void SoTFViewportGroup::callback(SoCallbackAction* action) { traverseInRegions(action, -1); }
void SoTFViewportGroup::getBoundingBox(SoGetBoundingBoxAction* action) { traverseInRegions(action, -1); }
void SoTFViewportGroup::pick(SoPickAction* action) { traverseInRegions(action, pickChild_); }
void SoTFViewportGroup::rayPick(SoRayPickAction* action) { traverseInRegions(action, pickChild_); }

void SoTFViewportGroup::getMatrix(SoGetMatrixAction* action) {
  int numIndices = 0;
  const int* indices = nullptr;
  // Only the child on the path contributes; siblings are separated from it.
  if (action->getPathCode(numIndices, indices) == SoAction::IN_PATH && numIndices > 0) {
    children->traverse(action, indices[numIndices - 1]);
  }
}

void SoTFViewportGroup::handleEvent(SoHandleEventAction* action) {
  const SoEvent* event = action->getEvent();
  if (!event) return;
  const int child = getChildAt(event->getPosition(), SoViewportRegionElement::get(action->getState()));
  lastEventChild_ = child;
  if (child < 0) return;
  const int previous = pickChild_;
  pickChild_ = child;
  traverseInRegions(action, child);
  pickChild_ = previous;
}
