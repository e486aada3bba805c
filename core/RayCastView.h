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
/// slab's colour with the lighting at the slab's middle, t_k - step / 2 (sample 0: at the sample;
/// the midpoint rule, whose error falls with the square of the step where the back sample's
/// falls with the step: +0.4 to +1.1 dB against the 8x image on the peer benchmark's shaded
/// volumes); a post-classified sample is shaded at itself (core/Compositing.h). Compositing,
/// front to back:
///   - ALPHA: C += (1 - A) c a', A += (1 - A) a'; the fast caster stops once A >= terminationThreshold;
///   - MIP: per-channel maximum of (c a, a) (table alpha, as the slicer);
///   - AIP: sum of (c a, a) h / D, D the extent of the box along n (so, as for the slicer's
///     planes, the mean over all planes across the box; planes a ray misses count as zero).
///
/// Edge refinement (ALPHA only; RayCastParameters::edgeRefinement K >= 2, edgeThreshold T). The
/// data is not linear between samples one step apart where a ray crosses a steep edge (bone next
/// to soft tissue: 1000+ HU within about a voxel), so which part of a narrow TF band (the vessel
/// trapezoid) such a step passes through depends on where the samples fall: rings. Every step from
/// sample k - 1 (table position x_f) to sample k (x_b), k >= 1, with |x_b - x_f| > T N (N the
/// table's entries, so T is a fraction of the LUT's data range [dataMin, dataMax]) is therefore
/// split into K equal sub-steps, with PreIntegrated only where the step's own slab (the lookup
/// below) is not transparent (its values span no visible TF entry; this spares the refinement of
/// the many steps across air, fat and soft tissue that the TF hides): the data is sampled (same interpolation) at the K - 1 inner points
/// t_(k-1) + i step / K, i = 1 .. K - 1, and each sub-step is classified as a whole step is, with
/// the sub-step's length step / K: PreIntegrated, the slab from sub-sample i - 1 to i at the ratio
/// (step / K) / smallest spacing; Post, sub-sample i (i = 1 .. K, sub-sample K being sample k)
/// with its opacity corrected to step / K. Shading is evaluated as for a whole step: at a
/// sub-step's middle (PreIntegrated) or at its sub-sample (Post). Sub-steps are composited front to back in order; a step not refined is exactly as
/// above, so K = 1 gives the unrefined image. A leap (the fast caster's) never refines
/// across the samples it skips; the first sample after a leap refines against the sample before it
/// like any other. MIP and AIP ignore the refinement.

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
  /// Edge refinement's sub-steps K per refined step (the definition above); 1 (or less): off;
  /// more than kMaxEdgeRefinement counts as kMaxEdgeRefinement (edgeRefinementSteps()).
  int edgeRefinement = 1;
  /// Edge refinement's threshold T: a step is refined where its two table positions differ by more
  /// than T times the table's entries (a fraction of the LUT's data range); NaN: never.
  float edgeThreshold = 0.05f;
};

/// The most sub-steps edge refinement splits a step into.
constexpr int kMaxEdgeRefinement = 16;

/// The edge refinement a renderer applies for `p` and a table of `entries` entries: sub-steps K
/// (1: off; edgeRefinement clamped to [1, kMaxEdgeRefinement]; 1 for MIP and AIP and for a NaN
/// threshold) and the table-position difference T N above which a step is refined (T < 0 counts
/// as 0).
struct EdgeRefinement {
  int steps = 1;       ///< K
  float span = 0.0f;   ///< T N, table positions
};
/// See EdgeRefinement.
SHAPETF_EXPORT EdgeRefinement edgeRefinementSteps(const RayCastParameters& p, int entries);

/// One pixel's ray and the samples it takes.
struct RaySegment {
  Vec3 origin;        ///< the near-plane point, object space
  Vec3 direction;     ///< unit
  float first = 0.0f; ///< t of sample 0 (t0 + j h)
  float step = 0.0f;  ///< along the ray: h / cos theta
  float opacityRatio = 1.0f; ///< step / smallest spacing
  int count = 0;      ///< samples; 0 when the ray misses
  int plane = 0;      ///< the lattice plane of sample 0 (j above): a ray's sample k lies on plane + k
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
