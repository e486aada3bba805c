#include <ShapeTF/core/HeadPhantom.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/internal/PhantomBlur.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace shapetf {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kAirHu = -1000.0f;
constexpr float kScalpHu = 40.0f;
constexpr float kBrainHu = 30.0f;
constexpr int kOffset = 1024;
// Subsamples per axis for the voxels a vessel touches.
constexpr int kVesselSubsamples = 4;
// Half the diagonal of a unit cube: beyond this distance from a plane the voxel is on one side.
constexpr float kHalfDiagonal = 0.8661f;

using internal::Fixed;
using internal::fromFixed;
using internal::toFixed;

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
  bool sac;
};

// Integer hash (splitmix64 finaliser): the same noise on every platform and compiler.
int noiseAt(std::uint64_t index, std::uint32_t seed) {
  std::uint64_t z = index * 0x9E3779B97F4A7C15ull + (static_cast<std::uint64_t>(seed) << 32) + seed;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<int>(z % (2 * kHeadPhantomNoise + 1)) - kHeadPhantomNoise;
}

// The fraction of a unit cube centred on the origin where n.x <= t (n a unit normal): the
// inclusion-exclusion sum of the corner simplices, evaluated on the smaller side for precision.
double cubeFraction(double nx, double ny, double nz, double t) {
  const double m[3] = {std::max(std::fabs(nx), 1e-3), std::max(std::fabs(ny), 1e-3), std::max(std::fabs(nz), 1e-3)};
  const double sum = m[0] + m[1] + m[2];
  double a = t + 0.5 * sum;
  if (a <= 0.0) return 0.0;
  if (a >= sum) return 1.0;
  const bool flip = a > 0.5 * sum;
  if (flip) a = sum - a;
  const auto cube = [](double x) { return x > 0.0 ? x * x * x : 0.0; };
  double v = cube(a) - cube(a - m[0]) - cube(a - m[1]) - cube(a - m[2]) + cube(a - m[0] - m[1]) +
             cube(a - m[0] - m[2]) + cube(a - m[1] - m[2]);
  v = std::clamp(v / (6.0 * m[0] * m[1] * m[2]), 0.0, 1.0);
  return flip ? 1.0 - v : v;
}

// An ellipsoid surface seen from one voxel: its scaled radius at the centre (1 on the surface) and
// the fraction of the voxel inside it.
struct Coverage {
  float radius;
  float inside;
};

Coverage ellipsoidCoverage(Vec p, Vec s, float voxel, bool partialVolume) {
  const Vec q{p.x / s.x, p.y / s.y, p.z / s.z};
  const float r = std::sqrt(dot(q, q));
  if (!partialVolume || r < 1e-6f) return {r, r <= 1.0f ? 1.0f : 0.0f};
  // First-order signed distance (mm, > 0 outside) and normal of the level set through p.
  const Vec g{q.x / s.x / r, q.y / s.y / r, q.z / s.z / r};
  const float gl = std::sqrt(dot(g, g));
  const float d = (r - 1.0f) / gl / voxel;
  if (d >= kHalfDiagonal) return {r, 0.0f};
  if (d <= -kHalfDiagonal) return {r, 1.0f};
  return {r, static_cast<float>(cubeFraction(g.x / gl, g.y / gl, g.z / gl, -d))};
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

// The head's shells at one voxel: fractions inside the skin, the outer and the inner skull
// surface (nested), and the bone value between the tables at the voxel centre.
struct Shells {
  float head, skull, brain;
  float boneHu;
  HeadPhantomLabel centre; // the tissue at the voxel centre
};

Shells shellsAt(Vec p, const Layers& l, float voxel, bool pv) {
  const Coverage i = ellipsoidCoverage(p, l.skullInner, voxel, pv);
  if (i.inside == 1.0f) return {1.0f, 1.0f, 1.0f, 1800.0f, HeadPhantomLabel::BRAIN}; // the nested shells too
  const Coverage h = ellipsoidCoverage(p, l.outer, voxel, pv);
  if (h.inside == 0.0f) return {0.0f, 0.0f, 0.0f, 1800.0f, HeadPhantomLabel::AIR};
  const Coverage o = ellipsoidCoverage(p, l.skullOuter, voxel, pv);
  Shells s;
  s.head = h.inside;
  s.skull = std::min(o.inside, s.head);
  s.brain = std::min(i.inside, s.skull);
  // Position across the shell, 0 at the outer surface and 1 at the inner one.
  const float den = (1.0f - o.radius) + (i.radius - 1.0f);
  const float t = den > 0.0f ? std::clamp((1.0f - o.radius) / den, 0.0f, 1.0f) : 0.0f;
  s.boneHu = 1000.0f + 800.0f * std::fabs(std::cos(kPi * t));
  s.centre = i.radius <= 1.0f ? HeadPhantomLabel::BRAIN
           : o.radius <= 1.0f ? HeadPhantomLabel::BONE
           : h.radius <= 1.0f ? HeadPhantomLabel::SCALP
                              : HeadPhantomLabel::AIR;
  return s;
}

// Appends the curve c(t), t in [0, 1], as capsules about 2 mm long.
void addCurve(std::vector<Capsule>& out, const std::function<Vec(float)>& c, float length, float radius,
              float minRadius) {
  const int pieces = std::max(4, static_cast<int>(std::ceil(length / 2.0f)));
  const float r = std::max(radius, minRadius);
  for (int i = 0; i < pieces; ++i)
    out.push_back({c(static_cast<float>(i) / pieces), c(static_cast<float>(i + 1) / pieces), r, 450.0f, 200.0f, false});
}

// The arteries, drawn with the nose at +y and mirrored to LPS (nose at -y) at the end.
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
  v.push_back({sac, sac, std::max(7.0f, 2.0f * spacing), 380.0f, 250.0f, true});
  for (Capsule& c : v) {
    c.a.y = -c.a.y;
    c.b.y = -c.b.y;
  }
  return v;
}

float distanceToSegment(Vec p, const Capsule& c) {
  const Vec ab = c.b - c.a;
  const float len2 = dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(dot(p - c.a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  const Vec d = p - (c.a + t * ab);
  return std::sqrt(dot(d, d));
}

// The brightest vessel profile at p among the capsules listed (false when p is in none).
bool vesselHu(Vec p, const std::vector<Capsule>& all, const std::pair<std::size_t, int>* first,
              const std::pair<std::size_t, int>* last, float& hu, bool& sac) {
  bool found = false;
  for (const auto* it = first; it != last; ++it) {
    const Capsule& c = all[static_cast<std::size_t>(it->second)];
    const float d = distanceToSegment(p, c) / c.radius;
    if (d >= 1.0f) continue;
    const float v = c.wallHu + (c.centreHu - c.wallHu) * (1.0f - d * d);
    if (!found || v > hu) {
      hu = v;
      sac = c.sac;
    }
    found = true;
  }
  return found;
}

} // namespace

Volume makeHeadPhantom(int size, std::uint32_t seed) {
  HeadPhantomOptions o;
  o.size = size;
  o.seed = seed;
  return makeHeadPhantom(o);
}

Volume makeHeadPhantom(const HeadPhantomOptions& options) { return makeHeadPhantomImage(options).volume; }

HeadPhantomImage makeHeadPhantomImage(const HeadPhantomOptions& options) {
  const int size = options.size;
  if (size < kHeadPhantomMinSize || size > kHeadPhantomMaxSize)
    throw Error("head phantom: size " + std::to_string(size) + " is outside [" +
                std::to_string(kHeadPhantomMinSize) + ", " + std::to_string(kHeadPhantomMaxSize) + "]");
  if (!(options.psfFwhmVoxels >= 0.0f && options.psfFwhmVoxels <= 4.0f))
    throw Error("head phantom: psfFwhmVoxels " + std::to_string(options.psfFwhmVoxels) + " is outside [0, 4]");
  const bool pv = options.partialVolume;
  const bool cta = options.coverage == HeadPhantomCoverage::CTA;
  HeadPhantomImage out;
  Volume& vol = out.volume;
  vol.dims = {{size, size, size}};
  const float s = kHeadPhantomFieldOfView / static_cast<float>(size);
  vol.spacing = {{s, s, s}};
  vol.valueOffset = -static_cast<float>(kOffset);
  vol.valueScale = 1.0f;
  vol.bitsUsed = 12;
  vol.unit = "HU";
  const std::size_t n = vol.voxelCount();
  std::vector<Fixed>& hu = vol.voxels;
  hu.assign(n, toFixed(kAirHu));
  out.labels.assign(n, static_cast<std::uint8_t>(HeadPhantomLabel::AIR));

  const auto pos = [&](int i) { return (static_cast<float>(i) + 0.5f - 0.5f * static_cast<float>(size)) * s; };
  const auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * size + static_cast<std::size_t>(j)) * size + static_cast<std::size_t>(i);
  };
  // The part of a voxel at height z inside the scan range (the slab z <= top).
  const auto scanned = [&](float z) {
    if (!cta) return 1.0f;
    return pv ? std::clamp(0.5f - (z - kHeadPhantomCtaTop) / s, 0.0f, 1.0f) : (z <= kHeadPhantomCtaTop ? 1.0f : 0.0f);
  };
  const Layers layers = makeLayers(s);
  std::array<int, 3> lo{{size, size, size}}, hi{{-1, -1, -1}}; // extent of the tissue

  for (int k = 0; k < size; ++k) {
    const float inScan = scanned(pos(k));
    if (inScan == 0.0f) continue;
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const Vec p{pos(i), pos(j), pos(k)};
        const Shells sh = shellsAt(p, layers, s, pv);
        if (sh.head == 0.0f) continue;
        const int idx[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], idx[d]);
          hi[d] = std::max(hi[d], idx[d]);
        }
        const float tissue = kScalpHu * (sh.head - sh.skull) + sh.boneHu * (sh.skull - sh.brain) + kBrainHu * sh.brain;
        const std::size_t at = index(i, j, k);
        hu[at] = toFixed(kAirHu + inScan * (tissue - kAirHu * sh.head));
        if (!cta || pos(k) <= kHeadPhantomCtaTop) out.labels[at] = static_cast<std::uint8_t>(sh.centre);
      }
  }

  // Vessels: list the (voxel, capsule) pairs whose voxel a capsule may touch, then average the
  // brightest profile over each voxel's subsamples; vessels replace brain only.
  const std::vector<Capsule> vessels = makeVessels(s);
  std::vector<std::pair<std::size_t, int>> touched;
  const auto toIndex = [&](float mm) { return static_cast<int>(std::floor(mm / s + 0.5f * size - 0.5f)); };
  for (std::size_t ci = 0; ci < vessels.size(); ++ci) {
    const Capsule& c = vessels[ci];
    const float reach = c.radius + (pv ? kHalfDiagonal * s : 0.0f);
    int lo[3], hi[3];
    const float a[3] = {c.a.x, c.a.y, c.a.z}, b[3] = {c.b.x, c.b.y, c.b.z};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max(0, toIndex(std::min(a[d], b[d]) - reach));
      hi[d] = std::min(size - 1, toIndex(std::max(a[d], b[d]) + reach) + 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          if (distanceToSegment({pos(i), pos(j), pos(k)}, c) < reach) touched.emplace_back(index(i, j, k), static_cast<int>(ci));
  }
  std::sort(touched.begin(), touched.end());
  const int sub = pv ? kVesselSubsamples : 1;
  for (std::size_t first = 0; first < touched.size();) {
    std::size_t last = first;
    while (last < touched.size() && touched[last].first == touched[first].first) ++last;
    const std::size_t at = touched[first].first;
    const int i = static_cast<int>(at % size), j = static_cast<int>((at / size) % size), k = static_cast<int>(at / (static_cast<std::size_t>(size) * size));
    const Vec p{pos(i), pos(j), pos(k)};
    const float inScan = scanned(p.z);
    const Shells sh = shellsAt(p, layers, s, pv);
    if (inScan > 0.0f && sh.brain > 0.0f) {
      float sum = 0.0f;
      int count = 0;
      for (int c = 0; c < sub; ++c)
        for (int b = 0; b < sub; ++b)
          for (int a = 0; a < sub; ++a) {
            const auto offset = [&](int q) { return ((static_cast<float>(q) + 0.5f) / static_cast<float>(sub) - 0.5f) * s; };
            float v = 0.0f;
            bool sac = false;
            if (vesselHu(p + Vec{offset(a), offset(b), offset(c)}, vessels, &touched[first], &touched[0] + last, v, sac)) {
              sum += v;
              ++count;
            }
          }
      const float fraction = std::min(static_cast<float>(count) / static_cast<float>(sub * sub * sub), sh.brain);
      if (count > 0) hu[at] = toFixed(fromFixed(hu[at]) + inScan * fraction * (sum / static_cast<float>(count) - kBrainHu));
      float centreHu = 0.0f;
      bool sac = false;
      if (out.labels[at] == static_cast<std::uint8_t>(HeadPhantomLabel::BRAIN) &&
          vesselHu(p, vessels, &touched[first], &touched[0] + last, centreHu, sac))
        out.labels[at] = static_cast<std::uint8_t>(sac ? HeadPhantomLabel::ANEURYSM : HeadPhantomLabel::VESSEL);
    }
    first = last;
  }

  if (options.psfFwhmVoxels > 0.0f) internal::blurPhantom(hu, size, options.psfFwhmVoxels, lo, hi);

  for (std::size_t at = 0; at < n; ++at) {
    int v = static_cast<int>(std::lround(fromFixed(hu[at])));
    // Noise on tissue only, and air stays the floor: the values never go below -1000 HU.
    if (options.noise && v != static_cast<int>(kAirHu)) v = std::max(v + noiseAt(at, options.seed), static_cast<int>(kAirHu));
    vol.voxels[at] = static_cast<std::uint16_t>(std::clamp(v + kOffset, 0, 4095));
  }
  const auto [mn, mx] = std::minmax_element(vol.voxels.begin(), vol.voxels.end());
  vol.minValue = vol.valueOffset + static_cast<float>(*mn);
  vol.maxValue = vol.valueOffset + static_cast<float>(*mx);
  return out;
}

} // namespace shapetf
