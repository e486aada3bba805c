#include <ShapeTF/internal/SlicerGradient.h>

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/GradientVolume.h>

#include <algorithm>

namespace shapetf::internal {

bool SlicerGradient::prepare(SliceRequest& request, std::shared_ptr<const Volume> provided, bool preIntegratedAsked,
                             const std::function<void(const std::string&)>& warn) {
  if (!request.table || !request.table->gradientTable || request.table->gradientTable->empty()) {
    warnedPre_ = warnedPath_ = false; // a later 2D table warns again
    return false;
  }
  if (request.path == TexturePath::Texture2D) {
    if (!warnedPath_)
      warn("a 2D lookup table (value x gradient magnitude) is classified on the TEXTURE_3D path only; TEXTURE_2D "
           "classifies with its value envelope (1D)");
    warnedPath_ = true;
    return false;
  }
  warnedPath_ = false;
  if (preIntegratedAsked && request.mode == CompositingMode::Alpha) {
    if (!warnedPre_)
      warn("classification PREINTEGRATED needs a 4D table with a 2D lookup table (value x gradient magnitude); using POST");
    warnedPre_ = true;
  }
  const auto& volume = request.volume;
  const bool sameVolume = !volume_.expired() && !volume_.owner_before(volume) && !volume.owner_before(volume_) &&
                          volumeRevision_ == request.volumeRevision;
  if (!sameVolume) {
    volume_ = volume;
    volumeRevision_ = request.volumeRevision;
    own_.reset();
    eightBit_ = *std::max_element(volume->voxels.begin(), volume->voxels.end()) <= 255;
  }
  if (!provided) {
    if (!own_) own_ = std::make_shared<const Volume>(computeGradientMagnitude(*volume));
    provided = own_;
  } else {
    own_.reset();
  }
  if (provided != source_) {
    source_ = provided;
    // 8-bit value textures get an 8-bit gradient: one brick layout for both textures.
    uploaded_ = eightBit_ ? std::make_shared<const Volume>(requantizeGradient8(*provided)) : provided;
    ++revision_;
  }
  request.gradient = uploaded_;
  request.gradientRevision = revision_;
  return true;
}

} // namespace shapetf::internal
