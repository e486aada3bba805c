// The CPU ray caster's gradient volume (core/RayCaster.h, core/RayCasterSimd.h trilinearVector):
// shading's central differences from it must equal those of trilinear samples, and it is built
// only where it fits and only once per volume.
#include <catch2/catch.hpp>

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

using namespace shapetf;
using namespace shapetf::raycast;

TEST_CASE("the gradient volume's trilinear fetch equals central differences of trilinear samples", "[raycast]") {
  const int n = 10;
  std::mt19937 random(3);
  std::uniform_int_distribution<int> value(0, 4095);
  std::vector<std::uint16_t> volume(static_cast<std::size_t>(n * n * n));
  for (auto& v : volume) v = static_cast<std::uint16_t>(value(random));
  // (x, y, z, 0) central differences of every voxel but the outer layer.
  std::vector<std::int16_t> gradients(4 * volume.size(), 0);
  auto at = [&](int k) { return static_cast<int>(volume[static_cast<std::size_t>(k)]); };
  for (int z = 1; z + 1 < n; ++z)
    for (int y = 1; y + 1 < n; ++y)
      for (int x = 1; x + 1 < n; ++x) {
        const int i = (z * n + y) * n + x;
        gradients[4 * static_cast<std::size_t>(i)] = static_cast<std::int16_t>(at(i + 1) - at(i - 1));
        gradients[4 * static_cast<std::size_t>(i) + 1] = static_cast<std::int16_t>(at(i + n) - at(i - n));
        gradients[4 * static_cast<std::size_t>(i) + 2] = static_cast<std::int16_t>(at(i + n * n) - at(i - n * n));
      }
  std::uniform_real_distribution<float> where(1.0f, static_cast<float>(n - 2) - 1e-3f);
  const std::uint16_t* vol = volume.data();
  for (int trial = 0; trial < 2000; ++trial) {
    const float qx = where(random), qy = where(random), qz = where(random);
    float g[4];
    store4(g, trilinearVector(gradients.data(), n, n * n, qx, qy, qz));
    const float expected[3] = {trilinear(vol, n, n * n, qx + 1, qy, qz) - trilinear(vol, n, n * n, qx - 1, qy, qz),
                               trilinear(vol, n, n * n, qx, qy + 1, qz) - trilinear(vol, n, n * n, qx, qy - 1, qz),
                               trilinear(vol, n, n * n, qx, qy, qz + 1) - trilinear(vol, n, n * n, qx, qy, qz - 1)};
    for (int a = 0; a < 3; ++a) {
      INFO("trial " << trial << " axis " << a << ": " << g[a] << " against " << expected[a]);
      // Both are float roundings of the same exact value: within 8 float ulps of the values
      // (up to 4095, ulp 2^-12 below 4096), about 1e-6 of the range.
      REQUIRE(std::fabs(g[a] - expected[a]) <= 8.0f / 4096.0f);
    }
    CHECK(g[3] == 0.0f);
  }
}

TEST_CASE("shading builds the gradient volume once per volume, not for 16-bit ranges past 32767", "[raycast]") {
  auto phantom = std::make_shared<const Volume>(makeHeadPhantom(24));
  std::vector<Rgb> colors(4096, Rgb{1.0f, 0.8f, 0.6f});
  std::vector<float> alpha(4096, 0.0f);
  for (int i = 2000; i < 4096; ++i) alpha[static_cast<std::size_t>(i)] = 0.05f;
  const auto table = std::make_shared<const Classification>(makeClassification(colors, alpha, -1024.0f, 3072.0f));
  RayCastView view;
  view.width = view.height = 16;
  const Box box = volumeBox(*phantom);
  const Vec3 c = box.center(), s = box.size();
  view.ndcToObject[0] = {{s.x, 0, 0, 0}};
  view.ndcToObject[1] = {{0, s.y, 0, 0}};
  view.ndcToObject[2] = {{0, 0, s.z, 0}};
  view.ndcToObject[3] = {{c.x, c.y, c.z, 1}};
  RayCaster caster(2);
  caster.setVolume(phantom, 1);
  caster.setTable(table, 1);
  RayCastParameters p;
  std::vector<std::uint8_t> unshaded, shaded;
  caster.render(view, p, unshaded);
  CHECK(caster.statistics().gradientBuilds == 0);
  p.shading.enabled = true;
  caster.render(view, p, shaded);
  caster.render(view, p, shaded);
  CHECK(caster.statistics().gradientBuilds == 1);
  CHECK(shaded != unshaded);
  // A 16-bit volume spanning more than 32767: no gradient volume, shading still works.
  auto wide = std::make_shared<Volume>(*phantom);
  wide->voxels[0] = 40000;
  caster.setVolume(wide, 2);
  caster.render(view, p, shaded);
  CHECK(caster.statistics().gradientBuilds == 1);
  p.shading.enabled = false;
  caster.render(view, p, unshaded);
  CHECK(shaded != unshaded);
}
