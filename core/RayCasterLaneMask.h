#pragma once
/// \file
/// Lane masks and lane shuffles for core/RayCasterSimd.h's F4, for the CPU ray caster's packets
/// of four rays (core/RayCasterPacketTogether.h): comparisons, selection, clamping and the 4 x 4
/// transpose between one F4 per ray and one F4 per channel. SSE2, plain arrays elsewhere; every
/// operation is exact (a selection, a comparison, a sign or a conversion), so the variants give
/// the same bits.

#include <ShapeTF/core/RayCasterSimd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

namespace shapetf::raycast {

#if defined(__SSE2__)
/// Four lane flags.
struct M4 {
  __m128 v; ///< All bits set in a lane that is true.
};
/// Lane-wise a < b.
inline M4 lessThan(F4 a, F4 b) { return {_mm_cmplt_ps(a.v, b.v)}; }
/// Lane-wise a > b.
inline M4 greaterThan(F4 a, F4 b) { return {_mm_cmpgt_ps(a.v, b.v)}; }
/// Lane-wise a >= b.
inline M4 greaterEqual(F4 a, F4 b) { return {_mm_cmpge_ps(a.v, b.v)}; }
/// Lane-wise: a is NaN.
inline M4 unordered(F4 a) { return {_mm_cmpunord_ps(a.v, a.v)}; }
/// Lane-wise -a (the sign flipped, as the scalar unary minus).
inline F4 negate(F4 a) { return {_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))}; }
/// Lane-wise or.
inline M4 operator|(M4 a, M4 b) { return {_mm_or_ps(a.v, b.v)}; }
/// Lane-wise and.
inline M4 operator&(M4 a, M4 b) { return {_mm_and_ps(a.v, b.v)}; }
/// Bit i set where lane i is true.
inline int bits(M4 m) { return _mm_movemask_ps(m.v); }
/// Lane-wise m ? a : b.
inline F4 select(M4 m, F4 a, F4 b) { return {_mm_or_ps(_mm_and_ps(m.v, a.v), _mm_andnot_ps(m.v, b.v))}; }
/// a with the lanes where m is true set to +0.
inline F4 clearWhere(M4 m, F4 a) { return {_mm_andnot_ps(m.v, a.v)}; }
/// Lane-wise |a|.
inline F4 abs4(F4 a) { return {_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)}; }
/// Lane-wise a / b (IEEE, as the scalar division).
inline F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }
/// Lane-wise std::clamp(v, lo, hi): lo where v < lo, else hi where hi < v, else v.
inline F4 clamp4(F4 v, F4 lo, F4 hi) { return {_mm_min_ps(hi.v, _mm_max_ps(lo.v, v.v))}; }
/// Lane-wise float(int(a)): truncated toward zero (each lane within int's range).
inline F4 truncated(F4 a) { return {_mm_cvtepi32_ps(_mm_cvttps_epi32(a.v))}; }
/// Lane i of a in every lane.
template <int i>
inline F4 broadcast(F4 a) {
  return {_mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(i, i, i, i))};
}
/// a with its last lane replaced by w's last lane.
inline F4 withLane3(F4 a, F4 w) {
  const __m128 last = _mm_castsi128_ps(_mm_set_epi32(-1, 0, 0, 0));
  return {_mm_or_ps(_mm_andnot_ps(last, a.v), _mm_and_ps(last, w.v))};
}
/// Transposes the 4 x 4 matrix whose rows are a, b, c, d.
inline void transpose4(F4& a, F4& b, F4& c, F4& d) { _MM_TRANSPOSE4_PS(a.v, b.v, c.v, d.v); }
/// Lane i true where bit i of `lanes` is set.
inline M4 maskOf(int lanes) {
  const __m128i bit = _mm_setr_epi32(1, 2, 4, 8);
  return {_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(lanes), bit), bit))};
}

/// Four 32-bit integers, lane-wise arithmetic (sample indices: exact where a float is not).
struct I4 {
  __m128i v; ///< The four lanes.
};
/// The lanes (a, b, c, d).
inline I4 set4i(int a, int b, int c, int d) { return {_mm_setr_epi32(a, b, c, d)}; }
/// a in every lane.
inline I4 splat4i(int a) { return {_mm_set1_epi32(a)}; }
/// Lane-wise a + b (no overflow).
inline I4 operator+(I4 a, I4 b) { return {_mm_add_epi32(a.v, b.v)}; }
/// Lane-wise a < b.
inline M4 lessThan(I4 a, I4 b) { return {_mm_castsi128_ps(_mm_cmplt_epi32(a.v, b.v))}; }
/// Lane-wise a > b.
inline M4 greaterThan(I4 a, I4 b) { return {_mm_castsi128_ps(_mm_cmpgt_epi32(a.v, b.v))}; }
/// Lane-wise a == b.
inline M4 equal(I4 a, I4 b) { return {_mm_castsi128_ps(_mm_cmpeq_epi32(a.v, b.v))}; }
/// Lane-wise 2^n as a float from its bits (n in [-126, 127]; other lanes: any bits).
inline F4 pow2(I4 n) { return {_mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(n.v, _mm_set1_epi32(127)), 23))}; }
/// Lane-wise m ? a : b.
inline I4 select(M4 m, I4 a, I4 b) {
  const __m128i mi = _mm_castps_si128(m.v);
  return {_mm_or_si128(_mm_and_si128(mi, a.v), _mm_andnot_si128(mi, b.v))};
}
/// Lane-wise float(a), rounded to nearest as static_cast<float>.
inline F4 toFloat(I4 a) { return {_mm_cvtepi32_ps(a.v)}; }
/// Lane-wise int(a), truncated toward zero (each lane within int's range).
inline I4 toInt(F4 a) { return {_mm_cvttps_epi32(a.v)}; }
/// Writes the four lanes to p.
inline void store4i(std::int32_t* p, I4 a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a.v); }
#else
/// Four lane flags.
struct M4 {
  bool v[4]; ///< The lanes.
};
/// Lane-wise a < b.
inline M4 lessThan(F4 a, F4 b) { return {{a.v[0] < b.v[0], a.v[1] < b.v[1], a.v[2] < b.v[2], a.v[3] < b.v[3]}}; }
/// Lane-wise a > b.
inline M4 greaterThan(F4 a, F4 b) { return lessThan(b, a); }
/// Lane-wise a >= b.
inline M4 greaterEqual(F4 a, F4 b) { return {{a.v[0] >= b.v[0], a.v[1] >= b.v[1], a.v[2] >= b.v[2], a.v[3] >= b.v[3]}}; }
/// Lane-wise: a is NaN.
inline M4 unordered(F4 a) { return {{std::isnan(a.v[0]), std::isnan(a.v[1]), std::isnan(a.v[2]), std::isnan(a.v[3])}}; }
/// Lane-wise -a (the sign flipped, as the scalar unary minus).
inline F4 negate(F4 a) { return {{-a.v[0], -a.v[1], -a.v[2], -a.v[3]}}; }
/// Lane-wise or.
inline M4 operator|(M4 a, M4 b) { return {{a.v[0] || b.v[0], a.v[1] || b.v[1], a.v[2] || b.v[2], a.v[3] || b.v[3]}}; }
/// Lane-wise and.
inline M4 operator&(M4 a, M4 b) { return {{a.v[0] && b.v[0], a.v[1] && b.v[1], a.v[2] && b.v[2], a.v[3] && b.v[3]}}; }
/// Bit i set where lane i is true.
inline int bits(M4 m) { return (m.v[0] ? 1 : 0) | (m.v[1] ? 2 : 0) | (m.v[2] ? 4 : 0) | (m.v[3] ? 8 : 0); }
/// Lane-wise m ? a : b.
inline F4 select(M4 m, F4 a, F4 b) { return {{m.v[0] ? a.v[0] : b.v[0], m.v[1] ? a.v[1] : b.v[1], m.v[2] ? a.v[2] : b.v[2], m.v[3] ? a.v[3] : b.v[3]}}; }
/// a with the lanes where m is true set to +0.
inline F4 clearWhere(M4 m, F4 a) { return select(m, splat(0.0f), a); }
/// Lane-wise |a|.
inline F4 abs4(F4 a) { return {{std::fabs(a.v[0]), std::fabs(a.v[1]), std::fabs(a.v[2]), std::fabs(a.v[3])}}; }
/// Lane-wise a / b (IEEE, as the scalar division).
inline F4 operator/(F4 a, F4 b) { return {{a.v[0] / b.v[0], a.v[1] / b.v[1], a.v[2] / b.v[2], a.v[3] / b.v[3]}}; }
/// Lane-wise std::clamp(v, lo, hi): lo where v < lo, else hi where hi < v, else v.
inline F4 clamp4(F4 v, F4 lo, F4 hi) {
  F4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = v.v[i] < lo.v[i] ? lo.v[i] : hi.v[i] < v.v[i] ? hi.v[i] : v.v[i];
  return r;
}
/// Lane-wise float(int(a)): truncated toward zero (each lane within int's range).
inline F4 truncated(F4 a) {
  F4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = static_cast<float>(static_cast<std::int32_t>(a.v[i]));
  return r;
}
/// Lane i of a in every lane.
template <int i>
inline F4 broadcast(F4 a) {
  return splat(a.v[i]);
}
/// a with its last lane replaced by w's last lane.
inline F4 withLane3(F4 a, F4 w) { return {{a.v[0], a.v[1], a.v[2], w.v[3]}}; }
/// Transposes the 4 x 4 matrix whose rows are a, b, c, d.
inline void transpose4(F4& a, F4& b, F4& c, F4& d) {
  F4* rows[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) std::swap(rows[i]->v[j], rows[j]->v[i]);
}
/// Lane i true where bit i of `lanes` is set.
inline M4 maskOf(int lanes) { return {{(lanes & 1) != 0, (lanes & 2) != 0, (lanes & 4) != 0, (lanes & 8) != 0}}; }

/// Four 32-bit integers, lane-wise arithmetic (sample indices: exact where a float is not).
struct I4 {
  std::int32_t v[4]; ///< The four lanes.
};
/// The lanes (a, b, c, d).
inline I4 set4i(int a, int b, int c, int d) { return {{a, b, c, d}}; }
/// a in every lane.
inline I4 splat4i(int a) { return {{a, a, a, a}}; }
/// Lane-wise a + b (no overflow).
inline I4 operator+(I4 a, I4 b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}}; }
/// Lane-wise a < b.
inline M4 lessThan(I4 a, I4 b) { return {{a.v[0] < b.v[0], a.v[1] < b.v[1], a.v[2] < b.v[2], a.v[3] < b.v[3]}}; }
/// Lane-wise a > b.
inline M4 greaterThan(I4 a, I4 b) { return lessThan(b, a); }
/// Lane-wise a == b.
inline M4 equal(I4 a, I4 b) { return {{a.v[0] == b.v[0], a.v[1] == b.v[1], a.v[2] == b.v[2], a.v[3] == b.v[3]}}; }
/// Lane-wise 2^n as a float from its bits (n in [-126, 127]; other lanes: any bits).
inline F4 pow2(I4 n) {
  F4 r;
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t bits = static_cast<std::uint32_t>(n.v[i] + 127) << 23;
    std::memcpy(&r.v[i], &bits, sizeof bits);
  }
  return r;
}
/// Lane-wise m ? a : b.
inline I4 select(M4 m, I4 a, I4 b) { return {{m.v[0] ? a.v[0] : b.v[0], m.v[1] ? a.v[1] : b.v[1], m.v[2] ? a.v[2] : b.v[2], m.v[3] ? a.v[3] : b.v[3]}}; }
/// Lane-wise float(a), rounded to nearest as static_cast<float>.
inline F4 toFloat(I4 a) {
  return {{static_cast<float>(a.v[0]), static_cast<float>(a.v[1]), static_cast<float>(a.v[2]), static_cast<float>(a.v[3])}};
}
/// Lane-wise int(a), truncated toward zero (each lane within int's range).
inline I4 toInt(F4 a) {
  return {{static_cast<std::int32_t>(a.v[0]), static_cast<std::int32_t>(a.v[1]), static_cast<std::int32_t>(a.v[2]),
           static_cast<std::int32_t>(a.v[3])}};
}
/// Writes the four lanes to p.
inline void store4i(std::int32_t* p, I4 a) { std::memcpy(p, a.v, sizeof a.v); }
#endif

/// Lane-wise float(ceilToInt(a)) for |a| < 2^31.
inline F4 ceil4(F4 a) {
  const F4 t = truncated(a);
  return t + select(lessThan(t, a), splat(1.0f), splat(0.0f));
}

/// opacityFromDepth() lane by lane: the same float operations, so the same bits.
inline F4 opacityFromDepth4(F4 x) {
  const F4 minusX = negate(x), one = splat(1.0f);
  const I4 n = toInt(minusX * splat(1.44269504f) - splat(0.5f));
  const F4 nf = toFloat(n);
  const F4 r = (minusX - nf * splat(0.693145752f)) - nf * splat(1.42860677e-6f);
  const F4 q =
      r * (one + r * (splat(0.5f) + r * (splat(1.66666667e-1f) +
                                         r * (splat(4.16666667e-2f) + r * (splat(8.33333333e-3f) + r * (splat(1.38888889e-3f) + r * splat(1.98412698e-4f)))))));
  const F4 two = pow2(n); // valid where x < 80 (n >= -116)
  const F4 general = negate(two * q + (two - one));
  return select(lessThan(x, splat(80.0f)), select(equal(n, splat4i(0)), negate(q), general), one);
}

} // namespace shapetf::raycast
