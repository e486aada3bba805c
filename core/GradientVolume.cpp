#include <ShapeTF/core/GradientVolume.h>

#include <ShapeTF/core/ThreadPool.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

// Derivative along one axis at index i of n, from the values before, at and after i.
inline float derivative(int i, int n, float before, float at, float after, float spacing) {
  if (n < 2) return 0.0f;
  if (i == 0) return (after - at) / spacing;
  if (i == n - 1) return (at - before) / spacing;
  return (after - before) / (2.0f * spacing);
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
    for (int y = 0; y < ny; ++y) {
      const std::size_t row = static_cast<std::size_t>(z) * sz + static_cast<std::size_t>(y) * sy;
      for (int x = 0; x < nx; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x) * sx;
        const float c = v.voxels[i];
        const float gx = derivative(x, nx, x > 0 ? v.voxels[i - sx] : c, c, x + 1 < nx ? v.voxels[i + sx] : c, v.spacing[0]);
        const float gy = derivative(y, ny, y > 0 ? v.voxels[i - sy] : c, c, y + 1 < ny ? v.voxels[i + sy] : c, v.spacing[1]);
        const float gz = derivative(z, nz, z > 0 ? v.voxels[i - sz] : c, c, z + 1 < nz ? v.voxels[i + sz] : c, v.spacing[2]);
        const float m = scale * std::sqrt(gx * gx + gy * gy + gz * gz);
        magnitude[i] = m;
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
      g.voxels[i] = static_cast<std::uint16_t>(std::min(65535L, std::lround(magnitude[i] * inverse)));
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
