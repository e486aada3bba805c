#include <ShapeTF/core/GradientVolume.h>

#include <ShapeTF/core/ThreadPool.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

// The neighbour rows/slices along one axis at index i of n and the factor that turns their
// difference into a derivative per mm: central inside, one-sided at the ends, 0 for n = 1.
struct Neighbours {
  std::ptrdiff_t before = 0, after = 0; // offsets in voxels
  float factor = 0.0f;
};

Neighbours neighbours(int i, int n, std::ptrdiff_t stride, float spacing) {
  if (n < 2) return {};
  if (i == 0) return {0, stride, 1.0f / spacing};
  if (i == n - 1) return {-stride, 0, 1.0f / spacing};
  return {-stride, stride, 0.5f / spacing};
}

} // namespace

Volume computeGradientMagnitude(const Volume& v, int threads) {
  Volume g;
  g.dims = v.dims;
  g.spacing = v.spacing;
  g.direction = v.direction;
  g.origin = v.origin;
  g.bitsUsed = 16;
  g.unit = v.unit + "/mm";
  g.valueOffset = 0.0f;
  if (v.empty()) return g;
  const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx), sz = static_cast<std::size_t>(nx) * ny;
  std::vector<float> magnitude(v.voxelCount());
  std::vector<float> sliceMax(static_cast<std::size_t>(nz), 0.0f);
  const float scale = v.valueScale; // the offset cancels in every difference
  ThreadPool pool(threads);
  pool.run(nz, [&](int z) {
    float top = 0.0f;
    const Neighbours nzb = neighbours(z, nz, static_cast<std::ptrdiff_t>(sz), v.spacing[2]);
    for (int y = 0; y < ny; ++y) {
      const Neighbours nyb = neighbours(y, ny, static_cast<std::ptrdiff_t>(sy), v.spacing[1]);
      const std::size_t row = static_cast<std::size_t>(z) * sz + static_cast<std::size_t>(y) * sy;
      const std::uint16_t* c = &v.voxels[row];
      const std::uint16_t* yb = c + nyb.before;
      const std::uint16_t* ya = c + nyb.after;
      const std::uint16_t* zb = c + nzb.before;
      const std::uint16_t* za = c + nzb.after;
      float* out = &magnitude[row];
      // x inside first (no branches, vectorizable), then the two ends one-sided.
      const float hx = 0.5f / v.spacing[0];
      auto magnitudeAt = [&](int x, float gx) {
        const float gy = (static_cast<float>(ya[x]) - static_cast<float>(yb[x])) * nyb.factor;
        const float gz = (static_cast<float>(za[x]) - static_cast<float>(zb[x])) * nzb.factor;
        return scale * std::sqrt(gx * gx + gy * gy + gz * gz);
      };
      for (int x = 1; x + 1 < nx; ++x) {
        const float m = magnitudeAt(x, (static_cast<float>(c[x + 1]) - static_cast<float>(c[x - 1])) * hx);
        out[x] = m;
        top = std::max(top, m);
      }
      for (int x : {0, nx - 1}) { // the same voxel twice when nx = 1: harmless
        const Neighbours nxb = neighbours(x, nx, static_cast<std::ptrdiff_t>(sx), v.spacing[0]);
        const float m = magnitudeAt(x, (static_cast<float>(c[x + nxb.after]) - static_cast<float>(c[x + nxb.before])) * nxb.factor);
        out[x] = m;
        top = std::max(top, m);
      }
    }
    sliceMax[static_cast<std::size_t>(z)] = top;
  });
  const float largest = *std::max_element(sliceMax.begin(), sliceMax.end());
  g.valueScale = largest > 0.0f ? largest / 65535.0f : 1.0f;
  g.voxels.resize(magnitude.size());
  const float inverse = 1.0f / g.valueScale;
  pool.run(nz, [&](int z) {
    const std::size_t begin = static_cast<std::size_t>(z) * sz, end = begin + sz;
    for (std::size_t i = begin; i < end; ++i)
      g.voxels[i] = static_cast<std::uint16_t>(std::min(65535.0f, magnitude[i] * inverse + 0.5f)); // round half up, >= 0
  });
  const auto [lo, hi] = std::minmax_element(g.voxels.begin(), g.voxels.end());
  g.minValue = g.valueScale * static_cast<float>(*lo);
  g.maxValue = g.valueScale * static_cast<float>(*hi);
  return g;
}

Volume requantizeGradient8(const Volume& gradient) {
  Volume g = gradient;
  if (g.empty()) return g;
  const std::uint16_t top = *std::max_element(gradient.voxels.begin(), gradient.voxels.end());
  const float largest = gradient.valueScale * static_cast<float>(top);
  g.valueScale = largest > 0.0f ? largest / 255.0f : 1.0f;
  g.bitsUsed = 8;
  const double ratio = static_cast<double>(gradient.valueScale) / static_cast<double>(g.valueScale);
  std::uint16_t lo = 255, hi = 0;
  for (std::size_t i = 0; i < g.voxels.size(); ++i) {
    const auto s = static_cast<std::uint16_t>(std::min(255L, std::lround(gradient.voxels[i] * ratio)));
    g.voxels[i] = s;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  g.minValue = g.valueScale * lo;
  g.maxValue = g.valueScale * hi;
  return g;
}

} // namespace shapetf
