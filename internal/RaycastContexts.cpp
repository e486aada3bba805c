#include <ShapeTF/internal/RaycastContexts.h>

#include <ShapeTF/internal/RaycastRenderer.h>

#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/misc/SoContextHandler.h>

namespace shapetf::internal {

RaycastContexts::RaycastContexts() { SoContextHandler::addContextDestructionCallback(contextDestroyed, this); }

RaycastContexts::~RaycastContexts() {
  SoContextHandler::removeContextDestructionCallback(contextDestroyed, this);
  for (auto& entry : renderers_) {
    SoGLCacheContextElement::scheduleDeleteCallback(entry.first, deleteScheduled, entry.second.release());
  }
}

RaycastRenderer& RaycastContexts::renderer(std::uint32_t contextId) {
  auto& r = renderers_[contextId];
  if (!r) r = std::make_unique<RaycastRenderer>();
  return *r;
}

void RaycastContexts::contextDestroyed(std::uint32_t contextId, void* closure) {
  auto* self = static_cast<RaycastContexts*>(closure);
  const auto it = self->renderers_.find(contextId);
  if (it == self->renderers_.end()) return;
  it->second->release();
  self->renderers_.erase(it);
}

void RaycastContexts::deleteScheduled(void* closure, std::uint32_t) {
  std::unique_ptr<RaycastRenderer> renderer(static_cast<RaycastRenderer*>(closure));
  renderer->release();
}

} // namespace shapetf::internal
