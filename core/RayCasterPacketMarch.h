#pragma once
/// \file
/// The CPU ray caster's march of a packet of four rays (core/RayCasterPackets.cpp,
/// docs/raycasting.md "eighth pass"). Each step, every live lane either leaps out of the empty
/// block its sample stands in or takes that sample; the lanes need not stand on one plane.
/// Positions, cells, leaps, fetches, table positions and the compositing are 4-lane vectors, the
/// compositing with one vector per channel ((C_r, C_g, C_b, A) of the four rays, transposed); only
/// the table lookups, the unfolded grid's exponential, the headlight and edge refinement's
/// sub-steps are per lane. Each lane visits the samples of a ray marched alone, in its order and
/// with its float operations (core/RayCastView.h; tests/core/TestRayCasterPackets.cpp pins the
/// frames of the one-ray loop that drew them until 2026-12-17), so the image is the same byte for
/// byte. Internal to core/RayCaster.

#include <ShapeTF/core/RayCasterLaneMask.h>
#include <ShapeTF/core/RayCasterTileContext.h>
#include <ShapeTF/core/RayCasterTileRays.h>

#include <algorithm>
#include <cstdint>

namespace shapetf::raycast {

/// One ray of a packet: what its march reads, and its result.
struct PacketLane {
  const TileRay* ray = nullptr;      ///< its ray (positions for the headlight and the sub-steps)
  int begin = 0;                     ///< its first sample
  int end = 0;                       ///< one past its last sample; 0: no ray
  F4 acc{};                          ///< (C, A), premultiplied
  std::uint64_t taken = 0;           ///< samples classified
  float ratio = 1.0f;                ///< slab length in reference thicknesses
  bool folded = false;               ///< looks its slabs up in the folded table
  const std::uint16_t* slabTable = nullptr; ///< the folded or the unfolded grid
  bool subStepsFolded = false;       ///< refined sub-steps in the folded sub-step table
  float toEye[3] = {0.0f, 0.0f, 0.0f}; ///< minus the ray's direction
};

/// The premultiplied slab (c a, a) of the unfolded grid's means m = (E, S) over r reference
/// thicknesses: false where it is transparent (S not > 0).
SHAPETF_HOT_INLINE inline bool slabFromMeans(F4 m, float r, F4& slab) {
  const float extinction = lane3(m);
  if (!(extinction > 0.0f)) return false;
  const float tau = extinction * r;
  const float ac = opacityFromDepth(tau);
  const float weight = tau > 1e-12f ? ac / extinction : r;
  slab = withLane3(min4(m * splat(weight), splat(ac)), splat(ac));
  return true;
}

/// slab (c a, a) lit by the headlight at sample parameter u of lane l's ray: each colour
/// min(c a light + specular a, a); unchanged where the gradient defines no normal.
template <typename T>
SHAPETF_HOT_INLINE inline F4 shadedSlab(const TileContext<T>& c, const PacketLane& l, float u, F4 slab) {
  float light = 1.0f, spec = 0.0f;
  const float* o = l.ray->q0;
  const float* d = l.ray->dq;
  if (!c.lighting(o[0] + u * d[0], o[1] + u * d[1], o[2] + u * d[2], l.toEye, light, spec)) return slab;
  const float ac = lane3(slab);
  return withLane3(min4(splat(ac), slab * splat(light) + splat(spec * ac)), slab);
}

/// A packet's rays: lane i's sample k at (q0x, q0y, q0z) + k (dqx, dqy, dqz), lane i.
struct PacketRays {
  F4 q0x; ///< sample 0 per lane, padded voxel coordinates: x
  F4 q0y; ///< y
  F4 q0z; ///< z
  F4 dqx; ///< one step per lane: x
  F4 dqy; ///< y
  F4 dqz; ///< z
  /// The lanes' samples k (per lane).
  SHAPETF_HOT_INLINE void positions(F4 k, F4& x, F4& y, F4& z) const {
    x = q0x + k * dqx;
    y = q0y + k * dqy;
    z = q0z + k * dqz;
  }
};

/// samplesToLeaveBlock() for four lanes at once: the same float operations lane by lane.
struct PacketLeap {
  M4 rising[3];  ///< per axis, the lanes whose dq > 0
  M4 falling[3]; ///< and dq < 0
  F4 idq[3];     ///< 1 / dq per axis and lane (0 where dq is 0)
  F4 cellSize;   ///< in voxels

  /// For the lanes' rays' steps dq[axis][lane] and the cells' edge, voxels.
  void set(const float (&dq)[3][4], int cell) {
    cellSize = splat(static_cast<float>(cell));
    for (int a = 0; a < 3; ++a) {
      const F4 step = load4(dq[a]);
      rising[a] = greaterThan(step, splat(0.0f));
      falling[a] = lessThan(step, splat(0.0f));
      alignas(16) float inverse[4];
      for (int i = 0; i < 4; ++i) inverse[i] = dq[a][i] != 0.0f ? 1.0f / dq[a][i] : 0.0f;
      idq[a] = load4(inverse);
    }
  }
  /// Samples from box voxel coordinates (bx, by, bz) in cell (cx, cy, cz) out of the empty block of
  /// chessboard radius d, per lane.
  SHAPETF_HOT_INLINE F4 samples(F4 bx, F4 by, F4 bz, F4 cx, F4 cy, F4 cz, F4 d) const {
    const F4 b[3] = {bx, by, bz}, cell[3] = {cx, cy, cz};
    const F4 one = splat(1.0f);
    F4 steps = splat(1e30f);
    for (int a = 0; a < 3; ++a) {
      const F4 up = ((cell[a] + d) * cellSize - b[a]) * idq[a];
      const F4 down = ((cell[a] - d + one) * cellSize - b[a]) * idq[a];
      steps = select(rising[a], min4(steps, up), select(falling[a], min4(steps, down), steps));
    }
    const F4 n = ceil4(min4(steps, splat(1e9f)));
    return select(lessThan(n, one), one, n);
  }
};

/// Marches the four lanes of a packet to their ends, one step() at a time: each step, every live
/// lane either leaps out of the empty block its sample stands in or takes that sample, as a lone
/// ray would; fetches, table positions and compositing as 4-lane vectors, one vector per
/// channel. A lane that is done (opaque, or out of samples) stays put, composites nothing and
/// waits for the others. Two marches stepped in turn keep two independent chains of loads and
/// arithmetic in flight. refineStep(lane, s, front, back) composites an edge-refined step of one
/// lane (its sub-steps, one by one) into lane.acc; finish() writes each lane's acc and taken.
template <typename T, bool shade, bool refine, typename Refine>
class LaneMarch {
public:
  /// A march of the four lanes over their samples [begin, end).
  LaneMarch(const TileContext<T>& context, const PacketRays& rays, const PacketLeap& leap, PacketLane (&lane)[4], Refine& refineStep)
      : c(context), rays(rays), leap(leap), lane(lane), refineStep(refineStep),
        k(set4i(lane[0].begin, lane[1].begin, lane[2].begin, lane[3].begin)),
        end(set4i(lane[0].end, lane[1].end, lane[2].end, lane[3].end)), alive(bits(lessThan(k, end))) {}
  /// Whether a lane has samples left and is not opaque.
  bool running() const { return alive != 0; }
  /// One step of every live lane.
  SHAPETF_HOT_INLINE void step() {
    const F4 zero = splat(0.0f), one = splat(1.0f);
    const F4 mapScale = splat(c.mapScale), mapOffset = splat(c.mapOffset);
    const F4 gridMin = splat(c.gridMin), gridScale = splat(c.gridScale), gridLast = splat(c.gridLast);
    const F4 gridTop = splat(static_cast<float>(c.gridSize - 2));
    const F4 qmin = splat(c.qmin), invCell = splat(c.invCell);
    const F4 lastCell[3] = {splat(static_cast<float>(c.counts[0] - 1)), splat(static_cast<float>(c.counts[1] - 1)),
                            splat(static_cast<float>(c.counts[2] - 1))};
    const I4 zeroI = splat4i(0), oneI = splat4i(1);
    const F4 kf = toFloat(k); // as a lone ray converts its sample index
    F4 qx, qy, qz;
    rays.positions(kf, qx, qy, qz);
    int sampling = alive, visibleCells = alive;
    if (c.skip) {
      // Each lane's cell, clamped to the last cell before the truncation (the same cell for
      // coordinates > -1); a lane in an empty one leaps out of its empty block instead of sampling.
      const F4 bx = qx - qmin, by = qy - qmin, bz = qz - qmin;
      const F4 cx = truncated(min4(bx * invCell, lastCell[0]));
      const F4 cy = truncated(min4(by * invCell, lastCell[1]));
      const F4 cz = truncated(min4(bz * invCell, lastCell[2]));
      alignas(16) std::int32_t cell[3][4];
      truncate4(cx, cell[0]);
      truncate4(cy, cell[1]);
      truncate4(cz, cell[2]);
      int empty[4];
      for (int i = 0; i < 4; ++i)
        empty[i] = c.distance[(static_cast<std::ptrdiff_t>(cell[2][i]) * c.counts[1] + cell[1][i]) * c.counts[0] + cell[0][i]];
      const F4 d = set4(static_cast<float>(empty[0]), static_cast<float>(empty[1]), static_cast<float>(empty[2]),
                        static_cast<float>(empty[3]));
      const int emptyCells = alive & bits(greaterThan(d, zero));
      int leaping = emptyCells;
      // A lane that took sample k - 1 in a visible cell and now stands in an empty one: the slab
      // from k - 1 to k carries k - 1's value, which the empty cell's range need not hold (a
      // value read one voxel beyond it). That slab is taken where its values reach a visible
      // table entry (one entry more on each side, for the float positions).
      const int trailing = emptyCells & fromVisible;
      if (trailing) {
        alignas(16) float fronts[4], backs[4];
        store4(fronts, previous);
        store4(backs, mapScale * ahead + mapOffset); // sample k, fetched a step ahead
        for (int i = 0; i < 4; ++i) {
          if (!(trailing >> i & 1)) continue;
          const double lo = std::min(fronts[i], backs[i]), hi = std::max(fronts[i], backs[i]);
          const OpacityRangeQuery& e = *c.entries;
          if (!(aheadValid >> i & 1) || e.nextOpaque(e.firstEntryAt(lo - 1.0)) <= e.lastEntryAt(hi + 1.0)) leaping &= ~(1 << i);
        }
      }
      visibleCells = alive & ~emptyCells;
      fromVisible &= ~leaping;
      if (leaping) {
        const I4 to = k + toInt(leap.samples(bx, by, bz, cx, cy, cz, d));
        const int out = leaping & ~bits(lessThan(to, end));
        alive &= ~out; // out of samples: stays at its last sample
        k = select(maskOf(leaping & ~out), to, k);
        sampling = alive & ~leaping;
        hasPrevious &= ~leaping;
        aheadValid &= ~leaping;
        if (!sampling) return;
      }
    }
    // A lane's value comes from the fetch one step ahead where it took sample k - 1; the next
    // step's values are fetched before this step's samples are classified.
    const F4 values = (sampling & ~aheadValid) ? trilinear4(c.volume, c.sy, c.sz, qx, qy, qz) : ahead;
    const I4 following = k + oneI;
    const M4 more = lessThan(following, end);
    aheadValid = sampling & bits(more);
    if (aheadValid) {
      F4 nx, ny, nz;
      rays.positions(toFloat(select(more, following, k)), nx, ny, nz);
      ahead = trilinear4(c.volume, c.sy, c.sz, nx, ny, nz);
    }
    const F4 back = mapScale * values + mapOffset;
    // The slab's front: sample k - 1 where the lane took it, else fetched (after a leap, or at the
    // first sample of a ray that starts late); sample 0's slab has no length.
    F4 front = previous;
    const M4 later = greaterThan(k, zeroI); // not sample 0
    const int needFront = sampling & ~hasPrevious & bits(later);
    if (needFront) {
      F4 fx, fy, fz;
      rays.positions(toFloat(select(later, k + splat4i(-1), k)), fx, fy, fz);
      const F4 fetched = mapScale * trilinear4(c.volume, c.sy, c.sz, fx, fy, fz) + mapOffset;
      front = select(maskOf(needFront), fetched, previous);
    }
    front = select(later, front, back);
    // The bilinear lookup's grid cells and fractions, as slabMeans() computes them.
    const F4 gx = clamp4((front - gridMin) * gridScale, zero, gridLast);
    const F4 gy = clamp4((back - gridMin) * gridScale, zero, gridLast);
    const F4 ix = min4(truncated(gx), gridTop), iy = min4(truncated(gy), gridTop);
    const F4 fx = gx - ix, fy = gy - iy;
    alignas(16) std::int32_t cellX[4], cellY[4], at[4];
    alignas(16) float atf[4];
    truncate4(ix, cellX);
    truncate4(iy, cellY);
    store4i(at, k);
    store4(atf, kf);
    const int edges = refine ? sampling & bits(greaterThan(abs4(back - front), splat(c.edges.span)) & later) : 0;
    int refined = 0;
    // Lane i's slab, ready to composite, or 0 where it adds nothing, is not sampled or is refined.
    // (Lanes that do not sample look up a table entry too, at a valid position, and drop it below:
    // cheaper than a branch that mispredicts.)
    auto slab = [&](int i, F4 lfx, F4 lfy) SHAPETF_HOT_INLINE {
      const PacketLane& l = lane[i];
      F4 m = c.slabAt(l.slabTable, cellX[i], cellY[i], lfx, lfy);
      if (refine && (edges >> i & 1) && lane3(m) > 0.0f) {
        refined |= 1 << i;
        return zero;
      }
      if (!l.folded) {
        if (!slabFromMeans(m, l.ratio, m)) return zero;
      } else if (shade && !(lane3(m) > 0.0f)) {
        return zero;
      }
      // Shaded at the slab's middle (sample 0's slab has no length: at the sample).
      if (shade && (sampling >> i & 1)) m = shadedSlab(c, l, at[i] > 0 ? atf[i] - 0.5f : atf[i], m);
      return m;
    };
    F4 m0 = slab(0, broadcast<0>(fx), broadcast<0>(fy));
    F4 m1 = slab(1, broadcast<1>(fx), broadcast<1>(fy));
    F4 m2 = slab(2, broadcast<2>(fx), broadcast<2>(fy));
    F4 m3 = slab(3, broadcast<3>(fx), broadcast<3>(fy));
    transpose4(m0, m1, m2, m3);
    const M4 idle = maskOf(~sampling & 15);
    m0 = clearWhere(idle, m0), m1 = clearWhere(idle, m1), m2 = clearWhere(idle, m2), m3 = clearWhere(idle, m3);
    // Front to back, every lane at once: C += (1 - A) c a, A += (1 - A) a.
    const F4 t = one - a;
    r = r + t * m0;
    g = g + t * m1;
    b = b + t * m2;
    a = a + t * m3;
    if (refine && refined) {
      alignas(16) float acc[4][4], fronts[4], backs[4];
      store4(acc[0], r), store4(acc[1], g), store4(acc[2], b), store4(acc[3], a);
      store4(fronts, front), store4(backs, back);
      for (int i = 0; i < 4; ++i) {
        if (!(refined >> i & 1)) continue;
        PacketLane& l = lane[i];
        l.acc = set4(acc[0][i], acc[1][i], acc[2][i], acc[3][i]);
        refineStep(l, at[i], fronts[i], backs[i]);
        alignas(16) float v[4];
        store4(v, l.acc);
        for (int ch = 0; ch < 4; ++ch) acc[ch][i] = v[ch];
      }
      r = load4(acc[0]), g = load4(acc[1]), b = load4(acc[2]), a = load4(acc[3]);
    }
    const M4 took = maskOf(sampling);
    taken = taken + select(took, oneI, zeroI);
    previous = select(took, back, previous);
    hasPrevious |= sampling;
    fromVisible = sampling & visibleCells;
    // A lane done (opaque, or out of samples) stays at its last sample, so that its positions stay
    // in the volume.
    alive &= ~(sampling & (bits(greaterEqual(a, splat(c.threshold))) | ~bits(more)));
    k = select(took & more, following, k);
  }
  /// Writes each lane's (C, A) and samples taken.
  void finish() {
    transpose4(r, g, b, a);
    const F4 acc[4] = {r, g, b, a};
    alignas(16) std::int32_t counts[4];
    store4i(counts, taken);
    for (int i = 0; i < 4; ++i) {
      lane[i].acc = acc[i];
      lane[i].taken += static_cast<std::uint64_t>(counts[i]);
    }
  }

private:
  const TileContext<T>& c;
  const PacketRays& rays;
  const PacketLeap& leap;
  PacketLane (&lane)[4];
  Refine& refineStep;
  I4 k;              // the sample each lane is at
  const I4 end;      // one past its last
  int alive;         // lanes with samples left, not opaque
  F4 previous = splat(0.0f); // table position of sample k - 1 where the lane took it
  int hasPrevious = 0;       // lanes whose last sample was k - 1
  int fromVisible = 0;       // lanes that took sample k - 1 in a visible cell
  F4 r = splat(0.0f), g = splat(0.0f), b = splat(0.0f), a = splat(0.0f); // (C, A) per channel
  I4 taken = splat4i(0);     // samples per lane
  int aheadValid = 0;        // lanes whose sample k was fetched one step ahead
  F4 ahead = splat(0.0f);
};

} // namespace shapetf::raycast
