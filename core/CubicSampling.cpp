#include <ShapeTF/core/CubicSampling.h>

#include <algorithm>
#include <cmath>

namespace shapetf {
namespace {

// The four clamped voxel indices and the fraction along one axis at texture coordinate t.
void axisTaps(float t, int n, int index[4], float& fraction) {
  const float u = t * static_cast<float>(n) - 0.5f;
  const float f = std::floor(u);
  fraction = u - f;
  const int i = static_cast<int>(f);
  for (int k = 0; k < 4; ++k) index[k] = std::clamp(i - 1 + k, 0, n - 1);
}

// The direct 64-term sum with per-axis weights (value or derivative weights per axis), written
// without the padded copy so that the references do not share the fast caster's indexing.
float weightedSum(const Volume& volume, const int ix[4], const int iy[4], const int iz[4], const float wx[4],
                  const float wy[4], const float wz[4]) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        sum += static_cast<double>(wx[i]) * wy[j] * wz[k] * volume.at(ix[i], iy[j], iz[k]);
  return static_cast<float>(sum);
}

} // namespace

float sampleCubic(const Volume& volume, Vec3 t) {
  if (volume.empty()) return 0.0f;
  int ix[4], iy[4], iz[4];
  float ax, ay, az, wx[4], wy[4], wz[4];
  axisTaps(t.x, volume.dims[0], ix, ax);
  axisTaps(t.y, volume.dims[1], iy, ay);
  axisTaps(t.z, volume.dims[2], iz, az);
  cubicBSplineWeights(ax, wx);
  cubicBSplineWeights(ay, wy);
  cubicBSplineWeights(az, wz);
  return weightedSum(volume, ix, iy, iz, wx, wy, wz);
}

Vec3 gradientCubic(const Volume& volume, Vec3 t) {
  if (volume.empty()) return {};
  int ix[4], iy[4], iz[4];
  float ax, ay, az, wx[4], wy[4], wz[4], dx[4], dy[4], dz[4];
  axisTaps(t.x, volume.dims[0], ix, ax);
  axisTaps(t.y, volume.dims[1], iy, ay);
  axisTaps(t.z, volume.dims[2], iz, az);
  cubicBSplineWeights(ax, wx);
  cubicBSplineWeights(ay, wy);
  cubicBSplineWeights(az, wz);
  cubicBSplineDerivativeWeights(ax, dx);
  cubicBSplineDerivativeWeights(ay, dy);
  cubicBSplineDerivativeWeights(az, dz);
  return {weightedSum(volume, ix, iy, iz, dx, wy, wz), weightedSum(volume, ix, iy, iz, wx, dy, wz),
          weightedSum(volume, ix, iy, iz, wx, wy, dz)};
}

} // namespace shapetf
