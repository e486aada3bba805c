#pragma once
/// \file
/// What the CPU ray caster's linear sample loops (core/RayCasterTile.cpp, one ray at a time;
/// core/RayCasterPackets.cpp, packets of four) share for one frame: the padded volume, the
/// occupancy, the LUT and the pre-integrated tables as the loops read them, and the fetch, the
/// headlight and the table lookup. Internal to core/RayCaster. A loop copies the context into a
/// local, so that the compiler keeps its fields in registers.

#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/RayCasterSimd.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

// The sample loops' helpers are called from several places. Whether GCC inlines them changes with
// unrelated edits; where it does not, the ray's accumulated colour lives in memory and every
// sample pays a call (measured: 7% of an unshaded CTA frame for one helper).
#if defined(__GNUC__)
#define SHAPETF_HOT_INLINE __attribute__((always_inline))
#else
#define SHAPETF_HOT_INLINE
#endif

namespace shapetf::raycast {

/// One frame's constants as a sample loop over `T` voxels reads them (RayCaster::tileContext).
template <typename T>
struct TileContext {
  const T* volume = nullptr;  ///< the padded copy
  std::ptrdiff_t sy = 0;      ///< its y stride in voxels
  std::ptrdiff_t sz = 0;      ///< its z stride in voxels
  Box box;                    ///< the volume's box, object space
  float voxel = 1.0f;         ///< the smallest spacing
  float inv[3] = {1.0f, 1.0f, 1.0f}; ///< 1 / spacing per axis
  float qmin = 0.0f;          ///< padded coordinate of the box's lower face
  std::array<int, 3> counts{{0, 0, 0}}; ///< occupancy cells per axis
  float invCell = 1.0f;       ///< 1 / cell size in voxels
  const std::uint8_t* distance = nullptr; ///< chessboard distance to a visible cell, 0: visible
  bool skip = false;          ///< leap over empty cells
  const OpacityRangeQuery* entries = nullptr; ///< the table's visible entries
  const VisibleDepthBounds* bounds = nullptr; ///< each screen block's planes, or null
  const float* lut = nullptr; ///< (n + 1) RGBA entries
  float lutLast = 0.0f;       ///< n - 1
  float mapScale = 1.0f;      ///< stored value -> table position: the factor
  float mapOffset = 0.0f;     ///< and the offset
  bool alpha = true;          ///< ALPHA compositing
  bool mip = false;           ///< MIP (neither: AIP)
  bool shade = false;         ///< ALPHA with shading
  float threshold = 1.0f;     ///< early ray termination
  ShadingParameters shading;  ///< the headlight
  float gradientScale[3] = {0.0f, 0.0f, 0.0f}; ///< central difference -> gradient per axis
  const std::int16_t* gradients = nullptr;     ///< the gradient volume, or null
  bool pre = false;           ///< pre-integrated ALPHA
  int gridSize = 0;           ///< pre-integrated grid points per axis
  const std::uint16_t* quads = nullptr; ///< the unfolded grid as halves, or null
  std::ptrdiff_t quadRow = 0; ///< halves from one grid row to the next
  float gridLast = 0.0f;      ///< gridSize - 1
  float gridMin = 0.0f;       ///< table position of grid point 0
  float gridScale = 0.0f;     ///< grid points per table position
  const std::uint16_t* foldedQuads = nullptr;  ///< the frame's folded slab length, or null
  float foldedRatio = 0.0f;   ///< that slab length, reference thicknesses
  const std::uint16_t* subStepQuads = nullptr; ///< the refinement sub-step's, or null
  EdgeRefinement edges;       ///< core/RayCastView.h
  float subStep = 1.0f;       ///< 1 / edges.steps

  /// The trilinear sample at padded voxel coordinates.
  SHAPETF_HOT_INLINE float fetch(float qx, float qy, float qz) const { return trilinear(volume, sy, sz, qx, qy, qz); }

  /// Headlight factors at a sample; false where the gradient defines no normal. The gradient is
  /// the central differences one voxel apart: one fetch of the gradient volume where there is one
  /// (the same value), else six fetches of the volume.
  SHAPETF_HOT_INLINE bool lighting(float qx, float qy, float qz, const float* toEye, float& light, float& spec) const {
    float g[3];
    if (gradients) {
      float d[4];
      store4(d, trilinearVector(gradients, sy, sz, qx, qy, qz));
      for (int a = 0; a < 3; ++a) g[a] = d[a] * gradientScale[a];
    } else {
      g[0] = (fetch(qx + 1, qy, qz) - fetch(qx - 1, qy, qz)) * gradientScale[0];
      g[1] = (fetch(qx, qy + 1, qz) - fetch(qx, qy - 1, qz)) * gradientScale[1];
      g[2] = (fetch(qx, qy, qz + 1) - fetch(qx, qy, qz - 1)) * gradientScale[2];
    }
    const float gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(gl >= shading.gradientThreshold)) return false;
    const float nl = std::fabs(g[0] * toEye[0] + g[1] * toEye[1] + g[2] * toEye[2]) / gl;
    light = shading.ambient + shading.diffuse * nl;
    spec = shading.specular * std::pow(nl, shading.shininess);
    return true;
  }

  /// The entry of a halves grid (quads: the means (E, S); a folded table: the slab's (c a, a))
  /// for the slab from table position front to back, bilinear.
  SHAPETF_HOT_INLINE F4 slabMeans(const std::uint16_t* table, float front, float back) const {
    const float gx = std::clamp((front - gridMin) * gridScale, 0.0f, gridLast);
    const float gy = std::clamp((back - gridMin) * gridScale, 0.0f, gridLast);
    const int ix = std::min(static_cast<int>(gx), gridSize - 2), iy = std::min(static_cast<int>(gy), gridSize - 2);
    const float fx = gx - static_cast<float>(ix), fy = gy - static_cast<float>(iy);
    return slabAt(table, ix, iy, splat(fx), splat(fy));
  }

  /// slabMeans() from its grid cell (ix, iy) and the fractions fx, fy within it (in every lane).
  SHAPETF_HOT_INLINE F4 slabAt(const std::uint16_t* table, int ix, int iy, F4 fx, F4 fy) const {
    const std::uint16_t* cell = table + quadRow * iy + 4 * ix;
    F4 a0, a1, b0, b1;
    loadHalves(cell, a0, a1);
    loadHalves(cell + quadRow, b0, b1);
    const F4 lo = a0 + (a1 - a0) * fx, hi = b0 + (b1 - b0) * fx;
    return lo + (hi - lo) * fy;
  }

  /// Whether a ray of slab length `ratio` (reference thicknesses) takes the folded table.
  bool folded(float ratio) const {
    return foldedQuads && (!quads || std::fabs(ratio - foldedRatio) <= RayCaster::kFoldTolerance * foldedRatio);
  }
};

} // namespace shapetf::raycast

namespace shapetf {

template <typename T>
raycast::TileContext<T> RayCaster::tileContext(const RayCastParameters& p, const T* volume) const {
  raycast::TileContext<T> c;
  const Volume& v = *volume_;
  c.volume = volume;
  c.sy = paddedDims_[0];
  c.sz = static_cast<std::ptrdiff_t>(paddedDims_[0]) * paddedDims_[1];
  c.box = volumeBox(v);
  c.voxel = std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2]));
  for (int a = 0; a < 3; ++a) {
    c.inv[a] = 1.0f / v.spacing[static_cast<std::size_t>(a)];
    c.gradientScale[a] = c.inv[a] / (2.0f * 65535.0f);
  }
  c.qmin = kPad - 0.5f;
  c.counts = cells_.counts();
  c.invCell = 1.0f / static_cast<float>(cellSize_);
  c.distance = distance_.data();
  c.skip = p.skipEmptySpace && !distance_.empty();
  c.entries = &entries_;
  c.bounds = c.skip && boundsReady_ ? &bounds_ : nullptr;
  c.lut = lut_.data();
  c.lutLast = static_cast<float>(table_->size() - 1);
  c.mapScale = static_cast<float>(map_.scale);
  c.mapOffset = static_cast<float>(map_.offset);
  c.alpha = p.mode == CompositingMode::Alpha;
  c.mip = p.mode == CompositingMode::Mip;
  c.shade = c.alpha && p.shading.enabled;
  c.threshold = p.terminationThreshold;
  c.shading = p.shading;
  c.gradients = gradients_.empty() ? nullptr : gradients_.data();
  c.pre = c.alpha && p.classification == ClassificationMode::PreIntegrated && preReady_ && !pre_.empty();
  if (c.pre) {
    c.gridSize = pre_.size();
    c.quads = quads_.empty() ? nullptr : quads_.data() + quadStart_;
    c.quadRow = static_cast<std::ptrdiff_t>(halfTableRow(c.gridSize));
    c.gridLast = static_cast<float>(c.gridSize - 1);
    c.gridMin = static_cast<float>(pre_.positionMin());
    c.gridScale = static_cast<float>((c.gridSize - 1) / (pre_.positionMax() - pre_.positionMin()));
    c.foldedQuads = frameFolded_ ? frameFolded_->halves.data() + frameFolded_->start : nullptr;
    c.foldedRatio = c.foldedQuads ? frameFolded_->ratio : 0.0f;
    c.subStepQuads = c.foldedQuads && subStepFolded_ ? subStepFolded_->halves.data() + subStepFolded_->start : nullptr;
  }
  c.edges = edgeRefinementSteps(p, table_->size());
  c.subStep = 1.0f / static_cast<float>(c.edges.steps);
  return c;
}

} // namespace shapetf
