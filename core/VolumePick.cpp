#include <ShapeTF/core/VolumePick.h>

#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

// The continuous voxel index of object-space point p: voxel i's centre is at index i.
std::array<float, 3> continuousIndex(const Volume& volume, const Box& box, Vec3 p) {
  std::array<float, 3> c{};
  for (int a = 0; a < 3; ++a) c[a] = (p[a] - box.min[a]) / volume.spacing[a] - 0.5f;
  return c;
}

float clampedFloat(float v, float lo, float hi, float fallback) { return std::isnan(v) ? fallback : std::clamp(v, lo, hi); }

} // namespace

float interpolatedStoredValue(const Volume& volume, Vec3 p) {
  const std::array<float, 3> c = continuousIndex(volume, volumeBox(volume), p);
  int i0[3], i1[3];
  float f[3];
  for (int a = 0; a < 3; ++a) {
    const float x = std::clamp(c[a], 0.0f, static_cast<float>(volume.dims[a] - 1));
    i0[a] = static_cast<int>(std::floor(x));
    i1[a] = std::min(i0[a] + 1, volume.dims[a] - 1);
    f[a] = x - static_cast<float>(i0[a]);
  }
  float v = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const int x = corner & 1 ? i1[0] : i0[0], y = corner & 2 ? i1[1] : i0[1], z = corner & 4 ? i1[2] : i0[2];
    const float w = (corner & 1 ? f[0] : 1.0f - f[0]) * (corner & 2 ? f[1] : 1.0f - f[1]) * (corner & 4 ? f[2] : 1.0f - f[2]);
    if (w != 0.0f) v += w * static_cast<float>(volume.at(x, y, z));
  }
  return v;
}

std::optional<VolumePickHit> pickVolume(const Volume& volume, const Classification& table, Vec3 origin, Vec3 direction,
                                        const VolumePickOptions& options) {
  if (volume.empty() || table.empty()) return std::nullopt;
  const float len = length(direction);
  if (!(len > 0.0f) || !std::isfinite(len)) return std::nullopt;
  const Vec3 d = direction * (1.0f / len);
  const Box box = volumeBox(volume);

  // The ray's stretch inside the box (slab method), cut to the requested distance range.
  float t0 = std::max(0.0f, options.minDistance), t1 = options.maxDistance;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0f) {
      if (origin[a] < box.min[a] || origin[a] > box.max[a]) return std::nullopt;
      continue;
    }
    float u = (box.min[a] - origin[a]) / d[a], v = (box.max[a] - origin[a]) / d[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  if (!(t0 <= t1)) return std::nullopt;

  const float threshold = clampedFloat(options.opacityThreshold, 0.0f, 1.0f, 0.0f);
  const float voxel = std::min(volume.spacing[0], std::min(volume.spacing[1], volume.spacing[2]));
  const float step = clampedFloat(options.stepVoxels, 0.01f, 4.0f, 0.25f) * voxel;
  const LutIndexMap map = lutIndexMap(table, volume);
  const auto steps = static_cast<long>(std::floor((t1 - t0) / step));
  for (long n = 0; n <= steps; ++n) {
    const float t = t0 + static_cast<float>(n) * step;
    const Vec3 p = origin + d * t;
    bool clipped = false;
    for (const auto& plane : options.clipPlanes)
      clipped = clipped || plane[0] * p.x + plane[1] * p.y + plane[2] * p.z + plane[3] < 0.0f;
    if (clipped) continue;
    const float stored = interpolatedStoredValue(volume, p);
    const Rgba c = classify(table, map(stored));
    if (!(c.a > 0.0f) || c.a < threshold) continue;

    VolumePickHit hit;
    hit.distance = t;
    hit.position = p;
    hit.rgba = c;
    hit.value = volume.valueOffset + volume.valueScale * stored;
    const std::array<float, 3> ci = continuousIndex(volume, box, p);
    for (int a = 0; a < 3; ++a)
      hit.voxel[a] = std::clamp(static_cast<int>(std::floor(ci[a] + 0.5f)), 0, volume.dims[a] - 1);
    hit.voxelValue = volume.valueAt(hit.voxel[0], hit.voxel[1], hit.voxel[2]);
    Vec3 patient{volume.origin[0], volume.origin[1], volume.origin[2]};
    for (int a = 0; a < 3; ++a)
      for (int c3 = 0; c3 < 3; ++c3) patient[c3] += ci[a] * volume.spacing[a] * volume.direction[a][c3];
    hit.patientPosition = patient;
    return hit;
  }
  return std::nullopt;
}

} // namespace shapetf
