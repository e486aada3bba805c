#pragma once
// The opaque cube of the depth tests of the volume nodes (SceneCitizenTest, VolumeShapeImageTest,
// TransparencyTypesImageTest): its scene graph, the frame it makes alone, and its entry distance
// per ray for the CPU references.

#include <ShapeTF/core/ReferenceCompositor.h>

#include <cstdint>
#include <functional>
#include <vector>

class SoNode;
class SoSeparator;
namespace ShapeTF {
class OffscreenImageRenderer;
}

namespace shapetf::test {

struct CubeFixture {
  Vec3 centre;
  float half; ///< half the edge length

  /// A flat green (0.1, 0.8, 0.2), unlit cube (not referenced).
  SoSeparator* makeNode() const;
  /// `camera` and `cube` alone: the frame the volume is composited over.
  static std::vector<std::uint8_t> renderAlone(ShapeTF::OffscreenImageRenderer& renderer, SoNode* camera,
                                               SoNode* cube);
  /// The same through any renderer (e.g. one with another transparency type).
  static std::vector<std::uint8_t> renderAlone(const std::function<std::vector<std::uint8_t>(SoNode*)>& render,
                                               SoNode* camera, SoNode* cube);
  /// The ray parameter where `r` enters the cube; infinity where it misses.
  float entry(const Ray& r) const;
  /// The reference's depthLimit: where each ray of `view` enters the cube, infinity where it misses.
  std::function<float(int, int)> entryDistance(const ReferenceView& view) const;
  /// Whether the RGB pixel `rgb` of the cube alone shows the cube (green above 100).
  static bool showsCube(const std::uint8_t* rgb) { return rgb[1] > 100; }
  /// The pixels of `background` (the cube alone) that show the cube.
  static int cubePixels(const std::vector<std::uint8_t>& background);
  /// The cube pixels of `background` that `image` shows reddened by the volume in front of the cube.
  static int coveredPixels(const std::vector<std::uint8_t>& image, const std::vector<std::uint8_t>& background);
};

} // namespace shapetf::test
