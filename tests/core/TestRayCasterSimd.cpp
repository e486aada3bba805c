// The CPU ray caster's inner-loop arithmetic (core/RayCasterSimd.h) against the plain formulas it
// stands for: the same bits where the header promises them (halves, ceil, trilinear), within its
// stated error where it approximates (1 - e^-x).
#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCasterSimd.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using namespace shapetf;

TEST_CASE("storeHalves gives toHalf's bits lane by lane", "[raycast][halves]") {
  std::vector<float> values = {0.0f, -0.0f, -1.0f, std::nanf(""), std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(), 65504.0f, 65503.9f, 65519.0f, 1e30f,
                               6.103515625e-05f, 6.1035e-05f, 6.1036e-05f, 2.98e-8f, 2.9e-8f, 1e-30f,
                               std::numeric_limits<float>::denorm_min(), 1.0f, 0.5f, 0.99951171875f, 0.999755859375f};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> exponent(-30.0f, 17.0f);
  for (int i = 0; i < 20000; ++i) values.push_back(std::exp2(exponent(rng)));
  while (values.size() % 4) values.push_back(0.25f);
  for (std::size_t i = 0; i < values.size(); i += 4) {
    std::uint16_t vector[4];
    raycast::storeHalves(vector, raycast::load4(&values[i]));
    for (std::size_t k = 0; k < 4; ++k) {
      INFO("value " << values[i + k]);
      CHECK(vector[k] == raycast::toHalf(values[i + k]));
    }
  }
}

TEST_CASE("ceilToInt is std::ceil for the leap distances, negative, integral and huge ones included", "[raycast]") {
  std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1e-30f, -1e-30f, 3.0f, 3.0000002f, 2.9999998f,
                               -2.9999998f, 7.5f, 1e9f, -1e9f, 16777216.0f, 16777218.0f, 1.0e9f - 64.0f};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> any(-300.0f, 300.0f);
  for (int i = 0; i < 20000; ++i) values.push_back(any(rng));
  for (int i = -40; i <= 40; ++i) {
    values.push_back(static_cast<float>(i));
    values.push_back(std::nextafter(static_cast<float>(i), 1e9f));
    values.push_back(std::nextafter(static_cast<float>(i), -1e9f));
  }
  for (float v : values) {
    INFO("value " << v);
    CHECK(raycast::ceilToInt(v) == static_cast<int>(std::ceil(v)));
  }
}

TEST_CASE("the trilinear fetch is the scalar formula bit for bit, 8- and 16-bit, one point or four", "[raycast]") {
  const int n = 6;
  const std::ptrdiff_t sy = n, sz = n * n;
  std::mt19937 rng(7);
  std::vector<std::uint16_t> wide(static_cast<std::size_t>(n * n * n));
  std::vector<std::uint8_t> narrow(wide.size());
  std::uniform_int_distribution<int> value(0, 65535);
  for (std::size_t i = 0; i < wide.size(); ++i) {
    wide[i] = static_cast<std::uint16_t>(value(rng));
    narrow[i] = static_cast<std::uint8_t>(wide[i] >> 8);
  }
  auto plain = [&](auto volume, float qx, float qy, float qz) {
    const int ix = static_cast<int>(qx), iy = static_cast<int>(qy), iz = static_cast<int>(qz);
    const float fx = qx - static_cast<float>(ix), fy = qy - static_cast<float>(iy), fz = qz - static_cast<float>(iz);
    const auto* b = volume + ix + iy * sy + iz * sz;
    const float v000 = b[0], v100 = b[1], v010 = b[sy], v110 = b[sy + 1];
    const float v001 = b[sz], v101 = b[sz + 1], v011 = b[sz + sy], v111 = b[sz + sy + 1];
    const float c00 = v000 + (v100 - v000) * fx, c10 = v010 + (v110 - v010) * fx;
    const float c01 = v001 + (v101 - v001) * fx, c11 = v011 + (v111 - v011) * fx;
    const float c0 = c00 + (c10 - c00) * fy, c1 = c01 + (c11 - c01) * fy;
    return c0 + (c1 - c0) * fz;
  };
  std::uniform_real_distribution<float> position(0.0f, static_cast<float>(n - 1) - 1e-3f);
  for (int i = 0; i < 5000; ++i) {
    const float x = position(rng), y = position(rng), z = position(rng);
    INFO("at " << x << ", " << y << ", " << z);
    CHECK(raycast::trilinear(wide.data(), sy, sz, x, y, z) == plain(wide.data(), x, y, z));
    CHECK(raycast::trilinear(narrow.data(), sy, sz, x, y, z) == plain(narrow.data(), x, y, z));
  }
  // trilinear4 (the packets of four rays) gives each lane trilinear()'s bits.
  for (int i = 0; i < 2000; ++i) {
    float q[3][4];
    for (auto& axis : q)
      for (float& v : axis) v = position(rng);
    const raycast::F4 qx = raycast::load4(q[0]), qy = raycast::load4(q[1]), qz = raycast::load4(q[2]);
    float wideLanes[4], narrowLanes[4];
    raycast::store4(wideLanes, raycast::trilinear4(wide.data(), sy, sz, qx, qy, qz));
    raycast::store4(narrowLanes, raycast::trilinear4(narrow.data(), sy, sz, qx, qy, qz));
    for (int k = 0; k < 4; ++k) {
      INFO("lane " << k << " at " << q[0][k] << ", " << q[1][k] << ", " << q[2][k]);
      CHECK(wideLanes[k] == raycast::trilinear(wide.data(), sy, sz, q[0][k], q[1][k], q[2][k]));
      CHECK(narrowLanes[k] == raycast::trilinear(narrow.data(), sy, sz, q[0][k], q[1][k], q[2][k]));
    }
  }
}

TEST_CASE("opacityFromDepth is 1 - e^-x within a few float ulps, exactly 1 from 80 on", "[raycast]") {
  std::vector<float> depths = {0.0f, 1e-30f, 1e-12f, 1e-6f, 0.001f, 0.1f, 0.34657f, 0.5f, 1.0f, 2.0f, 10.0f, 17.0f, 79.9f};
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> exponent(-40.0f, 6.2f);
  for (int i = 0; i < 20000; ++i) depths.push_back(std::exp2(exponent(rng)));
  for (float x : depths) {
    INFO("depth " << x);
    const double exact = -std::expm1(-static_cast<double>(x));
    const double got = raycast::opacityFromDepth(x);
    CHECK(std::fabs(got - exact) <= 4.0 * std::numeric_limits<float>::epsilon() * exact);
  }
  CHECK(raycast::opacityFromDepth(80.0f) == 1.0f);
  CHECK(raycast::opacityFromDepth(1e30f) == 1.0f);
  CHECK(raycast::opacityFromDepth(std::numeric_limits<float>::infinity()) == 1.0f);
}
