#pragma once
/// \file
/// What the volume renderers composite and how, shared by the GL renderer and the CPU reference.
///
/// Every sample is classified (core/Classification.h) into colour c and opacity a and enters the
/// accumulation as the premultiplied (c * a', a'):
///   - Alpha: emission-absorption, back to front, "over": C = c a' + (1 - a') C, with a' the
///     opacity corrected for the distance between samples along the ray;
///   - Mip: maximum intensity projection, per channel maximum of (c a, a) with the table's a;
///   - Aip: average intensity projection, the sum of (c a, a) / (number of slice planes), i.e. the
///     mean over all planes across the volume (planes a ray does not meet count as zero).
/// The pixel is then C + (1 - A) * background.
///
/// Pre-integrated Alpha: a slice at ray point p stands for the slab from p - L/2 to p + L/2 along
/// the ray (L the distance between planes along this ray), clipped to the volume box, so that the
/// slabs of neighbouring planes abut and tile the ray inside the box exactly (a plane just outside
/// the box contributes its slab's inside part). The slab is cut into m equal parts (m =
/// SoVolumeSlicer::slabSamples), each classified from the samples at its two ends
/// (core/PreIntegratedTable.h) and composited front to back.
/// Shading multiplies the slab's premultiplied colour as it does a sample's, with the normal at p:
/// rgb' = min(rgb * (ambient + diffuse |n.l|) + specular |n.h|^shininess * alpha, alpha).
///
/// Shading (optional, Alpha only): Blinn-Phong with a headlight, the normal from central
/// differences of the data one voxel apart (scaled by the spacing), two-sided:
/// c' = c * (ambient + diffuse * |n.l|) + specular * |n.h|^shininess, h = l for a headlight;
/// where the gradient is too small to define a normal (below gradientThreshold, in stored-value
/// units per millimetre) c stays unshaded. With Interpolation::Cubic the normal is the analytic
/// gradient of the cubic B-spline (core/CubicSampling.h) at the sample instead, in the same units.
///
/// Reconstruction (Interpolation): every sample value, linear or cubic, follows core/CubicSampling.h
/// or GL's trilinear filter; the choice applies to every mode, both classifications and shading.

namespace shapetf {

/// What a ray accumulates (see the file description).
enum class CompositingMode {
  Alpha, ///< emission-absorption ("over")
  Mip,   ///< maximum intensity projection
  Aip    ///< average intensity projection
};

/// How Alpha compositing classifies: Post, one sample per slice (core/Classification.h), or
/// PreIntegrated, the slab between the samples half a slice in front of and behind the slice
/// (core/PreIntegratedTable.h). Mip and Aip always classify post.
enum class ClassificationMode {
  Post,         ///< one LUT entry per sample
  PreIntegrated ///< the pre-integrated slab between two samples
};

/// How the renderers reconstruct the volume between voxel centres: Linear (trilinear, GL's
/// filter: C0, 8 voxels a sample) or Cubic (the uniform cubic B-spline of core/CubicSampling.h:
/// C2, no overshoot, 64 voxels a sample, 8 trilinear fetches on the GPU; it removes the
/// voxel-grid rings of narrow TF bands at sharp edges, docs/rendering.md).
enum class Interpolation {
  Linear, ///< trilinear
  Cubic   ///< cubic B-spline (core/CubicSampling.h)
};

/// Blinn-Phong headlight shading parameters (see the file description).
struct ShadingParameters {
  bool enabled = false;            ///< shade at all (Alpha only)
  float ambient = 0.3f;            ///< light factor where the normal faces away
  float diffuse = 0.7f;            ///< weight of |n.l|
  float specular = 0.25f;          ///< weight of the highlight |n.h|^shininess
  float shininess = 16.0f;         ///< highlight exponent
  float gradientThreshold = 1e-3f; ///< smallest gradient length (stored value / 65535 per mm) that defines a normal
};

} // namespace shapetf
