#include "PhantomFixture.h"

#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/PngWriter.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoCamera.h>

#include <map>

namespace shapetf::test {

const std::shared_ptr<const Volume>& smallPhantom(int size) {
  // A map's elements stay where they are: the reference handed out stays valid.
  static std::map<int, std::shared_ptr<const Volume>> made;
  auto& volume = made[size];
  if (!volume) volume = phantom(size);
  return volume;
}

RayCastView cameraRayCastView(const SoCamera& camera, int width, int height) {
  SbMatrix affine, projection;
  camera.getViewVolume(static_cast<float>(width) / static_cast<float>(height)).getMatrices(affine, projection);
  const SbMatrix inverse = (affine * projection).inverse();
  RayCastView v;
  v.width = width;
  v.height = height;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) v.ndcToObject[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = inverse[i][j];
  return v;
}

int litPixels(const std::vector<std::uint8_t>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) n += (rgb[i] | rgb[i + 1] | rgb[i + 2]) ? 1 : 0;
  return n;
}

void PngPairKeeper::operator()(const std::string& name, const std::vector<std::uint8_t>& a,
                               const std::vector<std::uint8_t>& b) const {
  const std::string dir = makeTempDir(prefix + name);
  writePng(dir + "/" + aName, width, height, 3, a, true);
  writePng(dir + "/" + bName, width, height, 3, b, true);
}

} // namespace shapetf::test
