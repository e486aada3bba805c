#include <ShapeTF/core/HeadPhantom.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace shapetf {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kAirHu = -1000;
constexpr int kScalpHu = 40;
constexpr int kBrainHu = 30;
constexpr int kOffset = 1024;

struct Vec {
  float x, y, z;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(float s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
float dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A piece of a vessel: a capsule around segment a-b, with the centre and wall values of its profile.
struct Capsule {
  Vec a, b;
  float radius;
  float centreHu, wallHu;
};

// Integer hash (splitmix64 finaliser): the same noise on every platform and compiler.
int noiseAt(std::uint64_t index, std::uint32_t seed) {
  std::uint64_t z = index * 0x9E3779B97F4A7C15ull + (static_cast<std::uint64_t>(seed) << 32) + seed;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<int>(z % (2 * kHeadPhantomNoise + 1)) - kHeadPhantomNoise;
}

// Scaled radius of p in the ellipsoid with semi-axes s: 1 on its surface.
float ellipsoidRadius(Vec p, Vec s) {
  return std::sqrt((p.x / s.x) * (p.x / s.x) + (p.y / s.y) * (p.y / s.y) + (p.z / s.z) * (p.z / s.z));
}

struct Layers {
  Vec outer;      // skin surface
  Vec skullOuter; // below the scalp
  Vec skullInner; // brain surface
};

Layers makeLayers(float spacing) {
  const Vec outer{100.0f, 115.0f, 105.0f};
  const float scalp = 4.0f;
  const float skull = std::max(7.0f, 2.5f * spacing);
  const auto shrink = [](Vec v, float d) { return Vec{v.x - d, v.y - d, v.z - d}; };
  return {outer, shrink(outer, scalp), shrink(outer, scalp + skull)};
}

// Background tissue at p, in HU before noise; `brain` tells whether vessels may go there.
int backgroundHu(Vec p, const Layers& l, bool& brain) {
  brain = false;
  if (ellipsoidRadius(p, l.outer) > 1.0f) return kAirHu;
  const float ro = ellipsoidRadius(p, l.skullOuter);
  if (ro > 1.0f) return kScalpHu;
  const float ri = ellipsoidRadius(p, l.skullInner);
  if (ri > 1.0f) {
    // Position across the shell, 0 at the outer surface and 1 at the inner one.
    const float t = std::clamp((1.0f - ro) / ((1.0f - ro) + (ri - 1.0f)), 0.0f, 1.0f);
    return static_cast<int>(std::lround(1000.0f + 800.0f * std::fabs(std::cos(kPi * t))));
  }
  brain = true;
  return kBrainHu;
}

// Appends the curve c(t), t in [0, 1], as capsules about 2 mm long.
void addCurve(std::vector<Capsule>& out, const std::function<Vec(float)>& c, float length, float radius,
              float minRadius) {
  const int pieces = std::max(4, static_cast<int>(std::ceil(length / 2.0f)));
  const float r = std::max(radius, minRadius);
  for (int i = 0; i < pieces; ++i)
    out.push_back({c(static_cast<float>(i) / pieces), c(static_cast<float>(i + 1) / pieces), r, 450.0f, 200.0f});
}

std::vector<Capsule> makeVessels(float spacing) {
  std::vector<Capsule> v;
  const float minR = 0.8f * spacing;
  const float z0 = -30.0f;
  // Circle of Willis: an ellipse in the plane z = z0.
  addCurve(v, [&](float t) { return Vec{22.0f * std::cos(2 * kPi * t), 26.0f * std::sin(2 * kPi * t), z0}; },
           160.0f, 1.8f, minR);
  for (const float side : {-1.0f, 1.0f}) {
    // Internal carotid with a siphon bend, from the skull base to the side of the ring.
    addCurve(v, [&](float t) {
      return Vec{side * (22.0f + 6.0f * std::sin(kPi * t)), 10.0f * (1.0f - t) + 8.0f * std::sin(2 * kPi * t),
                 -85.0f + 55.0f * t};
    }, 70.0f, 2.6f, minR);
    // Middle cerebral artery, out to the side and up.
    addCurve(v, [&](float t) {
      return Vec{side * (22.0f + 53.0f * t), 10.0f * std::sin(kPi * t), z0 + 25.0f * t * t};
    }, 65.0f, 2.0f, minR);
    // Anterior cerebral artery, forward and up over the front of the brain.
    addCurve(v, [&](float t) {
      const float a = 0.5f * kPi * t;
      return Vec{side * (8.0f - 5.0f * t), 25.0f + 35.0f * std::sin(a), z0 + 85.0f * (1.0f - std::cos(a)) +
                 10.0f * t};
    }, 110.0f, 1.6f, minR);
    // Posterior cerebral artery, back and to the side.
    addCurve(v, [&](float t) {
      return Vec{side * (10.0f + 40.0f * t), -25.0f - 45.0f * t, z0 + 10.0f * std::sin(kPi * t)};
    }, 65.0f, 1.6f, minR);
  }
  // Basilar artery, from below and behind to the back of the ring.
  addCurve(v, [&](float t) { return Vec{0.0f, -40.0f + 14.0f * t + 4.0f * std::sin(kPi * t), -85.0f + 55.0f * t}; },
           60.0f, 2.2f, minR);
  // Aneurysm sac on the anterior communicating artery: a degenerate capsule is a sphere.
  const Vec sac{0.0f, 32.0f, -26.0f};
  v.push_back({sac, sac, std::max(7.0f, 2.0f * spacing), 380.0f, 250.0f});
  return v;
}

float distanceToSegment(Vec p, const Capsule& c) {
  const Vec ab = c.b - c.a;
  const float len2 = dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(dot(p - c.a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  const Vec d = p - (c.a + t * ab);
  return std::sqrt(dot(d, d));
}

} // namespace

Volume makeHeadPhantom(int size, std::uint32_t seed) {
  if (size < kHeadPhantomMinSize || size > kHeadPhantomMaxSize)
    throw Error("head phantom: size " + std::to_string(size) + " is outside [" +
                std::to_string(kHeadPhantomMinSize) + ", " + std::to_string(kHeadPhantomMaxSize) + "]");
  Volume vol;
  vol.dims = {{size, size, size}};
  const float s = kHeadPhantomFieldOfView / static_cast<float>(size);
  vol.spacing = {{s, s, s}};
  vol.valueOffset = -static_cast<float>(kOffset);
  vol.valueScale = 1.0f;
  vol.bitsUsed = 12;
  vol.unit = "HU";
  const std::size_t n = vol.voxelCount();
  vol.voxels.assign(n, static_cast<std::uint16_t>(kAirHu + kOffset));
  std::vector<bool> brain(n, false);

  const auto pos = [&](int i) { return (static_cast<float>(i) + 0.5f - 0.5f * static_cast<float>(size)) * s; };
  const Layers layers = makeLayers(s);
  const auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * size + static_cast<std::size_t>(j)) * size + static_cast<std::size_t>(i);
  };
  const auto store = [&](std::size_t at, int hu) {
    vol.voxels[at] = static_cast<std::uint16_t>(std::clamp(hu + noiseAt(at, seed) + kOffset, 0, 4095));
  };

  for (int k = 0; k < size; ++k)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        bool inBrain = false;
        const int hu = backgroundHu({pos(i), pos(j), pos(k)}, layers, inBrain);
        const std::size_t at = index(i, j, k);
        brain[at] = inBrain;
        if (hu != kAirHu) store(at, hu);
      }

  // Vessels: visit only the voxels in each capsule's bounding box; the brightest profile wins.
  const auto toIndex = [&](float mm) { return static_cast<int>(std::floor(mm / s + 0.5f * size - 0.5f)); };
  for (const Capsule& c : makeVessels(s)) {
    int lo[3], hi[3];
    const float a[3] = {c.a.x, c.a.y, c.a.z}, b[3] = {c.b.x, c.b.y, c.b.z};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max(0, toIndex(std::min(a[d], b[d]) - c.radius));
      hi[d] = std::min(size - 1, toIndex(std::max(a[d], b[d]) + c.radius) + 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const std::size_t at = index(i, j, k);
          if (!brain[at]) continue;
          const float d = distanceToSegment({pos(i), pos(j), pos(k)}, c) / c.radius;
          if (d >= 1.0f) continue;
          const int hu = static_cast<int>(std::lround(c.wallHu + (c.centreHu - c.wallHu) * (1.0f - d * d)));
          const int stored = std::clamp(hu + noiseAt(at, seed) + kOffset, 0, 4095);
          if (stored > vol.voxels[at]) vol.voxels[at] = static_cast<std::uint16_t>(stored);
        }
  }

  const auto [mn, mx] = std::minmax_element(vol.voxels.begin(), vol.voxels.end());
  vol.minValue = vol.valueOffset + static_cast<float>(*mn);
  vol.maxValue = vol.valueOffset + static_cast<float>(*mx);
  return vol;
}

} // namespace shapetf
