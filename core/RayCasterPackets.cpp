// The CPU ray caster's pre-integrated ALPHA loop (RayCaster::renderTilePackets): the rays of a
// tile in packets of 2 x 2 neighbouring pixels, two packets marched in turn
// (core/RayCasterPacketMarch.h), each ray starting and ending at its block's visible planes
// (core/VisibleDepthBounds.h). Each ray (lane) visits the samples a ray marched alone would, in
// its order, with the same operations, so the image is the same byte for byte. docs/raycasting.md,
// seventh and eighth passes.

#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/RayCasterPacketMarch.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/RayCasterTileContext.h>
#include <ShapeTF/core/RayCasterTileRays.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace shapetf {
namespace {

using raycast::F4;
using raycast::PacketLane;

// A packet's lanes, rays and leaps from its four rays (rays[i].end 0: no ray).
template <typename T>
struct Packet {
  PacketLane lane[4];
  raycast::PacketRays rays;
  raycast::PacketLeap leap;

  Packet(const raycast::TileContext<T>& c, const raycast::TileRay* tileRays, int pad, int cellSize) {
    alignas(16) float q0[3][4], dq[3][4];
    for (int i = 0; i < 4; ++i) {
      const raycast::TileRay& r = tileRays[i];
      PacketLane& l = lane[i];
      l.ray = &r;
      l.begin = r.begin;
      l.end = r.end;
      l.acc = raycast::splat(0.0f);
      const bool samples = l.begin < l.end;
      for (int a = 0; a < 3; ++a) {
        // A lane without samples fetches at a padded voxel (and composites nothing).
        q0[a][i] = samples ? r.q0[a] : static_cast<float>(pad);
        dq[a][i] = samples ? r.dq[a] : 0.0f;
      }
      // Such a lane looks its (dropped) slabs up in a table too.
      l.folded = samples ? c.folded(r.segment.opacityRatio) : c.foldedQuads != nullptr;
      l.slabTable = l.folded ? c.foldedQuads : c.quads;
      if (!samples) continue;
      l.ratio = r.segment.opacityRatio;
      l.subStepsFolded = l.folded && c.subStepQuads;
      for (int a = 0; a < 3; ++a) l.toEye[a] = -r.segment.direction[a];
    }
    rays = {raycast::load4(q0[0]), raycast::load4(q0[1]), raycast::load4(q0[2]),
            raycast::load4(dq[0]), raycast::load4(dq[1]), raycast::load4(dq[2])};
    leap.set(dq, cellSize);
  }

  // Writes the lanes' pixels; the samples taken.
  std::uint64_t write() const {
    std::uint64_t taken = 0;
    for (const PacketLane& l : lane) {
      if (l.end == 0) continue;
      taken += l.taken;
      float rgba[4];
      raycast::store4(rgba, l.acc);
      for (int a = 0; a < 4; ++a) l.ray->pixel[a] = raycast::toByte(rgba[a]);
    }
    return taken;
  }
};

// One packet, or two (second non-null) marched in turn, with shading and edge refinement as
// compile-time constants; the samples taken.
template <typename T, bool shade, bool refine>
std::uint64_t marchPackets(const raycast::TileContext<T>& context, const raycast::TileRay* first, const raycast::TileRay* second,
                           int pad, int cellSize) {
  const raycast::TileContext<T> c = context; // a local: its fields stay in registers
  // The premultiplied slab (c a, a), shaded at sample parameter u (a slab's middle), composited;
  // true once the lane is opaque.
  auto compositeOpacity = [&](PacketLane& l, F4 slab, float u) SHAPETF_HOT_INLINE {
    if (shade) slab = raycast::shadedSlab(c, l, u, slab);
    l.acc = l.acc + raycast::splat(1.0f - raycast::lane3(l.acc)) * slab;
    return raycast::lane3(l.acc) >= c.threshold;
  };
  // The slab of means m (unfolded grid), r reference thicknesses long.
  auto compositeMeans = [&](PacketLane& l, F4 m, float r, float u) SHAPETF_HOT_INLINE {
    F4 slab;
    return raycast::slabFromMeans(m, r, slab) && compositeOpacity(l, slab, u);
  };
  // The folded slab m = (c a, a). Unshaded, a transparent slab adds (1 - A) 0 = 0 (the same
  // bytes): no branch, which mispredicts where transparent and visible samples alternate.
  auto compositeFolded = [&](PacketLane& l, F4 m, float u) SHAPETF_HOT_INLINE {
    if (shade && !(raycast::lane3(m) > 0.0f)) return false;
    return compositeOpacity(l, m, u);
  };
  // Edge refinement's sub-steps of the slab before sample s (core/RayCastView.h), the samples from
  // table position front to back; true once the lane is opaque.
  auto refineStep = [&](PacketLane& l, int s, float front, float back) SHAPETF_HOT_INLINE {
    bool opaque = false;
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
    return opaque;
  };
  using March = raycast::LaneMarch<T, shade, refine, decltype(refineStep)>;
  Packet<T> one(c, first, pad, cellSize);
  March a(c, one.rays, one.leap, one.lane, refineStep);
  if (!second) {
    while (a.running()) a.step();
    a.finish();
    return one.write();
  }
  Packet<T> two(c, second, pad, cellSize);
  March b(c, two.rays, two.leap, two.lane, refineStep);
  while (a.running() || b.running()) {
    if (a.running()) a.step();
    if (b.running()) b.step();
  }
  a.finish();
  b.finish();
  return one.write() + two.write();
}

} // namespace

template <typename T>
std::uint64_t RayCaster::renderTilePackets(const RayCastView& view, const RayCastParameters& p, const raycast::TileContext<T>& context,
                                           int tile, std::uint8_t* rgba) const {
  std::uint64_t taken = 0;
  auto run = [&](auto shadeFlag, auto refineFlag) {
    constexpr bool shade = decltype(shadeFlag)::value, refine = decltype(refineFlag)::value;
    // Packets in pairs, marched in turn (raycast::LaneMarch).
    raycast::TileRay pending[4];
    bool waiting = false;
    raycast::forEachTilePacket(view, p, context.box, context.voxel, context.inv, kPad, kTile, tile, rgba, context.bounds,
                               [&](const raycast::TileRay* rays) {
                                 if (!waiting) {
                                   std::copy(rays, rays + 4, pending);
                                   waiting = true;
                                   return;
                                 }
                                 taken += marchPackets<T, shade, refine>(context, pending, rays, kPad, cellSize_);
                                 waiting = false;
                               });
    if (waiting) taken += marchPackets<T, shade, refine>(context, pending, nullptr, kPad, cellSize_);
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
