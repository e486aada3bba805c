#pragma once
/// \file
/// The CPU ray caster's inner-loop arithmetic (core/RayCaster.cpp): a four-float vector F4
/// (SSE2, which every x86-64 CPU has, so no run-time dispatch; plain arrays elsewhere), the
/// trilinear fetch from the padded volume, and 1 - e^-x without a call into libm. Each performs
/// the very float operations of the scalar formulas in the same order (SSE2 has no fused
/// multiply-add), so the image does not depend on which variant is compiled.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace shapetf {
namespace raycast {

#if defined(__SSE2__)
/// Four floats, lane-wise arithmetic.
struct F4 {
  __m128 v; ///< The four lanes.
};
/// The four floats at p (no alignment needed).
inline F4 load4(const float* p) { return {_mm_loadu_ps(p)}; }
/// a in every lane.
inline F4 splat(float a) { return {_mm_set1_ps(a)}; }
/// Lane-wise a + b.
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
/// Lane-wise a - b.
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
/// Lane-wise a * b.
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
/// Lane-wise min(a, b), as std::min for numbers (b where a is NaN).
inline F4 min4(F4 a, F4 b) { return {_mm_min_ps(b.v, a.v)}; }
/// The last lane.
inline float lane3(F4 a) { return _mm_cvtss_f32(_mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(3, 3, 3, 3))); }
/// Writes the four lanes to p (no alignment needed).
inline void store4(float* p, F4 a) { _mm_storeu_ps(p, a.v); }
/// The lanes (a, b, c, d).
inline F4 set4(float a, float b, float c, float d) { return {_mm_setr_ps(a, b, c, d)}; }
/// The four lanes truncated toward zero (each within int's range), written to p.
inline void truncate4(F4 a, std::int32_t* p) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_cvttps_epi32(a.v)); }
#else
/// Four floats, lane-wise arithmetic.
struct F4 {
  float v[4]; ///< The four lanes.
};
/// The four floats at p.
inline F4 load4(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
/// a in every lane.
inline F4 splat(float a) { return {{a, a, a, a}}; }
/// Lane-wise a + b.
inline F4 operator+(F4 a, F4 b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}}; }
/// Lane-wise a - b.
inline F4 operator-(F4 a, F4 b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2], a.v[3] - b.v[3]}}; }
/// Lane-wise a * b.
inline F4 operator*(F4 a, F4 b) { return {{a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]}}; }
/// Lane-wise min(a, b), as std::min for numbers (b where a is NaN).
inline F4 min4(F4 a, F4 b) {
  F4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = b.v[i] < a.v[i] ? b.v[i] : a.v[i];
  return r;
}
/// The last lane.
inline float lane3(F4 a) { return a.v[3]; }
/// Writes the four lanes to p.
inline void store4(float* p, F4 a) { std::memcpy(p, a.v, sizeof a.v); }
/// The lanes (a, b, c, d).
inline F4 set4(float a, float b, float c, float d) { return {{a, b, c, d}}; }
/// The four lanes truncated toward zero (each within int's range), written to p.
inline void truncate4(F4 a, std::int32_t* p) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::int32_t>(a.v[i]);
}
#endif

/// A colour or opacity as a byte: [0, 1] to 0 .. 255, rounded; below 0 counts as 0, above 1 as 1.
inline std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::min(std::max(v, 0.0f), 1.0f) * 255.0f + 0.5f); }

/// ceil(x) for |x| < 2^31 (truncation is ceil below 0, and one more above a non-integer x >= 0):
/// SSE2 has no rounding instruction, and its std::ceil is a dozen instructions.
inline int ceilToInt(float x) {
  const int i = static_cast<int>(x);
  return i + (static_cast<float>(i) < x ? 1 : 0);
}

/// Trilinear at padded voxel coordinate (qx, qy, qz) >= 0 (truncation is floor): the eight
/// voxels from x + y sy + z sz on, interpolated along x, then y, then z.
template <typename T>
inline float trilinear(const T* volume, std::ptrdiff_t sy, std::ptrdiff_t sz, float qx, float qy, float qz) {
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy), iz = static_cast<int>(qz);
  const float fx = qx - static_cast<float>(ix), fy = qy - static_cast<float>(iy), fz = qz - static_cast<float>(iz);
  const T* b = volume + ix + iy * sy + iz * sz;
#if defined(__SSE2__)
  // The four x-neighbour pairs as 32-bit words, one lane each: (v000 v100) (v010 v110) (v001 v101)
  // (v011 v111), widened to 32-bit integers and converted.
  std::uint32_t p[4];
  const T* rows[4] = {b, b + sy, b + sz, b + sz + sy};
  for (int i = 0; i < 4; ++i) {
    if constexpr (sizeof(T) == 2) {
      std::memcpy(&p[i], rows[i], 4);
    } else {
      p[i] = static_cast<std::uint32_t>(rows[i][0]) | (static_cast<std::uint32_t>(rows[i][1]) << 16);
    }
  }
  const __m128i words = _mm_set_epi32(static_cast<int>(p[3]), static_cast<int>(p[2]), static_cast<int>(p[1]),
                                      static_cast<int>(p[0]));
  const __m128i zero = _mm_setzero_si128();
  const __m128 lo = _mm_cvtepi32_ps(_mm_unpacklo_epi16(words, zero)); // v000 v100 v010 v110
  const __m128 hi = _mm_cvtepi32_ps(_mm_unpackhi_epi16(words, zero)); // v001 v101 v011 v111
  const __m128 left = _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0));  // v000 v010 v001 v011
  const __m128 right = _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 1, 3, 1)); // v100 v110 v101 v111
  const __m128 c = _mm_add_ps(left, _mm_mul_ps(_mm_sub_ps(right, left), _mm_set1_ps(fx))); // c00 c10 c01 c11
  const __m128 even = _mm_shuffle_ps(c, c, _MM_SHUFFLE(2, 0, 2, 0));                      // c00 c01
  const __m128 odd = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 1, 3, 1));                       // c10 c11
  const __m128 e = _mm_add_ps(even, _mm_mul_ps(_mm_sub_ps(odd, even), _mm_set1_ps(fy)));  // c0 c1
  const float c0 = _mm_cvtss_f32(e), c1 = _mm_cvtss_f32(_mm_shuffle_ps(e, e, _MM_SHUFFLE(1, 1, 1, 1)));
  return c0 + (c1 - c0) * fz;
#else
  const float v000 = b[0], v100 = b[1], v010 = b[sy], v110 = b[sy + 1];
  const float v001 = b[sz], v101 = b[sz + 1], v011 = b[sz + sy], v111 = b[sz + sy + 1];
  const float c00 = v000 + (v100 - v000) * fx, c10 = v010 + (v110 - v010) * fx;
  const float c01 = v001 + (v101 - v001) * fx, c11 = v011 + (v111 - v011) * fx;
  const float c0 = c00 + (c10 - c00) * fy, c1 = c01 + (c11 - c01) * fy;
  return c0 + (c1 - c0) * fz;
#endif
}

/// trilinear() at four points at once, lane i at (qx, qy, qz) lane i: the same operations lane
/// by lane, so the same values (the ray caster's packets of four rays).
template <typename T>
inline F4 trilinear4(const T* volume, std::ptrdiff_t sy, std::ptrdiff_t sz, F4 qx, F4 qy, F4 qz) {
#if defined(__SSE2__)
  const __m128i ix = _mm_cvttps_epi32(qx.v), iy = _mm_cvttps_epi32(qy.v), iz = _mm_cvttps_epi32(qz.v);
  const __m128 fx = _mm_sub_ps(qx.v, _mm_cvtepi32_ps(ix)), fy = _mm_sub_ps(qy.v, _mm_cvtepi32_ps(iy)),
               fz = _mm_sub_ps(qz.v, _mm_cvtepi32_ps(iz));
  alignas(16) std::int32_t x[4], y[4], z[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(x), ix);
  _mm_store_si128(reinterpret_cast<__m128i*>(y), iy);
  _mm_store_si128(reinterpret_cast<__m128i*>(z), iz);
  // Per lane the four x-neighbour pairs as 32-bit words (as trilinear()), gathered into one
  // vector per pair (built in registers: four narrow stores read back as one vector would stall).
  std::uint32_t w[4][4]; // [lane][pair]
  for (int i = 0; i < 4; ++i) {
    const T* b = volume + x[i] + y[i] * sy + z[i] * sz;
    const T* rows[4] = {b, b + sy, b + sz, b + sz + sy};
    for (int r = 0; r < 4; ++r) {
      if constexpr (sizeof(T) == 2) {
        std::memcpy(&w[i][r], rows[r], 4);
      } else {
        w[i][r] = static_cast<std::uint32_t>(rows[r][0]) | (static_cast<std::uint32_t>(rows[r][1]) << 16);
      }
    }
  }
  const __m128i low = _mm_set1_epi32(0xffff);
  __m128 v0[4], v1[4]; // pair r: its first and its second voxel, all lanes
  for (int r = 0; r < 4; ++r) {
    const __m128i words = _mm_set_epi32(static_cast<int>(w[3][r]), static_cast<int>(w[2][r]), static_cast<int>(w[1][r]),
                                        static_cast<int>(w[0][r]));
    v0[r] = _mm_cvtepi32_ps(_mm_and_si128(words, low));
    v1[r] = _mm_cvtepi32_ps(_mm_srli_epi32(words, 16));
  }
  __m128 c[4]; // c00 c10 c01 c11
  for (int r = 0; r < 4; ++r) c[r] = _mm_add_ps(v0[r], _mm_mul_ps(_mm_sub_ps(v1[r], v0[r]), fx));
  const __m128 c0 = _mm_add_ps(c[0], _mm_mul_ps(_mm_sub_ps(c[1], c[0]), fy));
  const __m128 c1 = _mm_add_ps(c[2], _mm_mul_ps(_mm_sub_ps(c[3], c[2]), fy));
  return {_mm_add_ps(c0, _mm_mul_ps(_mm_sub_ps(c1, c0), fz))};
#else
  F4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = trilinear(volume, sy, sz, qx.v[i], qy.v[i], qz.v[i]);
  return r;
#endif
}

/// x >= 0 as an IEEE half (binary16) bit pattern, rounded to nearest (ties up): 11 significant
/// bits, so within 2^-11 relative; below 2^-25 it is 0, from 65504 on the largest half.
inline std::uint16_t toHalf(float x) {
  if (!(x > 0.0f)) return 0;
  if (x >= 65504.0f) return 0x7bff;
  if (x < 6.103515625e-05f) return static_cast<std::uint16_t>(x * 16777216.0f + 0.5f); // subnormal: units of 2^-24
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  // Exponent and top 10 mantissa bits, rebiased from 127 to 15, plus the rounding bit (a carry
  // runs into the exponent as it should).
  return static_cast<std::uint16_t>(((b >> 13) - (112u << 10)) + ((b >> 12) & 1u));
}

/// The four lanes of x as toHalf() bit patterns at out[0..3], the same bits lane by lane, without
/// its branches (the table builds of a TF change convert 2 x 10^6 values; where the values
/// alternate between the subnormal, normal and zero cases the branches mispredict).
inline void storeHalves(std::uint16_t* out, F4 x) {
#if defined(__SSE2__)
  const __m128 v = x.v;
  const __m128i bits = _mm_castps_si128(v);
  const __m128i normal = _mm_add_epi32(_mm_sub_epi32(_mm_srli_epi32(bits, 13), _mm_set1_epi32(112 << 10)),
                                       _mm_and_si128(_mm_srli_epi32(bits, 12), _mm_set1_epi32(1)));
  // Clamped to the subnormal range first, so that the conversion stays within int for every lane.
  const __m128 smallest = _mm_set1_ps(6.103515625e-05f);
  const __m128i subnormal =
      _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(_mm_min_ps(v, smallest), _mm_set1_ps(16777216.0f)), _mm_set1_ps(0.5f)));
  const __m128i isSubnormal = _mm_castps_si128(_mm_cmplt_ps(v, smallest));
  const __m128i isLargest = _mm_castps_si128(_mm_cmpge_ps(v, _mm_set1_ps(65504.0f)));
  const __m128i isPositive = _mm_castps_si128(_mm_cmpgt_ps(v, _mm_setzero_ps())); // false for NaN
  __m128i h = _mm_or_si128(_mm_and_si128(isSubnormal, subnormal), _mm_andnot_si128(isSubnormal, normal));
  h = _mm_or_si128(_mm_and_si128(isLargest, _mm_set1_epi32(0x7bff)), _mm_andnot_si128(isLargest, h));
  h = _mm_and_si128(isPositive, h);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_packs_epi32(h, h)); // all within 0 .. 0x7bff
#else
  for (int i = 0; i < 4; ++i) out[i] = toHalf(x.v[i]);
#endif
}

/// The eight non-negative halves at p (16 bytes) as two F4s: p[0..3] and p[4..7]. A half's bits
/// shifted into a float's place are that value times 2^-112, exactly (subnormals included).
inline void loadHalves(const std::uint16_t* p, F4& first, F4& second) {
#if defined(__SSE2__)
  const __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const __m128i zero = _mm_setzero_si128();
  const __m128 scale = _mm_set1_ps(5.192296858534828e33f); // 2^112
  first.v = _mm_mul_ps(_mm_castsi128_ps(_mm_slli_epi32(_mm_unpacklo_epi16(h, zero), 13)), scale);
  second.v = _mm_mul_ps(_mm_castsi128_ps(_mm_slli_epi32(_mm_unpackhi_epi16(h, zero), 13)), scale);
#else
  for (int i = 0; i < 8; ++i) {
    const std::uint32_t bits = static_cast<std::uint32_t>(p[i]) << 13;
    float f;
    std::memcpy(&f, &bits, sizeof f);
    (i < 4 ? first.v[i] : second.v[i - 4]) = f * 5.192296858534828e33f;
  }
#endif
}

/// 1 - e^-x for x >= 0 (an opacity from an optical depth), within about 2 float ulps of
/// -expm1(-x) and as exact for tiny x; exactly 1 from x = 80 on (e^-80 is below a float ulp of 1).
/// Inline and without libm (the expm1f call was 7% of a frame).
inline float opacityFromDepth(float x) {
  if (!(x < 80.0f)) return 1.0f;
  // -x = n ln2 + r with n = round(-x / ln2) (-x <= 0, so truncating -x / ln2 - 0.5 rounds), |r| <= ln2 / 2;
  // e^-x - 1 = 2^n (e^r - 1) + (2^n - 1).
  const int n = static_cast<int>(-x * 1.44269504f - 0.5f);
  const float nf = static_cast<float>(n);
  const float r = (-x - nf * 0.693145752f) - nf * 1.42860677e-6f;
  // e^r - 1 by its Taylor series to r^7 (error below 1e-8 relative for |r| <= 0.35).
  const float q =
      r * (1.0f + r * (0.5f + r * (1.66666667e-1f + r * (4.16666667e-2f + r * (8.33333333e-3f + r * (1.38888889e-3f + r * 1.98412698e-4f))))));
  if (n == 0) return -q;
  // 2^n from its bits (n >= -116 here, a normal float).
  const std::uint32_t bits = static_cast<std::uint32_t>(n + 127) << 23;
  float two;
  std::memcpy(&two, &bits, sizeof two);
  return -(two * q + (two - 1.0f));
}

/// Trilinear at padded voxel coordinate (qx, qy, qz) of a volume of four 16-bit signed
/// components per voxel (x, y, z, unused: core/RayCaster's gradient volume), all four components
/// as one F4, interpolated along x, then y, then z as trilinear(); sy, sz in voxels.
inline F4 trilinearVector(const std::int16_t* volume, std::ptrdiff_t sy, std::ptrdiff_t sz, float qx, float qy, float qz) {
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy), iz = static_cast<int>(qz);
  const F4 fx = splat(qx - static_cast<float>(ix)), fy = splat(qy - static_cast<float>(iy)), fz = splat(qz - static_cast<float>(iz));
  const std::int16_t* b = volume + 4 * (ix + iy * sy + iz * sz);
  auto corner = [](const std::int16_t* p) {
#if defined(__SSE2__)
    const __m128i h = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
    return F4{_mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(h, h), 16))};
#else
    return F4{{static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]), static_cast<float>(p[3])}};
#endif
  };
  const std::ptrdiff_t y = 4 * sy, z = 4 * sz;
  const F4 v000 = corner(b), v100 = corner(b + 4), v010 = corner(b + y), v110 = corner(b + y + 4);
  const F4 v001 = corner(b + z), v101 = corner(b + z + 4), v011 = corner(b + z + y), v111 = corner(b + z + y + 4);
  const F4 c00 = v000 + (v100 - v000) * fx, c10 = v010 + (v110 - v010) * fx;
  const F4 c01 = v001 + (v101 - v001) * fx, c11 = v011 + (v111 - v011) * fx;
  const F4 c0 = c00 + (c10 - c00) * fy, c1 = c01 + (c11 - c01) * fy;
  return c0 + (c1 - c0) * fz;
}

} // namespace raycast
} // namespace shapetf
