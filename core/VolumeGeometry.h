#pragma once
/// \file
/// Where a volume lies in space: the model matrix from its dimensions and spacing, and its patient
/// orientation (Volume::direction, Volume::origin; LPS, see Volume.h).
///
/// Convention: millimetres, the volume centred on the origin, axes along x, y, z. The matrix maps
/// texture coordinates (u, v, w) in [0, 1]^3 (voxel i's centre at u = (i + 0.5) / dims[0]) to
/// p = ((u - 0.5) * dims[0] * spacing[0], ...), so the box spans -extent/2..+extent/2 with
/// extent = dims * spacing. It is stored in Coin's layout (SbMatrix: row vectors, p = t * M, the
/// translation in the last row): m[0][0] = extent x, m[1][1] = extent y, m[2][2] = extent z,
/// m[3] = (-extent x / 2, -extent y / 2, -extent z / 2, 1).
///
/// The renderer draws that centred box and then turns it into the patient frame with
/// volumeOrientationMatrix(): the rotation or reflection of Volume::direction about the box
/// centre. So anterior, left and superior land where they should (LPS world axes) for every
/// reader, while the volume stays centred on the origin (cameras framing the box keep working);
/// the patient origin (a translation) is given by volumePatientMatrix() but not applied.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <array>

namespace shapetf {

/// A 4x4 matrix in Coin's layout (row vectors, translation in the last row), m[row][column].
using Matrix4 = std::array<std::array<float, 4>, 4>;

/// The model matrix above. Dimensions below 1 or non-positive spacings give a zero extent on that
/// axis (the caller validates; loaders never produce them).
SHAPETF_EXPORT Matrix4 volumeModelMatrix(const std::array<int, 3>& dims, const std::array<float, 3>& spacing);

/// The centre of voxel (i, j, k) in mm under the same convention.
SHAPETF_EXPORT std::array<float, 3> voxelCentre(const std::array<int, 3>& dims, const std::array<float, 3>& spacing,
                                                int i, int j, int k);

/// Object space (the centred box) to the patient frame about the centre: row a is
/// Volume::direction[a] (Coin layout, p_patient = p_object * M), no translation.
SHAPETF_EXPORT Matrix4 volumeOrientationMatrix(const Volume& volume);

/// True when Volume::direction is the identity (within 1e-6): nothing to apply.
SHAPETF_EXPORT bool hasIdentityOrientation(const Volume& volume);

/// Texture coordinates [0, 1]^3 to patient LPS mm, the file's full affine: voxel (i, j, k)'s
/// centre lands at origin + sum_a index_a * spacing_a * direction[a].
SHAPETF_EXPORT Matrix4 volumePatientMatrix(const Volume& volume);

/// volumeModelMatrix(dims, spacing) followed by volumeOrientationMatrix(): texture coordinates to
/// the oriented, centred box the renderer draws.
SHAPETF_EXPORT Matrix4 orientedModelMatrix(const Volume& volume);

/// Sets Volume::direction from three axis vectors (any length > 0, normalized here) and
/// Volume::origin. Throws shapetf::Error naming `what` when a vector is zero or not finite, or the
/// three are (nearly) coplanar.
SHAPETF_EXPORT void setVolumeOrientation(Volume& volume, const std::array<std::array<double, 3>, 3>& axes,
                                         const std::array<double, 3>& origin, const std::string& what);

} // namespace shapetf
