// The ray caster's four-sample batches (core/RayCasterSimd.h, core/RayCasterTile.cpp) must give
// exactly the one-sample functions' bits, so that batching changes no image.
#include <catch2/catch.hpp>

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

using namespace shapetf;
using namespace shapetf::raycast;

namespace {

std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

template <typename T>
void checkTrilinear4(int maxValue) {
  const int n = 12;
  std::mt19937 random(7);
  std::vector<T> volume(static_cast<std::size_t>(n * n * n));
  std::uniform_int_distribution<int> value(0, maxValue);
  for (T& v : volume) v = static_cast<T>(value(random));
  // Points whose eight neighbours are inside: [0, n - 1) on every axis, voxel corners included.
  std::uniform_real_distribution<float> where(0.0f, static_cast<float>(n - 1) - 1e-3f);
  int exactCorners = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    float q[3][4];
    for (auto& axis : q)
      for (float& c : axis) c = trial % 10 == 0 ? static_cast<float>(static_cast<int>(where(random))) : where(random);
    float out[4];
    store4(out, trilinear4(volume.data(), n, n * n, load4(q[0]), load4(q[1]), load4(q[2])));
    for (int i = 0; i < 4; ++i) {
      const float one = trilinear(volume.data(), n, n * n, q[0][i], q[1][i], q[2][i]);
      INFO("trial " << trial << " lane " << i << ": " << out[i] << " against " << one);
      REQUIRE(bits(out[i]) == bits(one));
      if (trial % 10 == 0) {
        // At a voxel the value is that voxel's.
        const std::size_t at = static_cast<std::size_t>(q[0][i]) + static_cast<std::size_t>(q[1][i]) * n +
                               static_cast<std::size_t>(q[2][i]) * n * n;
        exactCorners += out[i] == static_cast<float>(volume[at]) ? 1 : 0;
      }
    }
  }
  CHECK(exactCorners == 800);
}

} // namespace

TEST_CASE("four-sample trilinear equals the one-sample trilinear bit for bit", "[raycast]") {
  checkTrilinear4<std::uint8_t>(255);
  checkTrilinear4<std::uint16_t>(65535);
}

TEST_CASE("four-lane slab opacity equals the one-sample opacity bit for bit", "[raycast]") {
  std::mt19937 random(11);
  std::vector<float> depths = {0.0f, 1e-30f, 1e-12f, 1e-7f, 0.3465f, 0.3466f, 0.6931f, 1.0f, 79.99f, 80.0f, 1e9f};
  std::uniform_real_distribution<float> uniform(0.0f, 100.0f);
  std::exponential_distribution<float> small(50.0f);
  for (int i = 0; i < 4000; ++i) depths.push_back(i % 2 ? uniform(random) : small(random));
  while (depths.size() % 4) depths.push_back(0.5f);
  for (std::size_t i = 0; i < depths.size(); i += 4) {
    float out[4];
    store4(out, opacityFromDepth4(load4(&depths[i])));
    for (std::size_t k = 0; k < 4; ++k) {
      const float x = depths[i + k];
      INFO("depth " << x);
      REQUIRE(bits(out[k]) == bits(opacityFromDepth(x)));
      // And it is the opacity: within 4e-7 of 1 - e^-x.
      REQUIRE(std::fabs(static_cast<double>(out[k]) + std::expm1(-static_cast<double>(x))) <= 4e-7);
    }
  }
  // NaN counts as opaque, as the one-sample function has it.
  float nan[4] = {std::nanf(""), 1.0f, 2.0f, 3.0f}, out[4];
  store4(out, opacityFromDepth4(load4(nan)));
  CHECK(out[0] == 1.0f);
}

TEST_CASE("the four-lane helpers: truncation, min, max, division", "[raycast]") {
  float out[4];
  store4(out, trunc4(set4(2.75f, 0.0f, 511.999f, 3.0f)));
  CHECK(out[0] == 2.0f);
  CHECK(out[1] == 0.0f);
  CHECK(out[2] == 511.0f);
  CHECK(out[3] == 3.0f);
  int ints[4];
  storeInt4(ints, set4(2.75f, 0.0f, 511.999f, 3.0f));
  CHECK(ints[0] == 2);
  CHECK(ints[2] == 511);
  store4(out, max4(min4(set4(-1.0f, 0.5f, 9.0f, 2.0f), splat(3.0f)), splat(0.0f)));
  CHECK(out[0] == 0.0f);
  CHECK(out[1] == 0.5f);
  CHECK(out[2] == 3.0f);
  CHECK(out[3] == 2.0f);
  store4(out, set4(1.0f, 2.0f, 3.0f, 4.0f) / splat(4.0f));
  CHECK(out[3] == 1.0f);
  CHECK(out[0] == 0.25f);
}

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
