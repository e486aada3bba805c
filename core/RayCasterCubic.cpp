// RayCaster's cubic B-spline path (RayCastParameters::interpolation Cubic): the same rays,
// lattice, leaping, classification and compositing as the linear loop of core/RayCaster.cpp, with
// every value and shading gradient from core/CubicSampling.h on the padded copy. Kept apart so that
// the linear inner loop can be tuned on its own; a cubic sample reads 64 voxels, so the few
// float operations the linear loop saves by its SIMD table lookups do not matter here.
#include <ShapeTF/core/RayCaster.h>

#include <ShapeTF/core/CubicSampling.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/RayCasterTileRays.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>

namespace shapetf {

void RayCaster::renderCubicTiles(const RayCastView& view, const RayCastParameters& p, int tiles, std::uint8_t* rgba,
                                 std::vector<std::uint64_t>& samples) {
  if (!padded8_.empty()) {
    pool_.run(tiles, [&](int t) { renderTileCubic(view, p, t, padded8_.data(), rgba, samples[static_cast<std::size_t>(t)]); });
  } else {
    pool_.run(tiles, [&](int t) { renderTileCubic(view, p, t, padded_.data(), rgba, samples[static_cast<std::size_t>(t)]); });
  }
}

template <typename T>
void RayCaster::renderTileCubic(const RayCastView& view, const RayCastParameters& p, int tile, const T* vol,
                                std::uint8_t* rgba, std::uint64_t& samples) const {
  const Volume& v = *volume_;
  const Box box = volumeBox(v);
  const float voxel = std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2]));
  const float inv[3] = {1.0f / v.spacing[0], 1.0f / v.spacing[1], 1.0f / v.spacing[2]};
  const std::ptrdiff_t sy = paddedDims_[0], sz = static_cast<std::ptrdiff_t>(paddedDims_[0]) * paddedDims_[1];
  const float qmin = kPad - 0.5f;
  const auto counts = cells_.counts();
  const float invCell = 1.0f / static_cast<float>(cellSize_);
  const bool skip = p.skipEmptySpace && !distance_.empty();
  const float lutLast = static_cast<float>(table_->size() - 1);
  const float mapScale = static_cast<float>(map_.scale), mapOffset = static_cast<float>(map_.offset);
  const bool alpha = p.mode == CompositingMode::Alpha, mip = p.mode == CompositingMode::Mip;
  const bool shade = alpha && p.shading.enabled;
  const ShadingParameters& sh = p.shading;
  // Per voxel -> per mm, in normalized 16-bit units (as the linear path's central differences).
  const float gradientScale[3] = {inv[0] / 65535.0f, inv[1] / 65535.0f, inv[2] / 65535.0f};
  auto lighting = [&](float qx, float qy, float qz, const float* toEye, float& light, float& spec) {
    float g[3];
    cubicGradientPadded(vol, sy, sz, qx, qy, qz, g);
    for (int a = 0; a < 3; ++a) g[a] *= gradientScale[a];
    const float gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(gl >= sh.gradientThreshold)) return false;
    const float nl = std::fabs(g[0] * toEye[0] + g[1] * toEye[1] + g[2] * toEye[2]) / gl;
    light = sh.ambient + sh.diffuse * nl;
    spec = sh.specular * std::pow(nl, sh.shininess);
    return true;
  };
  const bool pre = alpha && p.classification == ClassificationMode::PreIntegrated && preReady_ && !pre_.empty();
  const float* lut = lut_.data();

  // Edge refinement (core/RayCastView.h), as the linear loop.
  const EdgeRefinement edges = edgeRefinementSteps(p, table_->size());
  const bool refine = edges.steps > 1;
  const float subStep = 1.0f / static_cast<float>(edges.steps);

  std::uint64_t taken = 0;
  raycast::forEachTileRay(view, p, box, voxel, inv, kPad, kTile, tile, rgba, [&](const raycast::TileRay& ray) {
      const RaySegment& s = ray.segment;
      const float* q0 = ray.q0;
      const float* dq = ray.dq;
      const float idq[3] = {dq[0] != 0.0f ? 1.0f / dq[0] : 0.0f, dq[1] != 0.0f ? 1.0f / dq[1] : 0.0f,
                            dq[2] != 0.0f ? 1.0f / dq[2] : 0.0f};
      // Counted in a local, as the linear loop: the frame's std::uint64_t may alias the strides.
      std::uint64_t rayTaken = 0;
      auto valueAt = [&](float k) {
        return cubicPadded(vol, sy, sz, q0[0] + k * dq[0], q0[1] + k * dq[1], q0[2] + k * dq[2]);
      };
      const float ratio = s.opacityRatio;
      const float toEye[3] = {-s.direction.x, -s.direction.y, -s.direction.z};
      float C[4] = {0, 0, 0, 0};
      int previousK = -2;
      int nextK = -1;
      float nextValue = 0.0f; // value of sample nextK
      double previous = 0.0;
      // The looked-up slab q (premultiplied), shaded at (qx, qy, qz), composited; true once the
      // ray is opaque. compositeSlab: the slab between two table positions, `r` reference
      // thicknesses long.
      auto compositeLookup = [&](const Rgba& q, float qx, float qy, float qz) {
        if (!(q.a > 0.0f)) return false;
        float slab[4] = {q.r, q.g, q.b, q.a};
        float light = 1.0f, spec = 0.0f;
        if (shade && lighting(qx, qy, qz, toEye, light, spec))
          for (int c = 0; c < 3; ++c) slab[c] = std::min(q.a, slab[c] * light + spec * q.a);
        const float t = 1.0f - C[3];
        for (int c = 0; c < 4; ++c) C[c] += t * slab[c];
        return C[3] >= p.terminationThreshold;
      };
      auto compositeSlab = [&](double front, double back, float r, float qx, float qy, float qz) {
        return compositeLookup(pre_.lookup(front, back, r), qx, qy, qz);
      };
      // ALPHA post-classification at a table position for `r` reference thicknesses; true once opaque.
      auto compositeSample = [&](float position, float r, float qx, float qy, float qz) {
        const float xl = std::clamp(position, 0.0f, lutLast);
        const int i = static_cast<int>(xl);
        const float f = xl - static_cast<float>(i);
        const float* e = lut + 4 * i;
        const float a = e[3] + (e[7] - e[3]) * f;
        if (a <= 0.0f) return false;
        float rgb[3] = {e[0] + (e[4] - e[0]) * f, e[1] + (e[5] - e[1]) * f, e[2] + (e[6] - e[2]) * f};
        float light = 1.0f, spec = 0.0f;
        if (shade && lighting(qx, qy, qz, toEye, light, spec))
          for (float& c : rgb) c = std::min(1.0f, c * light + spec);
        const float ac = a >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - a, r);
        const float t = (1.0f - C[3]) * ac;
        for (int c = 0; c < 3; ++c) C[c] += t * rgb[c];
        C[3] += t;
        return C[3] >= p.terminationThreshold;
      };
      for (int k = 0; k < s.count; ++k) {
        const float kf = static_cast<float>(k);
        const float qx = q0[0] + kf * dq[0], qy = q0[1] + kf * dq[1], qz = q0[2] + kf * dq[2];
        if (skip) {
          // Every sample looks up its cell (core/RayCasterTile.cpp says why).
          const float b[3] = {qx - qmin, qy - qmin, qz - qmin};
          int c[3];
          for (int a = 0; a < 3; ++a)
            c[a] = std::min(static_cast<int>(b[a] * invCell), counts[static_cast<std::size_t>(a)] - 1);
          // A cubic sample reads one voxel further than the cells' ranges hold (two instead of
          // one), so a cell is empty for it only when its neighbours are too: distance d - 1.
          const int d = distance_[static_cast<std::size_t>((static_cast<std::ptrdiff_t>(c[2]) * counts[1] + c[1]) * counts[0] + c[0])];
          if (d > 1) {
            // The block of cells of radius d - 1 around it is empty for it: leave it.
            k += raycast::samplesToLeaveBlock(b, c, d - 1, cellSize_, dq, idq) - 1;
            continue;
          }
        }
        ++rayTaken;
        const float value = nextK == k ? nextValue : cubicPadded(vol, sy, sz, qx, qy, qz);
        // The next sample's value first, as the linear loop does (core/RayCasterTile.cpp).
        if (k + 1 < s.count) {
          nextValue = valueAt(kf + 1.0f);
          nextK = k + 1;
        }
        if (refine && k > 0) {
          // Edge refinement (core/RayCastView.h): a step across a steep edge in edges.steps
          // sub-steps, each sampled and classified on its own.
          const double back = mapScale * value + mapOffset;
          const float kb = static_cast<float>(k - 1);
          const double front = previousK == k - 1 ? previous : mapScale * valueAt(kb) + mapOffset;
          previousK = k;
          previous = back;
          // Pre-integrated, a step whose slab is transparent is not refined (as the linear loop).
          const Rgba whole = pre ? pre_.lookup(front, back, ratio) : Rgba{0.0f, 0.0f, 0.0f, 1.0f};
          if (std::fabs(back - front) > static_cast<double>(edges.span) && whole.a > 0.0f) {
            const float r = ratio * subStep;
            bool opaque = false;
            double f = front;
            for (int i = 1; i <= edges.steps && !opaque; ++i) {
              const float u = kb + static_cast<float>(i) * subStep;
              const bool last = i == edges.steps;
              const float px = last ? qx : q0[0] + u * dq[0], py = last ? qy : q0[1] + u * dq[1], pz = last ? qz : q0[2] + u * dq[2];
              const double b = last ? back : mapScale * cubicPadded(vol, sy, sz, px, py, pz) + mapOffset;
              if (pre) {
                // A slab is shaded at its middle (core/RayCastView.h).
                const float um = u - 0.5f * subStep;
                opaque = compositeSlab(f, b, r, q0[0] + um * dq[0], q0[1] + um * dq[1], q0[2] + um * dq[2]);
              } else {
                opaque = compositeSample(static_cast<float>(b), r, px, py, pz);
              }
              f = b;
            }
            rayTaken += static_cast<std::uint64_t>(edges.steps - 1);
            if (opaque) break;
            continue;
          }
          if (pre ? compositeLookup(whole, qx - 0.5f * dq[0], qy - 0.5f * dq[1], qz - 0.5f * dq[2])
                  : compositeSample(static_cast<float>(back), ratio, qx, qy, qz))
            break;
          continue;
        }
        if (pre) {
          const double back = mapScale * value + mapOffset;
          double front = back;
          if (k > 0) front = previousK == k - 1 ? previous : mapScale * valueAt(static_cast<float>(k - 1)) + mapOffset;
          previousK = k;
          previous = back;
          // Shaded at the slab's middle (sample 0's slab has no length: at the sample).
          const float middle = k > 0 ? 0.5f : 0.0f;
          if (compositeSlab(front, back, ratio, qx - middle * dq[0], qy - middle * dq[1], qz - middle * dq[2])) break;
          continue;
        }
        if (alpha) {
          if (compositeSample(mapScale * value + mapOffset, ratio, qx, qy, qz)) break;
          continue;
        }
        const float xl = std::clamp(mapScale * value + mapOffset, 0.0f, lutLast);
        const int i = static_cast<int>(xl);
        const float f = xl - static_cast<float>(i);
        const float* e = lut + 4 * i;
        const float a = e[3] + (e[7] - e[3]) * f;
        const float rgb[3] = {e[0] + (e[4] - e[0]) * f, e[1] + (e[5] - e[1]) * f, e[2] + (e[6] - e[2]) * f};
        if (mip) {
          for (int c = 0; c < 3; ++c) C[c] = std::max(C[c], rgb[c] * a);
          C[3] = std::max(C[3], a);
        } else {
          for (int c = 0; c < 3; ++c) C[c] += rgb[c] * a * s.aipWeight;
          C[3] += a * s.aipWeight;
        }
      }
      taken += rayTaken;
      for (int c = 0; c < 4; ++c) ray.pixel[c] = raycast::toByte(C[c]);
  });
  samples = taken;
}

template void RayCaster::renderTileCubic<std::uint8_t>(const RayCastView&, const RayCastParameters&, int, const std::uint8_t*,
                                                       std::uint8_t*, std::uint64_t&) const;
template void RayCaster::renderTileCubic<std::uint16_t>(const RayCastView&, const RayCastParameters&, int, const std::uint16_t*,
                                                        std::uint8_t*, std::uint64_t&) const;

} // namespace shapetf
