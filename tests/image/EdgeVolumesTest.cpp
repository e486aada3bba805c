// Volumes at the edge (hardening): one voxel, a single slice, a 512 x 512 x 1000 16-bit volume that
// must go up as several bricks, and dimensions whose byte count overflows 32 bits.
#include <catch2/catch.hpp>

#include "PhantomFixture.h"
#include "SliceScene.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <memory>

using shapetf::test::litPixels;

namespace {

// A CT-like block: `value` HU inside, air outside.
std::shared_ptr<const shapetf::Volume> block(int nx, int ny, int nz, float huInside) {
  auto v = std::make_shared<shapetf::Volume>();
  v->dims = {nx, ny, nz};
  v->spacing = {1.0f, 1.0f, 1.0f};
  v->valueOffset = -1024.0f;
  v->bitsUsed = 12;
  v->unit = "HU";
  v->voxels.assign(v->voxelCount(), static_cast<std::uint16_t>(huInside + 1024.0f));
  v->minValue = v->maxValue = huInside;
  return v;
}

} // namespace

TEST_CASE("edge volumes: one voxel and a single slice render on both texture paths", "[image][edge]") {
  for (const auto& dims : {std::array<int, 3>{1, 1, 1}, std::array<int, 3>{16, 16, 1}, std::array<int, 3>{1, 8, 8}}) {
    for (int mode = 0; mode < 2; ++mode) {
      INFO("dims " << dims[0] << "x" << dims[1] << "x" << dims[2] << (mode ? " 2D" : " 3D"));
      shapetf::test::SliceScene scene(block(dims[0], dims[1], dims[2], 300.0f), 20.0f, 10.0f, 32, 32);
      scene.slicer->textureMode = mode ? SoVolumeSlicer::TEXTURE_2D : SoVolumeSlicer::TEXTURE_3D;
      scene.setTable(shapetf::test::phantomTable(0.9f));
      ShapeTF::OffscreenImageRenderer renderer(32, 32);
      const auto image = renderer.render(scene.root);
      CHECK(litPixels(image) > 0);
      CHECK(scene.slicer->getStatistics().volumeUploads == 1);
    }
  }
}

TEST_CASE("edge volumes: 512 x 512 x 1000 16-bit goes up as bricks and renders like one texture", "[image][edge][large]") {
  auto volume = std::make_shared<shapetf::Volume>();
  volume->dims = {512, 512, 1000};
  volume->spacing = {0.5f, 0.5f, 0.5f};
  volume->valueOffset = -1024.0f;
  volume->bitsUsed = 12;
  volume->voxels.resize(volume->voxelCount());
  // A sphere of 300 HU in air: each z slab filled by rows.
  for (int z = 0; z < 1000; ++z)
    for (int y = 0; y < 512; ++y) {
      std::uint16_t* row = volume->voxels.data() + (static_cast<std::size_t>(z) * 512 + y) * 512;
      const float dy = (y - 256) / 256.0f, dz = (z - 500) / 500.0f;
      for (int x = 0; x < 512; ++x) {
        const float dx = (x - 256) / 256.0f;
        row[x] = dx * dx + dy * dy + dz * dz < 0.6f ? 1324 : 24;
      }
    }
  volume->minValue = -1000.0f;
  volume->maxValue = 300.0f;
  shapetf::test::SliceScene scene(volume, 30.0f, 20.0f, 32, 32);
  scene.slicer->numSlices = 32;
  scene.slicer->maxBrickMegabytes = 64.0f;
  scene.setTable(shapetf::test::phantomTable(0.5f));
  ShapeTF::OffscreenImageRenderer renderer(32, 32);
  const auto image = renderer.render(scene.root);
  const shapetf::RenderStatistics stats = scene.slicer->getStatistics();
  CHECK(stats.textureBricks >= 8);
  CHECK(stats.voxelBytes == 512u * 512u * 1000u * 2u);
  CHECK(stats.textureBytes >= stats.voxelBytes / 2);
  CHECK(litPixels(image) > 100);
}

TEST_CASE("edge volumes: dimensions whose byte count overflows 32 bits are refused before reading", "[image][edge]") {
  shapetf::VolumeLoadOptions options;
  options.format = shapetf::VolumeFormat::RAW;
  options.fileName = SHAPETF_SOURCE_DIR "/iv/tf/cta_01.iv"; // any small file
  options.voxelType = shapetf::VoxelType::UNSIGNED_SHORT;
  for (const auto& dims : {std::array<std::int64_t, 3>{65536, 65536, 2}, std::array<std::int64_t, 3>{4096, 4096, 4096},
                           std::array<std::int64_t, 3>{-1, 512, 512}, std::array<std::int64_t, 3>{0, 1, 1}}) {
    options.dimensions = dims;
    INFO(dims[0] << " x " << dims[1] << " x " << dims[2]);
    CHECK_THROWS_WITH(shapetf::loadVolume(options), Catch::Contains("cta_01.iv"));
  }
}
