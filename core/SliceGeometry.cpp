#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

// The twelve edges of a box as pairs of corner indices (bit 0 = x, bit 1 = y, bit 2 = z), each
// from the smaller to the larger corner, so that a shared edge is always walked the same way.
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

void boxRange(const Box& box, Vec3 n, float& dMin, float& dMax) {
  dMin = dMax = dot(n, box.corner(0));
  for (int i = 1; i < 8; ++i) {
    const float d = dot(n, box.corner(i));
    dMin = std::min(dMin, d);
    dMax = std::max(dMax, d);
  }
}

SlicePlanes evenPlanes(const Box& box, Vec3 n, int count) {
  SlicePlanes planes;
  planes.normal = n;
  if (count < 1) return planes;
  float dMin = 0.0f, dMax = 0.0f;
  boxRange(box, n, dMin, dMax);
  planes.spacing = (dMax - dMin) / static_cast<float>(count);
  planes.distances.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    // Back to front: the first plane is the farthest.
    planes.distances[static_cast<std::size_t>(i)] = dMin + (static_cast<float>(count - 1 - i) + 0.5f) * planes.spacing;
  }
  return planes;
}

} // namespace

SlicePlanes viewAlignedPlanes(const Box& box, Vec3 viewDirection, int count) {
  const Vec3 n = normalize(viewDirection);
  if (length(n) == 0.0f) return {};
  return evenPlanes(box, n, count);
}

int dominantAxis(Vec3 viewDirection) {
  const float ax = std::fabs(viewDirection.x), ay = std::fabs(viewDirection.y), az = std::fabs(viewDirection.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}

SlicePlanes objectAlignedPlanes(const Box& box, Vec3 viewDirection, int count) {
  if (length(viewDirection) == 0.0f) return {};
  const int axis = dominantAxis(viewDirection);
  Vec3 n;
  n[axis] = viewDirection[axis] >= 0.0f ? 1.0f : -1.0f;
  return evenPlanes(box, n, count);
}

int slicePolygon(const Box& box, Vec3 normal, float d, std::array<Vec3, 6>& out) {
  int count = 0;
  for (const auto& edge : kEdges) {
    const Vec3 a = box.corner(edge[0]);
    const Vec3 b = box.corner(edge[1]);
    const float da = dot(normal, a) - d;
    const float db = dot(normal, b) - d;
    // Half-open test: a corner exactly on the plane belongs to the edges leaving it upwards, so a
    // vertex is not produced twice.
    if ((da < 0.0f) == (db < 0.0f)) continue;
    const float t = da / (da - db);
    if (count < 6) out[static_cast<std::size_t>(count++)] = a + (b - a) * t;
  }
  if (count < 3) return 0;
  // Order around the centroid by angle in the plane; (u, v, normal) is right-handed, and angles
  // ascending about +normal are counter-clockwise for a viewer looking along -normal, so sort
  // descending for a viewer looking along +normal.
  Vec3 c;
  for (int i = 0; i < count; ++i) c = c + out[static_cast<std::size_t>(i)];
  c = c * (1.0f / static_cast<float>(count));
  const int axis = dominantAxis(normal);
  Vec3 helper;
  helper[(axis + 1) % 3] = 1.0f;
  const Vec3 u = normalize(cross(helper, normal));
  const Vec3 v = cross(normal, u);
  std::array<float, 6> angle{};
  for (int i = 0; i < count; ++i) {
    const Vec3 r = out[static_cast<std::size_t>(i)] - c;
    angle[static_cast<std::size_t>(i)] = std::atan2(dot(r, v), dot(r, u));
  }
  // Insertion sort of at most six entries, descending angle.
  for (int i = 1; i < count; ++i) {
    for (int j = i; j > 0 && angle[static_cast<std::size_t>(j)] > angle[static_cast<std::size_t>(j - 1)]; --j) {
      std::swap(angle[static_cast<std::size_t>(j)], angle[static_cast<std::size_t>(j - 1)]);
      std::swap(out[static_cast<std::size_t>(j)], out[static_cast<std::size_t>(j - 1)]);
    }
  }
  // A plane through a single edge or corner yields a degenerate polygon: drop it.
  const Vec3 area = cross(out[1] - out[0], out[2] - out[0]);
  if (count == 3 && length(area) == 0.0f) return 0;
  return count;
}

Box volumeBox(const Volume& volume) {
  Vec3 half;
  for (int i = 0; i < 3; ++i) half[i] = 0.5f * static_cast<float>(volume.dims[static_cast<std::size_t>(i)]) * volume.spacing[static_cast<std::size_t>(i)];
  return {half * -1.0f, half};
}

Vec3 textureCoordinate(const Box& box, Vec3 p) {
  const Vec3 s = box.size();
  Vec3 t;
  for (int i = 0; i < 3; ++i) t[i] = s[i] > 0.0f ? (p[i] - box.min[i]) / s[i] : 0.5f;
  return t;
}

} // namespace shapetf
