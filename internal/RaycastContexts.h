#pragma once
// The per-context GL state of one SoVolumeRaycaster: one RaycastRenderer per Coin cache
// context, freed when Coin destroys the context or, when the node goes first, the next time that
// context is current (the same life cycle as SlicerContexts).

#include <cstdint>
#include <map>
#include <memory>

namespace shapetf::internal {

class RaycastRenderer;

class RaycastContexts {
public:
  RaycastContexts();
  ~RaycastContexts();
  RaycastContexts(const RaycastContexts&) = delete;
  RaycastContexts& operator=(const RaycastContexts&) = delete;

  /// The renderer of context `contextId` (created on first use; the context must be current).
  RaycastRenderer& renderer(std::uint32_t contextId);
  std::size_t contextCount() const { return renderers_.size(); }

private:
  static void contextDestroyed(std::uint32_t contextId, void* closure);
  static void deleteScheduled(void* closure, std::uint32_t contextId);

  std::map<std::uint32_t, std::unique_ptr<RaycastRenderer>> renderers_;
};

} // namespace shapetf::internal
