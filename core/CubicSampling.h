#pragma once
/// \file
/// Cubic B-spline reconstruction of a volume, shared by the fast CPU ray caster
/// (core/RayCaster.h), the CPU references (core/ReferenceCompositor.h, core/ReferenceRayCaster.h)
/// and mirrored by the GLSL samplers of both GL renderers.
///
/// Why: trilinear reconstruction is only C0. At a sharp edge (a CT's bone-brain boundary, about
/// one voxel of point-spread) the values of a narrow TF band fall into one voxel interval whose
/// linear slope depends on where the edge sits in the voxel, so the band's thickness, and its
/// opacity, change by a factor of about 3 from one voxel layer to the next: concentric
/// "wood-grain" rings that follow the voxel grid (docs/rendering.md, "Voxel-grid rings"). The
/// uniform cubic B-spline is C2, never overshoots (its weights are >= 0 and sum to 1, so a value
/// lies between the smallest and largest of the 4 x 4 x 4 voxels it reads) and varies the band
/// thickness far less (0.55-0.69 voxel instead of 0.24-0.77 at a one-voxel PSF).
///
/// Definition. Voxel i of an axis with n voxels has its centre at texture coordinate
/// (i + 0.5) / n (GL conventions); u = t n - 0.5, i = floor(u), a = u - i. The value is
/// sum over the 4 x 4 x 4 voxels (i - 1 .. i + 2 per axis) of w_x w_y w_z v, with the B-spline
/// weights of a below. It is an approximating filter: at a voxel centre it gives
/// (v[i-1] + 4 v[i] + v[i+1]) / 6, not v[i] (no prefilter: that would bring back overshoot).
/// Borders: voxels outside the volume take the value of the nearest voxel on the face
/// (clamp-to-edge, as GL_CLAMP_TO_EDGE gives the GLSL samplers and as the fast caster's padded
/// copy holds them), so a constant volume stays constant up to and beyond its faces.
/// The gradient is the analytic derivative of the same spline (C1), per voxel along each axis.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <cstddef>

namespace shapetf {

/// The four cubic B-spline weights for voxels i - 1, i, i + 1, i + 2 at fraction a in [0, 1]
/// past voxel i: (1 - a)^3 / 6, (3 a^3 - 6 a^2 + 4) / 6, (-3 a^3 + 3 a^2 + 3 a + 1) / 6, a^3 / 6.
/// Each is >= 0 and they sum to 1.
inline void cubicBSplineWeights(float a, float w[4]) {
  const float b = 1.0f - a, a2 = a * a, a3 = a2 * a;
  w[0] = b * b * b * (1.0f / 6.0f);
  w[1] = (3.0f * a3 - 6.0f * a2 + 4.0f) * (1.0f / 6.0f);
  w[2] = (-3.0f * a3 + 3.0f * a2 + 3.0f * a + 1.0f) * (1.0f / 6.0f);
  w[3] = a3 * (1.0f / 6.0f);
}

/// d/da of cubicBSplineWeights: -(1 - a)^2 / 2, (3 a^2 - 4 a) / 2, (-3 a^2 + 2 a + 1) / 2, a^2 / 2
/// (they sum to 0; the first two are <= 0, the last two >= 0, which the GLSL two-fetch form uses).
inline void cubicBSplineDerivativeWeights(float a, float d[4]) {
  const float b = 1.0f - a, a2 = a * a;
  d[0] = -0.5f * b * b;
  d[1] = 0.5f * (3.0f * a2 - 4.0f * a);
  d[2] = 0.5f * (-3.0f * a2 + 2.0f * a + 1.0f);
  d[3] = 0.5f * a2;
}

/// The cubic B-spline value, in stored-value units, at texture coordinate t of `volume` (see the
/// definition above; any t, borders clamped to the edge). An empty volume gives 0.
SHAPETF_EXPORT float sampleCubic(const Volume& volume, Vec3 t);

/// The analytic gradient of sampleCubic at t: d value / d u per axis, stored-value units per voxel
/// (divide by the spacing for millimetres). An empty volume gives 0.
SHAPETF_EXPORT Vec3 gradientCubic(const Volume& volume, Vec3 t);

/// The cubic B-spline value on a padded copy of a volume whose voxel (x, y, z) lies at
/// volume[x + y sy + z sz] with voxel centres at whole coordinates q: reads the voxels
/// floor(q) - 1 .. floor(q) + 2, which the caller guarantees exist (the fast caster keeps two
/// replicated voxels around the volume). Separable: 16 x-rows of 4, then y, then z.
template <typename T>
inline float cubicPadded(const T* volume, std::ptrdiff_t sy, std::ptrdiff_t sz, float qx, float qy, float qz) {
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy), iz = static_cast<int>(qz);
  float wx[4], wy[4], wz[4];
  cubicBSplineWeights(qx - static_cast<float>(ix), wx);
  cubicBSplineWeights(qy - static_cast<float>(iy), wy);
  cubicBSplineWeights(qz - static_cast<float>(iz), wz);
  const T* base = volume + (ix - 1) + (iy - 1) * sy + (iz - 1) * sz;
  float sum = 0.0f;
  for (int k = 0; k < 4; ++k) {
    float plane = 0.0f;
    for (int j = 0; j < 4; ++j) {
      const T* r = base + j * sy + k * sz;
      plane += wy[j] * (wx[0] * static_cast<float>(r[0]) + wx[1] * static_cast<float>(r[1]) +
                        wx[2] * static_cast<float>(r[2]) + wx[3] * static_cast<float>(r[3]));
    }
    sum += wz[k] * plane;
  }
  return sum;
}

/// The analytic gradient of cubicPadded at q, stored-value units per voxel, into g[0..2]; one
/// pass over the same 64 voxels.
template <typename T>
inline void cubicGradientPadded(const T* volume, std::ptrdiff_t sy, std::ptrdiff_t sz, float qx, float qy, float qz, float g[3]) {
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy), iz = static_cast<int>(qz);
  float wx[4], wy[4], wz[4], dx[4], dy[4], dz[4];
  const float ax = qx - static_cast<float>(ix), ay = qy - static_cast<float>(iy), az = qz - static_cast<float>(iz);
  cubicBSplineWeights(ax, wx);
  cubicBSplineWeights(ay, wy);
  cubicBSplineWeights(az, wz);
  cubicBSplineDerivativeWeights(ax, dx);
  cubicBSplineDerivativeWeights(ay, dy);
  cubicBSplineDerivativeWeights(az, dz);
  const T* base = volume + (ix - 1) + (iy - 1) * sy + (iz - 1) * sz;
  float gx = 0.0f, gy = 0.0f, gz = 0.0f;
  for (int k = 0; k < 4; ++k) {
    float px = 0.0f, py = 0.0f, pz = 0.0f;
    for (int j = 0; j < 4; ++j) {
      const T* r = base + j * sy + k * sz;
      const float v[4] = {static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2]), static_cast<float>(r[3])};
      const float rowW = wx[0] * v[0] + wx[1] * v[1] + wx[2] * v[2] + wx[3] * v[3];
      const float rowD = dx[0] * v[0] + dx[1] * v[1] + dx[2] * v[2] + dx[3] * v[3];
      px += wy[j] * rowD;
      py += dy[j] * rowW;
      pz += wy[j] * rowW;
    }
    gx += wz[k] * px;
    gy += wz[k] * py;
    gz += dz[k] * pz;
  }
  g[0] = gx;
  g[1] = gy;
  g[2] = gz;
}

} // namespace shapetf
