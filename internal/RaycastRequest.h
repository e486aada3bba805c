#pragma once
// What SoVolumeRaycaster hands the GL module for one frame: plain data, no node pointer.

#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/RenderStatistics.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstdint>
#include <memory>

namespace shapetf::internal {

enum class RaycastBackend { Cpu, Gpu };

struct RaycastRequest {
  std::shared_ptr<const Volume> volume;
  std::uint64_t volumeRevision = 0;
  std::shared_ptr<const Classification> table;
  std::uint64_t tableRevision = 0;
  RayCastParameters parameters;
  /// Inverse of model * view * projection; the clip planes in object space. view.width/height
  /// are the image's pixels (half the viewport's when halfResolution).
  RayCastView view;
  /// x, y, width, height of the GL viewport, pixels.
  std::array<int, 4> viewport{{0, 0, 0, 0}};
  bool halfResolution = false;
  /// The node's CPU caster: prepared volume and table, occupancy cells for the GPU path too.
  RayCaster* caster = nullptr;
  /// Largest single 3D texture, bytes (the GPU path needs the volume in one texture).
  std::size_t maxTextureBytes = 0;
  RenderStatistics* statistics = nullptr;
};

} // namespace shapetf::internal
