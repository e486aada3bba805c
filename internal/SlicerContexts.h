#pragma once
// The per-context GL state of one SoVolumeSlicer: one SliceRenderer per Coin cache context,
// created on first use there and freed when Coin destroys the context
// (SoContextHandler::addContextDestructionCallback) or, when the node goes first, the next time
// that context is current (SoGLCacheContextElement::scheduleDeleteCallback). No global cache: the
// node owns this object.

#include <ShapeTF/internal/SliceRequest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace shapetf::internal {

class SliceRenderer;

class SlicerContexts {
public:
  SlicerContexts();
  ~SlicerContexts();
  SlicerContexts(const SlicerContexts&) = delete;
  SlicerContexts& operator=(const SlicerContexts&) = delete;

  /// Renders in context `contextId`, which must be current. False with a message on GL failure.
  bool render(std::uint32_t contextId, const SliceRequest& request, std::string& error);
  /// Contexts that hold GL objects now.
  std::size_t contextCount() const { return renderers_.size(); }

private:
  static void contextDestroyed(std::uint32_t contextId, void* closure);
  static void deleteScheduled(void* closure, std::uint32_t contextId);

  std::map<std::uint32_t, std::unique_ptr<SliceRenderer>> renderers_;
};

} // namespace shapetf::internal
