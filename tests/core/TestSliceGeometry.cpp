// Proxy geometry of texture slicing: planes through a box and their polygons.
#include <catch2/catch.hpp>

#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>

using namespace shapetf;

namespace {

const Box kBox{{-2.0f, -1.0f, -0.5f}, {2.0f, 1.0f, 0.5f}};

bool onBoxSurface(const Box& b, Vec3 p, float eps = 1e-5f) {
  bool inside = true, onFace = false;
  for (int a = 0; a < 3; ++a) {
    inside = inside && p[a] >= b.min[a] - eps && p[a] <= b.max[a] + eps;
    onFace = onFace || std::fabs(p[a] - b.min[a]) < eps || std::fabs(p[a] - b.max[a]) < eps;
  }
  return inside && onFace;
}

} // namespace

TEST_CASE("view-aligned planes are evenly spaced across the box, back to front", "[slices]") {
  const Vec3 dir = normalize({0.3f, -0.5f, 0.8f});
  const SlicePlanes planes = viewAlignedPlanes(kBox, {0.3f, -0.5f, 0.8f}, 10);
  REQUIRE(planes.distances.size() == 10);
  CHECK(planes.normal.x == Approx(dir.x));
  float dMin = 1e9f, dMax = -1e9f;
  for (int i = 0; i < 8; ++i) {
    dMin = std::min(dMin, dot(dir, kBox.corner(i)));
    dMax = std::max(dMax, dot(dir, kBox.corner(i)));
  }
  CHECK(planes.spacing == Approx((dMax - dMin) / 10));
  CHECK(planes.distances.front() == Approx(dMax - 0.5f * planes.spacing));
  CHECK(planes.distances.back() == Approx(dMin + 0.5f * planes.spacing));
  for (std::size_t i = 1; i < planes.distances.size(); ++i) {
    CHECK(planes.distances[i - 1] - planes.distances[i] == Approx(planes.spacing));
  }
}

TEST_CASE("no planes for zero count or zero direction", "[slices]") {
  CHECK(viewAlignedPlanes(kBox, {0, 0, 1}, 0).distances.empty());
  CHECK(viewAlignedPlanes(kBox, {0, 0, 0}, 5).distances.empty());
  CHECK(objectAlignedPlanes(kBox, {0, 0, 0}, 5).distances.empty());
}

TEST_CASE("object-aligned stacks switch at 45 degrees and face away from the viewer", "[slices]") {
  CHECK(dominantAxis({0.71f, 0.70f, 0.0f}) == 0);
  CHECK(dominantAxis({0.70f, 0.71f, 0.0f}) == 1);
  CHECK(dominantAxis({0.1f, 0.2f, -0.9f}) == 2);
  const SlicePlanes p = objectAlignedPlanes(kBox, {0.1f, -0.9f, 0.2f}, 4);
  CHECK(p.normal == Vec3{0.0f, -1.0f, 0.0f});
  REQUIRE(p.distances.size() == 4);
  CHECK(p.spacing == Approx(0.5f));
  // Along -y the box spans d in [-1, 1]; back to front is descending d.
  CHECK(p.distances[0] == Approx(0.75f));
  CHECK(p.distances[3] == Approx(-0.75f));
}

TEST_CASE("axis plane through the box middle gives its four-corner cross-section", "[slices]") {
  std::array<Vec3, 6> poly;
  const int n = slicePolygon(kBox, {0, 0, 1}, 0.1f, poly);
  REQUIRE(n == 4);
  for (int i = 0; i < n; ++i) {
    CHECK(poly[static_cast<std::size_t>(i)].z == Approx(0.1f));
    CHECK(std::fabs(poly[static_cast<std::size_t>(i)].x) == Approx(2.0f));
    CHECK(std::fabs(poly[static_cast<std::size_t>(i)].y) == Approx(1.0f));
  }
}

TEST_CASE("oblique planes give 3 to 6 vertices on the box surface, convex and counter-clockwise", "[slices]") {
  const Vec3 dir = normalize({0.4f, 0.7f, -0.59f});
  const SlicePlanes planes = viewAlignedPlanes(kBox, dir, 64);
  bool sawHexagon = false, sawTriangle = false;
  for (float d : planes.distances) {
    std::array<Vec3, 6> poly;
    const int n = slicePolygon(kBox, dir, d, poly);
    REQUIRE(n >= 3);
    REQUIRE(n <= 6);
    sawHexagon = sawHexagon || n == 6;
    sawTriangle = sawTriangle || n == 3;
    for (int i = 0; i < n; ++i) {
      const Vec3 p = poly[static_cast<std::size_t>(i)];
      CHECK(dot(dir, p) == Approx(d).margin(1e-4));
      CHECK(onBoxSurface(kBox, p));
      // Every turn is the same way (convex), and counter-clockwise for a viewer looking along dir:
      // the edge cross products point back at the viewer.
      const Vec3 a = poly[static_cast<std::size_t>(i)], b = poly[static_cast<std::size_t>((i + 1) % n)],
                 c = poly[static_cast<std::size_t>((i + 2) % n)];
      CHECK(dot(cross(b - a, c - b), dir) < 0.0f);
    }
  }
  CHECK(sawHexagon);
  CHECK(sawTriangle);
}

TEST_CASE("planes that miss or only touch the box give no polygon", "[slices]") {
  std::array<Vec3, 6> poly;
  CHECK(slicePolygon(kBox, {0, 0, 1}, 0.6f, poly) == 0);
  CHECK(slicePolygon(kBox, {0, 0, 1}, -0.6f, poly) == 0);
  // Through the corner (2, 1, 0.5) only.
  const Vec3 n = normalize({1, 1, 1});
  CHECK(slicePolygon(kBox, n, dot(n, Vec3{2, 1, 0.5f}), poly) == 0);
}

TEST_CASE("neighbouring boxes produce bit-identical vertices on their shared face", "[slices]") {
  const Box left{{0, 0, 0}, {1, 1, 1}}, right{{1, 0, 0}, {2, 1, 1}};
  const Vec3 n = normalize({0.3f, 0.5f, 0.81f});
  std::array<Vec3, 6> a, b;
  const float d = dot(n, Vec3{1.0f, 0.5f, 0.5f});
  const int na = slicePolygon(left, n, d, a), nb = slicePolygon(right, n, d, b);
  REQUIRE(na >= 3);
  REQUIRE(nb >= 3);
  int shared = 0;
  for (int i = 0; i < na; ++i) {
    if (a[static_cast<std::size_t>(i)].x != 1.0f) continue;
    for (int j = 0; j < nb; ++j) shared += a[static_cast<std::size_t>(i)] == b[static_cast<std::size_t>(j)] ? 1 : 0;
  }
  CHECK(shared == 2);
}

TEST_CASE("volume box is centred with dims times spacing, texture coordinates span it", "[slices]") {
  Volume v;
  v.dims = {{10, 20, 5}};
  v.spacing = {{0.5f, 1.0f, 2.0f}};
  const Box b = volumeBox(v);
  CHECK(b.min == Vec3{-2.5f, -10.0f, -5.0f});
  CHECK(b.max == Vec3{2.5f, 10.0f, 5.0f});
  const Vec3 t = textureCoordinate(b, {0.0f, 10.0f, -5.0f});
  CHECK(t.x == Approx(0.5f));
  CHECK(t.y == Approx(1.0f));
  CHECK(t.z == Approx(0.0f));
}
