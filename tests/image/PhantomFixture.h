#pragma once
// What the phantom image tests share besides SliceScene: the small phantoms (made once per
// process), the reference ray caster's view of a camera, the count of lit pixels, and the pair of
// images kept for a look when a comparison fails.

#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class SoCamera;

namespace shapetf::test {

/// The phantom (SliceScene.h's `phantom`) at `size` voxels a side, made on the first call for that
/// size and shared by every later one in the process.
const std::shared_ptr<const Volume>& smallPhantom(int size);

/// The reference ray caster's view (core/RayCastView.h) of `camera` in a `width` x `height`
/// image: its view volume's NDC taken back to object space; no depth limit.
RayCastView cameraRayCastView(const SoCamera& camera, int width, int height);

/// The pixels of an RGB image (3 bytes a pixel) that are not black.
int litPixels(const std::vector<std::uint8_t>& rgb);

/// Keeps the two images of a failed comparison for a look: `(name, a, b)` writes the RGB images
/// `a` and `b` (`width` x `height`, rows from the bottom) as PNGs `aName` and `bName` into a
/// fresh folder `prefix + name` under the build tree (makeTempDir).
struct PngPairKeeper {
  std::string prefix;
  int width;
  int height;
  std::string aName;
  std::string bName;

  void operator()(const std::string& name, const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) const;
};

} // namespace shapetf::test
