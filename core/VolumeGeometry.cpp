#include <ShapeTF/core/VolumeGeometry.h>

#include <algorithm>

namespace shapetf {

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

} // namespace shapetf
