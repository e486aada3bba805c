#pragma once
/// \file
/// The per-tile ray set-up that the CPU ray caster's sample loops share (core/RayCasterTile.cpp,
/// core/RayCasterCubic.cpp one ray at a time, core/RayCasterPackets.cpp in 2 x 2 packets): a
/// tile's pixel bounds, each pixel's segment (core/RayCastView.h) and its first sample and step in
/// padded voxel coordinates, and the leap out of an empty block. Internal to core/RayCaster.

#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/VisibleDepthBounds.h>
#include <ShapeTF/core/VolumeGeometry.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace shapetf::raycast {

/// One pixel's ray: its segment, sample 0 at padded voxel coordinate q0, dq between samples, and
/// where its four RGBA bytes go.
struct TileRay {
  RaySegment segment; ///< core/RayCastView.h
  int begin = 0;      ///< the first sample that may be visible
  int end = 0;        ///< one past the last (at most segment.count)
  float q0[3];        ///< sample 0, padded voxel coordinates
  float dq[3];        ///< one step, padded voxel coordinates
  std::uint8_t* pixel; ///< its premultiplied RGBA bytes
};

/// Pixel (x, y)'s ray in r (its segment, first sample and step, pixel); false where it misses
/// the box. `pad` is the padded copy's margin in voxels (a voxel centre i of the volume is at
/// padded coordinate i + pad).
inline bool setUpTileRay(const RayCastView& view, const RayCastParameters& p, const Box& box, float voxel, const float inv[3],
                         int pad, std::uint8_t* rgba, int x, int y, TileRay& r) {
  r.segment = raySegment(view, box, voxel, p, x, y);
  if (r.segment.count == 0) return false;
  const RaySegment& s = r.segment;
  for (int a = 0; a < 3; ++a) {
    r.q0[a] = (s.origin[a] + s.direction[a] * s.first - box.min[a]) * inv[a] + (static_cast<float>(pad) - 0.5f);
    r.dq[a] = s.direction[a] * s.step * inv[a];
  }
  r.pixel = rgba + (static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) + static_cast<std::size_t>(x)) * 4;
  r.begin = 0;
  r.end = s.count;
  return true;
}

/// Pixel bounds [x0, x1) x [y0, y1) of tile `tile` (tiles of tileSize^2 pixels, row-major over
/// the image).
inline void tileBounds(const RayCastView& view, int tileSize, int tile, int& x0, int& y0, int& x1, int& y1) {
  const int tilesX = (view.width + tileSize - 1) / tileSize;
  x0 = (tile % tilesX) * tileSize;
  y0 = (tile / tilesX) * tileSize;
  x1 = std::min(view.width, x0 + tileSize);
  y1 = std::min(view.height, y0 + tileSize);
}

/// Calls f(ray) for every pixel of tile `tile` whose ray meets the box (setUpTileRay()).
template <typename F>
void forEachTileRay(const RayCastView& view, const RayCastParameters& p, const Box& box, float voxel, const float inv[3],
                    int pad, int tileSize, int tile, std::uint8_t* rgba, F&& f) {
  int x0, y0, x1, y1;
  tileBounds(view, tileSize, tile, x0, y0, x1, y1);
  TileRay r{};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (setUpTileRay(view, p, box, voxel, inv, pad, rgba, x, y, r)) f(r);
}

/// Calls f(rays) for each 2 x 2 block of pixels of tile `tile` of which at least one ray meets the
/// box: rays[0 .. 4) row by row as setUpTileRay() sets them up; end 0 for a pixel whose ray
/// misses the box or that lies outside the image. With `bounds` (non-null), each ray's samples
/// [begin, end) are cut to its block's planes, and a packet whose block has none is skipped.
template <typename F>
void forEachTilePacket(const RayCastView& view, const RayCastParameters& p, const Box& box, float voxel, const float inv[3],
                       int pad, int tileSize, int tile, std::uint8_t* rgba, const VisibleDepthBounds* bounds, F&& f) {
  int x0, y0, x1, y1;
  tileBounds(view, tileSize, tile, x0, y0, x1, y1);
  TileRay rays[4];
  for (int by = y0; by < y1; by += 2) {
    for (int bx = x0; bx < x1; bx += 2) {
      int first = 0, last = 0;
      if (bounds && !bounds->planes(bx, by, first, last)) continue;
      bool any = false;
      for (int i = 0; i < 4; ++i) {
        const int x = bx + (i & 1), y = by + (i >> 1);
        TileRay& r = rays[i];
        r = TileRay{};
        if (!(x < x1 && y < y1 && setUpTileRay(view, p, box, voxel, inv, pad, rgba, x, y, r))) continue;
        if (bounds) {
          const std::int64_t plane = r.segment.plane;
          r.begin = static_cast<int>(std::max<std::int64_t>(0, first - plane));
          r.end = static_cast<int>(std::min<std::int64_t>(r.end, static_cast<std::int64_t>(last) - plane + 1));
          if (r.begin >= r.end) r.begin = r.end = 0;
        }
        any = any || r.end > 0;
      }
      if (any) f(rays);
    }
  }
}

/// The samples from one at box voxel coordinates b (in cell c of cellSize^3 voxels) to the first
/// beyond the block of cells [c - (d - 1), c + d) along a ray of step dq (idq: 1 / dq per axis,
/// 0 where dq is 0), at least 1: how far a ray leaps out of an empty block of chessboard radius d.
inline int samplesToLeaveBlock(const float b[3], const int c[3], int d, int cellSize, const float dq[3], const float idq[3]) {
  float steps = 1e30f;
  for (int a = 0; a < 3; ++a) {
    if (dq[a] > 0.0f) steps = std::min(steps, (static_cast<float>((c[a] + d) * cellSize) - b[a]) * idq[a]);
    else if (dq[a] < 0.0f) steps = std::min(steps, (static_cast<float>((c[a] - d + 1) * cellSize) - b[a]) * idq[a]);
  }
  return std::max(ceilToInt(std::min(steps, 1e9f)), 1);
}

} // namespace shapetf::raycast
