// Soak (hardening): 1,000 offscreen frames with a TF change before each, then 100 volume loads and
// unloads. Resident memory and the slicer's GL objects stay within a small bound.
#include <catch2/catch.hpp>

#include "SliceScene.h"

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace {

long residentKilobytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

} // namespace

TEST_CASE("soak: 1,000 frames with TF changes and 100 volume loads keep memory and GL objects bounded", "[soak][image]") {
  shapetf::test::SliceScene scene(shapetf::test::phantom(24), 30.0f, 20.0f, 48, 48);
  scene.slicer->numSlices = 24;
  ShapeTF::OffscreenImageRenderer renderer(48, 48);
  scene.setTable(shapetf::test::phantomTable(0.4f));
  const std::vector<std::uint8_t> first = renderer.render(scene.root);
  long rssAfterWarmUp = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    scene.setTable(shapetf::test::phantomTable(0.1f + 0.8f * static_cast<float>(frame % 10) / 9.0f));
    const std::vector<std::uint8_t> image = renderer.render(scene.root);
    REQUIRE(image.size() == first.size());
    if (frame == 50) rssAfterWarmUp = residentKilobytes();
  }
  const long framesGrowth = residentKilobytes() - rssAfterWarmUp;
  const shapetf::RenderStatistics afterFrames = scene.slicer->getStatistics();
  CHECK(afterFrames.volumeUploads == 1);
  CHECK(afterFrames.lutUploads >= 1000);
  CHECK(scene.slicer->getContextCount() == 1);

  const long beforeLoads = residentKilobytes();
  const std::size_t textureBytesOfOne = afterFrames.textureBytes;
  for (int load = 0; load < 100; ++load) {
    // A new volume each time (alternating sizes), as a loader reading another file would give.
    scene.volume = shapetf::test::phantom(load % 2 ? 24 : 20);
    ++scene.revision;
    renderer.render(scene.root);
  }
  const long loadsGrowth = residentKilobytes() - beforeLoads;
  const shapetf::RenderStatistics afterLoads = scene.slicer->getStatistics();
  CHECK(afterLoads.volumeUploads == 101);
  CHECK(scene.slicer->getContextCount() == 1);
  // Only the current volume's textures are held.
  CHECK(afterLoads.textureBytes <= textureBytesOfOne);
  std::printf("soak frames: resident %+ld kB over 950 frames, %+ld kB over 100 loads\n", framesGrowth, loadsGrowth);
  CHECK(framesGrowth < 16 * 1024);
  CHECK(loadsGrowth < 16 * 1024);
}
