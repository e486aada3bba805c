// The packet march's lane operations (core/RayCasterLaneMask.h) and its four-lane leap
// (core/RayCasterPacketMarch.h's PacketLeap) against the scalar code they stand for: the same
// bits lane by lane, NaN, signed zeros and sample indices past 2^24 included.
#include <catch2/catch.hpp>

#include <ShapeTF/core/RayCasterLaneMask.h>
#include <ShapeTF/core/RayCasterPacketMarch.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace shapetf;
using namespace shapetf::raycast;

namespace {

std::uint32_t bitsOf(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

std::vector<float> lanes(F4 a) {
  float v[4];
  store4(v, a);
  return {v[0], v[1], v[2], v[3]};
}

} // namespace

TEST_CASE("clamp4, truncated and ceil4 are std::clamp, int truncation and ceilToInt bit for bit", "[raycast][lanes]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<float> values = {0.0f, -0.0f, nan, inf, -inf, 511.0f, 511.5f, 510.99997f, -3.5f, 1e-30f, -1e-30f, 7.0f, 1e9f, 16777217.0f};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> any(-600.0f, 600.0f);
  for (int i = 0; i < 4000; ++i) values.push_back(any(rng));
  while (values.size() % 4) values.push_back(2.5f);
  const float lo = 0.0f, hi = 511.0f;
  for (std::size_t i = 0; i < values.size(); i += 4) {
    const F4 v = load4(&values[i]);
    const auto clamped = lanes(clamp4(v, splat(lo), splat(hi)));
    for (std::size_t k = 0; k < 4; ++k) {
      const float x = values[i + k];
      INFO("value " << x);
      CHECK(bitsOf(clamped[k]) == bitsOf(std::clamp(x, lo, hi)));
      if (std::isfinite(x) && std::fabs(x) < 2e9f) {
        CHECK(lanes(truncated(v))[k] == static_cast<float>(static_cast<int>(x)));
        CHECK(lanes(ceil4(v))[k] == static_cast<float>(ceilToInt(x)));
      }
    }
  }
}

TEST_CASE("opacityFromDepth4 is opacityFromDepth bit for bit", "[raycast][lanes]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<float> values = {0.0f, -0.0f, 1e-30f, 1e-12f, 1e-7f, 0.346f, 0.347f, 0.5f, 1.0f, 79.99f, 80.0f, 80.01f, 1e9f, inf, nan,
                               std::numeric_limits<float>::denorm_min()};
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> exponent(-40.0f, 7.0f);
  for (int i = 0; i < 40000; ++i) values.push_back(std::exp2(exponent(rng)));
  while (values.size() % 4) values.push_back(3.0f);
  for (std::size_t i = 0; i < values.size(); i += 4) {
    const auto got = lanes(opacityFromDepth4(load4(&values[i])));
    for (std::size_t k = 0; k < 4; ++k) {
      INFO("depth " << values[i + k]);
      CHECK(bitsOf(got[k]) == bitsOf(opacityFromDepth(values[i + k])));
    }
  }
}

TEST_CASE("masks, selection, transpose and the integer lanes behave lane by lane", "[raycast][lanes]") {
  for (int m = 0; m < 16; ++m) {
    CHECK(bits(maskOf(m)) == m);
    const auto picked = lanes(select(maskOf(m), set4(1, 2, 3, 4), set4(5, 6, 7, 8)));
    const auto cleared = lanes(clearWhere(maskOf(m), set4(1, 2, 3, 4)));
    for (int i = 0; i < 4; ++i) {
      CHECK(picked[static_cast<std::size_t>(i)] == static_cast<float>((m >> i & 1) ? i + 1 : i + 5));
      CHECK(bitsOf(cleared[static_cast<std::size_t>(i)]) == ((m >> i & 1) ? 0u : bitsOf(static_cast<float>(i + 1))));
    }
  }
  CHECK(bits(lessThan(set4(1, 2, 3, 4), splat(2.5f))) == 0b0011);
  CHECK(bits(greaterEqual(set4(1, 2, 3, 4), splat(3.0f))) == 0b1100);
  CHECK(bits(greaterThan(set4(1, 2, 3, 4), splat(3.0f))) == 0b1000);
  CHECK(bits(lessThan(splat(std::nanf("")), splat(1.0f)) | greaterEqual(splat(std::nanf("")), splat(1.0f))) == 0);
  CHECK(lanes(broadcast<2>(set4(1, 2, 3, 4))) == std::vector<float>{3, 3, 3, 3});
  CHECK(lanes(withLane3(set4(1, 2, 3, 4), splat(9.0f))) == std::vector<float>{1, 2, 3, 9});
  CHECK(lanes(abs4(set4(-1, 2, -0.0f, -4))) == std::vector<float>{1, 2, 0, 4});
  CHECK(bitsOf(lanes(negate(set4(0.0f, 1, -2, 3)))[0]) == bitsOf(-0.0f));
  CHECK(lanes(set4(1, 9, -4, 0) / set4(2, 3, 8, 5)) == std::vector<float>{0.5f, 3.0f, -0.5f, 0.0f});
  CHECK(bits(unordered(set4(std::nanf(""), 1, std::numeric_limits<float>::infinity(), std::nanf("")))) == 0b1001);
  CHECK(lanes(pow2(set4i(0, 1, -3, 10))) == std::vector<float>{1.0f, 2.0f, 0.125f, 1024.0f});
  CHECK(bits(equal(set4i(1, 2, 3, 4), splat4i(3))) == 0b0100);

  F4 a = set4(0, 1, 2, 3), b = set4(4, 5, 6, 7), c = set4(8, 9, 10, 11), d = set4(12, 13, 14, 15);
  transpose4(a, b, c, d);
  CHECK(lanes(a) == std::vector<float>{0, 4, 8, 12});
  CHECK(lanes(b) == std::vector<float>{1, 5, 9, 13});
  CHECK(lanes(c) == std::vector<float>{2, 6, 10, 14});
  CHECK(lanes(d) == std::vector<float>{3, 7, 11, 15});

  // Sample indices past 2^24, where a float can no longer count on: the integers still do, and
  // convert as static_cast<float> does.
  const int big = (1 << 24) + 1;
  const I4 k = set4i(0, big, std::numeric_limits<int>::max() / 2, -7);
  std::int32_t next[4];
  store4i(next, k + splat4i(1));
  CHECK(next[0] == 1);
  CHECK(next[1] == big + 1);
  CHECK(next[2] == std::numeric_limits<int>::max() / 2 + 1);
  CHECK(next[3] == -6);
  CHECK(bits(lessThan(k, splat4i(big + 1))) == 0b1011);
  CHECK(bits(greaterThan(k, splat4i(0))) == 0b0110);
  const auto asFloat = lanes(toFloat(k));
  CHECK(asFloat[1] == static_cast<float>(big));
  CHECK(asFloat[2] == static_cast<float>(std::numeric_limits<int>::max() / 2));
  std::int32_t chosen[4];
  store4i(chosen, select(maskOf(0b0101), k, splat4i(42)));
  CHECK(chosen[0] == 0);
  CHECK(chosen[1] == 42);
  CHECK(chosen[3] == 42);
  std::int32_t truncatedInts[4];
  store4i(truncatedInts, toInt(set4(2.9f, -2.9f, 1e9f, 0.0f)));
  CHECK(truncatedInts[0] == 2);
  CHECK(truncatedInts[1] == -2);
  CHECK(truncatedInts[2] == 1000000000);
}

TEST_CASE("the packet leap is samplesToLeaveBlock lane by lane, axes without motion included", "[raycast][lanes]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> coordinate(0.0f, 80.0f), step(-1.2f, 1.2f);
  std::uniform_int_distribution<int> radius(1, 9), axis(0, 5);
  const int cellSize = 4;
  for (int round = 0; round < 3000; ++round) {
    float dq[3][4], idq[3][4], b[3][4], cellF[3][4], d[4];
    int cell[3][4];
    for (int i = 0; i < 4; ++i) {
      const int still = axis(rng); // 0..2: that axis does not move (an axis-aligned ray)
      for (int a = 0; a < 3; ++a) {
        dq[a][i] = a == still ? 0.0f : step(rng);
        if (std::fabs(dq[a][i]) < 1e-3f && a != still) dq[a][i] = 1e-3f;
        idq[a][i] = dq[a][i] != 0.0f ? 1.0f / dq[a][i] : 0.0f;
        b[a][i] = coordinate(rng);
        cell[a][i] = static_cast<int>(b[a][i] / static_cast<float>(cellSize));
        cellF[a][i] = static_cast<float>(cell[a][i]);
      }
      d[i] = static_cast<float>(radius(rng));
    }
    PacketLeap leap;
    leap.set(dq, cellSize);
    const auto n = lanes(leap.samples(load4(b[0]), load4(b[1]), load4(b[2]), load4(cellF[0]), load4(cellF[1]), load4(cellF[2]), load4(d)));
    for (int i = 0; i < 4; ++i) {
      const float bi[3] = {b[0][i], b[1][i], b[2][i]}, dqi[3] = {dq[0][i], dq[1][i], dq[2][i]}, idqi[3] = {idq[0][i], idq[1][i], idq[2][i]};
      const int ci[3] = {cell[0][i], cell[1][i], cell[2][i]};
      const int expected = samplesToLeaveBlock(bi, ci, static_cast<int>(d[i]), cellSize, dqi, idqi);
      INFO("round " << round << " lane " << i);
      CHECK(n[static_cast<std::size_t>(i)] == static_cast<float>(expected));
    }
  }
}
