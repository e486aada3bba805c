// The CPU ray caster's sample loop (RayCaster::renderTile): one 16 x 16 tile of rays, one ray and
// one sample at a time. The preparation (padded volume, occupancy, tables, gradient volume) is
// core/RayCaster.cpp. (Batches of four consecutive samples as 4-lane vectors gave the same bytes
// but were 10-25% slower: visible runs between leaps are mostly shorter than four samples, and
// the lanes' values went through memory. Marching a bundle of 2 x 2 or 4 x 4 neighbouring rays
// together, 16-32 planes at a time, gave the same bytes too, 10% slower: the first-level cache
// misses it saved are not what a sample waits for; docs/raycasting.md.)

#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/RayCasterTileRays.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace shapetf {
namespace {

using raycast::F4;

// The sample loop's helpers are lambdas called from several places. Whether GCC inlines them
// changes with unrelated edits; where it does not, the ray's accumulated colour lives in memory
// and every sample pays a call (measured: 7% of an unshaded CTA frame for compositeOpacity).
#if defined(__GNUC__)
#define SHAPETF_HOT_INLINE __attribute__((always_inline))
#else
#define SHAPETF_HOT_INLINE
#endif

inline std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::min(v, 1.0f) * 255.0f + 0.5f); }

} // namespace

template <typename T>
void RayCaster::renderTile(const RayCastView& view, const RayCastParameters& p, int tile, const T* vol, std::uint8_t* rgba,
                           std::uint64_t& samples) const {
  const Volume& v = *volume_;
  const Box box = volumeBox(v);
  const float voxel = std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2]));
  const float inv[3] = {1.0f / v.spacing[0], 1.0f / v.spacing[1], 1.0f / v.spacing[2]};
  const std::ptrdiff_t sy = paddedDims_[0], sz = static_cast<std::ptrdiff_t>(paddedDims_[0]) * paddedDims_[1];
  const float qmin = kPad - 0.5f;
  const auto counts = cells_.counts();
  const float invCell = 1.0f / static_cast<float>(kCellSize);
  const std::uint8_t* distance = distance_.data();
  const bool skip = p.skipEmptySpace && !distance_.empty();
  const float* lut = lut_.data();
  const float lutLast = static_cast<float>(table_->size() - 1);
  const float mapScale = static_cast<float>(map_.scale), mapOffset = static_cast<float>(map_.offset);
  const bool alpha = p.mode == CompositingMode::Alpha, mip = p.mode == CompositingMode::Mip;
  const bool shadeOn = alpha && p.shading.enabled;
  const float threshold = p.terminationThreshold;
  const ShadingParameters& sh = p.shading;
  const float gradientScale[3] = {inv[0] / (2.0f * 65535.0f), inv[1] / (2.0f * 65535.0f), inv[2] / (2.0f * 65535.0f)};
  // The sample fetch at padded voxel coordinates (the linear path: trilinear with GL's
  // conventions; another interpolation would branch here).
  auto fetch = [=](float qx, float qy, float qz) SHAPETF_HOT_INLINE { return raycast::trilinear(vol, sy, sz, qx, qy, qz); };
  // Central differences one voxel apart: from the gradient volume where there is one (the same
  // value, one fetch), else six fetches of the volume.
  const std::int16_t* gradients = gradients_.empty() ? nullptr : gradients_.data();
  auto gradient = [=](float qx, float qy, float qz, float* g) SHAPETF_HOT_INLINE {
    if (gradients) {
      float d[4];
      raycast::store4(d, raycast::trilinearVector(gradients, sy, sz, qx, qy, qz));
      for (int a = 0; a < 3; ++a) g[a] = d[a] * gradientScale[a];
      return;
    }
    g[0] = (fetch(qx + 1, qy, qz) - fetch(qx - 1, qy, qz)) * gradientScale[0];
    g[1] = (fetch(qx, qy + 1, qz) - fetch(qx, qy - 1, qz)) * gradientScale[1];
    g[2] = (fetch(qx, qy, qz + 1) - fetch(qx, qy, qz - 1)) * gradientScale[2];
  };
  // Headlight factors at a sample; false where the gradient defines no normal.
  auto lighting = [=](float qx, float qy, float qz, const float* toEye, float& light, float& spec) SHAPETF_HOT_INLINE {
    float d[3];
    gradient(qx, qy, qz, d);
    const float gx = d[0], gy = d[1], gz = d[2];
    const float gl = std::sqrt(gx * gx + gy * gy + gz * gz);
    if (!(gl >= sh.gradientThreshold)) return false;
    const float nl = std::fabs(gx * toEye[0] + gy * toEye[1] + gz * toEye[2]) / gl;
    light = sh.ambient + sh.diffuse * nl;
    spec = sh.specular * std::pow(nl, sh.shininess);
    return true;
  };
  const bool preOn = alpha && p.classification == ClassificationMode::PreIntegrated && preReady_ && !pre_.empty();
  const int gridSize = preOn ? pre_.size() : 0;
  // Grid cell (ix, iy) with its four corners, in halves (buildQuads).
  const std::uint16_t* quads = preOn && !quads_.empty() ? quads_.data() + quadStart_ : nullptr;
  const std::ptrdiff_t quadRow = static_cast<std::ptrdiff_t>(halfTableRow(gridSize));
  const float gridLast = static_cast<float>(gridSize - 1);
  const float gridMin = static_cast<float>(pre_.positionMin());
  const float gridScale = preOn ? static_cast<float>((gridSize - 1) / (pre_.positionMax() - pre_.positionMin())) : 0.0f;
  // The same grid with the frame's slab length folded in (RayCaster::setFoldSlabLength), for the
  // rays of that length.
  const std::uint16_t* foldedQuads = preOn && frameFolded_ ? frameFolded_->halves.data() + frameFolded_->start : nullptr;
  const float foldedRatio = foldedQuads ? frameFolded_->ratio : 0.0f;
  // And of the edge-refinement sub-step, for the sub-steps of those rays.
  const std::uint16_t* subStepQuads = foldedQuads && subStepFolded_ ? subStepFolded_->halves.data() + subStepFolded_->start : nullptr;

  // Edge refinement (core/RayCastView.h): sub-steps and the position difference that triggers them.
  const EdgeRefinement edges = edgeRefinementSteps(p, table_->size());
  const bool refineOn = edges.steps > 1;
  const float subStep = 1.0f / static_cast<float>(edges.steps);

  // The tile's rays with shading, edge refinement and pre-integration (on or off) as compile-time
  // constants: one loop per combination, without the branches and the register pressure of the
  // others' code (docs/raycasting.md, seventh pass).
  auto tileRays = [&](auto shadeFlag, auto refineFlag, auto preFlag) {
    constexpr bool shade = decltype(shadeFlag)::value, refine = decltype(refineFlag)::value, pre = decltype(preFlag)::value;
    std::uint64_t taken = 0;
    raycast::forEachTileRay(view, p, box, voxel, inv, kPad, kTile, tile, rgba, [=, &taken](const raycast::TileRay& ray) SHAPETF_HOT_INLINE {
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
        // Without the unfolded grid (render() builds it for perspective views and edge refinement
        // only) every ray is of the folded length.
        const bool folded = foldedQuads && (!quads || std::fabs(ratio - foldedRatio) <= kFoldTolerance * foldedRatio);
        const std::uint16_t* slabTable = folded ? foldedQuads : quads;
        const bool subStepsFolded = folded && subStepQuads;
        const float toEye[3] = {-s.direction.x, -s.direction.y, -s.direction.z};
        float C0 = 0, C1 = 0, C2 = 0, A = 0;
        F4 acc = raycast::splat(0.0f); // pre-integrated ALPHA: (C, A)
        int previousK = -2;
        float previous = 0.0f; // table position of sample previousK
        int nextK = -1;
        float nextValue = 0.0f; // value of sample nextK
        // The grid entry of `table` (quads: the means (E, S); foldedQuads: the slab's (c a, a)) for
        // the slab from table position front to back.
        auto slabMeans = [&](const std::uint16_t* table, float front, float back) SHAPETF_HOT_INLINE {
          const float gx = std::clamp((front - gridMin) * gridScale, 0.0f, gridLast);
          const float gy = std::clamp((back - gridMin) * gridScale, 0.0f, gridLast);
          const int ix = std::min(static_cast<int>(gx), gridSize - 2), iy = std::min(static_cast<int>(gy), gridSize - 2);
          const float fx = gx - static_cast<float>(ix), fy = gy - static_cast<float>(iy);
          const std::uint16_t* cell = table + quadRow * iy + 4 * ix;
          F4 a0, a1, b0, b1;
          raycast::loadHalves(cell, a0, a1);
          raycast::loadHalves(cell + quadRow, b0, b1);
          const F4 vfx = raycast::splat(fx);
          const F4 lo = a0 + (a1 - a0) * vfx, hi = b0 + (b1 - b0) * vfx;
          return lo + (hi - lo) * raycast::splat(fy);
        };
        // The premultiplied slab (c a, a) in `slab`, shaded at sample parameter u along the ray (a
        // slab's middle; its position computed only where shading needs it), composited; true once
        // the ray is opaque.
        auto compositeOpacity = [&](float* slab, float u) SHAPETF_HOT_INLINE {
          const float ac = slab[3];
          if (shade) {
            float light = 1.0f, spec = 0.0f;
            if (lighting(q0[0] + u * dq[0], q0[1] + u * dq[1], q0[2] + u * dq[2], toEye, light, spec)) {
              for (int c = 0; c < 3; ++c) slab[c] = std::min(ac, slab[c] * light + spec * ac);
            }
          }
          acc = acc + raycast::splat(1.0f - A) * raycast::load4(slab);
          A = raycast::lane3(acc);
          return A >= threshold;
        };
        // The slab of means m (slabMeans()), `r` reference thicknesses long, likewise.
        auto compositeMeans = [&](F4 m, float r, float u) SHAPETF_HOT_INLINE {
          const float extinction = raycast::lane3(m);
          if (!(extinction > 0.0f)) return false;
          const float tau = extinction * r;
          const float ac = raycast::opacityFromDepth(tau);
          const float weight = tau > 1e-12f ? ac / extinction : r;
          float slab[4];
          raycast::store4(slab, raycast::min4(m * raycast::splat(weight), raycast::splat(ac)));
          slab[3] = ac;
          return compositeOpacity(slab, u);
        };
        // The folded slab m = (c a, a) of this ray's length, shaded and composited likewise.
        auto compositeFolded = [&](F4 m, float u) SHAPETF_HOT_INLINE {
          // Unshaded, a transparent slab adds (1 - A) 0 = 0 (the same bytes): no branch, which
          // mispredicts where transparent and visible samples alternate.
          if (shade && !(raycast::lane3(m) > 0.0f)) return false;
          float slab[4];
          raycast::store4(slab, m);
          return compositeOpacity(slab, u);
        };
        // The whole step's entry `m` of slabTable, composited.
        auto compositeStep = [&](F4 m, float u) SHAPETF_HOT_INLINE { return folded ? compositeFolded(m, u) : compositeMeans(m, ratio, u); };
        // ALPHA post-classification of the sample at table position `position` standing for `r`
        // reference thicknesses (opacity corrected unless `corrected` is false), shaded at (qx, qy,
        // qz); true once the ray is opaque.
        auto compositeSample = [&](float position, float r, bool corrected, float qx, float qy, float qz) SHAPETF_HOT_INLINE {
          const float xl = std::clamp(position, 0.0f, lutLast);
          const int i = static_cast<int>(xl);
          const float f = xl - static_cast<float>(i);
          const float* e = lut + 4 * i;
          const float a = e[3] + (e[7] - e[3]) * f;
          if (a <= 0.0f) return false; // most samples: no colour needed
          float cr = e[0] + (e[4] - e[0]) * f, cg = e[1] + (e[5] - e[1]) * f, cb = e[2] + (e[6] - e[2]) * f;
          float light = 1.0f, spec = 0.0f;
          if (shade && lighting(qx, qy, qz, toEye, light, spec)) {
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
          return A >= threshold;
        };
        for (int k = 0; k < s.count; ++k) {
          // Inside the box by construction (the segment is); rounding stays well within the two
          // padding voxels, so no clamping.
          const float kf = static_cast<float>(k);
          const float qx = q0[0] + kf * dq[0];
          const float qy = q0[1] + kf * dq[1];
          const float qz = q0[2] + kf * dq[2];
          if (skip) {
            // Every sample looks up its cell: cheaper than computing where a visible cell ends and
            // branching there, a branch that mispredicted at nearly every cell (docs/raycasting.md,
            // sixth pass). Box coordinates in voxels, then the cell (b > -1 on the lattice, so
            // truncation is >= 0; the far face b = dims is clamped into the last cell).
            const float b[3] = {qx - qmin, qy - qmin, qz - qmin};
            int c[3];
            for (int a = 0; a < 3; ++a)
              c[a] = std::min(static_cast<int>(b[a] * invCell), counts[static_cast<std::size_t>(a)] - 1);
            const int empty = distance[(static_cast<std::ptrdiff_t>(c[2]) * counts[1] + c[1]) * counts[0] + c[0]];
            if (empty) {
              // The block of cells [c - (d - 1), c + d) is empty: leave it, to the first sample
              // beyond its face along the ray.
              k += raycast::samplesToLeaveBlock(b, c, empty, kCellSize, dq, idq) - 1;
              continue;
            }
          }
          ++rayTaken;
          const float value = nextK == k ? nextValue : fetch(qx, qy, qz);
          // The next sample's value, fetched before this one is classified: its loads then overlap
          // this sample's table lookup and compositing instead of waiting for them (docs/raycasting.md,
          // sixth pass). Wasted where the next sample is leapt over or the ray ends.
          if (k + 1 < s.count) {
            const float kn = kf + 1.0f;
            nextValue = fetch(q0[0] + kn * dq[0], q0[1] + kn * dq[1], q0[2] + kn * dq[2]);
            nextK = k + 1;
          }
          if (refine && k > 0) {
            // Edge refinement (core/RayCastView.h): a step across a steep edge is split into
            // edges.steps sub-steps, each sampled and classified on its own.
            const float back = mapScale * value + mapOffset;
            const float kb = static_cast<float>(k - 1);
            const float front = previousK == k - 1 ? previous
                                                   : mapScale * fetch(q0[0] + kb * dq[0], q0[1] + kb * dq[1], q0[2] + kb * dq[2]) + mapOffset;
            previousK = k;
            previous = back;
            // Pre-integrated, a step whose slab is transparent is not refined (its values span no
            // visible TF entry).
            const F4 whole = pre ? slabMeans(slabTable, front, back) : raycast::splat(1.0f);
            if (std::fabs(back - front) > edges.span && raycast::lane3(whole) > 0.0f) {
              const float r = ratio * subStep;
              bool opaque = false;
              float f = front;
              for (int i = 1; i <= edges.steps && !opaque; ++i) {
                const float u = kb + static_cast<float>(i) * subStep;
                const float px = i == edges.steps ? qx : q0[0] + u * dq[0];
                const float py = i == edges.steps ? qy : q0[1] + u * dq[1];
                const float pz = i == edges.steps ? qz : q0[2] + u * dq[2];
                const float b = i == edges.steps ? back : mapScale * fetch(px, py, pz) + mapOffset;
                // A folded ray's sub-steps are of the folded sub-step length; other rays' sub-steps
                // take the unfolded grid (render() builds it for them).
                if (!pre) {
                  opaque = compositeSample(b, r, true, px, py, pz);
                } else {
                  // A slab is shaded at its middle (core/RayCastView.h).
                  const float middle = u - 0.5f * subStep;
                  opaque = subStepsFolded ? compositeFolded(slabMeans(subStepQuads, f, b), middle)
                                          : compositeMeans(slabMeans(quads, f, b), r, middle);
                }
                f = b;
              }
              rayTaken += static_cast<std::uint64_t>(edges.steps - 1);
              if (opaque) break;
              continue;
            }
            if (pre ? compositeStep(whole, kf - 0.5f) : compositeSample(back, ratio, correct, qx, qy, qz)) break;
            continue;
          }
          if (pre) {
            const float back = mapScale * value + mapOffset;
            float front = back;
            if (k > 0 && previousK == k - 1) {
              front = previous;
            } else if (k > 0) {
              const float kb = static_cast<float>(k - 1);
              front = mapScale * fetch(q0[0] + kb * dq[0], q0[1] + kb * dq[1], q0[2] + kb * dq[2]) + mapOffset;
            }
            previousK = k;
            previous = back;
            // Shaded at the slab's middle (sample 0's slab has no length: at the sample).
            if (compositeStep(slabMeans(slabTable, front, back), k > 0 ? kf - 0.5f : kf)) break;
            continue;
          }
          if (alpha) {
            if (compositeSample(mapScale * value + mapOffset, ratio, correct, qx, qy, qz)) break;
            continue;
          }
          const float xl = std::clamp(mapScale * value + mapOffset, 0.0f, lutLast);
          const int i = static_cast<int>(xl);
          const float f = xl - static_cast<float>(i);
          const float* e = lut + 4 * i;
          const float a = e[3] + (e[7] - e[3]) * f;
          const float r = e[0] + (e[4] - e[0]) * f, g = e[1] + (e[5] - e[1]) * f, bl = e[2] + (e[6] - e[2]) * f;
          if (mip) {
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
        if (pre) {
          float c[4];
          raycast::store4(c, acc);
          C0 = c[0], C1 = c[1], C2 = c[2], A = c[3];
        }
        taken += rayTaken;
        std::uint8_t* o = ray.pixel;
        o[0] = toByte(C0);
        o[1] = toByte(C1);
        o[2] = toByte(C2);
        o[3] = toByte(A);
    });
    return taken;
  };
  auto withFlag = [](bool on, auto f) { return on ? f(std::true_type{}) : f(std::false_type{}); };
  samples = withFlag(shadeOn, [&](auto shadeFlag) {
    return withFlag(refineOn, [&](auto refineFlag) {
      return withFlag(preOn, [&](auto preFlag) { return tileRays(shadeFlag, refineFlag, preFlag); });
    });
  });
}

// render() (core/RayCaster.cpp) uses both voxel types.
template void RayCaster::renderTile<std::uint8_t>(const RayCastView&, const RayCastParameters&, int, const std::uint8_t*,
                                                  std::uint8_t*, std::uint64_t&) const;
template void RayCaster::renderTile<std::uint16_t>(const RayCastView&, const RayCastParameters&, int, const std::uint16_t*,
                                                   std::uint8_t*, std::uint64_t&) const;

} // namespace shapetf
