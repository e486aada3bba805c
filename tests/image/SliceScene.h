#pragma once
// A volume scene for the image tests: orbit camera, a volume source, SoLut, SoVolumeSlicer, and
// the CPU reference image of the same view.

#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <memory>
#include <vector>

class SoCallback;
class SoLut;
class SoOrthographicCamera;
class SoSeparator;
class SoVolumeSlicer;

namespace shapetf::test {

/// The phantom at `size` with a TF for it: vessels (150..500 HU) red, bone (> 900 HU) a faint
/// white ramp, everything else transparent; `vesselAlpha` scales the vessel opacity.
std::shared_ptr<const Volume> phantom(int size);
Classification phantomTable(float vesselAlpha = 0.4f);

class SliceScene {
public:
  SliceScene(std::shared_ptr<const Volume> volume, float azimuth, float elevation, int width, int height);
  ~SliceScene();
  SliceScene(const SliceScene&) = delete;
  SliceScene& operator=(const SliceScene&) = delete;

  /// Writes `table` into the SoLut's fields (as SoLUT1D's outputs would).
  void setTable(const Classification& table);
  /// The CPU reference of the slicer's current settings (slices, mode, path, shading,
  /// classification, opacityUnitDistance).
  std::vector<std::uint8_t> reference() const;
  /// The same with a scene's additions (clip planes, depth, background; its classification and
  /// reference thickness are taken from the slicer), seen through `view` (object-space rays;
  /// NULL: the orthographic camera's) with slices perpendicular to `viewDirection` (object space;
  /// NULL: the camera's; `camera` may then be NULL).
  std::vector<std::uint8_t> reference(ReferenceOptions options, const ReferenceView* view, const Vec3* viewDirection) const;

  SoSeparator* root = nullptr;
  SoOrthographicCamera* camera = nullptr;
  SoCallback* source = nullptr;
  SoLut* lut = nullptr;
  SoVolumeSlicer* slicer = nullptr;
  std::shared_ptr<const Volume> volume;
  std::uint64_t revision = 1;
  int width;
  int height;
};

} // namespace shapetf::test
