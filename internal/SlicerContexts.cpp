#include <ShapeTF/internal/SlicerContexts.h>

#include <ShapeTF/internal/SliceRenderer.h>

#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/misc/SoContextHandler.h>

namespace shapetf::internal {

SlicerContexts::SlicerContexts() { SoContextHandler::addContextDestructionCallback(contextDestroyed, this); }

SlicerContexts::~SlicerContexts() {
  SoContextHandler::removeContextDestructionCallback(contextDestroyed, this);
  // GL objects can only be deleted with their context current: hand each renderer to Coin, which
  // calls back when that context is current next (or is being destroyed).
  for (auto& entry : renderers_) {
    SoGLCacheContextElement::scheduleDeleteCallback(entry.first, deleteScheduled, entry.second.release());
  }
}

bool SlicerContexts::render(std::uint32_t contextId, const SliceRequest& request, std::string& error) {
  auto& renderer = renderers_[contextId];
  if (!renderer) renderer = std::make_unique<SliceRenderer>();
  return renderer->render(request, error);
}

void SlicerContexts::contextDestroyed(std::uint32_t contextId, void* closure) {
  auto* self = static_cast<SlicerContexts*>(closure);
  const auto it = self->renderers_.find(contextId);
  if (it == self->renderers_.end()) return;
  // Coin makes the dying context current before calling back.
  it->second->release();
  self->renderers_.erase(it);
}

void SlicerContexts::deleteScheduled(void* closure, std::uint32_t) {
  std::unique_ptr<SliceRenderer> renderer(static_cast<SliceRenderer*>(closure));
  renderer->release();
}

} // namespace shapetf::internal
