#include <ShapeTF/core/VolumeGeometry.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shapetf {
namespace {

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) m[r][c] += a[r][k] * b[k][c];
  return m;
}

} // namespace

Matrix4 volumeModelMatrix(const std::array<int, 3>& dims, const std::array<float, 3>& spacing) {
  Matrix4 m{};
  for (int d = 0; d < 3; ++d) {
    const float extent = static_cast<float>(std::max(dims[d], 0)) * std::max(spacing[d], 0.0f);
    m[d][d] = extent;
    m[3][d] = -0.5f * extent;
  }
  m[3][3] = 1.0f;
  return m;
}

std::array<float, 3> voxelCentre(const std::array<int, 3>& dims, const std::array<float, 3>& spacing, int i, int j,
                                 int k) {
  const int idx[3] = {i, j, k};
  std::array<float, 3> p{};
  for (int d = 0; d < 3; ++d)
    p[d] = (static_cast<float>(idx[d]) + 0.5f - 0.5f * static_cast<float>(dims[d])) * spacing[d];
  return p;
}

Matrix4 volumeOrientationMatrix(const Volume& volume) {
  Matrix4 m{};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) m[a][c] = volume.direction[a][c];
  m[3][3] = 1.0f;
  return m;
}

bool hasIdentityOrientation(const Volume& volume) {
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      if (std::fabs(volume.direction[a][c] - (a == c ? 1.0f : 0.0f)) > 1e-6f) return false;
  return true;
}

Matrix4 volumePatientMatrix(const Volume& volume) {
  // Texture u to index i = u * dims - 0.5, then index to LPS.
  Matrix4 m{};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) m[a][c] = static_cast<float>(volume.dims[a]) * volume.spacing[a] * volume.direction[a][c];
  for (int c = 0; c < 3; ++c) {
    float t = volume.origin[c];
    for (int a = 0; a < 3; ++a) t -= 0.5f * volume.spacing[a] * volume.direction[a][c];
    m[3][c] = t;
  }
  m[3][3] = 1.0f;
  return m;
}

Matrix4 orientedModelMatrix(const Volume& volume) {
  return multiply(volumeModelMatrix(volume.dims, volume.spacing), volumeOrientationMatrix(volume));
}

void setVolumeOrientation(Volume& volume, const std::array<std::array<double, 3>, 3>& axes,
                          const std::array<double, 3>& origin, const std::string& what) {
  std::array<std::array<double, 3>, 3> u{};
  for (int a = 0; a < 3; ++a) {
    const double len = std::sqrt(axes[a][0] * axes[a][0] + axes[a][1] * axes[a][1] + axes[a][2] * axes[a][2]);
    if (!std::isfinite(len) || len <= 0.0)
      throw Error(what + ": the direction of axis " + std::to_string(a) + " is zero or not finite");
    for (int c = 0; c < 3; ++c) u[a][c] = axes[a][c] / len;
  }
  const double det = u[0][0] * (u[1][1] * u[2][2] - u[1][2] * u[2][1]) - u[0][1] * (u[1][0] * u[2][2] - u[1][2] * u[2][0]) +
                     u[0][2] * (u[1][0] * u[2][1] - u[1][1] * u[2][0]);
  if (std::fabs(det) < 1e-3) throw Error(what + ": the three axis directions are (nearly) coplanar");
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(origin[c])) throw Error(what + ": the origin is not finite");
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) volume.direction[a][c] = static_cast<float>(u[a][c]);
  for (int c = 0; c < 3; ++c) volume.origin[c] = static_cast<float>(origin[c]);
}

} // namespace shapetf
