#pragma once
/// \file
/// A 3D vector of floats, the point and direction type of the plain C++ rendering core.

#include <cmath>

namespace shapetf {

/// A point or direction (x, y, z); the unit is the caller's (millimetres in the renderers). Default
/// (0, 0, 0).
struct Vec3 {
  float x = 0.0f; ///< First component.
  float y = 0.0f; ///< Second component.
  float z = 0.0f; ///< Third component.

  /// Component i: 0 gives x, 1 gives y, any other value z (not range-checked).
  float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  /// Writable component i: 0 gives x, 1 gives y, any other value z (not range-checked).
  float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  /// Componentwise sum.
  friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  /// Componentwise difference a - b.
  friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  /// Every component times s.
  friend Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
  /// Exact comparison of all three components (so a NaN component is never equal).
  friend bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

/// Dot product a.x b.x + a.y b.y + a.z b.z.
inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product a x b (right-handed).
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
/// Euclidean length sqrt(dot(a, a)).
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }
/// a / |a|; the zero vector stays zero.
inline Vec3 normalize(Vec3 a) {
  const float l = length(a);
  return l > 0.0f ? a * (1.0f / l) : a;
}

/// An axis-aligned box, min <= max on every axis (by convention of its makers; not checked).
struct Box {
  Vec3 min; ///< The corner with the smallest coordinates.
  Vec3 max; ///< The corner with the largest coordinates.
  /// Edge lengths max - min.
  Vec3 size() const { return max - min; }
  /// The centre (min + max) / 2.
  Vec3 center() const { return (min + max) * 0.5f; }
  /// Corner i in 0..7: bit 0 picks max.x over min.x, bit 1 max.y, bit 2 max.z (higher bits are
  /// ignored).
  Vec3 corner(int i) const { return {i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z}; }
};

} // namespace shapetf
