#pragma once
/// \file
/// The ray-casting definition shared by the fast CPU ray caster (core/RayCaster.h), the CPU
/// reference (core/ReferenceRayCaster.h) and the GLSL ray caster: which rays, which samples.
///
/// Rays. Pixel (x, y) of a width x height image (y from the bottom row) has the normalized device
/// coordinates u = 2 (x + 0.5) / width - 1, v = 2 (y + 0.5) / height - 1. Its ray starts on the near
/// plane, at ndcToObject applied to (u, v, -1), and runs towards (u, v, +1) (the far plane), in the
/// volume's object space (the space of volumeBox(), millimetres). ndcToObject is the inverse of
/// model * view * projection in Coin's layout (row vectors, p' = p M, translation in row 3),
/// followed by the division by w; orthographic and perspective cameras work alike.
///
/// Segment. The ray's part inside the volume box, the near/far planes, every clip plane
/// (half-space a x + b y + c z + d >= 0 in object space, the form glClipPlane keeps) and, where a
/// depth image is given, before the opaque geometry: the depth image holds the window depth
/// z in [0, 1] of the pixel (glDepthRange 0..1), the ray ends at the object point of (u, v, 2 z - 1).
/// Distances t are millimetres along the unit ray direction from the near-plane point.
///
/// Samples. With h = sampleDistance * (smallest voxel spacing) and n the view axis (the ray through
/// the image centre), the samples lie on the planes perpendicular to n at d = dNear + (m + 0.5 + j) h
/// (m whole) along n, dNear the box's nearest corner along n: where the slicer puts its slices, so
/// both renderers alias alike (entry-anchored samples would draw rings that follow the box faces).
/// A ray at angle theta to n steps h / cos theta from its first plane inside the segment
/// [t0, t1] to its last. j = 0, or with jitter j = jitterOffset(x, y) in [0, 1), a fixed per-pixel
/// hash (the same every frame, so still images are reproducible; noise instead of rings).
/// Each sample is trilinear with GL texture conventions, post-classified (core/Classification.h),
/// optionally shaded (core/Compositing.h), its opacity corrected to the real step along the ray:
/// a' = 1 - (1 - a)^(step / smallest spacing). With classification PreIntegrated (ALPHA only)
/// sample k instead stands for the slab from sample k - 1 (front) to sample k (back), one step
/// long: its premultiplied (c a, a) is the bilinear lookup of core/PreIntegratedTable.h for the two
/// values at the ratio step / smallest spacing, the table spanning the values present in the volume
/// at chooseSize(span, preIntegrationQuality); sample 0 has front = back. Shading multiplies the
/// slab's colour at its back sample (core/Compositing.h). Compositing, front to back:
///   - ALPHA: C += (1 - A) c a', A += (1 - A) a'; the fast caster stops once A >= terminationThreshold;
///   - MIP: per-channel maximum of (c a, a) (table alpha, as the slicer);
///   - AIP: sum of (c a, a) h / D, D the extent of the box along n (so, as for the slicer's
///     planes, the mean over all planes across the box; planes a ray misses count as zero).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/VolumeGeometry.h>

#include <cstdint>
#include <vector>

namespace shapetf {

/// The half-space a x + b y + c z + d >= 0 (object space) is kept.
struct ClipPlane {
  float a = 0.0f; ///< x coefficient of the plane's normal
  float b = 0.0f; ///< y coefficient
  float c = 1.0f; ///< z coefficient
  float d = 0.0f; ///< offset, millimetres times the normal's length
};

/// One image's rays: its size, the inverse matrix that unprojects it, and what cuts the rays.
struct RayCastView {
  /// Image width, pixels (<= 0: an empty image).
  int width = 0;
  /// Image height, pixels (<= 0: an empty image).
  int height = 0;
  /// Inverse of model * view * projection (Coin layout), normalized device coordinates to object space.
  Matrix4 ndcToObject{};
  /// Empty, or width * height window depths (rows bottom to top) of opaque geometry.
  std::vector<float> depth;
  /// The active clip planes, object space; every one cuts every ray.
  std::vector<ClipPlane> clipPlanes;
};

/// How the rays are sampled, classified and composited (the definition above).
struct RayCastParameters {
  /// ALPHA (front to back), MIP or AIP.
  CompositingMode mode = CompositingMode::Alpha;
  /// Headlight Blinn-Phong from central differences (ALPHA only; off by default).
  ShadingParameters shading;
  /// Distance between samples in units of the smallest voxel spacing, > 0.
  float sampleDistance = 1.0f;
  /// ALPHA only: a ray stops once its opacity reaches this (1 or more: never).
  float terminationThreshold = 0.99f;
  /// Leap over cells of the occupancy grid that the table makes fully transparent.
  bool skipEmptySpace = true;
  /// Shift each ray's samples by jitterOffset(x, y) of a step.
  bool jitter = false;
  /// ALPHA only (MIP and AIP always classify post): one sample's LUT entry, or the slab between
  /// consecutive samples.
  ClassificationMode classification = ClassificationMode::Post;
  /// Grid size of the pre-integrated table, in [0, 1] (PreIntegratedTable::chooseSize).
  float preIntegrationQuality = 0.5f;
  /// Reconstruction of every sample and of the shading gradient (core/CubicSampling.h for Cubic).
  Interpolation interpolation = Interpolation::Linear;
};

/// One pixel's ray and the samples it takes.
struct RaySegment {
  Vec3 origin;        ///< the near-plane point, object space
  Vec3 direction;     ///< unit
  float first = 0.0f; ///< t of sample 0 (t0 + j h)
  float step = 0.0f;  ///< along the ray: h / cos theta
  float opacityRatio = 1.0f; ///< step / smallest spacing
  int count = 0;      ///< samples; 0 when the ray misses
  float aipWeight = 0.0f; ///< h / D
};

/// p (u, v, z) through ndcToObject, divided by w.
SHAPETF_EXPORT Vec3 unprojectNdc(const Matrix4& ndcToObject, float u, float v, float z);

/// The view axis n: the unit direction of the ray through the image centre.
SHAPETF_EXPORT Vec3 viewAxis(const RayCastView& view);

/// The fixed per-pixel jitter in [0, 1): an integer hash of (x, y) (the GLSL ray caster computes
/// the same hash).
SHAPETF_EXPORT float jitterOffset(int x, int y);

/// Pixel (x, y)'s segment through `box` for the definition above; `voxel` is the smallest spacing.
SHAPETF_EXPORT RaySegment raySegment(const RayCastView& view, const Box& box, float voxel, const RayCastParameters& p,
                                     int x, int y);

/// Inverse of a 4x4 matrix (Coin layout); false when it is singular.
SHAPETF_EXPORT bool invertMatrix(const Matrix4& m, Matrix4& inverse);
/// a * b (Coin layout: p (a b) = (p a) b).
SHAPETF_EXPORT Matrix4 multiplyMatrix(const Matrix4& a, const Matrix4& b);

} // namespace shapetf
