#pragma once
// The node-side part of 2D classification in SoVolumeSlicer (no GL): decides per frame whether
// the request classifies with the 2D table (value x gradient magnitude) and hands it the gradient
// magnitude volume: SoGradientVolume's (from SoGradientVolumeElement) when it belongs to the
// volume, otherwise one computed here once per volume. It warns once when the 2D table forces a
// fallback (PREINTEGRATED -> POST; TEXTURE_2D -> the value envelope in 1D).

#include <ShapeTF/internal/SliceRequest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace shapetf::internal {

class SlicerGradient {
public:
  /// `request` has volume, table, path and mode set. When table carries a 2D table and the path is
  /// TEXTURE_3D, sets request.gradient (and its revision) and returns true: the caller then
  /// classifies post (preIntegratedAsked only decides the warning). `provided`: the gradient of
  /// request.volume from the scene, or NULL.
  bool prepare(SliceRequest& request, std::shared_ptr<const Volume> provided, bool preIntegratedAsked,
               const std::function<void(const std::string&)>& warn);

private:
  std::weak_ptr<const Volume> volume_;
  std::uint64_t volumeRevision_ = 0;
  bool eightBit_ = false;
  std::shared_ptr<const Volume> own_;          // computed here, for volume_
  std::shared_ptr<const Volume> source_;       // the gradient handed out (provided or own_)
  std::shared_ptr<const Volume> uploaded_;     // source_, or its 8-bit form for 8-bit volumes
  std::uint64_t revision_ = 0;
  bool warnedPre_ = false;
  bool warnedPath_ = false;
};

} // namespace shapetf::internal
