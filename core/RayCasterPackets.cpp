// The CPU ray caster's pre-integrated ALPHA loop (RayCaster::renderTilePackets): the rays of a
// tile in packets of 2 x 2 neighbouring pixels. Each ray (lane) visits the samples the one-ray
// loop (core/RayCasterTile.cpp) would, in its order, with the same operations, so the image is
// the same byte for byte; what the packet shares is the work of its lanes' positions, cells and
// trilinear fetches, done for all four at once where they stand on one plane (at one voxel per
// pixel or finer, neighbouring rays mostly do). The table lookups and the compositing stay per
// lane. docs/raycasting.md, seventh pass.

#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/RayCasterTileContext.h>
#include <ShapeTF/core/RayCasterTileRays.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace shapetf {
namespace {

using raycast::F4;

// One ray of a packet: its state between the packet's steps.
struct Lane {
  const raycast::TileRay* ray = nullptr;
  int end = 0;        // its samples; 0: no ray
  int next = 0;       // the next sample it visits
  int plane = 0;      // the lattice plane of its sample 0
  bool alive = false; // samples left and not opaque
  int previousK = -2;
  float previous = 0.0f; // table position of sample previousK
  F4 acc{};              // (C, A), premultiplied
  std::uint64_t taken = 0;
  float idq[3] = {0.0f, 0.0f, 0.0f}; // 1 / dq per axis, 0 where dq is 0
  float ratio = 1.0f;                // slab length in reference thicknesses
  bool folded = false;
  const std::uint16_t* slabTable = nullptr;
  bool subStepsFolded = false;
  float toEye[3] = {0.0f, 0.0f, 0.0f};

  std::int64_t nextPlane() const { return static_cast<std::int64_t>(plane) + next; }
};

// The packet loop, with shading and edge refinement as compile-time constants.
template <typename T, bool shade, bool refine>
std::uint64_t marchPacket(const raycast::TileContext<T>& context, const raycast::TileRay* rays, int pad, int cellSize) {
  const raycast::TileContext<T> c = context; // a local: its fields stay in registers
  Lane lane[4];
  alignas(16) float q0[3][4], dq[3][4];
  for (int i = 0; i < 4; ++i) {
    const raycast::TileRay& r = rays[i];
    Lane& l = lane[i];
    l.ray = &r;
    l.end = r.segment.count;
    l.alive = l.end > 0;
    l.acc = raycast::splat(0.0f);
    for (int a = 0; a < 3; ++a) {
      // A lane without a ray fetches at a padded voxel (and composites nothing).
      q0[a][i] = l.alive ? r.q0[a] : static_cast<float>(pad);
      dq[a][i] = l.alive ? r.dq[a] : 0.0f;
      l.idq[a] = r.dq[a] != 0.0f ? 1.0f / r.dq[a] : 0.0f;
    }
    if (!l.alive) continue;
    l.plane = r.segment.plane;
    l.ratio = r.segment.opacityRatio;
    l.folded = c.folded(l.ratio);
    l.slabTable = l.folded ? c.foldedQuads : c.quads;
    l.subStepsFolded = l.folded && c.subStepQuads;
    for (int a = 0; a < 3; ++a) l.toEye[a] = -r.segment.direction[a];
  }
  const F4 q0x = raycast::load4(q0[0]), q0y = raycast::load4(q0[1]), q0z = raycast::load4(q0[2]);
  const F4 dqx = raycast::load4(dq[0]), dqy = raycast::load4(dq[1]), dqz = raycast::load4(dq[2]);

  // The premultiplied slab (c a, a), shaded at sample parameter u (a slab's middle), composited;
  // true once the lane is opaque.
  auto compositeOpacity = [&](Lane& l, float* slab, float u) SHAPETF_HOT_INLINE {
    const float ac = slab[3];
    if (shade) {
      float light = 1.0f, spec = 0.0f;
      const float* o = l.ray->q0;
      const float* d = l.ray->dq;
      if (c.lighting(o[0] + u * d[0], o[1] + u * d[1], o[2] + u * d[2], l.toEye, light, spec)) {
        for (int a = 0; a < 3; ++a) slab[a] = std::min(ac, slab[a] * light + spec * ac);
      }
    }
    l.acc = l.acc + raycast::splat(1.0f - raycast::lane3(l.acc)) * raycast::load4(slab);
    return raycast::lane3(l.acc) >= c.threshold;
  };
  // The slab of means m (unfolded grid), r reference thicknesses long.
  auto compositeMeans = [&](Lane& l, F4 m, float r, float u) SHAPETF_HOT_INLINE {
    const float extinction = raycast::lane3(m);
    if (!(extinction > 0.0f)) return false;
    const float tau = extinction * r;
    const float ac = raycast::opacityFromDepth(tau);
    const float weight = tau > 1e-12f ? ac / extinction : r;
    float slab[4];
    raycast::store4(slab, raycast::min4(m * raycast::splat(weight), raycast::splat(ac)));
    slab[3] = ac;
    return compositeOpacity(l, slab, u);
  };
  // The folded slab m = (c a, a). Unshaded, a transparent slab adds (1 - A) 0 = 0 (the same
  // bytes): no branch, which mispredicts where transparent and visible samples alternate.
  auto compositeFolded = [&](Lane& l, F4 m, float u) SHAPETF_HOT_INLINE {
    if (shade && !(raycast::lane3(m) > 0.0f)) return false;
    float slab[4];
    raycast::store4(slab, m);
    return compositeOpacity(l, slab, u);
  };
  auto compositeStep = [&](Lane& l, F4 m, float u) SHAPETF_HOT_INLINE {
    return l.folded ? compositeFolded(l, m, u) : compositeMeans(l, m, l.ratio, u);
  };
  // Lane l's sample l.next, of value `value` (frontValue: the value of the sample before it,
  // needed where that was not the lane's previous visit); false once the lane is done.
  auto visit = [&](Lane& l, float value, float frontValue) SHAPETF_HOT_INLINE {
    const int s = l.next;
    const float sf = static_cast<float>(s);
    ++l.taken;
    const float back = c.mapScale * value + c.mapOffset;
    const float front = s == 0 ? back : l.previousK == s - 1 ? l.previous : c.mapScale * frontValue + c.mapOffset;
    l.previousK = s;
    l.previous = back;
    bool opaque = false;
    if (refine && s > 0) {
      // Edge refinement (core/RayCastView.h); a step whose slab is transparent is not refined.
      const F4 whole = c.slabMeans(l.slabTable, front, back);
      if (std::fabs(back - front) > c.edges.span && raycast::lane3(whole) > 0.0f) {
        const float r = l.ratio * c.subStep;
        const float sb = static_cast<float>(s - 1);
        const float* o = l.ray->q0;
        const float* d = l.ray->dq;
        float f = front;
        for (int j = 1; j <= c.edges.steps && !opaque; ++j) {
          const float u = sb + static_cast<float>(j) * c.subStep;
          const float b = j == c.edges.steps ? back : c.mapScale * c.fetch(o[0] + u * d[0], o[1] + u * d[1], o[2] + u * d[2]) + c.mapOffset;
          const float middle = u - 0.5f * c.subStep; // shaded at the sub-slab's middle
          opaque = l.subStepsFolded ? compositeFolded(l, c.slabMeans(c.subStepQuads, f, b), middle)
                                    : compositeMeans(l, c.slabMeans(c.quads, f, b), r, middle);
          f = b;
        }
        l.taken += static_cast<std::uint64_t>(c.edges.steps - 1);
      } else {
        opaque = compositeStep(l, whole, sf - 0.5f);
      }
    } else {
      // Shaded at the slab's middle (sample 0's slab has no length: at the sample).
      opaque = compositeStep(l, c.slabMeans(l.slabTable, front, back), s > 0 ? sf - 0.5f : sf);
    }
    l.next = s + 1;
    if (opaque || l.next >= l.end) l.alive = false;
    return l.alive;
  };
  // Lane samples of k at kf (lanes without a ray: at their padded voxel).
  auto positions = [&](F4 k, F4& qx, F4& qy, F4& qz) SHAPETF_HOT_INLINE {
    qx = q0x + k * dqx;
    qy = q0y + k * dqy;
    qz = q0z + k * dqz;
  };
  auto nextSamples = [&](int ahead) SHAPETF_HOT_INLINE {
    return raycast::set4(static_cast<float>(lane[0].next + ahead), static_cast<float>(lane[1].next + ahead),
                         static_cast<float>(lane[2].next + ahead), static_cast<float>(lane[3].next + ahead));
  };
  const F4 qminV = raycast::splat(c.qmin), invCellV = raycast::splat(c.invCell);
  const F4 lastCell[3] = {raycast::splat(static_cast<float>(c.counts[0] - 1)), raycast::splat(static_cast<float>(c.counts[1] - 1)),
                          raycast::splat(static_cast<float>(c.counts[2] - 1))};
  for (;;) {
    // While all four lanes stand on one plane, in visible cells, each with its previous sample's
    // table position: one step for all, without the per-lane bookkeeping below. The next step's
    // values are fetched before this step's samples are classified (the one-ray loop's
    // look-ahead), where every lane has a next sample.
    bool together = true;
    for (const Lane& l : lane)
      together = together && l.alive && l.nextPlane() == lane[0].nextPlane() && (l.next == 0 || l.previousK == l.next - 1);
    bool fetched = false;
    F4 ahead = raycast::splat(0.0f);
    while (together) {
      F4 qx, qy, qz;
      positions(nextSamples(0), qx, qy, qz);
      if (c.skip) {
        // The cells as below, clamped to the last cell before the truncation (the same cell
        // for b > -1).
        alignas(16) std::int32_t cell[3][4];
        raycast::truncate4(raycast::min4((qx - qminV) * invCellV, lastCell[0]), cell[0]);
        raycast::truncate4(raycast::min4((qy - qminV) * invCellV, lastCell[1]), cell[1]);
        raycast::truncate4(raycast::min4((qz - qminV) * invCellV, lastCell[2]), cell[2]);
        int empty = 0;
        for (int i = 0; i < 4; ++i)
          empty |= c.distance[(static_cast<std::ptrdiff_t>(cell[2][i]) * c.counts[1] + cell[1][i]) * c.counts[0] + cell[0][i]];
        if (empty) break;
      }
      alignas(16) float values[4];
      raycast::store4(values, fetched ? ahead : raycast::trilinear4(c.volume, c.sy, c.sz, qx, qy, qz));
      fetched = true;
      for (const Lane& l : lane) fetched = fetched && l.next + 1 < l.end;
      if (fetched) {
        F4 nx, ny, nz;
        positions(nextSamples(1), nx, ny, nz);
        ahead = raycast::trilinear4(c.volume, c.sy, c.sz, nx, ny, nz);
      }
      bool alive = true;
      for (int i = 0; i < 4; ++i) alive = visit(lane[i], values[i], 0.0f) && alive;
      together = alive;
    }
    // The lanes due at the lowest plane that one of them visits next.
    std::int64_t plane = std::numeric_limits<std::int64_t>::max();
    for (const Lane& l : lane)
      if (l.alive) plane = std::min(plane, l.nextPlane());
    if (plane == std::numeric_limits<std::int64_t>::max()) break;
    alignas(16) float kf[4];
    bool due[4];
    for (int i = 0; i < 4; ++i) {
      due[i] = lane[i].alive && lane[i].nextPlane() == plane;
      kf[i] = static_cast<float>(lane[i].alive ? lane[i].next : 0);
    }
    F4 qx, qy, qz;
    positions(raycast::load4(kf), qx, qy, qz);
    alignas(16) float px[4], py[4], pz[4];
    raycast::store4(px, qx);
    raycast::store4(py, qy);
    raycast::store4(pz, qz);
    bool anyDue = false, needFront = false;
    for (int i = 0; i < 4; ++i) {
      if (!due[i]) continue;
      Lane& l = lane[i];
      if (c.skip) {
        // The one-ray loop's cell lookup and leap (core/RayCasterTile.cpp).
        const float b[3] = {px[i] - c.qmin, py[i] - c.qmin, pz[i] - c.qmin};
        int cell[3];
        for (int a = 0; a < 3; ++a) cell[a] = std::min(static_cast<int>(b[a] * c.invCell), c.counts[static_cast<std::size_t>(a)] - 1);
        const int empty = c.distance[(static_cast<std::ptrdiff_t>(cell[2]) * c.counts[1] + cell[1]) * c.counts[0] + cell[0]];
        if (empty) {
          l.next += raycast::samplesToLeaveBlock(b, cell, empty, cellSize, l.ray->dq, l.idq);
          if (l.next >= l.end) l.alive = false;
          due[i] = false;
          continue;
        }
      }
      anyDue = true;
      if (l.next > 0 && l.previousK != l.next - 1) needFront = true;
    }
    if (!anyDue) continue;
    alignas(16) float values[4], fronts[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    raycast::store4(values, raycast::trilinear4(c.volume, c.sy, c.sz, qx, qy, qz));
    if (needFront) {
      alignas(16) float kb[4];
      for (int i = 0; i < 4; ++i) kb[i] = due[i] && lane[i].next > 0 ? static_cast<float>(lane[i].next - 1) : kf[i];
      F4 bx, by, bz;
      positions(raycast::load4(kb), bx, by, bz);
      raycast::store4(fronts, raycast::trilinear4(c.volume, c.sy, c.sz, bx, by, bz));
    }
    for (int i = 0; i < 4; ++i)
      if (due[i]) visit(lane[i], values[i], fronts[i]);
  }
  std::uint64_t taken = 0;
  for (const Lane& l : lane) {
    if (l.end == 0) continue;
    taken += l.taken;
    float rgba[4];
    raycast::store4(rgba, l.acc);
    for (int a = 0; a < 4; ++a) l.ray->pixel[a] = raycast::toByte(rgba[a]);
  }
  return taken;
}

} // namespace

template <typename T>
std::uint64_t RayCaster::renderTilePackets(const RayCastView& view, const RayCastParameters& p, const raycast::TileContext<T>& context,
                                           int tile, std::uint8_t* rgba) const {
  std::uint64_t taken = 0;
  auto run = [&](auto shadeFlag, auto refineFlag) {
    constexpr bool shade = decltype(shadeFlag)::value, refine = decltype(refineFlag)::value;
    raycast::forEachTilePacket(view, p, context.box, context.voxel, context.inv, kPad, kTile, tile, rgba,
                               [&](const raycast::TileRay* rays) {
                                 taken += marchPacket<T, shade, refine>(context, rays, kPad, kCellSize);
                               });
  };
  const bool refine = context.edges.steps > 1;
  if (context.shade) {
    refine ? run(std::true_type{}, std::true_type{}) : run(std::true_type{}, std::false_type{});
  } else {
    refine ? run(std::false_type{}, std::true_type{}) : run(std::false_type{}, std::false_type{});
  }
  return taken;
}

template std::uint64_t RayCaster::renderTilePackets<std::uint8_t>(const RayCastView&, const RayCastParameters&,
                                                                  const raycast::TileContext<std::uint8_t>&, int, std::uint8_t*) const;
template std::uint64_t RayCaster::renderTilePackets<std::uint16_t>(const RayCastView&, const RayCastParameters&,
                                                                   const raycast::TileContext<std::uint16_t>&, int, std::uint8_t*) const;

} // namespace shapetf
