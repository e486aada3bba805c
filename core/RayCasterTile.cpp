// The CPU ray caster's linear sample loop (RayCaster::renderTile): one 16 x 16 tile of rays. The
// pre-integrated ALPHA frames (the default) go to the packet loop, core/RayCasterPackets.cpp;
// this one ray at a time, one sample at a time loop draws post-classified ALPHA, MIP and AIP. The
// preparation (padded volume, occupancy, tables, gradient volume) is core/RayCaster.cpp. (Tried
// and dropped, docs/raycasting.md: batches of four consecutive samples of a ray as 4-lane vectors,
// 10-25% slower, because visible runs between leaps are mostly shorter than four samples; and
// bundles of 2 x 2 or 4 x 4 rays marched a chunk of 16-32 planes at a time for the cache's sake,
// 10% slower, because the first-level misses they saved are not what a sample waits for.)

#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/RayCasterTileContext.h>
#include <ShapeTF/core/RayCasterTileRays.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace shapetf {

template <typename T>
void RayCaster::renderTile(const RayCastView& view, const RayCastParameters& p, int tile, const T* vol, std::uint8_t* rgba,
                           std::uint64_t& samples) const {
  const raycast::TileContext<T> context = tileContext(p, vol);
  if (context.pre) {
    samples = renderTilePackets(view, p, context, tile, rgba);
    return;
  }
  // The tile's rays with shading and edge refinement as compile-time constants: one loop per
  // combination, without the branches and the register pressure of the others' code
  // (docs/raycasting.md, seventh pass).
  auto tileRays = [&](auto shadeFlag, auto refineFlag) {
    constexpr bool shade = decltype(shadeFlag)::value, refine = decltype(refineFlag)::value;
    const raycast::TileContext<T> c = context; // a local: its fields stay in registers
    std::uint64_t taken = 0;
    auto march = [=, &taken](const raycast::TileRay& ray) SHAPETF_HOT_INLINE {
      const RaySegment& s = ray.segment;
      const float* q0 = ray.q0;
      const float* dq = ray.dq;
      const float idq[3] = {dq[0] != 0.0f ? 1.0f / dq[0] : 0.0f, dq[1] != 0.0f ? 1.0f / dq[1] : 0.0f,
                            dq[2] != 0.0f ? 1.0f / dq[2] : 0.0f};
      // Counted in a local: the frame's counter is a std::uint64_t, which may alias the strides
      // (std::ptrdiff_t), so each increment through it made every sample reload them.
      std::uint64_t rayTaken = 0;
      const float ratio = s.opacityRatio;
      const bool correct = std::fabs(ratio - 1.0f) > 1e-6f;
      const float toEye[3] = {-s.direction.x, -s.direction.y, -s.direction.z};
      float C0 = 0, C1 = 0, C2 = 0, A = 0;
      int previousK = -2;
      float previous = 0.0f; // table position of sample previousK
      int nextK = -1;
      float nextValue = 0.0f; // value of sample nextK
      // ALPHA post-classification of the sample at table position `position` standing for `r`
      // reference thicknesses (opacity corrected unless `corrected` is false), shaded at (qx, qy,
      // qz); true once the ray is opaque.
      auto compositeSample = [&](float position, float r, bool corrected, float qx, float qy, float qz) SHAPETF_HOT_INLINE {
        const float xl = std::clamp(position, 0.0f, c.lutLast);
        const int i = static_cast<int>(xl);
        const float f = xl - static_cast<float>(i);
        const float* e = c.lut + 4 * i;
        const float a = e[3] + (e[7] - e[3]) * f;
        if (a <= 0.0f) return false; // most samples: no colour needed
        float cr = e[0] + (e[4] - e[0]) * f, cg = e[1] + (e[5] - e[1]) * f, cb = e[2] + (e[6] - e[2]) * f;
        float light = 1.0f, spec = 0.0f;
        if (shade && c.lighting(qx, qy, qz, toEye, light, spec)) {
          cr = std::min(1.0f, cr * light + spec);
          cg = std::min(1.0f, cg * light + spec);
          cb = std::min(1.0f, cb * light + spec);
        }
        const float ac = !corrected ? a : (a >= 1.0f ? 1.0f : 1.0f - std::exp2(r * std::log2(1.0f - a)));
        const float t = (1.0f - A) * ac;
        C0 += t * cr;
        C1 += t * cg;
        C2 += t * cb;
        A += t;
        return A >= c.threshold;
      };
      for (int k = 0; k < s.count; ++k) {
        // Inside the box by construction (the segment is); rounding stays well within the two
        // padding voxels, so no clamping.
        const float kf = static_cast<float>(k);
        const float qx = q0[0] + kf * dq[0];
        const float qy = q0[1] + kf * dq[1];
        const float qz = q0[2] + kf * dq[2];
        if (c.skip) {
          // Every sample looks up its cell: cheaper than computing where a visible cell ends and
          // branching there, a branch that mispredicted at nearly every cell (docs/raycasting.md,
          // sixth pass). Box coordinates in voxels, then the cell (b > -1 on the lattice, so
          // truncation is >= 0; the far face b = dims is clamped into the last cell).
          const float b[3] = {qx - c.qmin, qy - c.qmin, qz - c.qmin};
          int cell[3];
          for (int a = 0; a < 3; ++a)
            cell[a] = std::min(static_cast<int>(b[a] * c.invCell), c.counts[static_cast<std::size_t>(a)] - 1);
          const int empty = c.distance[(static_cast<std::ptrdiff_t>(cell[2]) * c.counts[1] + cell[1]) * c.counts[0] + cell[0]];
          if (empty) {
            // The block of cells [c - (d - 1), c + d) is empty: leave it, to the first sample
            // beyond its face along the ray.
            k += raycast::samplesToLeaveBlock(b, cell, empty, cellSize_, dq, idq) - 1;
            continue;
          }
        }
        ++rayTaken;
        const float value = nextK == k ? nextValue : c.fetch(qx, qy, qz);
        // The next sample's value, fetched before this one is classified: its loads then overlap
        // this sample's table lookup and compositing instead of waiting for them (docs/raycasting.md,
        // sixth pass). Wasted where the next sample is leapt over or the ray ends.
        if (k + 1 < s.count) {
          const float kn = kf + 1.0f;
          nextValue = c.fetch(q0[0] + kn * dq[0], q0[1] + kn * dq[1], q0[2] + kn * dq[2]);
          nextK = k + 1;
        }
        if (refine && k > 0) {
          // Edge refinement (core/RayCastView.h): a step across a steep edge is split into
          // edges.steps sub-steps, each sampled and classified on its own.
          const float back = c.mapScale * value + c.mapOffset;
          const float kb = static_cast<float>(k - 1);
          const float front = previousK == k - 1 ? previous
                                                 : c.mapScale * c.fetch(q0[0] + kb * dq[0], q0[1] + kb * dq[1], q0[2] + kb * dq[2]) + c.mapOffset;
          previousK = k;
          previous = back;
          if (std::fabs(back - front) > c.edges.span) {
            const float r = ratio * c.subStep;
            bool opaque = false;
            for (int i = 1; i <= c.edges.steps && !opaque; ++i) {
              const float u = kb + static_cast<float>(i) * c.subStep;
              const float px = i == c.edges.steps ? qx : q0[0] + u * dq[0];
              const float py = i == c.edges.steps ? qy : q0[1] + u * dq[1];
              const float pz = i == c.edges.steps ? qz : q0[2] + u * dq[2];
              const float b = i == c.edges.steps ? back : c.mapScale * c.fetch(px, py, pz) + c.mapOffset;
              opaque = compositeSample(b, r, true, px, py, pz);
            }
            rayTaken += static_cast<std::uint64_t>(c.edges.steps - 1);
            if (opaque) break;
            continue;
          }
          if (compositeSample(back, ratio, correct, qx, qy, qz)) break;
          continue;
        }
        if (c.alpha) {
          if (compositeSample(c.mapScale * value + c.mapOffset, ratio, correct, qx, qy, qz)) break;
          continue;
        }
        const float xl = std::clamp(c.mapScale * value + c.mapOffset, 0.0f, c.lutLast);
        const int i = static_cast<int>(xl);
        const float f = xl - static_cast<float>(i);
        const float* e = c.lut + 4 * i;
        const float a = e[3] + (e[7] - e[3]) * f;
        const float r = e[0] + (e[4] - e[0]) * f, g = e[1] + (e[5] - e[1]) * f, bl = e[2] + (e[6] - e[2]) * f;
        if (c.mip) {
          C0 = std::max(C0, r * a);
          C1 = std::max(C1, g * a);
          C2 = std::max(C2, bl * a);
          A = std::max(A, a);
        } else {
          C0 += r * a * s.aipWeight;
          C1 += g * a * s.aipWeight;
          C2 += bl * a * s.aipWeight;
          A += a * s.aipWeight;
        }
      }
      taken += rayTaken;
      std::uint8_t* o = ray.pixel;
      o[0] = raycast::toByte(C0);
      o[1] = raycast::toByte(C1);
      o[2] = raycast::toByte(C2);
      o[3] = raycast::toByte(A);
    };
    raycast::forEachTileRay(view, p, c.box, c.voxel, c.inv, kPad, kTile, tile, rgba, march);
    return taken;
  };
  const bool refine = context.edges.steps > 1;
  if (context.shade) {
    samples = refine ? tileRays(std::true_type{}, std::true_type{}) : tileRays(std::true_type{}, std::false_type{});
  } else {
    samples = refine ? tileRays(std::false_type{}, std::true_type{}) : tileRays(std::false_type{}, std::false_type{});
  }
}

// render() (core/RayCaster.cpp) uses both voxel types.
template void RayCaster::renderTile<std::uint8_t>(const RayCastView&, const RayCastParameters&, int, const std::uint8_t*,
                                                  std::uint8_t*, std::uint64_t&) const;
template void RayCaster::renderTile<std::uint16_t>(const RayCastView&, const RayCastParameters&, int, const std::uint16_t*,
                                                   std::uint8_t*, std::uint64_t&) const;

} // namespace shapetf
