#pragma once
/// \file
/// Where a volume lies in space: the model matrix from its dimensions and spacing.
///
/// Convention: millimetres, the volume centred on the origin, axes along x, y, z. The matrix maps
/// texture coordinates (u, v, w) in [0, 1]^3 (voxel i's centre at u = (i + 0.5) / dims[0]) to
/// p = ((u - 0.5) * dims[0] * spacing[0], ...), so the box spans -extent/2..+extent/2 with
/// extent = dims * spacing. It is stored in Coin's layout (SbMatrix: row vectors, p = t * M, the
/// translation in the last row): m[0][0] = extent x, m[1][1] = extent y, m[2][2] = extent z,
/// m[3] = (-extent x / 2, -extent y / 2, -extent z / 2, 1).

#include <ShapeTF/ShapeTFExport.h>

#include <array>

namespace shapetf {

using Matrix4 = std::array<std::array<float, 4>, 4>;

/// The model matrix above. Dimensions below 1 or non-positive spacings give a zero extent on that
/// axis (the caller validates; loaders never produce them).
SHAPETF_EXPORT Matrix4 volumeModelMatrix(const std::array<int, 3>& dims, const std::array<float, 3>& spacing);

/// The centre of voxel (i, j, k) in mm under the same convention.
SHAPETF_EXPORT std::array<float, 3> voxelCentre(const std::array<int, 3>& dims, const std::array<float, 3>& spacing,
                                                int i, int j, int k);

} // namespace shapetf
